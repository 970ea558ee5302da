// `sailcone season` through the command line: the documents it writes (schema sailcone.season,
// the per-date fields the issue names, a CSV row per date, the figure) and its bad input: a
// one-line message naming the flag or key, the range and the value; exit 2; nothing written
// (an existing output kept).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_call.hpp"
#include "support/temp_dir.hpp"

namespace sailcone::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string season_config = std::string(SAILCONE_SOURCE_DIR) + "/analysis/season-fig8-dawn-dusk.json";

TEST(SeasonCli, WritesOneRecordPerDateWithTheNamedFields) {
  const fs::path dir = test::fresh_dir("season_cli") / "out";
  const auto r = test::call_cli({"season", season_config, "--from", "2027-03-20", "--to", "2027-07-18", "--step-days",
                                 "30", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const json doc = json::parse(test::slurp(dir / "season.json"));
  EXPECT_EQ(doc["schema"], "sailcone.season");
  ASSERT_EQ(doc["records"].size(), 5u);  // Mar 20, Apr 19, May 19, Jun 18, Jul 18
  for (const auto& rec : doc["records"]) {
    for (const char* key : {"date", "sun_angle_to_orbit_normal_deg", "eclipse_fraction", "pointing_error_mean_deg",
                            "pointing_error_peak_to_peak_deg", "stable", "raise_rate_km_per_day"}) {
      EXPECT_TRUE(rec.contains(key)) << key;
    }
  }
  EXPECT_EQ(doc["records"][0]["date"], "2027-03-20T00:00:00Z");
  EXPECT_EQ(doc["records"][4]["date"], "2027-07-18T00:00:00Z");
  // June: the dawn-dusk orbit's eclipse season; March: none.
  EXPECT_EQ(doc["records"][0]["eclipse_fraction"], 0.0);
  EXPECT_GT(doc["records"][3]["eclipse_fraction"].get<double>(), 0.15);
  const std::string csv = test::slurp(dir / "season.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_EQ(csv.rfind("date,julian_date,sun_angle_to_orbit_normal_deg,", 0), 0u);
  EXPECT_GT(fs::file_size(dir / "season.png"), 10000u);
  EXPECT_TRUE(fs::exists(dir / "season.svg"));
}

TEST(SeasonCli, BadInputIsOneLineExitTwoAndWritesNothing) {
  const fs::path base = test::fresh_dir("season_bad");
  const std::string circle = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json";
  json eccentric = json::parse(test::slurp(season_config));
  eccentric["orbit"]["eccentricity"] = 0.5;
  const std::string ecc_file = (base / "eccentric.json").string();
  std::ofstream(ecc_file) << eccentric.dump();
  struct Bad {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Bad> cases{
      {{"season", season_config, "--from", "2027-02-30"}, "--from: "},
      {{"season", season_config, "--from", "1900-01-01"}, "--from: "},
      {{"season", season_config, "--from", "2027-05-01", "--to", "2027-04-01"}, "--to: must be after"},
      {{"season", season_config, "--step-days", "0"},
       "--step-days: must be in [0.0416667, 366] (1 h to a year), got 0"},
      {{"season", season_config, "--from", "2049-12-01"}, "(the default: a year after --from)"},
      {{"season", circle}, "orbit: a season needs an orbit placed among the seasons"},
      {{"season", ecc_file}, "orbit.eccentricity: must be in [0, 0.5), got 0.5"},
  };
  for (const Bad& b : cases) {
    const fs::path out = base / "out";
    std::vector<std::string> args = b.args;
    args.insert(args.end(), {"--out", out.string()});
    const auto r = test::call_cli(args);
    EXPECT_EQ(r.code, 2) << b.message << "\n" << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << "expected: " << b.message << "\n     got: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << b.message;
  }
  // An existing season is kept when the next run is refused.
  const fs::path kept = base / "kept";
  fs::create_directories(kept);
  std::ofstream(kept / "season.json") << "previous";
  const auto r = test::call_cli({"season", season_config, "--step-days", "-1", "--out", kept.string(), "--force"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(test::slurp(kept / "season.json"), "previous");
}

// A tilted control torque (Fig. 10's full misalignment) is no longer refused: the records carry
// the invariant torus (its termination, nodes, rotation number and normal exponents), the
// verdict from the exponents and no subharmonic, and the document says the responses are tori.
TEST(SeasonCli, ATiltedTorquesSeasonRecordsItsTori) {
  const fs::path dir = test::fresh_dir("season_cli_tilt") / "out";
  const std::string tilted = std::string(SAILCONE_SOURCE_DIR) + "/analysis/season-fig10-dawn-dusk.json";
  const auto r = test::call_cli(
      {"season", tilted, "--from", "2027-03-20", "--to", "2027-04-19", "--step-days", "30", "--out", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("responses: invariant tori"), std::string::npos) << r.out;
  const json doc = json::parse(test::slurp(dir / "season.json"));
  EXPECT_EQ(doc["quasi_periodic"], true);
  EXPECT_NE(doc["quasi_periodic_reason"].get<std::string>().find("simulation.imperfections.misalign_tilt_deg"),
            std::string::npos);
  EXPECT_NE(doc["method"]["response"].get<std::string>().find("invariant torus"), std::string::npos);
  ASSERT_EQ(doc["records"].size(), 2u);
  for (const auto& rec : doc["records"]) {
    ASSERT_EQ(rec["found"], true) << rec.dump();
    EXPECT_EQ(rec["torus"]["termination"], "converged");
    EXPECT_GE(rec["torus"]["nodes"].get<int>(), 11);
    EXPECT_EQ(rec["torus"]["normal_exponents_per_orbit"].size(), 5u);
    // The torus's field names are those of periodic's and continue's torus documents.
    EXPECT_NEAR(rec["torus"]["rotation_number_turns_per_orbit"].get<double>(), -1.3846, 0.05);
    EXPECT_TRUE(rec["subharmonic"].is_null());
    EXPECT_EQ(rec["verdict"], "stable");
    // The largest normal exponent's multiplier modulus.
    EXPECT_NEAR(rec["max_multiplier_modulus"].get<double>(),
                std::exp(rec["torus"]["normal_exponents_per_orbit"][0].get<double>()), 1e-15);
    // The tilt's ripple over Fig. 8's orbit-periodic response (0.34 deg on March 20 with the rotation alone).
    EXPECT_GT(rec["pointing_error_peak_to_peak_deg"].get<double>(), 0.4);
  }
  const std::string csv = test::slurp(dir / "season.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
}

TEST(SeasonCli, ClosedFormCommandsSayWhenTheOrbitIsOutsideTheirQuestion) {
  const fs::path dir = test::fresh_dir("scope_note");
  json ecc = json::parse(test::slurp(std::string(SAILCONE_SOURCE_DIR) + "/analysis/paper-example.json"));
  ecc["environment"] = {{"atmosphere", "vallado"}};
  ecc["orbit"]["eccentricity"] = 0.01;
  const std::string file = (dir / "ecc.json").string();
  std::ofstream(file) << ecc.dump();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"params", "--config", file},
        {"equilibria", "--config", file, "--spin", "-1.036"},
        {"bifurcation", "--config", file, "--points", "11", "--out", (dir / "b").string()}}) {
    const auto r = test::call_cli(args);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: orbit: this case's orbit is eccentric (e = 0.01); the closed forms"),
              std::string::npos)
        << args[0] << ": " << r.err;
  }
  const json doc = json::parse(test::slurp(dir / "b" / "bifurcation.json"));
  EXPECT_NE(doc["case"]["closed_form_scope"].get<std::string>().find("circle of the same semi-major axis"),
            std::string::npos);
  // The paper's own case: no note.
  const auto r = test::call_cli({"equilibria", "--spin", "-1.036"});
  EXPECT_EQ(r.err, "");
}

}  // namespace
}  // namespace sailcone::cli
