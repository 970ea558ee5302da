#include "sailcone/config/case_config.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/orbit_precession.hpp"
#include "sailcone/astro/solar_ephemeris.hpp"
#include "sailcone/config/json_reader.hpp"
#include "sailcone/config/solar_activity_file.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/utf8.hpp"

namespace sailcone::config {

namespace {

using nlohmann::json;

/// One numeric key: its range, unit and whether it must be present.
struct NumberKey {
  std::string_view name;
  std::string_view unit;  // shown in brackets, empty for dimensionless
  double lo;
  bool lo_inclusive;
  double hi;
  bool hi_inclusive;
  bool required;
};

// The schema, in one place (docs/reference/config.md mirrors it).
constexpr std::array<NumberKey, 9> sailcraft_keys{{
    {"sail_area", "m^2", 0.0, false, unbounded, false, true},
    {"sail_mass", "kg", 0.0, false, unbounded, false, true},
    {"bus_mass", "kg", 0.0, false, unbounded, false, true},
    {"cm_offset", "m", 0.0, true, unbounded, false, false},
    {"bus_position", "m", 0.0, true, unbounded, false, false},
    {"drag_coefficient", "", 0.0, true, 10.0, true, true},
    {"specular_fraction", "", 0.0, true, 1.0, true, true},
    {"inertia_normal", "kg m^2", 0.0, false, unbounded, false, false},
    {"inertia_transverse", "kg m^2", 0.0, false, unbounded, false, false},
}};
constexpr std::array<NumberKey, 8> orbit_keys{{
    {"altitude", "m", 0.0, false, unbounded, false, true},
    {"gravitational_parameter", "m^3/s^2", 0.0, false, unbounded, false, false},
    {"body_radius", "m", 0.0, false, unbounded, false, false},
    {"eccentricity", "", 0.0, true, 0.5, false, false},
    {"argument_of_perigee_deg", "deg", 0.0, true, 360.0, false, false},
    {"inclination_deg", "deg", 0.0, true, 180.0, true, false},
    {"raan_deg", "deg", 0.0, true, 360.0, false, false},
    {"ltan_hours", "h", 0.0, true, 24.0, false, false},
}};
// The orbit's keys that are not numbers.
constexpr std::array<std::string_view, 2> orbit_text_keys{"inclination", "epoch"};
constexpr std::array<NumberKey, 3> environment_keys{{
    {"harris_priester_exponent", "", 2.0, true, 6.0, true, false},
    {"density", "kg/m^3", 0.0, true, unbounded, false, false},
    {"solar_pressure", "N/m^2", 0.0, true, unbounded, false, false},
}};
constexpr std::array<NumberKey, 5> coefficient_keys{{
    {"tau_am", "N m", 0.0, true, unbounded, false, true},
    {"tau_sm", "N m", 0.0, true, unbounded, false, true},
    {"inertia_normal", "kg m^2", 0.0, false, unbounded, false, true},
    {"inertia_transverse", "kg m^2", 0.0, false, unbounded, false, true},
    {"orbit_rate", "rad/s", 0.0, false, unbounded, false, true},
}};
constexpr std::array<std::string_view, 6> top_keys{"description", "sun_direction", "sailcraft",
                                                   "orbit",       "environment",   "coefficients"};

std::string format_number(double v) {
  return fmt::format("{}", v);
}

std::string key_range_text(const NumberKey& k) {
  const std::string unit = k.unit.empty() ? "" : fmt::format(" [{}]", k.unit);
  if (std::isinf(k.hi)) {
    return fmt::format("must be {} {}{}", k.lo_inclusive ? ">=" : ">", format_number(k.lo), unit);
  }
  return fmt::format("must be in {}{}, {}{}{}", k.lo_inclusive ? "[" : "(", format_number(k.lo), format_number(k.hi),
                     k.hi_inclusive ? "]" : ")", unit);
}

std::string type_name(const json& v) {
  return json_type_name(v);
}

template <std::size_t N>
std::vector<std::string_view> names_of(const std::array<NumberKey, N>& keys) {
  std::vector<std::string_view> out;
  for (const NumberKey& k : keys) out.push_back(k.name);
  return out;
}

void reject_unknown(const json& obj, std::string_view path, const std::vector<std::string_view>& valid) {
  check_object_keys(obj, path, valid);
}

const json* require_object(const json& parent, std::string_view key, bool required) {
  const auto it = parent.find(key);
  if (it == parent.end()) {
    if (required) fail(key, "required object is missing");
    return nullptr;
  }
  if (!it->is_object()) fail(key, fmt::format("must be an object, got {}", type_name(*it)));
  return &*it;
}

/// The validated value of a numeric key, or nullopt when absent and optional.
template <std::size_t N>
std::optional<double> number(const json& obj, std::string_view path, const std::array<NumberKey, N>& keys,
                             std::string_view name) {
  const auto spec = std::find_if(keys.begin(), keys.end(), [&](const NumberKey& k) { return k.name == name; });
  const std::string full = fmt::format("{}.{}", path, name);
  const auto it = obj.find(name);
  if (it == obj.end()) {
    if (spec->required) fail(full, fmt::format("required key is missing ({})", key_range_text(*spec)));
    return std::nullopt;
  }
  if (!it->is_number()) {
    fail(full, fmt::format("must be a number{}, got {}{}", spec->unit.empty() ? "" : fmt::format(" [{}]", spec->unit),
                           type_name(*it), it->is_string() || it->is_boolean() ? " " + it->dump() : ""));
  }
  const double v = it->get<double>();
  if (!std::isfinite(v)) fail(full, fmt::format("must be finite, got {}", format_number(v)));
  const bool lo_ok = spec->lo_inclusive ? v >= spec->lo : v > spec->lo;
  const bool hi_ok = spec->hi_inclusive ? v <= spec->hi : v < spec->hi;
  if (!lo_ok || !hi_ok) fail(full, fmt::format("{}, got {}", key_range_text(*spec), format_number(v)));
  return v;
}

void check_inertia_pair(std::string_view path, double i_n, double i_t) {
  // An axisymmetric rigid body obeys the triangle inequality I_n <= I_T + I_T.
  if (i_n > 2.0 * i_t * (1.0 + 1e-12)) {
    fail(path, fmt::format("inertia_normal must be <= 2 * inertia_transverse (triangle "
                           "inequality of a rigid body), got I_n = {} kg m^2, I_T = {} kg m^2",
                           format_number(i_n), format_number(i_t)));
  }
}

std::string atmosphere_choices() {
  std::string out;
  for (const std::string_view l : atmosphere::atmosphere_labels())
    out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", l);
  return out;
}

/// environment.solar_activity (nrlmsise00 only): exactly one of {f107, f107a, ap}, {level},
/// {profile}; a profile path is relative to the config file's directory.
std::shared_ptr<const atmosphere::SolarActivitySpec> parse_solar_activity(const json& sa, const std::string& origin) {
  constexpr std::string_view path = "environment.solar_activity";
  const std::string forms =
      "give {\"level\": \"minimum\" | \"mean\" | \"maximum\"}, {\"f107\", \"f107a\", \"ap\"} "
      "or {\"profile\": \"predicted\" or a CSV table's path}";
  if (!sa.is_object()) fail(path, fmt::format("must be an object ({}), got {}", forms, type_name(sa)));
  check_object_keys(sa, path, {"f107", "f107a", "ap", "level", "profile"});
  const bool values = sa.contains("f107") || sa.contains("f107a") || sa.contains("ap");
  const bool level = sa.contains("level");
  const bool profile = sa.contains("profile");
  if (int(values) + int(level) + int(profile) != 1) fail(path, fmt::format("exactly one form: {}", forms));
  atmosphere::SolarActivitySpec s;
  if (values) {
    s.kind = atmosphere::SolarActivitySpec::Kind::values;
    auto req = [&](std::string_view k, double lo, double hi) {
      const auto v = ranged_number(sa, path, k, {lo, hi}, k == "ap" ? "" : "sfu");
      if (!v) fail(key_path(path, k), "required key is missing (the values form needs f107, f107a and ap)");
      return *v;
    };
    s.values = {req("f107", atmosphere::f107_min, atmosphere::f107_max),
                req("f107a", atmosphere::f107_min, atmosphere::f107_max),
                req("ap", atmosphere::ap_min, atmosphere::ap_max)};
  } else if (level) {
    s.kind = atmosphere::SolarActivitySpec::Kind::level;
    const std::vector<std::string_view> labels(atmosphere::solar_activity_level_labels().begin(),
                                               atmosphere::solar_activity_level_labels().end());
    s.level = *atmosphere::solar_activity_level_from_label(*choice(sa, path, "level", labels));
  } else {
    s.kind = atmosphere::SolarActivitySpec::Kind::profile;
    const json& p = sa.at("profile");
    if (!p.is_string() || p.get<std::string>().empty()) {
      fail(key_path(path, "profile"), fmt::format("must be \"predicted\" or a CSV table's path, got {}", type_name(p)));
    }
    const std::string name = p.get<std::string>();
    if (name == "predicted") {
      s.profile = atmosphere::predicted_solar_activity_profile();
    } else {
      std::filesystem::path file(name);
      const std::filesystem::path base = std::filesystem::path(origin).parent_path();
      if (file.is_relative() && !base.empty() && std::filesystem::is_regular_file(origin)) file = base / file;
      s.profile = load_solar_activity_profile(file.string(), key_path(path, "profile"));
    }
  }
  return std::make_shared<const atmosphere::SolarActivitySpec>(std::move(s));
}

/// environment.atmosphere and its options; nullopt when no model is named.
std::optional<atmosphere::AtmosphereSpec> parse_atmosphere(const json& env, const std::string& origin) {
  const auto it = env.find("atmosphere");
  const auto exp_it = env.find("harris_priester_exponent");
  const auto ext_it = env.find("extrapolate_above_table");
  const auto sa_it = env.find("solar_activity");
  if (it == env.end()) {
    if (sa_it != env.end()) {
      fail("environment.solar_activity", "applies only with environment.atmosphere \"nrlmsise00\", which is missing");
    }
    if (exp_it != env.end() || ext_it != env.end()) {
      fail(exp_it != env.end() ? "environment.harris_priester_exponent" : "environment.extrapolate_above_table",
           "applies only with environment.atmosphere, which is missing");
    }
    return std::nullopt;
  }
  if (!it->is_string())
    fail("environment.atmosphere", fmt::format("must be one of {}, got {}", atmosphere_choices(), type_name(*it)));
  const auto m = atmosphere::atmosphere_from_label(it->get<std::string>());
  if (!m) {
    fail("environment.atmosphere",
         fmt::format("must be one of {}, got \"{}\"", atmosphere_choices(), it->get<std::string>()));
  }
  atmosphere::AtmosphereSpec spec;
  spec.model = *m;
  if (const auto e = number(env, "environment", environment_keys, "harris_priester_exponent")) {
    if (*m != atmosphere::AtmosphereModel::harris_priester_orbit_average) {
      fail("environment.harris_priester_exponent", fmt::format("applies only to \"harris_priester_orbit_average\", "
                                                               "got atmosphere \"{}\"",
                                                               it->get<std::string>()));
    }
    spec.bulge_exponent = *e;
  }
  if (ext_it != env.end()) {
    if (!ext_it->is_boolean()) {
      fail("environment.extrapolate_above_table", fmt::format("must be true or false, got {}", type_name(*ext_it)));
    }
    spec.extrapolate_above = ext_it->get<bool>();
  }
  if (*m == atmosphere::AtmosphereModel::nrlmsise00) {
    if (sa_it == env.end()) {
      fail("environment.solar_activity",
           "required key is missing: the \"nrlmsise00\" atmosphere needs the solar and "
           "geomagnetic activity ({\"level\": \"minimum\" | \"mean\" | \"maximum\"}, "
           "{\"f107\", \"f107a\", \"ap\"} or {\"profile\": ...})");
    }
    spec.solar_activity = parse_solar_activity(*sa_it, origin);
  } else if (sa_it != env.end()) {
    fail("environment.solar_activity",
         fmt::format("applies only to the \"nrlmsise00\" atmosphere, got \"{}\"", it->get<std::string>()));
  }
  return spec;
}

/// orbit.eccentricity and argument_of_perigee_deg, with the perigee above the Earth and inside
/// the atmosphere model's table (the density is evaluated at every altitude of the orbit).
void parse_orbit_shape(const json& orbit, model::Design& d) {
  auto ob = [&](std::string_view n) { return number(orbit, "orbit", orbit_keys, n); };
  const double e = ob("eccentricity").value_or(0.0);
  d.orbit.eccentricity = e;
  d.orbit.argument_of_perigee = ob("argument_of_perigee_deg").value_or(0.0) * constants::rad_per_deg;
  model::check_orbit_shape(d, "orbit.eccentricity");
}

/// The orbit's plane among the seasons: inclination (or "sun_synchronous"), the node (raan_deg
/// or ltan_hours) and the epoch, all three or none.
std::optional<astro::OrbitPlacement> parse_placement(const json& orbit, const astro::Orbit& o) {
  auto ob = [&](std::string_view n) { return number(orbit, "orbit", orbit_keys, n); };
  const bool any = orbit.contains("inclination_deg") || orbit.contains("inclination") || orbit.contains("raan_deg") ||
                   orbit.contains("ltan_hours") || orbit.contains("epoch");
  if (!any) return std::nullopt;
  const std::string_view need =
      "a placed orbit needs orbit.inclination_deg (or inclination: \"sun_synchronous\"), "
      "orbit.raan_deg or orbit.ltan_hours, and orbit.epoch";
  astro::OrbitPlacement p{};
  const auto inc = ob("inclination_deg");
  const auto inc_text = orbit.find("inclination");
  if (inc && inc_text != orbit.end()) fail("orbit", "give either inclination_deg or inclination, not both");
  if (inc) {
    p.inclination = *inc * constants::rad_per_deg;
  } else if (inc_text != orbit.end()) {
    if (!inc_text->is_string() || inc_text->get<std::string>() != "sun_synchronous") {
      fail("orbit.inclination",
           fmt::format("must be \"sun_synchronous\" (or give orbit.inclination_deg in [0, 180]), got {}",
                       inc_text->is_string() ? "\"" + inc_text->get<std::string>() + "\"" : type_name(*inc_text)));
    }
    p.sun_synchronous = true;
    const astro::OrbitShape shape{o.body_radius + o.altitude, o.eccentricity, o.gravitational_parameter, o.body_radius,
                                  constants::earth_j2};
    try {
      p.inclination = astro::sun_synchronous_inclination(shape);
    } catch (const std::invalid_argument& ex) {
      throw input_error(fmt::format("orbit.{}", ex.what()));
    }
  } else {
    fail("orbit.inclination_deg", fmt::format("required key is missing: {}", need));
  }
  p.raan = ob("raan_deg");
  p.ltan_hours = ob("ltan_hours");
  if (p.raan && p.ltan_hours) fail("orbit", "give either raan_deg or ltan_hours, not both");
  if (!p.raan && !p.ltan_hours) fail("orbit.ltan_hours", fmt::format("required key is missing: {}", need));
  if (p.raan) *p.raan *= constants::rad_per_deg;
  const auto ep = orbit.find("epoch");
  if (ep == orbit.end()) fail("orbit.epoch", fmt::format("required key is missing: {}", need));
  if (!ep->is_string()) fail("orbit.epoch", fmt::format("must be an ISO 8601 UTC date string, got {}", type_name(*ep)));
  p.epoch = ep->get<std::string>();
  p.epoch_jd = astro::parse_iso8601_utc(p.epoch, "orbit.epoch");
  (void)astro::sun_position(p.epoch_jd, "orbit.epoch");  // inside the ephemeris' range
  return p;
}

model::Design parse_design(const json& craft, const json& orbit, const json& env, bool& from_bus,
                           const std::string& origin) {
  reject_unknown(craft, "sailcraft", names_of(sailcraft_keys));
  std::vector<std::string_view> orbit_names = names_of(orbit_keys);
  orbit_names.insert(orbit_names.end(), orbit_text_keys.begin(), orbit_text_keys.end());
  reject_unknown(orbit, "orbit", orbit_names);
  std::vector<std::string_view> env_names = names_of(environment_keys);
  env_names.insert(env_names.end(), {"atmosphere", "extrapolate_above_table", "shadow", "solar_activity"});
  reject_unknown(env, "environment", env_names);
  model::Design d{};
  auto& c = d.sailcraft;
  auto sc = [&](std::string_view n) { return number(craft, "sailcraft", sailcraft_keys, n); };
  c.sail_area = *sc("sail_area");
  c.sail_mass = *sc("sail_mass");
  c.bus_mass = *sc("bus_mass");
  const auto r_c = sc("cm_offset");
  const auto bus = sc("bus_position");
  if (r_c && bus) {
    fail("sailcraft", fmt::format("give either cm_offset or bus_position, not both (got "
                                  "cm_offset = {} m, bus_position = {} m)",
                                  format_number(*r_c), format_number(*bus)));
  }
  if (!r_c && !bus) {
    fail("sailcraft.cm_offset",
         "required key is missing (or give sailcraft.bus_position); "
         "must be >= 0 [m]");
  }
  from_bus = bus.has_value();
  c.cm_offset = r_c ? *r_c : model::cm_offset_for_bus_position(*bus, c.sail_mass, c.bus_mass);
  c.drag_coefficient = *sc("drag_coefficient");
  c.specular_fraction = *sc("specular_fraction");
  c.inertia_normal = sc("inertia_normal");
  c.inertia_transverse = sc("inertia_transverse");

  auto ob = [&](std::string_view n) { return number(orbit, "orbit", orbit_keys, n); };
  d.orbit.altitude = *ob("altitude");
  d.orbit.gravitational_parameter = ob("gravitational_parameter").value_or(constants::earth_mu);
  d.orbit.body_radius = ob("body_radius").value_or(constants::earth_radius);

  auto en = [&](std::string_view n) { return number(env, "environment", environment_keys, n); };
  d.environment.solar_pressure = en("solar_pressure").value_or(constants::solar_pressure_1au);
  d.environment.atmosphere = parse_atmosphere(env, origin);
  const auto density = en("density");
  d.environment.density_explicit = density.has_value();
  if (density) {
    d.environment.density = *density;
  } else if (d.environment.atmosphere) {
    // The altitude inside the model's range is checked here, where the key enters; the density
    // itself is resolved below, once the orbit's plane and date are read (NRLMSISE-00 needs them).
    (void)atmosphere::atmosphere_density(*d.environment.atmosphere, d.orbit.altitude, "orbit.altitude");
  } else {
    fail("environment.density", fmt::format("required key is missing (must be >= 0 [kg/m^3]; or name a model in "
                                            "environment.atmosphere: {})",
                                            atmosphere_choices()));
  }
  parse_orbit_shape(orbit, d);
  d.orbit.placement = parse_placement(orbit, d.orbit);
  d.environment.shadow = d.orbit.placement.has_value();
  if (const auto it = env.find("shadow"); it != env.end()) {
    if (!it->is_string() || (it->get<std::string>() != "none" && it->get<std::string>() != "cylindrical")) {
      fail("environment.shadow", fmt::format("must be \"none\" or \"cylindrical\", got {}",
                                             it->is_string() ? "\"" + it->get<std::string>() + "\"" : type_name(*it)));
    }
    d.environment.shadow = it->get<std::string>() == "cylindrical";
  }
  model::resolve_density(d, "orbit.altitude");
  return d;
}

model::Coefficients parse_coefficients(const json& obj) {
  reject_unknown(obj, "coefficients", names_of(coefficient_keys));
  auto n = [&](std::string_view name) { return *number(obj, "coefficients", coefficient_keys, name); };
  model::Coefficients k{};
  k.tau_am = n("tau_am");
  k.tau_sm = n("tau_sm");
  k.inertia_normal = n("inertia_normal");
  k.inertia_transverse = n("inertia_transverse");
  k.orbit_rate = n("orbit_rate");
  check_inertia_pair("coefficients", k.inertia_normal, k.inertia_transverse);
  return k;
}

void check_derived(const model::Coefficients& k) {
  const std::array<std::pair<std::string_view, double>, 5> values{{{"tau_am", k.tau_am},
                                                                   {"tau_sm", k.tau_sm},
                                                                   {"inertia_normal", k.inertia_normal},
                                                                   {"inertia_transverse", k.inertia_transverse},
                                                                   {"orbit_rate", k.orbit_rate}}};
  for (const auto& [name, v] : values) {
    if (!std::isfinite(v) || v < 0.0 || (v == 0.0 && name != "tau_am" && name != "tau_sm")) {
      fail("sailcraft", fmt::format("the physical inputs give a derived {} of {}, outside its "
                                    "valid range (finite, > 0)",
                                    name, format_number(v)));
    }
  }
  if (!std::isfinite(k.torque_scale()) || k.torque_scale() <= 0.0) {
    fail("sailcraft", fmt::format("the physical inputs give omega_o^2 I_n = {} N m, which must be "
                                  "finite and > 0",
                                  format_number(k.torque_scale())));
  }
}

/// The quantities every analysis divides by or compares with (Eqs. 24, 55-64): omega_o^2 I_n
/// must be a normal positive number and the torque ratios finite, or the margins come out NaN.
void check_scaled(std::string_view path, const model::Coefficients& k) {
  const double scale = k.torque_scale();
  if (!std::isfinite(scale) || !(scale >= std::numeric_limits<double>::min())) {
    fail(path, fmt::format("these coefficients give omega_o^2 I_n = {} N m, which must be a finite number of at least "
                           "{} (orbit_rate {} rad/s, inertia_normal {} kg m^2)",
                           format_number(scale), std::numeric_limits<double>::min(), format_number(k.orbit_rate),
                           format_number(k.inertia_normal)));
  }
  const std::array<std::pair<std::string_view, double>, 3> ratios{{{"tau_am / (omega_o^2 I_n)", k.tau_am / scale},
                                                                   {"tau_sm / (omega_o^2 I_n)", k.tau_sm / scale},
                                                                   {"tau_gm / (omega_o^2 I_n)", k.tau_gm() / scale}}};
  for (const auto& [name, v] : ratios) {
    if (!std::isfinite(v) || !std::isfinite(k.tau_gm())) {
      fail(path, fmt::format("these coefficients give {} = {}, which must be finite", name, format_number(v)));
    }
  }
}

}  // namespace

Case parse_case(const json& config, std::string origin) {
  if (!config.is_object()) {
    throw input_error(fmt::format("{}: the config must be a JSON object, got {}", origin, type_name(config)));
  }
  reject_unknown(config, "", {top_keys.begin(), top_keys.end()});
  Case c{};
  c.origin = utf8_text(origin);  // a file name is bytes; the documents need UTF-8
  c.cm_offset_from_bus_position = false;
  if (const auto it = config.find("description"); it != config.end()) {
    if (!it->is_string()) fail("description", fmt::format("must be a string, got {}", type_name(*it)));
    c.description = it->get<std::string>();
  }
  c.sun = model::SunDirection::orbit_normal;
  if (const auto it = config.find("sun_direction"); it != config.end()) {
    const auto bad = [&](const std::string& got) {
      fail("sun_direction", fmt::format("must be one of \"orbit_normal\", \"anti_orbit_normal\", got {}", got));
    };
    if (!it->is_string()) bad(type_name(*it));
    const auto sun = model::sun_direction_from_label(it->get<std::string>());
    if (!sun) bad(fmt::format("\"{}\"", it->get<std::string>()));
    c.sun = *sun;
  }
  const json* coeffs = require_object(config, "coefficients", false);
  const bool need_physical = coeffs == nullptr;
  const json* craft = require_object(config, "sailcraft", need_physical);
  const json* orbit = require_object(config, "orbit", need_physical);
  const json* env = require_object(config, "environment", need_physical);
  const bool any_physical = craft || orbit || env;
  if (any_physical) {
    // A partial physical form next to coefficients is still validated in full.
    if (!craft)
      fail("sailcraft",
           "required object is missing (the physical form needs "
           "sailcraft, orbit and environment)");
    if (!orbit)
      fail("orbit",
           "required object is missing (the physical form needs "
           "sailcraft, orbit and environment)");
    if (!env)
      fail("environment",
           "required object is missing (the physical form needs "
           "sailcraft, orbit and environment)");
    c.design = parse_design(*craft, *orbit, *env, c.cm_offset_from_bus_position, c.origin);
  }
  if (coeffs) {
    c.coefficients = parse_coefficients(*coeffs);
    c.source = model::CoefficientSource::coefficients;
    check_scaled("coefficients", c.coefficients);
  } else {
    c.coefficients = model::coefficients_from_design(*c.design);
    c.source = model::CoefficientSource::physical;
    check_derived(c.coefficients);
    check_scaled("sailcraft", c.coefficients);
    check_inertia_pair("sailcraft", c.coefficients.inertia_normal, c.coefficients.inertia_transverse);
  }
  return c;
}

Case load_case_file(const std::string& path) {
  return parse_case(read_json_file(path, "config"), path);
}

Case default_case() {
  return parse_case(json::parse(embedded_default_config()), "embedded default (analysis/paper-example.json)");
}

}  // namespace sailcone::config
