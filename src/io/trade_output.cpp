#include "sailcone/io/trade_output.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "sailcone/io/errors.hpp"
#include "sailcone/io/json_output.hpp"

namespace sailcone::io {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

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

/// What the summary keeps of one record.
struct Digest {
  std::size_t index = 0;
  std::string error;
  std::string method;
  std::string stable_class;
  double best_km_per_day = nan;
  std::string best_id;
  double target_k_min = nan;
  double target_km_per_day = nan;
  std::string target_raises;
  double optimum_km_per_day = nan;
  nlohmann::json optimum;
  nlohmann::json inputs;
};

Digest digest(const std::string& line) {
  const nlohmann::json j = nlohmann::json::parse(line);
  Digest d;
  d.index = j.at("index").get<std::size_t>();
  if (const auto e = j.find("error"); e != j.end()) {
    d.error = e->get<std::string>();
    return d;
  }
  d.method = j.at("method").get<std::string>();
  d.stable_class = j.at("class").get<std::string>();
  d.inputs = j.at("inputs");
  if (j.at("best_raising").is_object()) {
    d.best_km_per_day = j["best_raising"]["km_per_day"].get<double>();
    d.best_id = j["best_raising"]["id"].get<std::string>();
  }
  if (const auto t = j.find("target"); t != j.end() && !t->contains("error")) {
    d.target_k_min = (*t)["k_min"].get<double>();
    d.target_km_per_day = (*t)["km_per_day"].get<double>();
    d.target_raises = (*t)["raises"].get<std::string>();
  }
  if (const auto o = j.find("optimum"); o != j.end() && o->at("found").get<bool>()) {
    d.optimum_km_per_day = (*o)["km_per_day"].get<double>();
    d.optimum = *o;
  }
  return d;
}

ojson point_ref(const Digest& d) {
  ojson j;
  j["index"] = d.index;
  j["inputs"] = d.inputs;
  return j;
}

}  // namespace

