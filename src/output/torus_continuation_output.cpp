#include "sailcone/output/torus_continuation_output.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"

namespace sailcone::output {

namespace {
constexpr double torus_to_deg = constants::deg_per_rad;

/// "torus_fold" (where the branch turns back: a real normal multiplier at +1), else
/// "torus_neimark_sacker" (a complex pair of normal multipliers leaves the unit circle) or
/// "torus_real_multiplier" (one real normal multiplier passes +1 or -1 with the branch going on:
/// the exponents do not tell which).
const char* change_kind(const TorusStabilityChange& c) {
  if (c.at_fold) return "torus_fold";
  return c.exponents_at_zero == 2 ? "torus_neimark_sacker" : "torus_real_multiplier";
}
}  // namespace

ojson torus_continuation_document(const config::SimulationSpec& spec, const TorusContinuationOptions& o,
                                  const TorusContinuationResult& r) {
  ojson j = document_header("sailcone.torus_continuation");
  j["case"] = case_json(spec.c);
  j["method"] = {
      {"summary",
       "the invariant torus of the quasi-periodic response followed in one config key: the first torus from a long "
       "simulation (as periodic), each next one by Newton from the one before (its nodes extrapolated linearly), at "
       "equally spaced values; where a step fails, pseudo-arclength steps (the parameter an unknown, Keller's "
       "arclength condition) from the tangent there, which pass a fold of tori, located where the tangent's "
       "parameter component vanishes; stability changes where the largest normal Lyapunov exponent crosses zero, "
       "located by regula falsi"},
      {"why_not_periodic", r.start.why},
      {"points", o.points},
      {"max_halvings", o.max_halvings},
      {"locate_tolerance_per_orbit", o.locate_tolerance},
      {"torus_tolerance", o.start.torus_options.tolerance},
      {"torus_off_node_tolerance", o.start.torus_options.off_node_tolerance}};
  j["units"] = {{"parameter", "the key's own unit"},
                {"pointing_error_*_deg", "deg"},
                {"*_exponent*", "1/orbit"},
                {"rotation_number_turns_per_orbit", "turns of the spin angle per orbit"}};
  j["parameter"] = o.parameter;
  j["from"] = o.from;
  j["to"] = o.to;
  j["reference_L"] = {r.reference_L.x(), r.reference_L.y(), r.reference_L.z()};
  j["start"] = {{"long_simulation_converged", r.start.converged},
                {"long_simulation_verdict", to_string(r.start.verdict)},
                {"pointing_error_mean_deg", r.start.pointing_error_mean * torus_to_deg},
                {"pointing_error_max_deg", r.start.pointing_error_max * torus_to_deg},
                {"pointing_error_peak_to_peak_deg", r.start.pointing_error_peak_to_peak * torus_to_deg}};
  ojson points = ojson::array();
  for (const TorusBranchPoint& p : r.points) {
    const periodic::InvariantTorus& t = p.torus;
    points.push_back({{"parameter", p.parameter},
                      {"termination", to_string(t.termination)},
                      {"nodes", t.nodes},
                      {"residual", t.residual},
                      {"off_node_error", t.off_node_error},
                      {"rotation_number_turns_per_orbit", t.rotation_number},
                      {"normal_exponents_per_orbit", t.normal_exponents},
                      {"stable", t.stable},
                      {"pointing_error_mean_deg", t.pointing_error_mean * torus_to_deg},
                      {"pointing_error_max_deg", t.pointing_error_max * torus_to_deg},
                      {"pointing_error_peak_to_peak_deg", t.pointing_error_peak_to_peak * torus_to_deg}});
  }
  j["points"] = std::move(points);
  ojson changes = ojson::array();
  for (const TorusStabilityChange& c : r.changes) {
    changes.push_back({{"type", change_kind(c)},
                       {"parameter", c.parameter},
                       {"loses_stability", c.loses},
                       {"exponents_at_zero", c.exponents_at_zero},
                       {"largest_normal_exponent_per_orbit", c.largest_exponent}});
  }
  j["stability_changes"] = std::move(changes);
  if (r.arclength_from) {
    // Present where pseudo-arclength steps were taken (a natural step failed).
    ojson folds = ojson::array();
    for (const TorusFold& f : r.folds) {
      folds.push_back({{"parameter", f.parameter},
                       {"tangent_parameter_component", f.tangent_parameter},
                       {"after_point", f.after_point}});
    }
    j["folds"] = std::move(folds);
    j["pseudo_arclength_from_point"] = *r.arclength_from;
  }
  j["stop_reason"] = r.stop_reason;
  return j;
}

void write_torus_continuation_csv(std::ostream& out, const TorusContinuationResult& r) {
  out << "parameter,pointing_error_mean_deg,pointing_error_max_deg,pointing_error_peak_to_peak_deg,"
         "rotation_number_turns_per_orbit,largest_normal_exponent_per_orbit,largest_normal_multiplier_modulus,stable,"
         "nodes\n";
  for (const TorusBranchPoint& p : r.points) {
    const periodic::InvariantTorus& t = p.torus;
    const double e = t.normal_exponents.front();
    out << fmt::format("{},{},{},{},{},{},{},{},{}\n", p.parameter, t.pointing_error_mean * torus_to_deg,
                       t.pointing_error_max * torus_to_deg, t.pointing_error_peak_to_peak * torus_to_deg,
                       t.rotation_number, e, std::exp(e), t.stable ? 1 : 0, t.nodes);
  }
}

std::string torus_continuation_text(const TorusContinuationOptions& o, const TorusContinuationResult& r) {
  std::string s = fmt::format("invariant torus continued in {} from {} to {} ({}): {} tori, {}\n", o.parameter, o.from,
                              o.to, r.start.why.substr(0, r.start.why.find(':')), r.points.size(), r.stop_reason);
  s += fmt::format("  {:>14} {:>10} {:>10} {:>10} {:>11} {:>6}\n", "parameter", "mean [deg]", "max [deg]", "p-p [deg]",
                   "max |mu_n|", "nodes");
  for (const TorusBranchPoint& p : r.points) {
    const periodic::InvariantTorus& t = p.torus;
    s += fmt::format("  {:>14.6g} {:>10.4f} {:>10.4f} {:>10.4f} {:>11.5f} {:>6} {}\n", p.parameter,
                     t.pointing_error_mean * torus_to_deg, t.pointing_error_max * torus_to_deg,
                     t.pointing_error_peak_to_peak * torus_to_deg, std::exp(t.normal_exponents.front()), t.nodes,
                     t.stable ? "stable" : "unstable");
  }
  for (const TorusStabilityChange& c : r.changes) {
    s += fmt::format("  {} at {} = {:.8g}: the torus {} stability (largest normal exponent {:.2g} per orbit)\n",
                     change_kind(c), o.parameter, c.parameter, c.loses ? "loses" : "gains", c.largest_exponent);
  }
  if (r.arclength_from && *r.arclength_from > 0 && *r.arclength_from <= r.points.size()) {
    s += fmt::format("  pseudo-arclength steps after point {} ({} = {:.8g}), where a natural step failed\n",
                     *r.arclength_from - 1, o.parameter, r.points[*r.arclength_from - 1].parameter);
  }
  for (const TorusFold& f : r.folds) {
    s += fmt::format("  fold of tori at {} = {:.10g}: the branch turns back\n", o.parameter, f.parameter);
  }
  return s;
}

}  // namespace sailcone::output
