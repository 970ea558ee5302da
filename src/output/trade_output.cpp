#include "sailcone/output/trade_output.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"

#include "sailcone/internal/parallel_for.hpp"
#include "sailcone/internal/record_seal.hpp"
#include "sailcone/output/io_error.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

namespace {

ojson rate_json(const model::OrbitEffect& e) {
  ojson j;
  j["along_track_force"] = e.along_track_total;
  j["along_track_solar"] = e.along_track_solar;
  j["raises"] = e.raises > 0 ? "raise" : (e.raises < 0 ? "lower" : "neither");
  j["m_s_per_orbit"] = e.delta_v_per_orbit;
  j["km_per_orbit"] = e.delta_a_per_orbit / 1e3;
  j["km_per_day"] = e.delta_a_per_day / 1e3;
  return j;
}

ojson inputs_json(const trade::DesignPoint& p) {
  const model::Design& d = p.design;
  const model::Sailcraft& c = d.sailcraft;
  ojson in;
  in["altitude"] = d.orbit.altitude;
  in["cm_offset"] = c.cm_offset;
  in["sail_area"] = c.sail_area;
  in["sail_mass"] = c.sail_mass;
  in["bus_mass"] = c.bus_mass;
  in["drag_coefficient"] = c.drag_coefficient;
  in["specular_fraction"] = c.specular_fraction;
  in["atmosphere"] = d.environment.atmosphere && !d.environment.density_explicit
                         ? ojson(atmosphere::atmosphere_label(d.environment.atmosphere->model))
                         : ojson(nullptr);
  in["density"] = d.environment.density;
  if (d.environment.atmosphere && d.environment.atmosphere->nrlmsise && !d.environment.density_explicit) {
    const atmosphere::SolarActivity& a = d.environment.atmosphere->nrlmsise->activity;
    in["f107"] = a.f107;
    in["f107a"] = a.f107a;
    in["ap"] = a.ap;
  }
  in["spin_ratio"] = p.spin_ratio;
  if (p.target_beta) in["target_beta"] = *p.target_beta;
  if (p.mission) {
    const astro::Orbit& o = d.orbit;
    in["eccentricity"] = o.eccentricity;
    in["inclination"] = o.placement ? ojson(o.placement->inclination) : ojson(nullptr);
    in["ltan_hours"] = o.placement && o.placement->ltan_hours ? ojson(*o.placement->ltan_hours) : ojson(nullptr);
    in["raan"] = p.raan ? ojson(*p.raan) : ojson(nullptr);
    in["epoch"] = o.placement ? ojson(o.placement->epoch) : ojson(nullptr);
  }
  return in;
}

ojson optimum_json(const trade::RaisingOptimum& o) {
  ojson oj{{"found", o.found}};
  if (o.found) {
    oj["id"] = equilibria::signed_type_id(o.equilibrium.type, o.equilibrium.cos_beta_sign);
    oj["beta"] = o.equilibrium.beta;
    oj["phi"] = o.equilibrium.phi;
    oj["spin_ratio"] = o.spin_ratio;
    oj["k_min"] = o.k_min;
    oj["binding"] = o.binding;
    oj["active_constraint"] = o.active_constraint;
    oj.update(rate_json(o.effect));
  } else {
    oj["reason"] = o.reason;
  }
  return oj;
}

ojson point_ref(const config::TradeConfig& tc, std::size_t index) {
  ojson j;
  j["index"] = index;
  j["inputs"] = inputs_json(trade::design_point(tc.spec, index));
  return j;
}

}  // namespace

