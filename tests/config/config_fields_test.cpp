// The config's key tables: the reference tables of docs/reference/config.md are theirs, every
// key of every `init` template is one of their rows and inside its range, and the parsers
// refuse what the rows refuse (each numeric row with a bound, just outside it), name the
// nearest row for an unknown key, and take the rows' defaults for absent keys.
#include "sailcone/config/config_fields.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/templates.hpp"
#include "sailcone/config/trade_config.hpp"

namespace sailcone::config {
namespace {

using nlohmann::json;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool has_section(std::string_view path) {
  for (const SectionDoc& s : config_sections()) {
    if (s.path == path) return true;
  }
  return false;
}

// The docs are generated from the tables: a row added, renamed or given another range or
// default changes config.md, and this test says so. SAILCONE_UPDATE_DOCS=1 rewrites the file.
TEST(ConfigFields, TheReferenceTablesOfConfigMdAreTheTables) {
  const std::string path = std::string(SAILCONE_SOURCE_DIR) + "/docs/reference/config.md";
  const std::string md = read_text(path);
  const std::string generated = with_generated_tables(md);
  if (generated != md && std::getenv("SAILCONE_UPDATE_DOCS")) {
    std::ofstream(path, std::ios::binary) << generated;
    GTEST_SKIP() << "rewrote " << path;
  }
  EXPECT_EQ(generated, md) << "docs/reference/config.md's tables differ from the field tables; rerun this test "
                              "with SAILCONE_UPDATE_DOCS=1 to regenerate them";
  for (const SectionDoc& s : config_sections()) {
    EXPECT_NE(md.find("<!-- fields: " + s.path + " -->"), std::string::npos)
        << "config.md has no generated table of " << s.path;
  }
}

TEST(ConfigFields, TheGeneratorReplacesOnlyBetweenItsMarkers) {
  const std::string md = "before\n<!-- fields: trade.maps -->\nold\n<!-- end fields -->\nafter\n";
  const std::string out = with_generated_tables(md);
  EXPECT_EQ(out.rfind("before\n<!-- fields: trade.maps -->\n| key |", 0), 0u) << out;
  EXPECT_NE(out.find("| `x` | string |"), std::string::npos) << out;
  EXPECT_EQ(out.find("old"), std::string::npos);
  EXPECT_NE(out.find("<!-- end fields -->\nafter\n"), std::string::npos);
  EXPECT_THROW((void)with_generated_tables("<!-- fields: trade.nothing -->\n<!-- end fields -->"),
               std::invalid_argument);
  EXPECT_THROW((void)with_generated_tables("<!-- fields: trade.maps -->\nno end"), std::invalid_argument);
}

TEST(ConfigFields, RangesReadAsTheReferenceWritesThem) {
  EXPECT_EQ(range_table_text({0.0, unbounded, false}), "> 0");
  EXPECT_EQ(range_table_text({0.0, unbounded}), "≥ 0");
  EXPECT_EQ(range_table_text({0.0, 1.0, true, false}), "[0, 1)");
  EXPECT_EQ(range_table_text({1e3, 1e13}), "[1000, 1e13]");
  EXPECT_EQ(range_table_text({1e-14, 1e-3}), "[1e-14, 0.001]");
  EXPECT_EQ(range_table_text({}), "—");
}

/// The section an object under key `key` of section `at` is read with, if any.
std::string child_section(const std::string& at, const std::string& key) {
  if (has_section(at + "." + key)) return at + "." + key;
  if (key == "offset_from" || key == "target" || key == "reference") return "orientation";
  if (at == "trade.uncertainty" && key == "box") return "uncertainty";
  if (at.rfind("uncertainty", 0) == 0 && key != "solar_activity") return "uncertainty.interval";
  return "";
}

/// Every key of `obj` is a row of section `at`, every number of a numeric row is in range;
/// objects recurse into their sections. Returns how many keys it checked.
int check_against_tables(const json& obj, const std::string& at) {
  const SectionDoc s = config_section(at);
  int checked = 0;
  for (const auto& [key, value] : obj.items()) {
    const FieldDoc* row = nullptr;
    for (const FieldDoc& f : s.fields) {
      if (f.key == key) row = &f;
    }
    EXPECT_NE(row, nullptr) << at << "." << key << " is no row of its table";
    if (!row) continue;
    ++checked;
    if (row->kind == FieldKind::number || row->kind == FieldKind::integer) {
      EXPECT_TRUE(value.is_number()) << at << "." << key;
      const double v = value.get<double>();
      const Range& r = row->range;
      EXPECT_TRUE((r.lo_inclusive ? v >= r.lo : v > r.lo) && (r.hi_inclusive ? v <= r.hi : v < r.hi))
          << at << "." << key << " = " << v << " is outside " << range_table_text(r);
    }
    if (value.is_object()) {
      const std::string child = child_section(at, key);
      if (!child.empty()) checked += check_against_tables(value, child);
    }
  }
  return checked;
}

// The templates `sailcone init` writes use only the tables' keys, inside their ranges.
TEST(ConfigFields, EveryInitTemplateKeyIsARowInsideItsRange) {
  int checked = 0;
  for (const std::string_view kind : template_kinds) {
    const json t = json::parse(template_config(kind));
    if (t.contains("simulation")) checked += check_against_tables(t["simulation"], "simulation");
    if (t.contains("trade")) checked += check_against_tables(t["trade"], "trade");
  }
  EXPECT_GT(checked, 20);
}

json simulation_template() {
  return json::parse(template_config("simulation"));
}

/// Where a row of a simulation section sits in a config (the orientation: under controls.target).
json::json_pointer pointer_of(const std::string& section, std::string_view key) {
  std::string p = section == "orientation" ? "/simulation/controls/target" : "";
  if (section != "orientation") {
    for (const char c : section) p += c == '.' ? '/' : c;
    p = "/" + p;
  }
  return json::json_pointer(p + "/" + std::string(key));
}

// Each numeric row of the simulation's sections refuses a value just outside its range, with
// its key path: the check is the table's, not a list written beside it.
TEST(ConfigFields, EverySimulationRowRefusesAValueOutsideItsRange) {
  int tried = 0;
  for (const SectionDoc& s : simulation_sections()) {
    if (s.path.rfind("simulation.monte_carlo", 0) == 0) continue;  // read only with --monte-carlo
    for (const FieldDoc& f : s.fields) {
      if (f.kind != FieldKind::number && f.kind != FieldKind::integer) continue;
      for (const double bad : {f.range.lo - 1.0 - std::abs(f.range.lo), f.range.hi + 1.0 + std::abs(f.range.hi)}) {
        if (!std::isfinite(bad)) continue;
        json j = simulation_template();
        const json::json_pointer at = pointer_of(s.path, f.key);
        // A key with a second form is given alone.
        for (const auto& [a, b] : s.exclusive) {
          if (f.key == a || f.key == b) j[at.parent_pointer()].erase(std::string(f.key == a ? b : a));
        }
        if (s.path == "simulation.initial" && (f.key == "offset_deg" || f.key == "offset_direction_deg")) {
          j[at.parent_pointer()]["offset_from"] = {{"beta", 1.0}};
          j[at.parent_pointer()].erase("beta");
        }
        j[at] = bad;
        std::string what = "no error";
        try {
          (void)parse_simulation(j, "test");
        } catch (const std::invalid_argument& e) {
          what = e.what();
        }
        const std::string path =
            (s.path == "orientation" ? "simulation.controls.target" : s.path) + "." + std::string(f.key);
        EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << path << " = " << bad << ": " << what;
        EXPECT_NE(what.find("got"), std::string::npos) << what;
        ++tried;
      }
    }
  }
  EXPECT_GT(tried, 30);
}

TEST(ConfigFields, AnUnknownKeyNamesTheNearestRowOfItsSection) {
  json j = simulation_template();
  j["simulation"]["controls"]["damping_gian"] = 1.0;
  try {
    (void)parse_simulation(j, "test");
    FAIL() << "accepted an unknown key";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "simulation.controls.damping_gian: unknown key; did you mean 'damping_gain'?");
  }
  json t = json::parse(template_config("trade"));
  t["trade"]["optimization"] = {{"gain_bund", 1.0}};
  try {
    (void)parse_trade(t, "test");
    FAIL() << "accepted an unknown key";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "trade.optimization.gain_bund: unknown key; did you mean 'gain_bound'?");
  }
}

