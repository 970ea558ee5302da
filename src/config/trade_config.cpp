#include "sailcone/config/trade_config.hpp"

#include "sailcone/internal/hash.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/solar_ephemeris.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/version.hpp"

namespace sailcone::config {

namespace {

using nlohmann::json;
using trade::Axis;

/// Allowed range of an axis value (SI), in the words of the config schema.
struct Range {
  double lo;
  bool lo_open;
  double hi;
  bool hi_open;
};
Range axis_range(Axis a) {
  switch (a) {
    case Axis::altitude:
      return {0.0, true, unbounded, true};
    case Axis::cm_offset:
      return {0.0, false, unbounded, true};
    case Axis::sail_area:
    case Axis::sail_mass:
    case Axis::bus_mass:
      return {0.0, true, unbounded, true};
    case Axis::drag_coefficient:
      return {0.0, false, 10.0, false};
    case Axis::specular_fraction:
      return {0.0, false, 1.0, false};
    case Axis::target_beta:
      return {0.0, true, constants::pi, true};
    case Axis::eccentricity:
      return {0.0, false, 0.5, true};
    case Axis::inclination:
      return {0.0, false, constants::pi, false};
    case Axis::ltan_hours:
      return {0.0, false, 24.0, true};
    case Axis::f107:
      return {atmosphere::f107_min, false, atmosphere::f107_max, false};
    default:
      return {-unbounded, true, unbounded, true};
  }
}

std::string axis_range_text(Range r, std::string_view unit, double scale) {
  const std::string u = unit.empty() || unit == "-" ? "" : fmt::format(" [{}]", unit);
  if (std::isinf(r.hi) && std::isinf(r.lo)) return fmt::format("must be finite{}", u);
  if (std::isinf(r.hi)) return fmt::format("must be {} {}{}", r.lo_open ? ">" : ">=", r.lo / scale, u);
  return fmt::format("must be in {}{}, {}{}{}", r.lo_open ? "(" : "[", r.lo / scale, r.hi / scale,
                     r.hi_open ? ")" : "]", u);
}

double checked(const std::string& path, const json& v, Axis a, double scale, std::string_view unit) {
  const Range r = axis_range(a);
  if (!v.is_number()) fail(path, fmt::format("{}, got {}", axis_range_text(r, unit, scale), json_type_name(v)));
  const double x = v.get<double>() * scale;
  const bool ok = std::isfinite(x) && (r.lo_open ? x > r.lo : x >= r.lo) && (r.hi_open ? x < r.hi : x <= r.hi);
  if (!ok) fail(path, fmt::format("{}, got {}", axis_range_text(r, unit, scale), v.get<double>()));
  return x;
}

/// A number, an array of numbers, or {"from", "to", "count", "spacing"}.
std::vector<double> numeric_axis(const std::string& path, const json& v, Axis a, double scale, std::string_view unit) {
  std::vector<double> out;
  if (v.is_number()) {
    out.push_back(checked(path, v, a, scale, unit));
  } else if (v.is_array()) {
    if (v.empty()) fail(path, "must list at least one value, got an empty array");
    for (std::size_t i = 0; i < v.size(); ++i)
      out.push_back(checked(fmt::format("{}[{}]", path, i), v[i], a, scale, unit));
  } else if (v.is_object()) {
    check_object_keys(v, path, {"from", "to", "count", "spacing"});
    for (const char* k : {"from", "to", "count"}) {
      if (!v.contains(k)) fail(path + "." + k, "required key is missing (a range is {\"from\", \"to\", \"count\"})");
    }
    const double lo = checked(path + ".from", v["from"], a, scale, unit);
    const double hi = checked(path + ".to", v["to"], a, scale, unit);
    const json& c = v["count"];
    if (!c.is_number_integer() || c.get<long long>() < 1 || c.get<long long>() > 1'000'000) {
      fail(path + ".count", fmt::format("must be an integer in [1, 1000000], got {}", c.dump()));
    }
    const auto n = static_cast<std::size_t>(c.get<long long>());
    std::string spacing = "linear";
    if (const auto s = v.find("spacing"); s != v.end()) {
      if (!s->is_string() || (s->get<std::string>() != "linear" && s->get<std::string>() != "log")) {
        fail(path + ".spacing", fmt::format("must be \"linear\" or \"log\", got {}", s->dump()));
      }
      spacing = s->get<std::string>();
    }
    if (spacing == "log" && !(lo > 0.0 && hi > 0.0)) {
      fail(path + ".spacing",
           fmt::format("\"log\" needs from and to > 0, got from = {}, to = {}", lo / scale, hi / scale));
    }
    if (n == 1 && lo != hi)
      fail(path + ".count", fmt::format("is 1, so from and to must be equal, got {} and {}", lo / scale, hi / scale));
    for (std::size_t i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
      out.push_back(spacing == "log" ? std::exp(std::log(lo) + f * (std::log(hi) - std::log(lo))) : lo + f * (hi - lo));
    }
    out.back() = n == 1 ? lo : hi;  // the end exactly as given
  } else {
    fail(path, fmt::format("must be a number, an array of numbers or {{\"from\", \"to\", \"count\"}}, got {}",
                           json_type_name(v)));
  }
  return out;
}

std::vector<double> atmosphere_axis(const std::string& path, const json& v) {
  std::string choices;
  for (const std::string_view l : atmosphere::atmosphere_labels())
    choices += fmt::format("{}\"{}\"", choices.empty() ? "" : ", ", l);
  auto one = [&](const std::string& p, const json& x) {
    const auto m = x.is_string() ? atmosphere::atmosphere_from_label(x.get<std::string>()) : std::nullopt;
    if (!m) fail(p, fmt::format("must be one of {}, got {}", choices, x.is_string() ? x.dump() : json_type_name(x)));
    return static_cast<double>(*m);
  };
  std::vector<double> out;
  if (v.is_array()) {
    if (v.empty()) fail(path, "must list at least one model, got an empty array");
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(one(fmt::format("{}[{}]", path, i), v[i]));
  } else {
    out.push_back(one(path, v));
  }
  return out;
}

/// Dates: one ISO 8601 UTC text, an array of them, or {"from", "to", "count"} evenly spaced.
std::vector<double> epoch_axis(const std::string& path, const json& v) {
  auto one = [](const std::string& p, const json& x) {
    if (!x.is_string()) fail(p, fmt::format("must be an ISO 8601 UTC date string, got {}", json_type_name(x)));
    const double jd = astro::parse_iso8601_utc(x.get<std::string>(), p);
    (void)astro::sun_position(jd, p);  // inside the ephemeris' range
    return jd;
  };
  std::vector<double> out;
  if (v.is_string()) {
    out.push_back(one(path, v));
  } else if (v.is_array()) {
    if (v.empty()) fail(path, "must list at least one date, got an empty array");
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(one(fmt::format("{}[{}]", path, i), v[i]));
  } else if (v.is_object()) {
    check_object_keys(v, path, {"from", "to", "count"});
    for (const char* k : {"from", "to", "count"}) {
      if (!v.contains(k)) fail(path + "." + k, "required key is missing (a range is {\"from\", \"to\", \"count\"})");
    }
    const double lo = one(path + ".from", v["from"]);
    const double hi = one(path + ".to", v["to"]);
    const json& c = v["count"];
    if (!c.is_number_integer() || c.get<long long>() < 1 || c.get<long long>() > 100'000) {
      fail(path + ".count", fmt::format("must be an integer in [1, 100000], got {}", c.dump()));
    }
    const auto n = static_cast<std::size_t>(c.get<long long>());
    if (n == 1 && lo != hi) fail(path + ".count", "is 1, so from and to must be the same date");
    for (std::size_t i = 0; i < n; ++i) {
      out.push_back(n == 1 ? lo : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1));
    }
  } else {
    fail(path, fmt::format("must be a date, an array of dates or {{\"from\", \"to\", \"count\"}}, got {}",
                           json_type_name(v)));
  }
  return out;
}

double positive_number(const json& obj, const std::string& path, std::string_view key, double lo, double hi,
                       std::string_view unit, double fallback) {
  const auto it = obj.find(key);
  if (it == obj.end()) return fallback;
  const std::string full = path + "." + std::string(key);
  if (!it->is_number() || !std::isfinite(it->get<double>()) || !(it->get<double>() >= lo && it->get<double>() <= hi)) {
    fail(full, fmt::format("must be in [{}, {}] [{}], got {}", lo, hi, unit, it->dump()));
  }
  return it->get<double>();
}

}  // namespace