namespace {

/// A JSON object written straight into a buffer: the record format is fixed, and building a
/// DOM per point would cost more than the analysis itself.
class RecordWriter {
 public:
  RecordWriter& open() { return raw('{'); }
  RecordWriter& close() {
    out_.push_back('}');
    first_ = false;
    return *this;
  }
  RecordWriter& key(std::string_view k) {
    if (!first_) out_.push_back(',');
    first_ = true;
    out_.push_back('"');
    out_.append(k.data(), k.data() + k.size());
    out_.append(std::string_view("\":"));
    return *this;
  }
  RecordWriter& num(double v) {
    // Shortest round-trip text; JSON has no inf or NaN.
    if (std::isfinite(v))
      fmt::format_to(std::back_inserter(out_), "{}", v == 0.0 ? 0.0 : v);
    else
      out_.append(std::string_view("null"));
    return done();
  }
  RecordWriter& integer(std::size_t v) {
    fmt::format_to(std::back_inserter(out_), "{}", v);
    return done();
  }
  RecordWriter& boolean(bool v) {
    out_.append(v ? std::string_view("true") : std::string_view("false"));
    return done();
  }
  RecordWriter& null() {
    out_.append(std::string_view("null"));
    return done();
  }
  RecordWriter& str(std::string_view v) {
    out_.push_back('"');
    for (const char c : v) {
      if (c == '"' || c == '\\') {
        out_.push_back('\\');
        out_.push_back(c);
      } else if (static_cast<unsigned char>(c) < 0x20) {
        fmt::format_to(std::back_inserter(out_), "\\u{:04x}", static_cast<unsigned>(c));
      } else {
        out_.push_back(c);
      }
    }
    out_.push_back('"');
    return done();
  }
  RecordWriter& array_open() { return raw('['); }
  RecordWriter& array_close() {
    out_.push_back(']');
    return done();
  }
  /// A comma before the next element of an array.
  RecordWriter& next_element(bool first) {
    if (!first) out_.push_back(',');
    first_ = true;
    return *this;
  }
  /// With room for the checksum that seal_record appends, so that it does not reallocate.
  [[nodiscard]] std::string line() {
    std::string s;
    s.reserve(out_.size() + 40);
    s.append(out_.data(), out_.size());
    s.push_back('\n');
    return s;
  }

 private:
  RecordWriter& raw(char c) {
    out_.push_back(c);
    first_ = true;
    return *this;
  }
  RecordWriter& done() {
    first_ = false;
    return *this;
  }
  fmt::memory_buffer out_;
  bool first_ = true;
};

void write_rate(RecordWriter& w, const model::OrbitEffect& e) {
  w.key("along_track_force").num(e.along_track_total);
  w.key("along_track_solar").num(e.along_track_solar);
  w.key("raises").str(e.raises > 0 ? "raise" : (e.raises < 0 ? "lower" : "neither"));
  w.key("m_s_per_orbit").num(e.delta_v_per_orbit);
  w.key("km_per_orbit").num(e.delta_a_per_orbit / 1e3);
  w.key("km_per_day").num(e.delta_a_per_day / 1e3);
}

}  // namespace