std::string trade_record(const trade::DesignPointResult& r) {
  ojson j;
  j["index"] = r.point.index;
  if (!r.error.empty()) {
    j["error"] = r.error;
    return j.dump() + "\n";
  }
  const model::Design& d = r.point.design;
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
                         ? ojson(model::atmosphere_label(d.environment.atmosphere->model))
                         : ojson(nullptr);
  in["density"] = d.environment.density;
  in["spin_ratio"] = r.point.spin_ratio;
  if (r.point.target_beta) in["target_beta"] = *r.point.target_beta;
  j["inputs"] = in;
  const model::Coefficients& k = r.coefficients;
  j["coefficients"] = {{"tau_am", k.tau_am},
                       {"tau_sm", k.tau_sm},
                       {"tau_gm", k.tau_gm()},
                       {"inertia_normal", k.inertia_normal},
                       {"inertia_transverse", k.inertia_transverse},
                       {"orbit_rate", k.orbit_rate}};
  const double s = k.torque_scale();
  j["torque_ratios"] = {{"tau_am", k.tau_am / s}, {"tau_sm", k.tau_sm / s}, {"three_tau_gm", 3.0 * k.tau_gm() / s}};
  j["method"] = r.method;
  ojson eqs = ojson::array();
  for (const trade::EquilibriumOutcome& e : r.equilibria) {
    ojson q;
    q["id"] = e.id;
    q["beta"] = e.beta;
    q["phi"] = e.phi;
    q["verdict"] = equilibria::verdict_label(e.verdict);
    q["raises"] = e.effect.raises > 0 ? "raise" : (e.effect.raises < 0 ? "lower" : "neither");
    q["along_track_force"] = e.effect.along_track_total;
    q["km_per_day"] = e.effect.delta_a_per_day / 1e3;
    eqs.push_back(std::move(q));
  }
  j["equilibria"] = std::move(eqs);
  if (r.best_raising) {
    const trade::EquilibriumOutcome& b = r.equilibria[*r.best_raising];
    ojson bj{{"id", b.id}, {"beta", b.beta}, {"phi", b.phi}};
    bj.update(rate_json(b.effect));
    j["best_raising"] = std::move(bj);
  } else {
    j["best_raising"] = nullptr;
  }
  if (r.target) {
    const trade::TargetOutcome& t = *r.target;
    if (!t.error.empty()) {
      j["target"] = {{"error", t.error}};
    } else {
      ojson tj{{"id", t.id},
               {"beta", t.beta},
               {"phi", t.phi},
               {"spin_ratio", t.spin_ratio},
               {"k_min", t.k_min},
               {"binding", t.binding},
               {"verdict_without_control", equilibria::verdict_label(t.verdict_without_control)}};
      tj.update(rate_json(t.effect));
      j["target"] = std::move(tj);
    }
  }
  if (r.optimum) {
    const trade::RaisingOptimum& o = *r.optimum;
    ojson oj{{"found", o.found}};
    if (o.found) {
      oj["id"] = fmt::format("{}{}", equilibria::type_id(o.equilibrium.type), o.equilibrium.cos_beta_sign > 0 ? "+" : "-");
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
    j["optimum"] = std::move(oj);
  }
  j["class"] = r.stable_class();
  return j.dump() + "\n";
}

TradeSummary trade_summary(const TradeConfig& tc, const std::filesystem::path& records,
                           const trade::TorqueProfile& profile, unsigned threads) {
  std::ifstream in(records, std::ios::binary);
  if (!in) throw io_error(fmt::format("cannot read '{}'", records.string()));
  std::vector<std::string> lines;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) lines.push_back(std::move(line));
  const std::size_t n = trade::point_count(tc.spec);
  if (lines.size() != n) {
    throw io_error(fmt::format("'{}' holds {} records, expected {}", records.string(), lines.size(), n));
  }
  // Parse in parallel; the reduction below is sequential in index order.
  std::vector<Digest> digests(n);
  const unsigned t = std::max(1u, std::min<unsigned>(threads ? threads : std::thread::hardware_concurrency(), 64));
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(t);
  for (unsigned w = 0; w < t; ++w) {
    pool.emplace_back([&, w] {
      try {
        for (std::size_t i = w; i < n; i += t) digests[i] = digest(lines[i]);
      } catch (...) {
        errors[w] = std::current_exception();
      }
    });
  }
  for (auto& th : pool) th.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }

  TradeSummary s;
  ojson& doc = s.document;
  doc = document_header("sailcone.trade.summary");
  doc["case"] = tc.base.origin;
  doc["description"] = tc.base.description;
  doc["config_hash"] = tc.config_hash;
  doc["points"] = n;
  ojson axes = ojson::array();
  for (const trade::AxisValues& a : tc.spec.axes) {
    ojson aj{{"key", trade::axis_key(a.axis)}, {"unit", trade::axis_unit(a.axis)}, {"count", a.values.size()}};
    if (a.axis == trade::Axis::atmosphere) {
      ojson names = ojson::array();
      for (const double m : a.values) names.push_back(model::atmosphere_label(static_cast<model::AtmosphereModel>(static_cast<int>(m))));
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

  std::size_t errors_n = 0, raising = 0, target_raising = 0;
  std::map<std::string, std::size_t> classes;
  const Digest* best = nullptr;
  const Digest* least_gain = nullptr;
  const Digest* best_target = nullptr;
  const Digest* best_opt = nullptr;
  ojson error_points = ojson::array();
  for (const Digest& d : digests) {
    if (!d.error.empty()) {
      ++errors_n;
      if (error_points.size() < 20) error_points.push_back({{"index", d.index}, {"error", d.error}});
      continue;
    }
    ++classes[d.stable_class];
    if (!std::isnan(d.best_km_per_day)) {
      ++raising;
      if (!best || d.best_km_per_day > best->best_km_per_day) best = &d;
    }
    if (!std::isnan(d.target_k_min)) {
      if (!least_gain || d.target_k_min < least_gain->target_k_min) least_gain = &d;
      if (d.target_raises == "raise") {
        ++target_raising;
        if (!best_target || d.target_km_per_day > best_target->target_km_per_day) best_target = &d;
      }
    }
    if (!std::isnan(d.optimum_km_per_day) && (!best_opt || d.optimum_km_per_day > best_opt->optimum_km_per_day)) {
      best_opt = &d;
    }
  }
  doc["errors"] = errors_n;
  if (errors_n) doc["error_points"] = error_points;
  ojson cls;
  for (const auto& [k, v] : classes) cls[k] = v;
  doc["stable_class_counts"] = cls;
  doc["points_with_stable_raising_equilibrium"] = raising;
  if (best) {
    ojson b = point_ref(*best);
    b["id"] = best->best_id;
    b["km_per_day"] = best->best_km_per_day;
    doc["best_uncontrolled_raising"] = b;
  } else {
    doc["best_uncontrolled_raising"] = nullptr;
  }
  if (tc.spec.target_type) {
    ojson t;
    t["type"] = equilibria::type_id(*tc.spec.target_type);
    t["points_where_target_raises"] = target_raising;
    if (least_gain) {
      ojson g = point_ref(*least_gain);
      g["k_min"] = least_gain->target_k_min;
      g["km_per_day"] = least_gain->target_km_per_day;
      t["least_k_min"] = g;
    }
    if (best_target) {
      ojson g = point_ref(*best_target);
      g["k_min"] = best_target->target_k_min;
      g["km_per_day"] = best_target->target_km_per_day;
      t["fastest_raising"] = g;
    }
    doc["target"] = t;
  }
  if (tc.spec.optimization) {
    ojson o{{"gain_bound", tc.spec.optimization->gain_bound}};
    if (tc.spec.optimization->max_spin_ratio) o["max_spin_ratio"] = *tc.spec.optimization->max_spin_ratio;
    if (best_opt) {
      ojson b = point_ref(*best_opt);
      b["optimum"] = best_opt->optimum;
      o["best"] = b;
    } else {
      o["best"] = nullptr;
    }
    doc["optimization"] = o;
  }
  ojson prof;
  prof["density"] = profile.density_from_model ? "atmosphere model at each altitude"
                                               : "explicit density held at every altitude";
  if (!profile.samples.empty()) {
    prof["altitude_min"] = profile.samples.front().altitude;
    prof["altitude_max"] = profile.samples.back().altitude;
  }
  ojson cross = ojson::array();
  for (const trade::Crossover& c : profile.crossovers) cross.push_back({{"pair", c.pair}, {"altitude", c.altitude}});
  prof["crossovers"] = cross;
  doc["torque_crossovers"] = prof;

  if (tc.map_axes) {
    const auto [xa, ya] = *tc.map_axes;
    ojson m{{"x", trade::axis_key(xa)}, {"y", trade::axis_key(ya)},
            {"slice", "every other swept axis at its first value"}};
    doc["maps"] = m;
    for (const Digest& d : digests) {
      const trade::DesignPoint p = trade::design_point(tc.spec, d.index);
      bool in_slice = true;
      for (const trade::AxisValues& a : tc.spec.axes) {
        if (a.axis != xa && a.axis != ya && p.coordinate[static_cast<std::size_t>(a.axis)] != 0) in_slice = false;
      }
      if (!in_slice) continue;
      s.map.push_back({trade::axis_value(p, xa), trade::axis_value(p, ya), d.error.empty() ? d.stable_class : "error",
                       d.target_k_min, d.best_km_per_day, d.target_km_per_day, d.index});
    }
  }
  doc["units"] = {{"altitude", "m"},      {"cm_offset", "m"},        {"sail_area", "m^2"},   {"sail_mass", "kg"},
                  {"bus_mass", "kg"},     {"density", "kg/m^3"},     {"k_min", "N m/rad"},   {"km_per_day", "km/day"},
                  {"target_beta", "rad"}, {"gain_bound", "N m/rad"}, {"spin_ratio", "-"}};
  return s;
}

std::string trade_summary_text(const TradeSummary& s) {
  const ojson& d = s.document;
  std::string out = fmt::format("trade study: {} design points, {} errors\n", d["points"].get<std::size_t>(),
                                d["errors"].get<std::size_t>());
  out += "stable class counts (best stable raising equilibrium, else first stable, at the point's spin):\n";
  for (const auto& [k, v] : d["stable_class_counts"].items()) out += fmt::format("  {:<16} {}\n", k, v.get<std::size_t>());
  out += fmt::format("points with a stable orbit-raising equilibrium without control: {}\n",
                     d["points_with_stable_raising_equilibrium"].get<std::size_t>());
  if (d["best_uncontrolled_raising"].is_object()) {
    const ojson& b = d["best_uncontrolled_raising"];
    out += fmt::format("  best: point {} ({}), {:.6g} km/day\n", b["index"].get<std::size_t>(), b["id"].get<std::string>(),
                       b["km_per_day"].get<double>());
  }
  if (d.contains("target")) {
    const ojson& t = d["target"];
    out += fmt::format("target {}: raises the orbit at {} points\n", t["type"].get<std::string>(),
                       t["points_where_target_raises"].get<std::size_t>());
    if (t.contains("least_k_min")) {
      out += fmt::format("  least k_min {:.6g} N m/rad at point {}\n", t["least_k_min"]["k_min"].get<double>(),
                         t["least_k_min"]["index"].get<std::size_t>());
    }
    if (t.contains("fastest_raising")) {
      out += fmt::format("  fastest raising {:.6g} km/day at point {} (k_min {:.6g} N m/rad)\n",
                         t["fastest_raising"]["km_per_day"].get<double>(), t["fastest_raising"]["index"].get<std::size_t>(),
                         t["fastest_raising"]["k_min"].get<double>());
    }
  }
  if (d.contains("optimization")) {
    const ojson& o = d["optimization"];
    if (o["best"].is_object()) {
      const ojson& b = o["best"]["optimum"];
      out += fmt::format("optimum (k_n <= {:.6g} N m/rad): point {}, {} at beta {:.6g} rad, spin {:.6g}, {:.6g} km/day, "
                         "k_min {:.6g} N m/rad, active constraint: {}\n",
                         o["gain_bound"].get<double>(), o["best"]["index"].get<std::size_t>(), b["id"].get<std::string>(),
                         b["beta"].get<double>(), b["spin_ratio"].get<double>(), b["km_per_day"].get<double>(),
                         b["k_min"].get<double>(), b["active_constraint"].get<std::string>());
    } else {
      out += "optimum: no design point has a raising equilibrium within the gain bound\n";
    }
  }
  out += fmt::format("torque crossovers ({}):\n", d["torque_crossovers"]["density"].get<std::string>());
  for (const auto& c : d["torque_crossovers"]["crossovers"]) {
    out += fmt::format("  {:<24} {:.1f} km\n", c["pair"].get<std::string>(), c["altitude"].get<double>() / 1e3);
  }
  return out;
}

}  // namespace sailcone::io
