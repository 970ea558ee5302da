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

#include "field_table.hpp"
#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/solar_ephemeris.hpp"
#include "sailcone/config/config_fields.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/version.hpp"

namespace sailcone::config {

namespace {

using nlohmann::json;
using trade::Axis;

/// A value as written under a key of range `r` [unit], in SI (times `scale`).
double checked(const std::string& path, const json& v, const Range& r, double scale, std::string_view unit) {
  if (!v.is_number()) fail(path, fmt::format("{}, got {}", range_text(r, unit), json_type_name(v)));
  const double x = v.get<double>();
  const bool ok =
      std::isfinite(x) && (r.lo_inclusive ? x >= r.lo : x > r.lo) && (r.hi_inclusive ? x <= r.hi : x < r.hi);
  if (!ok) fail(path, fmt::format("{}, got {}", range_text(r, unit), x));
  return x * scale;
}

/// A number, an array of numbers, or {"from", "to", "count", "spacing"}.
std::vector<double> numeric_axis(const std::string& path, const json& v, const Range& a, double scale,
                                 std::string_view unit) {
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

using internal::Field;
using internal::Section;

/// The swept axes, in the order of trade::Axis (the order of the points).
const Section<std::vector<trade::AxisValues>>& sweep_section() {
  static const Section<std::vector<trade::AxisValues>> s = [] {
    Section<std::vector<trade::AxisValues>> t{"trade.sweep", {}, {{"target_beta", "target_beta_deg"}}};
    const auto row = [&](std::string_view key, FieldKind kind, std::string_view unit, Range r, std::string_view meaning,
                         std::string_view note = {}) {
      t.fields.push_back(
          {{key, kind, unit == "-" ? std::string_view() : unit, r, {}, "the base case's", meaning, note},
           nullptr,
           +[](std::vector<trade::AxisValues>& axes, const json& v, const std::string& p) {
             std::string_view key = std::string_view(p).substr(p.rfind('.') + 1);
             const FieldDoc& doc = sweep_section().row(key);
             const bool degrees = key == "target_beta_deg" || key == "inclination_deg";
             const Axis a = key == "target_beta_deg"   ? Axis::target_beta
                            : key == "inclination_deg" ? Axis::inclination
                                                       : *trade::axis_from_key(key);
             axes.push_back({a, a == Axis::atmosphere ? atmosphere_axis(p, v)
                                : a == Axis::epoch
                                    ? epoch_axis(p, v)
                                    : numeric_axis(p, v, doc.range, degrees ? constants::rad_per_deg : 1.0, doc.unit)});
           }});
    };
    const Range positive{0.0, unbounded, false};
    const Range non_negative{0.0, unbounded};
    row("altitude", FieldKind::value, "m", positive, "the orbit's altitude (a − R when eccentric)");
    row("cm_offset", FieldKind::value, "m", non_negative, "r_c, the c.p.–c.m. offset");
    row("sail_area", FieldKind::value, "m^2", positive, "the sail's area");
    row("sail_mass", FieldKind::value, "kg", positive, "the sail's mass");
    row("bus_mass", FieldKind::value, "kg", positive, "the bus's mass");
    row("drag_coefficient", FieldKind::value, "-", {0.0, 10.0}, "C_D");
    row("specular_fraction", FieldKind::value, "-", {0.0, 1.0}, "f_s");
    row("atmosphere", FieldKind::value, "", {}, "a model name or a list of them (the case's environment.atmosphere)");
    row("spin_ratio", FieldKind::value, "-", {}, "ω_no/ω_o at which the equilibria are listed (required)");
    row("target_beta", FieldKind::value, "rad", {0.0, constants::pi, false, false}, "the target's cone angle",
        "(0, π)");
    row("target_beta_deg", FieldKind::value, "deg", {0.0, 180.0, false, false}, "or in degrees");
    row("eccentricity", FieldKind::value, "-", {0.0, 0.5, true, false},
        "e (every eccentricity is checked with every altitude and atmosphere it meets)");
    row("inclination_deg", FieldKind::value, "deg", {0.0, 180.0}, "i (places the orbit)");
    row("ltan_hours", FieldKind::value, "h", {0.0, 24.0, true, false}, "the node's local time (places the orbit)");
    row("epoch", FieldKind::value, "", {},
        "a date, a list of dates, or {\"from\": date, \"to\": date, \"count\": n} (ISO 8601 UTC, 1950–2050)");
    row("f107", FieldKind::value, "sfu", {atmosphere::f107_min, atmosphere::f107_max},
        "F10.7 = F10.7A of the nrlmsise00 atmosphere, Ap the base's");
    return t;
  }();
  return s;
}

struct OptimizationDraft {
  std::optional<double> gain_bound;      ///< [N m/rad]
  std::optional<double> max_spin_ratio;  ///< [-]
};

const Section<OptimizationDraft>& optimization_section() {
  static const Section<OptimizationDraft> s{"trade.optimization",
                                            {
                                                {{"gain_bound",
                                                  FieldKind::number,
                                                  "N m/rad",
                                                  {0.0, unbounded, false},
                                                  {},
                                                  "required",
                                                  "the largest control-potential gain k_n allowed"},
                                                 +[](OptimizationDraft& d, double v) { d.gain_bound = v; }},
                                                {{"max_spin_ratio",
                                                  FieldKind::number,
                                                  "",
                                                  {0.0, unbounded, false},
                                                  {},
                                                  "unbounded",
                                                  "the largest |ω_no/ω_o| allowed"},
                                                 +[](OptimizationDraft& d, double v) { d.max_spin_ratio = v; }},
                                            }};
  return s;
}

/// A date under `path`, inside the ephemeris' range [Julian date].
double date_at(const json& v, const std::string& path) {
  if (!v.is_string()) fail(path, fmt::format("must be an ISO 8601 UTC date string, got {}", json_type_name(v)));
  const double jd = astro::parse_iso8601_utc(v.get<std::string>(), path);
  (void)astro::sun_position(jd, path);
  return jd;
}

const Section<trade::SeasonSweepSpec>& season_section() {
  static const Section<trade::SeasonSweepSpec> s{
      "trade.season",
      {
          {{"from", FieldKind::string, "", {}, {}, "each point's epoch", "the first date (ISO 8601 UTC)"},
           nullptr,
           +[](trade::SeasonSweepSpec& d, const json& v, const std::string& p) { d.from_jd = date_at(v, p); }},
          {{"to", FieldKind::string, "", {}, {}, "a year after from", "the last date (ISO 8601 UTC)"},
           nullptr,
           +[](trade::SeasonSweepSpec& d, const json& v, const std::string& p) { d.to_jd = date_at(v, p); }},
          {{"step_days", FieldKind::number, "d", {1.0 / 24.0, 366.0}, 1.0, "", "the step between dates", "[1/24, 366]"},
           +[](trade::SeasonSweepSpec& d, double v) { d.step_days = v; }},
          {{"gain_factor",
            FieldKind::number,
            "",
            {1.0, 1e3},
            2.0,
            "",
            "k_n = gain_factor × the target's k_min at each date"},
           +[](trade::SeasonSweepSpec& d, double v) { d.gain_factor = v; }},
          {{"spin_gain", FieldKind::number, "N m s", {1e-9, 1e3}, 0.01, "", "k_s of the spin control"},
           +[](trade::SeasonSweepSpec& d, double v) { d.spin_gain = v; }},
      }};
  return s;
}

struct UncertaintyDraft {
  const json* box = nullptr;
  const json* file = nullptr;
  std::optional<double> pointing_tolerance_deg;  ///< [deg]
};

const Section<UncertaintyDraft>& trade_uncertainty_section() {
  static const Section<UncertaintyDraft> s{
      "trade.uncertainty",
      {
          {{"box", FieldKind::object, "", {}, {}, "", "an uncertainty box (the uncertainty-box schema), or"},
           nullptr,
           +[](UncertaintyDraft& d, const json& v, const std::string&) { d.box = &v; }},
          {{"file", FieldKind::string, "", {}, {}, "", "its file, relative to this config"},
           nullptr,
           +[](UncertaintyDraft& d, const json& v, const std::string&) { d.file = &v; }},
          {{"pointing_tolerance_deg",
            FieldKind::number,
            "deg",
            {0.0, 180.0, false, false},
            {},
            "required",
            "the pointing error the robust gain must hold over the box"},
           +[](UncertaintyDraft& d, double v) { d.pointing_tolerance_deg = v; }},
      }};
  return s;
}

struct MapsDraft {
  const json* x = nullptr;
  const json* y = nullptr;
};

const Section<MapsDraft>& maps_section() {
  static const Section<MapsDraft> s{
      "trade.maps",
      {
          {{"x", FieldKind::string, "", {}, {}, "the first swept numeric axis with > 1 value", "the maps' x axis"},
           nullptr,
           +[](MapsDraft& d, const json& v, const std::string&) { d.x = &v; }},
          {{"y", FieldKind::string, "", {}, {}, "the second", "the maps' y axis"},
           nullptr,
           +[](MapsDraft& d, const json& v, const std::string&) { d.y = &v; }},
      }};
  return s;
}

struct TradeDraft {
  const json* sweep = nullptr;
  std::vector<trade::AxisValues> axes;
  const json* target = nullptr;
  double damping_gain = 0.0;  ///< [N m s/rad]
  std::optional<OptimizationDraft> optimization;
  std::optional<MapsDraft> maps;
  const json* season = nullptr;
  std::optional<UncertaintyDraft> uncertainty;
};

const Section<TradeDraft>& trade_section() {
  static const Section<TradeDraft> s{
      "trade",
      {
          {{"sweep", FieldKind::object, "", {}, {}, "required", "the swept axes (trade.sweep)"},
           nullptr,
           +[](TradeDraft& d, const json& v, const std::string& p) {
             d.sweep = &v;
             sweep_section().read(v, p, d.axes);
           }},
          {{"target",
            FieldKind::string,
            "",
            {},
            {},
            "none",
            "a type III id (III.A.1, III.A.2, III.B(+pi/2), III.B(-pi/2)); the sign of cos β follows from β"},
           nullptr,
           +[](TradeDraft& d, const json& v, const std::string&) { d.target = &v; }},
          {{"damping_gain",
            FieldKind::number,
            "N m s/rad",
            {0.0, unbounded, false},
            trade::TradeSpec{}.damping_gain,
            "",
            "k_d for the numerical eigenvalue verdicts"},
           +[](TradeDraft& d, double v) { d.damping_gain = v; }},
          {{"optimization", FieldKind::object, "", {}, {}, "none", "the design optimization (trade.optimization)"},
           nullptr,
           +[](TradeDraft& d, const json& v, const std::string& p) {
             OptimizationDraft o;
             optimization_section().read(v, p, o);
             d.optimization = o;
           }},
          {{"maps",
            FieldKind::object,
            "",
            {},
            {},
            "the first two swept axes with > 1 value",
            "the maps' axes (trade.maps)"},
           nullptr,
           +[](TradeDraft& d, const json& v, const std::string& p) {
             MapsDraft m;
             maps_section().read(v, p, m);
             d.maps = m;
           }},
          {{"season",
            FieldKind::object,
            "",
            {},
            {},
            "on with defaults when the study leaves the paper's geometry",
            "the season analysis of each point (trade.season)"},
           nullptr,
           +[](TradeDraft& d, const json& v, const std::string&) { d.season = &v; }},
          {{"uncertainty",
            FieldKind::object,
            "",
            {},
            {},
            "none",
            "each point's robust k_min over a box read around it (trade.uncertainty); needs target"},
           nullptr,
           +[](TradeDraft& d, const json& v, const std::string& p) {
             UncertaintyDraft u;
             trade_uncertainty_section().read(v, p, u);
             d.uncertainty = u;
           }},
      }};
  return s;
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
  TradeDraft d;
  trade_section().read(parts.section, "trade", d);
  trade::TradeSpec& spec = tc.spec;
  spec.base = *tc.base.design;
  spec.sun = tc.base.sun;
  if (!d.sweep) fail("trade.sweep", "required object is missing");
  spec.axes = std::move(d.axes);
  for (const trade::AxisValues& av : spec.axes) {
    if (av.axis != Axis::target_beta) continue;
    for (const double b : av.values) {
      if (std::abs(std::cos(b)) < 1e-9) {
        fail(fmt::format("trade.sweep.{}", d.sweep->contains("target_beta") ? "target_beta" : "target_beta_deg"),
             fmt::format("a type III target needs cos beta != 0, got {} rad", b));
      }
    }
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
  if (d.season && !mission) {
    fail("trade.season",
         "applies to an eccentric or placed orbit (orbit keys or trade.sweep axes eccentricity, "
         "inclination_deg, ltan_hours, epoch); this study has the paper's geometry");
  }
  std::size_t n = 1;
  for (const auto& a : spec.axes) {
    if (n > max_trade_points / a.values.size()) {
      fail("trade.sweep", fmt::format("the design space has more than {} points", max_trade_points));
    }
    n *= a.values.size();
  }

  if (d.target) {
    const json& v = *d.target;
    const auto type = v.is_string() ? equilibria::type_from_id(v.get<std::string>()) : std::nullopt;
    if (!type || !equilibria::is_type_iii(*type)) {
      fail("trade.target", fmt::format("must be a type III id (\"III.A.1\", \"III.A.2\", \"III.B(+pi/2)\", "
                                       "\"III.B(-pi/2)\"; the sign of cos beta follows from the cone angle), got {}",
                                       v.is_string() ? v.dump() : json_type_name(v)));
    }
    spec.target_type = type;
    if (!axis(Axis::target_beta))
      fail("trade.sweep.target_beta", "required with trade.target (the target's cone angle)");
  } else if (axis(Axis::target_beta)) {
    fail("trade.target", "required with trade.sweep.target_beta (the type the cone angle is on)");
  }
  spec.damping_gain = d.damping_gain;
  if (d.optimization) {
    if (!d.optimization->gain_bound)
      fail("trade.optimization.gain_bound", "required key is missing (must be > 0 [N m/rad])");
    spec.optimization = trade::OptimizationSpec{*d.optimization->gain_bound, d.optimization->max_spin_ratio};
  }
  if (d.uncertainty) {
    // trade.uncertainty: {"box": {...} or "file": PATH (relative to this config), "pointing_tolerance_deg"}
    const UncertaintyDraft& u = *d.uncertainty;
    if (!spec.target_type) fail("trade.target", "required with trade.uncertainty (the robust gain is the target's)");
    if ((u.box != nullptr) == (u.file != nullptr)) {
      fail("trade.uncertainty", "give the box once: \"box\" (the uncertainty object) or \"file\" (its path)");
    }
    trade::RobustSweepSpec rs;
    json box;
    if (u.box) {
      box = *u.box;
    } else {
      if (!u.file->is_string())
        fail("trade.uncertainty.file", fmt::format("must be a path, got {}", json_type_name(*u.file)));
      std::filesystem::path file(u.file->get<std::string>());
      const std::filesystem::path base = std::filesystem::path(origin).parent_path();
      if (file.is_relative() && !base.empty()) file = base / file;
      box = read_json_file(file.string(), "trade.uncertainty.file");
    }
    if (!u.pointing_tolerance_deg) {
      fail("trade.uncertainty.pointing_tolerance_deg", "required key is missing (must be in (0, 180) [deg])");
    }
    rs.pointing_tolerance = *u.pointing_tolerance_deg * constants::rad_per_deg;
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
    trade::SeasonSweepSpec ss;
    season_section().read(d.season ? *d.season : json::object(), "trade.season", ss);
    if (ss.from_jd && ss.to_jd && !(*ss.to_jd > *ss.from_jd))
      fail("trade.season.to", "must be after trade.season.from");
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
  if (d.maps) {
    std::array<Axis, 2> xy{};
    for (std::size_t i = 0; i < 2; ++i) {
      const std::string k = i == 0 ? "x" : "y";
      const json* v = i == 0 ? d.maps->x : d.maps->y;
      if (!v) fail("trade.maps." + k, "required key is missing (a swept axis key)");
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

std::vector<SectionDoc> trade_sections() {
  return {trade_section().doc(),        sweep_section().doc(),
          optimization_section().doc(), trade_uncertainty_section().doc(),
          season_section().doc(),       maps_section().doc()};
}

TradeConfig load_trade_file(const std::string& path) {
  return parse_trade(read_json_file(path, "file"), path);
}

}  // namespace sailcone::config