std::string trade_record(const trade::DesignPointResult& r) {
  RecordWriter w;
  w.open().key("index").integer(r.point.index);
  if (!r.error.empty()) {
    w.key("error").str(r.error).close();
    return seal_record(w.line());
  }
  const model::Design& d = r.point.design;
  const model::Sailcraft& c = d.sailcraft;
  w.key("inputs").open();
  w.key("altitude").num(d.orbit.altitude).key("cm_offset").num(c.cm_offset).key("sail_area").num(c.sail_area);
  w.key("sail_mass").num(c.sail_mass).key("bus_mass").num(c.bus_mass).key("drag_coefficient").num(c.drag_coefficient);
  w.key("specular_fraction").num(c.specular_fraction).key("atmosphere");
  if (d.environment.atmosphere && !d.environment.density_explicit)
    w.str(atmosphere::atmosphere_label(d.environment.atmosphere->model));
  else
    w.null();
  w.key("density").num(d.environment.density);
  if (d.environment.atmosphere && d.environment.atmosphere->nrlmsise && !d.environment.density_explicit) {
    const atmosphere::SolarActivity& a = d.environment.atmosphere->nrlmsise->activity;
    w.key("f107").num(a.f107).key("f107a").num(a.f107a).key("ap").num(a.ap);
  }
  w.key("spin_ratio").num(r.point.spin_ratio);
  if (r.point.target_beta) w.key("target_beta").num(*r.point.target_beta);
  if (r.point.mission) {
    const astro::Orbit& o = d.orbit;
    w.key("eccentricity").num(o.eccentricity).key("inclination");
    if (o.placement)
      w.num(o.placement->inclination);
    else
      w.null();
    w.key("ltan_hours");
    if (o.placement && o.placement->ltan_hours)
      w.num(*o.placement->ltan_hours);
    else
      w.null();
    w.key("raan");
    if (r.point.raan)
      w.num(*r.point.raan);
    else
      w.null();
    w.key("epoch");
    if (o.placement)
      w.str(o.placement->epoch);
    else
      w.null();
  }
  w.close();
  const model::Coefficients& k = r.coefficients;
  w.key("coefficients").open();
  w.key("tau_am").num(k.tau_am).key("tau_sm").num(k.tau_sm).key("tau_gm").num(k.tau_gm());
  w.key("inertia_normal").num(k.inertia_normal).key("inertia_transverse").num(k.inertia_transverse);
  w.key("orbit_rate").num(k.orbit_rate).close();
  const double s = k.torque_scale();
  w.key("torque_ratios").open();
  w.key("tau_am")
      .num(k.tau_am / s)
      .key("tau_sm")
      .num(k.tau_sm / s)
      .key("three_tau_gm")
      .num(3.0 * k.tau_gm() / s)
      .close();
  w.key("method").str(r.method);
  w.key("equilibria").array_open();
  for (std::size_t i = 0; i < r.equilibria.size(); ++i) {
    const trade::EquilibriumOutcome& e = r.equilibria[i];
    w.next_element(i == 0).open();
    w.key("id").str(e.id).key("beta").num(e.beta).key("phi").num(e.phi);
    w.key("verdict").str(equilibria::verdict_label(e.verdict));
    w.key("raises").str(e.effect.raises > 0 ? "raise" : (e.effect.raises < 0 ? "lower" : "neither"));
    w.key("along_track_force").num(e.effect.along_track_total).key("km_per_day").num(e.effect.delta_a_per_day / 1e3);
    w.close();
  }
  w.array_close();
  w.key("best_raising");
  if (r.best_raising) {
    const trade::EquilibriumOutcome& b = r.equilibria[*r.best_raising];
    w.open().key("id").str(b.id).key("beta").num(b.beta).key("phi").num(b.phi);
    write_rate(w, b.effect);
    w.close();
  } else {
    w.null();
  }
  if (r.target) {
    const trade::TargetOutcome& t = *r.target;
    w.key("target").open();
    if (!t.error.empty()) {
      w.key("error").str(t.error);
    } else {
      w.key("id").str(t.id).key("beta").num(t.beta).key("phi").num(t.phi).key("spin_ratio").num(t.spin_ratio);
      w.key("k_min").num(t.k_min).key("binding").str(t.binding);
      w.key("verdict_without_control").str(equilibria::verdict_label(t.verdict_without_control));
      write_rate(w, t.effect);
      if (t.robust) {
        const trade::RobustOutcome& ro = *t.robust;
        w.key("robust").open();
        if (!ro.error.empty()) {
          w.key("error").str(ro.error);
        } else {
          w.key("found").boolean(ro.found).key("confirmed").boolean(ro.confirmed).key("gain").num(ro.gain);
          w.key("worst_pointing_error_deg").num(ro.worst_pointing_error * constants::deg_per_rad);
          w.key("worst_case").open();
          for (const auto& [name, v] : ro.worst_point) w.key(name).num(v);
          w.close();
          if (!ro.region_note.empty()) w.key("physical_region").str(ro.region_note);
        }
        w.close();
      }
    }
    w.close();
  }
  if (r.optimum) {
    const trade::RaisingOptimum& o = *r.optimum;
    w.key("optimum").open().key("found").boolean(o.found);
    if (o.found) {
      w.key("id").str(equilibria::signed_type_id(o.equilibrium.type, o.equilibrium.cos_beta_sign));
      w.key("beta").num(o.equilibrium.beta).key("phi").num(o.equilibrium.phi).key("spin_ratio").num(o.spin_ratio);
      w.key("k_min").num(o.k_min).key("binding").str(o.binding).key("active_constraint").str(o.active_constraint);
      write_rate(w, o.effect);
    } else {
      w.key("reason").str(o.reason);
    }
    w.close();
  }
  if (r.season) {
    const trade::SeasonOutcome& so = *r.season;
    constexpr double deg = constants::deg_per_rad;
    w.key("season").open();
    if (!so.error.empty()) {
      w.key("error").str(so.error);
    } else {
      w.key("worst_date");
      if (so.worst_date.empty())
        w.null();
      else
        w.str(so.worst_date);
      w.key("sun_angle_to_orbit_normal_deg").num(so.sun_angle_to_orbit_normal * deg);
      w.key("eclipse_fraction").num(so.eclipse_fraction).key("potential_gain").num(so.potential_gain);
      w.key("found").boolean(so.found);
      if (so.found) {
        w.key("pointing_error_mean_deg").num(so.pointing_error_mean * deg);
        w.key("pointing_error_peak_to_peak_deg").num(so.pointing_error_peak_to_peak * deg);
        w.key("stable").boolean(so.stable).key("verdict").str(so.verdict);
        w.key("max_multiplier_modulus").num(so.max_multiplier_modulus);
        w.key("raise_rate_km_per_day").num(so.raise_rate_km_per_day);
      } else {
        w.key("reason").str(so.reason);
      }
    }
    w.close();
  }
  w.key("class").str(r.stable_class()).close();
  return seal_record(w.line());
}

