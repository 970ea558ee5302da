#include "sailcone/output/trade_points_csv.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/exceptions.hpp"
#include "sailcone/output/io_error.hpp"

namespace sailcone::output {

namespace {

using nlohmann::json;

/// Column name and the JSON pointer it is read from (in the record).
struct Column {
  std::string_view name;
  std::string_view pointer;
};

// One table of the columns, so that the header and the rows cannot drift apart.
constexpr std::array<Column, 43> columns{{
    {"index", "/index"},
    {"altitude_m", "/inputs/altitude"},
    {"cm_offset_m", "/inputs/cm_offset"},
    {"sail_area_m2", "/inputs/sail_area"},
    {"sail_mass_kg", "/inputs/sail_mass"},
    {"bus_mass_kg", "/inputs/bus_mass"},
    {"drag_coefficient", "/inputs/drag_coefficient"},
    {"specular_fraction", "/inputs/specular_fraction"},
    {"atmosphere", "/inputs/atmosphere"},
    {"density_kg_per_m3", "/inputs/density"},
    {"spin_ratio", "/inputs/spin_ratio"},
    {"target_beta_rad", "/inputs/target_beta"},
    {"method", "/method"},
    {"tau_am_N_m", "/coefficients/tau_am"},
    {"tau_sm_N_m", "/coefficients/tau_sm"},
    {"tau_gm_N_m", "/coefficients/tau_gm"},
    {"inertia_normal_kg_m2", "/coefficients/inertia_normal"},
    {"inertia_transverse_kg_m2", "/coefficients/inertia_transverse"},
    {"orbit_rate_rad_per_s", "/coefficients/orbit_rate"},
    {"equilibria", ""},         // count
    {"stable_equilibria", ""},  // count
    {"class", "/class"},
    {"best_raising_id", "/best_raising/id"},
    {"best_raising_beta_rad", "/best_raising/beta"},
    {"best_raising_phi_rad", "/best_raising/phi"},
    {"best_raising_km_per_day", "/best_raising/km_per_day"},
    {"target_id", "/target/id"},
    {"target_spin_ratio", "/target/spin_ratio"},
    {"target_k_min_N_m_per_rad", "/target/k_min"},
    {"target_binding", "/target/binding"},
    {"target_verdict_without_control", "/target/verdict_without_control"},
    {"target_raises", "/target/raises"},
    {"target_km_per_day", "/target/km_per_day"},
    {"target_error", "/target/error"},
    {"optimum_found", "/optimum/found"},
    {"optimum_id", "/optimum/id"},
    {"optimum_beta_rad", "/optimum/beta"},
    {"optimum_spin_ratio", "/optimum/spin_ratio"},
    {"optimum_k_min_N_m_per_rad", "/optimum/k_min"},
    {"optimum_km_per_day", "/optimum/km_per_day"},
    {"optimum_active_constraint", "/optimum/active_constraint"},
    {"optimum_reason", "/optimum/reason"},
    {"error", "/error"},
}};

// Off the paper's geometry (a study with a season): the orbit and the worst date's figures.
constexpr std::array<Column, 17> season_columns{{
    {"eccentricity", "/inputs/eccentricity"},
    {"inclination_rad", "/inputs/inclination"},
    {"ltan_hours", "/inputs/ltan_hours"},
    {"raan_rad", "/inputs/raan"},
    {"epoch", "/inputs/epoch"},
    {"season_worst_date", "/season/worst_date"},
    {"season_sun_angle_to_orbit_normal_deg", "/season/sun_angle_to_orbit_normal_deg"},
    {"season_eclipse_fraction", "/season/eclipse_fraction"},
    {"season_potential_gain_N_m_per_rad", "/season/potential_gain"},
    {"season_found", "/season/found"},
    {"season_pointing_error_mean_deg", "/season/pointing_error_mean_deg"},
    {"season_pointing_error_peak_to_peak_deg", "/season/pointing_error_peak_to_peak_deg"},
    {"season_stable", "/season/stable"},
    {"season_max_multiplier_modulus", "/season/max_multiplier_modulus"},
    {"season_raise_rate_km_per_day", "/season/raise_rate_km_per_day"},
    {"season_reason", "/season/reason"},
    {"season_error", "/season/error"},
}};

// With a robust gain per point (trade.uncertainty): the target's robust k_min.
constexpr std::array<Column, 5> robust_columns{{
    {"robust_found", "/target/robust/found"},
    {"robust_confirmed", "/target/robust/confirmed"},
    {"robust_k_min_N_m_per_rad", "/target/robust/gain"},
    {"robust_worst_pointing_error_deg", "/target/robust/worst_pointing_error_deg"},
    {"robust_error", "/target/robust/error"},
}};

/// A CSV field: text quoted when it holds a comma, quote or line break (RFC 4180).
std::string field(const json& v) {
  if (v.is_null()) return {};
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_unsigned()) return fmt::format("{}", v.get<std::uint64_t>());
  if (v.is_number_integer()) return fmt::format("{}", v.get<std::int64_t>());
  if (v.is_number()) return fmt::format("{}", v.get<double>());
  const std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string points_csv_header(bool with_season, bool with_robust) {
  std::string h;
  for (const Column& c : columns) {
    if (!h.empty()) h.push_back(',');
    h.append(c.name);
  }
  if (with_season) {
    for (const Column& c : season_columns) {
      h.push_back(',');
      h.append(c.name);
    }
  }
  if (with_robust) {
    for (const Column& c : robust_columns) {
      h.push_back(',');
      h.append(c.name);
    }
  }
  h.push_back('\n');
  return h;
}

namespace {
/// The value a JSON pointer ("/target/k_min") names in `r`, or nullptr: one lookup per token,
/// without building a json_pointer per cell (the rows are made 10^5 times). The columns'
/// pointers name object keys and array indices and need no ~ escapes.
const json* at_pointer(const json& r, std::string_view pointer) {
  const json* v = &r;
  std::size_t pos = 1;
  while (pos <= pointer.size()) {
    const std::size_t end = std::min(pointer.find('/', pos), pointer.size());
    const std::string_view token = pointer.substr(pos, end - pos);
    if (v->is_object()) {
      const auto it = v->find(token);
      if (it == v->end()) return nullptr;
      v = &*it;
    } else if (v->is_array()) {
      std::size_t i = 0;
      for (const char ch : token) {
        if (ch < '0' || ch > '9') return nullptr;
        i = 10 * i + static_cast<std::size_t>(ch - '0');
      }
      if (token.empty() || i >= v->size()) return nullptr;
      v = &(*v)[i];
    } else {
      return nullptr;
    }
    pos = end + 1;
  }
  return v;
}
}  // namespace

std::string points_csv_row(const json& r, bool with_season, bool with_robust) {
  std::string row;
  std::vector<const Column*> cols;
  for (const Column& c : columns) cols.push_back(&c);
  if (with_season)
    for (const Column& c : season_columns) cols.push_back(&c);
  if (with_robust)
    for (const Column& c : robust_columns) cols.push_back(&c);
  for (std::size_t i = 0; i < cols.size(); ++i) {
    const Column& c = *cols[i];
    std::string cell;
    if (c.name == "equilibria" || c.name == "stable_equilibria") {
      if (const auto e = r.find("equilibria"); e != r.end() && e->is_array()) {
        std::size_t n = 0;
        for (const json& q : *e) n += c.name == "equilibria" || q.value("verdict", "") == "stable";
        cell = fmt::format("{}", n);
      }
    } else if (const json* v = at_pointer(r, c.pointer)) {
      cell = field(*v);
    }
    if (i) row.push_back(',');
    row.append(cell);
  }
  row.push_back('\n');
  return row;
}

void write_points_csv(const std::filesystem::path& records, std::ostream& csv, bool with_season, bool with_robust) {
  std::ifstream in(records);
  if (!in) throw io_error(fmt::format("cannot read '{}'", records.string()));
  csv << points_csv_header(with_season, with_robust);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    if (++n == 1 || line.empty()) continue;  // the header record
    json r;
    try {
      r = json::parse(line);
    } catch (const json::exception& e) {
      throw analysis_error(fmt::format("{}: line {} is not a record: {}", records.string(), n, e.what()));
    }
    csv << points_csv_row(r, with_season, with_robust);
  }
  if (in.bad()) throw io_error(fmt::format("cannot read '{}'", records.string()));
}

}  // namespace sailcone::output