// An absent key takes its row's default: the numbers of the reference table are the parser's.
TEST(ConfigFields, AnAbsentKeyTakesItsRowsDefault) {
  json j = simulation_template();
  for (const char* k : {"duration_orbits", "samples_per_orbit"}) j["simulation"].erase(k);
  j["simulation"].erase("metrics");
  const SimulationSpec s = parse_simulation(j, "test");
  const SectionDoc top = config_section("simulation");
  const auto dflt = [&](const SectionDoc& sec, std::string_view key) {
    for (const FieldDoc& f : sec.fields) {
      if (f.key == key) return f.default_value.value();
    }
    throw std::logic_error("no row");
  };
  EXPECT_EQ(s.integration.duration_orbits, dflt(top, "duration_orbits"));
  EXPECT_EQ(s.integration.samples_per_orbit, dflt(top, "samples_per_orbit"));
  EXPECT_EQ(s.integration.relative_tolerance, dflt(top, "relative_tolerance"));
  EXPECT_EQ(s.integration.absolute_tolerance, dflt(top, "absolute_tolerance"));
  EXPECT_EQ(s.integration.max_rhs_evaluations, dflt(top, "max_rhs_evaluations"));
  EXPECT_EQ(s.metrics.last_orbits, dflt(config_section("simulation.metrics"), "last_orbits"));
  EXPECT_EQ(s.plant.imperfections.misalign_rotation, 0.0);
}

TEST(ConfigFields, AnUnknownSectionIsRefusedWithTheList) {
  try {
    (void)config_section("simulation.nothing");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.controls"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sailcone::config