trade::PointDigest digest_of_line(const std::string& line) {
  const nlohmann::json j = nlohmann::json::parse(line);
  trade::PointDigest d = trade::empty_digest();
  if (const auto e = j.find("error"); e != j.end()) {
    d.error = e->get<std::string>();
    return d;
  }
  d.stable_class = j.at("class").get<std::string>();
  if (j.at("best_raising").is_object()) {
    d.best_km_per_day = j["best_raising"]["km_per_day"].get<double>();
    d.best_id = j["best_raising"]["id"].get<std::string>();
  }
  if (const auto t = j.find("target"); t != j.end() && !t->contains("error")) {
    d.target_k_min = (*t)["k_min"].get<double>();
    d.target_km_per_day = (*t)["km_per_day"].get<double>();
    d.target_raises = (*t)["raises"].get<std::string>() == "raise";
  }
  if (const auto o = j.find("optimum"); o != j.end() && o->at("found").get<bool>()) {
    d.optimum_km_per_day = (*o)["km_per_day"].get<double>();
  }
  if (const auto se = j.find("season"); se != j.end()) {
    d.has_season = true;
    if (!se->contains("error") && (*se)["found"].get<bool>()) {
      d.season_stable = (*se)["stable"].get<bool>();
      d.season_km_per_day = (*se)["raise_rate_km_per_day"].get<double>();
      d.season_error_mean_deg = (*se)["pointing_error_mean_deg"].get<double>();
    }
  }
  return d;
}

std::vector<trade::PointDigest> digests_from_file(const std::filesystem::path& records, std::size_t count,
                                                  unsigned threads) {
  std::ifstream in(records, std::ios::binary);
  if (!in) throw io_error(fmt::format("cannot read '{}'", records.string()));
  std::vector<trade::PointDigest> out(count);
  const unsigned t = std::min(internal::resolve_threads(threads, count), 64u);
  // A batch of lines at a time, digested in parallel: memory does not grow with the file.
  constexpr std::size_t batch = 8192;
  std::vector<std::string> lines;
  lines.reserve(batch);
  std::string line;
  std::getline(in, line);  // header
  std::size_t done = 0;
  while (done < count) {
    lines.clear();
    while (lines.size() < batch && done + lines.size() < count && std::getline(in, line))
      lines.push_back(std::move(line));
    if (lines.empty()) break;
    internal::parallel_for(lines.size(), t, [&](std::size_t i) { out[done + i] = digest_of_line(lines[i]); });
    done += lines.size();
  }
  if (done != count) throw io_error(fmt::format("'{}' holds {} records, expected {}", records.string(), done, count));
  return out;
}