TradeConfig parse_trade(const json& config, const std::string& origin) {
  const CaseAndSection parts = split_case_and_section(config, "trade", origin);
  TradeConfig tc{};
  tc.base = parse_case(parts.case_part, origin);
  if (!tc.base.design || tc.base.source != model::CoefficientSource::physical) {
    fail("coefficients",
         "a trade study sweeps physical quantities: give sailcraft, orbit and environment, not a "
         "coefficients object");
  }
  const json& t = parts.section;
  check_object_keys(t, "trade", {"sweep", "target", "damping_gain", "optimization", "maps", "season", "uncertainty"});
  trade::TradeSpec& spec = tc.spec;
  spec.base = *tc.base.design;
  spec.sun = tc.base.sun;

  const auto sw = t.find("sweep");
  if (sw == t.end()) fail("trade.sweep", "required object is missing");
  std::vector<std::string_view> sweep_keys;
  for (std::size_t i = 0; i < trade::axis_count; ++i) {
    if (static_cast<Axis>(i) != Axis::inclination) sweep_keys.push_back(trade::axis_key(static_cast<Axis>(i)));
  }
  sweep_keys.push_back("target_beta_deg");
  sweep_keys.push_back("inclination_deg");
  check_object_keys(*sw, "trade.sweep", sweep_keys);
  if (sw->contains("target_beta") && sw->contains("target_beta_deg")) {
    fail("trade.sweep", "give target_beta or target_beta_deg, not both");
  }
  for (std::size_t i = 0; i < trade::axis_count; ++i) {
    const Axis a = static_cast<Axis>(i);
    std::string key(trade::axis_key(a));
    double scale = 1.0;
    std::string_view unit = trade::axis_unit(a);
    auto it = sw->find(key);
    if (a == Axis::target_beta && it == sw->end()) {
      it = sw->find("target_beta_deg");
      if (it != sw->end()) {
        key = "target_beta_deg";
        scale = constants::rad_per_deg;
        unit = "deg";
      }
    }
    if (a == Axis::inclination) {
      key = "inclination_deg";
      scale = constants::rad_per_deg;
      unit = "deg";
      it = sw->find(key);
    }
    if (it == sw->end()) continue;
    const std::string path = "trade.sweep." + key;
    trade::AxisValues av{a, a == Axis::atmosphere ? atmosphere_axis(path, *it)
                            : a == Axis::epoch    ? epoch_axis(path, *it)
                                                  : numeric_axis(path, *it, a, scale, unit)};
    if (a == Axis::target_beta) {
      for (const double b : av.values) {
        if (std::abs(std::cos(b)) < 1e-9)
          fail(path, fmt::format("a type III target needs cos beta != 0, got {} rad", b));
      }
    }
    spec.axes.push_back(std::move(av));
  }
  const auto axis = [&](Axis a) -> const trade::AxisValues* {
    for (const auto& v : spec.axes) {
      if (v.axis == a) return &v;
    }
    return nullptr;
  };
  if (!axis(Axis::spin_ratio)) {
    fail("trade.sweep.spin_ratio", "required key is missing (omega_no/omega_o at which the equilibria are listed)");
  }
  const model::Environment& env = spec.base.environment;
  const bool model_density = env.atmosphere && !env.density_explicit;
  if (axis(Axis::altitude) && axis(Axis::altitude)->values.size() > 1 && !model_density && !axis(Axis::atmosphere)) {
    fail("trade.sweep.altitude",
         "environment.density is explicit, so it would be held fixed at every altitude; "
         "remove it and name environment.atmosphere (or list trade.sweep.atmosphere)");
  }
  if (axis(Axis::f107)) {
    const bool msis_base = model_density && env.atmosphere->model == atmosphere::AtmosphereModel::nrlmsise00;
    const bool msis_axis =
        axis(Axis::atmosphere) &&
        std::all_of(axis(Axis::atmosphere)->values.begin(), axis(Axis::atmosphere)->values.end(),
                    [](double m) { return m == static_cast<double>(atmosphere::AtmosphereModel::nrlmsise00); });
    if (!(msis_base && !axis(Axis::atmosphere)) && !msis_axis) {
      fail("trade.sweep.f107",
           "applies to the \"nrlmsise00\" atmosphere (environment.atmosphere, no explicit "
           "environment.density, and no other model on trade.sweep.atmosphere)");
    }
  }
  // A profile of solar activity is read at each point's epoch: every epoch on the axis must lie
  // inside the table (refused here, before anything runs).
  if (model_density && env.atmosphere->model == atmosphere::AtmosphereModel::nrlmsise00 &&
      env.atmosphere->solar_activity && env.atmosphere->solar_activity->needs_date() && axis(Axis::epoch)) {
    for (const double jd : axis(Axis::epoch)->values) (void)env.atmosphere->solar_activity->at(jd, "trade.sweep.epoch");
  }
  if (axis(Axis::atmosphere) && env.density_explicit) {
    fail("trade.sweep.atmosphere", "environment.density is explicit and would override every model; remove it");
  }
  // Every altitude must be inside every atmosphere it is paired with.
  {
    std::vector<double> alts =
        axis(Axis::altitude) ? axis(Axis::altitude)->values : std::vector<double>{spec.base.orbit.altitude};
    std::vector<double> models;
    if (axis(Axis::atmosphere))
      models = axis(Axis::atmosphere)->values;
    else if (model_density)
      models = {static_cast<double>(env.atmosphere->model)};
    for (const double m : models) {
      atmosphere::AtmosphereSpec a = env.atmosphere.value_or(atmosphere::AtmosphereSpec{});
      a.model = static_cast<atmosphere::AtmosphereModel>(static_cast<int>(m));
      for (const double h : alts) (void)atmosphere::atmosphere_density(a, h, "trade.sweep.altitude");
    }
  }
  // Mission geometry: a placed orbit needs its inclination, node and epoch from the base orbit
  // or from axes; an eccentric orbit needs an atmosphere model at every point.
  const astro::Orbit& bo = spec.base.orbit;
  const bool placing = axis(Axis::inclination) || axis(Axis::ltan_hours) || axis(Axis::epoch);
  if (placing && !bo.placement) {
    if (!axis(Axis::inclination)) {
      fail("trade.sweep.inclination_deg", "required to place the orbit (the base orbit has no orbit.inclination_deg)");
    }
    if (!axis(Axis::ltan_hours))
      fail("trade.sweep.ltan_hours", "required to place the orbit (the base orbit has no node)");
    if (!axis(Axis::epoch))
      fail("trade.sweep.epoch", "required to place the orbit (the base orbit has no orbit.epoch)");
  }
  {
    // Every eccentricity with every altitude and atmosphere it is paired with: the perigee above
    // the table's floor, the apogee below its top.
    const std::vector<double> es =
        axis(Axis::eccentricity) ? axis(Axis::eccentricity)->values : std::vector<double>{bo.eccentricity};
    const std::vector<double> hs =
        axis(Axis::altitude) ? axis(Axis::altitude)->values : std::vector<double>{bo.altitude};
    std::vector<std::optional<double>> ms{std::nullopt};
    if (axis(Axis::atmosphere)) ms.assign(axis(Axis::atmosphere)->values.begin(), axis(Axis::atmosphere)->values.end());
    for (const double e : es) {
      if (e == 0.0) continue;
      for (const double h : hs) {
        for (const auto& m : ms) {
          model::Design d = spec.base;
          d.orbit.eccentricity = e;
          d.orbit.altitude = h;
          if (m) {
            atmosphere::AtmosphereSpec a = d.environment.atmosphere.value_or(atmosphere::AtmosphereSpec{});
            a.model = static_cast<atmosphere::AtmosphereModel>(static_cast<int>(*m));
            d.environment.atmosphere = a;
            d.environment.density_explicit = false;
          }
          model::check_orbit_shape(d, axis(Axis::eccentricity) ? "trade.sweep.eccentricity" : "orbit.eccentricity");
        }
      }
    }
  }
  const bool mission = placing || bo.placement || bo.eccentricity != 0.0 ||
                       (axis(Axis::eccentricity) &&
                        std::any_of(axis(Axis::eccentricity)->values.begin(), axis(Axis::eccentricity)->values.end(),
                                    [](double v) { return v != 0.0; }));
  if (const auto it = t.find("season"); it != t.end()) {
    if (!mission) {
      fail("trade.season",
           "applies to an eccentric or placed orbit (orbit keys or trade.sweep axes eccentricity, "
           "inclination_deg, ltan_hours, epoch); this study has the paper's geometry");
    }
    if (!it->is_object()) fail("trade.season", fmt::format("must be an object, got {}", json_type_name(*it)));
    check_object_keys(*it, "trade.season", {"from", "to", "step_days", "gain_factor", "spin_gain"});
  }
  std::size_t n = 1;
  for (const auto& a : spec.axes) {
    if (n > max_trade_points / a.values.size()) {
      fail("trade.sweep", fmt::format("the design space has more than {} points", max_trade_points));
    }
    n *= a.values.size();
  }

  if (const auto it = t.find("target"); it != t.end()) {
    const auto type = it->is_string() ? equilibria::type_from_id(it->get<std::string>()) : std::nullopt;
    if (!type || !equilibria::is_type_iii(*type)) {
      fail("trade.target", fmt::format("must be a type III id (\"III.A.1\", \"III.A.2\", \"III.B(+pi/2)\", "
                                       "\"III.B(-pi/2)\"; the sign of cos beta follows from the cone angle), got {}",
                                       it->is_string() ? it->dump() : json_type_name(*it)));
    }
    spec.target_type = type;
    if (!axis(Axis::target_beta))
      fail("trade.sweep.target_beta", "required with trade.target (the target's cone angle)");
  } else if (axis(Axis::target_beta)) {
    fail("trade.target", "required with trade.sweep.target_beta (the type the cone angle is on)");
  }
  if (const auto it = t.find("damping_gain"); it != t.end()) {
    if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() <= 0.0) {
      fail("trade.damping_gain", fmt::format("must be > 0 [N m s/rad], got {}", it->dump()));
    }
    spec.damping_gain = it->get<double>();
  }
  if (const auto it = t.find("optimization"); it != t.end()) {
    check_object_keys(*it, "trade.optimization", {"gain_bound", "max_spin_ratio"});
    const auto g = it->find("gain_bound");
    if (g == it->end()) fail("trade.optimization.gain_bound", "required key is missing (must be > 0 [N m/rad])");
    if (!g->is_number() || !std::isfinite(g->get<double>()) || g->get<double>() <= 0.0) {
      fail("trade.optimization.gain_bound", fmt::format("must be > 0 [N m/rad], got {}", g->dump()));
    }
    trade::OptimizationSpec o{g->get<double>(), std::nullopt};
    if (const auto s = it->find("max_spin_ratio"); s != it->end()) {
      if (!s->is_number() || !std::isfinite(s->get<double>()) || s->get<double>() <= 0.0) {
        fail("trade.optimization.max_spin_ratio", fmt::format("must be > 0 [-], got {}", s->dump()));
      }
      o.max_spin_ratio = s->get<double>();
    }
    spec.optimization = o;
  }
  if (const auto it = t.find("uncertainty"); it != t.end()) {
    // trade.uncertainty: {"box": {...} or "file": PATH (relative to this config), "pointing_tolerance_deg"}
    if (!it->is_object()) fail("trade.uncertainty", fmt::format("must be an object, got {}", json_type_name(*it)));
    check_object_keys(*it, "trade.uncertainty", {"box", "file", "pointing_tolerance_deg"});
    if (!spec.target_type) fail("trade.target", "required with trade.uncertainty (the robust gain is the target's)");
    if (it->contains("box") == it->contains("file")) {
      fail("trade.uncertainty", "give the box once: \"box\" (the uncertainty object) or \"file\" (its path)");
    }
    trade::RobustSweepSpec rs;
    json box;
    if (it->contains("box")) {
      box = it->at("box");
    } else {
      const json& f = it->at("file");
      if (!f.is_string()) fail("trade.uncertainty.file", fmt::format("must be a path, got {}", json_type_name(f)));
      std::filesystem::path file(f.get<std::string>());
      const std::filesystem::path base = std::filesystem::path(origin).parent_path();
      if (file.is_relative() && !base.empty()) file = base / file;
      box = read_json_file(file.string(), "trade.uncertainty.file");
    }
    const double tol_deg =
        positive_number(*it, "trade.uncertainty", "pointing_tolerance_deg", 1e-6, 179.999, "deg", 0.0);
    if (!it->contains("pointing_tolerance_deg")) {
      fail("trade.uncertainty.pointing_tolerance_deg", "required key is missing (must be in (0, 180) [deg])");
    }
    rs.pointing_tolerance = tol_deg * constants::rad_per_deg;
    // The box is read around the base design now, so that a bad one is refused before anything
    // runs; whether it contains the design's own values is checked at each point, around that
    // point's design (a swept key's base value is not used anywhere). The spin's nominal is each
    // point's target spin, unknown here.
    json without_spin = box;
    if (without_spin.is_object()) without_spin.erase("spin");
    (void)parse_uncertainty_box(without_spin, tc.base, tc.base.coefficients.orbit_rate, NominalCheck::skipped);
    rs.box_at = [box](const Case& c, double spin) { return parse_uncertainty_box(box, c, spin); };
    spec.robust = std::move(rs);
  }
  if (mission) {
    const json& se = t.contains("season") ? t["season"] : json::object();
    trade::SeasonSweepSpec ss;
    for (const char* k : {"from", "to"}) {
      if (const auto d = se.find(k); d != se.end()) {
        const std::string p = std::string("trade.season.") + k;
        if (!d->is_string()) fail(p, fmt::format("must be an ISO 8601 UTC date string, got {}", json_type_name(*d)));
        const double jd = astro::parse_iso8601_utc(d->get<std::string>(), p);
        (void)astro::sun_position(jd, p);
        (std::string_view(k) == "from" ? ss.from_jd : ss.to_jd) = jd;
      }
    }
    if (ss.from_jd && ss.to_jd && !(*ss.to_jd > *ss.from_jd))
      fail("trade.season.to", "must be after trade.season.from");
    ss.step_days = positive_number(se, "trade.season", "step_days", 1.0 / 24.0, 366.0, "d", 1.0);
    ss.gain_factor = positive_number(se, "trade.season", "gain_factor", 1.0, 1e3, "-", 2.0);
    ss.spin_gain = positive_number(se, "trade.season", "spin_gain", 1e-9, 1e3, "N m s", 0.01);
    if (!spec.target_type) {
      fail("trade.target",
           "required for an eccentric or placed orbit: the season analysis holds the target with "
           "gain_factor x k_min");
    }
    spec.season = ss;
  }

  // Map axes: given, or the first two swept numeric axes with more than one value.
  std::vector<Axis> candidates;
  for (const auto& a : spec.axes) {
    if (a.axis != Axis::atmosphere && a.values.size() > 1) candidates.push_back(a.axis);
  }
  if (const auto it = t.find("maps"); it != t.end()) {
    check_object_keys(*it, "trade.maps", {"x", "y"});
    std::array<Axis, 2> xy{};
    for (std::size_t i = 0; i < 2; ++i) {
      const std::string k = i == 0 ? "x" : "y";
      const auto v = it->find(k);
      if (v == it->end()) fail("trade.maps." + k, "required key is missing (a swept axis key)");
      const auto a = v->is_string() ? trade::axis_from_key(v->get<std::string>()) : std::nullopt;
      if (!a || std::find(candidates.begin(), candidates.end(), *a) == candidates.end()) {
        std::string names;
        for (const Axis c : candidates) names += fmt::format("{}\"{}\"", names.empty() ? "" : ", ", trade::axis_key(c));
        fail("trade.maps." + k, fmt::format("must be a swept numeric axis with more than one value ({}), got {}",
                                            names.empty() ? "none is swept" : names, v->dump()));
      }
      xy[i] = *a;
    }
    if (xy[0] == xy[1])
      fail("trade.maps", fmt::format("x and y must differ, got \"{}\" twice", trade::axis_key(xy[0])));
    tc.map_axes = std::pair{xy[0], xy[1]};
  } else if (candidates.size() >= 2) {
    tc.map_axes = std::pair{candidates[0], candidates[1]};
  }
  // Canonical text: nlohmann orders object keys, so equal configs hash equal.
  const std::string canonical = config.dump() + "|" + std::string(version());
  tc.config_hash = fmt::format("{:016x}", xxh3_64(canonical));
  tc.config_hash_v1 = fmt::format("{:016x}", fnv1a64(canonical));
  return tc;
}

TradeConfig load_trade_file(const std::string& path) {
  return parse_trade(read_json_file(path, "file"), path);
}

}  // namespace sailcone::config