ojson trade_summary_document(const config::TradeConfig& tc, const trade::TradeSummary& s,
                             const trade::TorqueProfile& profile) {
  ojson doc = document_header("sailcone.trade.summary");
  doc["case"] = tc.base.origin;
  doc["description"] = tc.base.description;
  doc["config_hash"] = tc.config_hash;
  doc["points"] = s.points;
  ojson axes = ojson::array();
  for (const trade::AxisValues& a : tc.spec.axes) {
    ojson aj{{"key", trade::axis_key(a.axis)}, {"unit", trade::axis_unit(a.axis)}, {"count", a.values.size()}};
    if (a.axis == trade::Axis::atmosphere) {
      ojson names = ojson::array();
      for (const double m : a.values)
        names.push_back(atmosphere::atmosphere_label(static_cast<atmosphere::AtmosphereModel>(static_cast<int>(m))));
      aj["values"] = names;
    } else {
      aj["min"] = *std::min_element(a.values.begin(), a.values.end());
      aj["max"] = *std::max_element(a.values.begin(), a.values.end());
    }
    axes.push_back(aj);
  }
  doc["axes"] = axes;
  doc["methods"] = {
      {"equilibria_and_verdicts", tc.spec.sun == model::SunDirection::orbit_normal
                                      ? "closed form (Eqs. 28-31, margins 57-64)"
                                      : "numerical (root finding on the sphere, damped-linearization eigenvalues)"},
      {"k_min", "closed form (margins with the control potential, Sec. V.C)"},
      {"orbit_rate", "closed form (flat-plate solar force, drag of Eq. 17, Gauss' equation for a circular orbit)"},
      {"optimum", "numerical (256-point scan per branch, then NLopt LN_COBYLA)"},
      {"crossovers", "numerical (bisection on the log ratio)"},
      {"density", "atmosphere model table (closed form per band)"}};
  doc["errors"] = s.errors;
  if (s.errors) {
    ojson error_points = ojson::array();
    for (const auto& [i, e] : s.error_points) error_points.push_back({{"index", i}, {"error", e}});
    doc["error_points"] = error_points;
  }
  ojson cls;
  for (const auto& [k, v] : s.stable_class_counts) cls[k] = v;
  doc["stable_class_counts"] = cls;
  doc["points_with_stable_raising_equilibrium"] = s.points_with_stable_raising_equilibrium;
  if (s.worst_season) {
    const trade::SeasonRanking& w = *s.worst_season;
    ojson se;
    se["ranking"] =
        "the raising rate of the target's response at the worst date of the season (largest sun angle "
        "to the orbit normal), among points where that response is stable";
    se["points_analysed"] = w.points_analysed;
    se["points_stable_at_worst_date"] = w.points_stable_at_worst_date;
    if (w.best_design) {
      ojson b = point_ref(tc, w.best_design->index);
      b["raise_rate_km_per_day"] = w.best_design->digest.season_km_per_day;
      b["pointing_error_mean_deg"] = w.best_design->digest.season_error_mean_deg;
      se["best_design"] = b;
    } else {
      se["best_design"] = nullptr;
    }
    doc["worst_season"] = se;
  }
  if (s.best_uncontrolled_raising) {
    ojson b = point_ref(tc, s.best_uncontrolled_raising->index);
    b["id"] = s.best_uncontrolled_raising->digest.best_id;
    b["km_per_day"] = s.best_uncontrolled_raising->digest.best_km_per_day;
    doc["best_uncontrolled_raising"] = b;
  } else {
    doc["best_uncontrolled_raising"] = nullptr;
  }
  if (s.target && tc.spec.target_type) {
    const trade::TargetRanking& tr = *s.target;
    ojson t;
    t["type"] = equilibria::type_id(*tc.spec.target_type);
    t["points_where_target_raises"] = tr.points_where_target_raises;
    t["points_with_target"] = tr.points_with_target;
    // least_k_min ranges over every point where the target has a k_min (raising or lowering);
    // least_k_min_raising over those where it raises the orbit.
    for (const auto& [key, at] :
         {std::pair{"least_k_min", &tr.least_k_min}, std::pair{"least_k_min_raising", &tr.least_k_min_raising}}) {
      if (!*at) continue;
      ojson g = point_ref(tc, (*at)->index);
      g["k_min"] = (*at)->digest.target_k_min;
      g["km_per_day"] = (*at)->digest.target_km_per_day;
      g["raises"] = (*at)->digest.target_raises;
      t[key] = g;
    }
    if (tr.fastest_raising) {
      ojson g = point_ref(tc, tr.fastest_raising->index);
      g["k_min"] = tr.fastest_raising->digest.target_k_min;
      g["km_per_day"] = tr.fastest_raising->digest.target_km_per_day;
      t["fastest_raising"] = g;
    }
    doc["target"] = t;
  }
  if (s.optimization && tc.spec.optimization) {
    ojson o{{"gain_bound", tc.spec.optimization->gain_bound}};
    if (tc.spec.optimization->max_spin_ratio) o["max_spin_ratio"] = *tc.spec.optimization->max_spin_ratio;
    if (s.optimization->best) {
      ojson b = point_ref(tc, s.optimization->best->first);
      b["optimum"] = optimum_json(s.optimization->best->second);
      o["best"] = b;
    } else {
      o["best"] = nullptr;
    }
    doc["optimization"] = o;
  }
  ojson prof;
  prof["density"] =
      profile.density_from_model ? "atmosphere model at each altitude" : "explicit density held at every altitude";
  if (!profile.samples.empty()) {
    prof["altitude_min"] = profile.samples.front().altitude;
    prof["altitude_max"] = profile.samples.back().altitude;
  }
  ojson cross = ojson::array();
  for (const trade::Crossover& c : profile.crossovers) cross.push_back({{"pair", c.pair}, {"altitude", c.altitude}});
  prof["crossovers"] = cross;
  doc["torque_crossovers"] = prof;
  if (s.map) {
    ojson m{{"x", trade::axis_key(s.map->x)},
            {"y", trade::axis_key(s.map->y)},
            {"slice", "every other swept axis at its first value"}};
    ojson warnings = ojson::array();
    for (const std::string& w : s.map->warnings) warnings.push_back(w);
    m["warnings"] = warnings;
    doc["maps"] = m;
  }
  doc["units"] = {{"altitude", "m"},      {"cm_offset", "m"},        {"sail_area", "m^2"}, {"sail_mass", "kg"},
                  {"bus_mass", "kg"},     {"density", "kg/m^3"},     {"k_min", "N m/rad"}, {"km_per_day", "km/day"},
                  {"target_beta", "rad"}, {"gain_bound", "N m/rad"}, {"spin_ratio", "-"}};
  return doc;
}

namespace {

/// "point 475 (altitude 833333 m, cm_offset 0.16 m)": a design named by its swept values.
std::string design_label(const config::TradeConfig& tc, std::size_t index) {
  const trade::DesignPoint p = trade::design_point(tc.spec, index);
  std::string values;
  for (const trade::AxisValues& a : tc.spec.axes) {
    if (a.values.size() < 2) continue;  // not swept: the same at every point
    if (!values.empty()) values += ", ";
    const double v = trade::axis_value(p, a.axis);
    if (a.axis == trade::Axis::atmosphere) {
      values +=
          fmt::format("{} {}", trade::axis_key(a.axis),
                      atmosphere::atmosphere_label(static_cast<atmosphere::AtmosphereModel>(static_cast<int>(v))));
      continue;
    }
    // Whole numbers (altitudes in m) in full, the rest to 6 digits.
    const std::string number =
        v == std::floor(v) && std::abs(v) < 1e15 ? fmt::format("{:.0f}", v) : fmt::format("{:.6g}", v);
    const std::string_view unit = trade::axis_unit(a.axis);
    values += unit.empty() || unit == "-" ? fmt::format("{} {}", trade::axis_key(a.axis), number)
                                          : fmt::format("{} {} {}", trade::axis_key(a.axis), number, unit);
  }
  return values.empty() ? fmt::format("point {}", index) : fmt::format("point {} ({})", index, values);
}

}  // namespace

std::string trade_summary_text(const config::TradeConfig& tc, const trade::TradeSummary& s,
                               const trade::TorqueProfile& profile) {
  std::string out = fmt::format("trade study: {} design points, {} errors\n", s.points, s.errors);
  out += "stable class counts (best stable raising equilibrium, else first stable, at the point's spin):\n";
  for (const auto& [k, v] : s.stable_class_counts) out += fmt::format("  {:<16} {}\n", k, v);
  out += fmt::format("points with a stable orbit-raising equilibrium without control: {}\n",
                     s.points_with_stable_raising_equilibrium);
  if (s.worst_season) {
    const trade::SeasonRanking& w = *s.worst_season;
    out += fmt::format("worst season: the target stays stable at its worst date at {} of {} points\n",
                       w.points_stable_at_worst_date, w.points_analysed);
    if (w.best_design) {
      out += fmt::format(
          "  best design (the largest raising rate at the worst date, target stable there): {}, {:.6g} km/day, mean "
          "error {:.4g} deg\n",
          design_label(tc, w.best_design->index), w.best_design->digest.season_km_per_day,
          w.best_design->digest.season_error_mean_deg);
    }
  }
  if (s.best_uncontrolled_raising) {
    const trade::RankedPoint& b = *s.best_uncontrolled_raising;
    out += fmt::format(
        "  best (the largest raising rate of a stable equilibrium without control): {}, {}, {:.6g} km/day\n",
        design_label(tc, b.index), b.digest.best_id, b.digest.best_km_per_day);
  }
  if (s.target && tc.spec.target_type) {
    const trade::TargetRanking& t = *s.target;
    const std::size_t with = t.points_with_target;
    const std::size_t raise = t.points_where_target_raises;
    out += fmt::format("target {}: has a k_min at {} points and raises the orbit at {} of them\n",
                       equilibria::type_id(*tc.spec.target_type), with, raise);
    if (t.least_k_min) {
      const trade::RankedPoint& g = *t.least_k_min;
      out += fmt::format("  least k_min over those {} points: {:.6g} N m/rad at {} ({} the orbit, {:.6g} km/day)\n",
                         with, g.digest.target_k_min, design_label(tc, g.index),
                         g.digest.target_raises ? "raises" : "lowers", g.digest.target_km_per_day);
    }
    if (t.least_k_min_raising) {
      const trade::RankedPoint& g = *t.least_k_min_raising;
      out += fmt::format("  least k_min among the {} raising points: {:.6g} N m/rad at {} ({:.6g} km/day)\n", raise,
                         g.digest.target_k_min, design_label(tc, g.index), g.digest.target_km_per_day);
    }
    if (t.fastest_raising) {
      const trade::RankedPoint& g = *t.fastest_raising;
      out += fmt::format(
          "  fastest raising among the {} raising points (the target at its target_beta): {:.6g} km/day at {} (k_min "
          "{:.6g} N m/rad)\n",
          raise, g.digest.target_km_per_day, design_label(tc, g.index), g.digest.target_k_min);
    }
  }
  if (s.optimization && tc.spec.optimization) {
    if (s.optimization->best) {
      const trade::RaisingOptimum& b = s.optimization->best->second;
      out += fmt::format(
          "optimum (k_n <= {:.6g} N m/rad; the largest raising rate over every equilibrium's beta and spin): {}, {} at "
          "beta {:.6g} rad, spin {:.6g}, {:.6g} km/day, k_min {:.6g} N m/rad, active constraint: {}\n",
          tc.spec.optimization->gain_bound, design_label(tc, s.optimization->best->first),
          equilibria::signed_type_id(b.equilibrium.type, b.equilibrium.cos_beta_sign), b.equilibrium.beta, b.spin_ratio,
          b.effect.delta_a_per_day / 1e3, b.k_min, b.active_constraint);
    } else {
      out += "optimum: no design point has a raising equilibrium within the gain bound\n";
    }
  }
  if (s.map) {
    for (const std::string& w : s.map->warnings) out += fmt::format("warning: {}\n", w);
  }
  out +=
      fmt::format("torque crossovers ({}):\n", profile.density_from_model ? "atmosphere model at each altitude"
                                                                          : "explicit density held at every altitude");
  for (const trade::Crossover& c : profile.crossovers)
    out += fmt::format("  {:<24} {:.1f} km\n", c.pair, c.altitude / 1e3);
  return out;
}

}  // namespace sailcone::output
