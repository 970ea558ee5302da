#include "sailcone/output/min_damping_output.hpp"

#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"

namespace sailcone::output {

namespace {
/// A rotation in degrees as the user gave it: the round trip through radians leaves
/// -6.000000000000001 for -6, so 12 significant digits (far below any misalignment's meaning).
double rotation_deg(double rad) {
  return std::stod(fmt::format("{:.12g}", rad * constants::deg_per_rad));
}
}  // namespace

std::string_view min_damping_status_token(MinDampingStatus s) {
  switch (s) {
    case MinDampingStatus::located:
      return "located";
    case MinDampingStatus::stable_over_range:
      return "stable_over_range";
    case MinDampingStatus::unstable_at_top:
      return "unstable_at_top";
    case MinDampingStatus::branch_ended:
      return "branch_ended";
  }
  return "?";
}

ojson min_damping_document(const config::SimulationSpec& spec, const MinDampingResult& r) {
  ojson j = document_header("sailcone.min_damping");
  j["case"] = case_json(spec.c);
  j["damping_gain_from"] = r.gain_from;
  j["damping_gain_to"] = r.gain_to;
  j["autonomous"] = r.autonomous;
  j["method"] = {
      {"target", "the response continuing the unperturbed equilibrium nearest simulation.controls.target"},
      {"search",
       "pseudo-arclength continuation in simulation.controls.damping_gain from damping_gain_to down; the "
       "first bifurcation is where the target stops being stable, located by bisection to 1/1024 of the step, then by linear interpolation of |mu| - 1"},
      {"boundary", "rotations in order, each started from the previous one's target at damping_gain_to"},
      {"torus",
       "on a quasi-periodic config (a torque tilt) the target is the invariant torus the simulation settles on at "
       "damping_gain_to, continued down at geometrically spaced gains; lost where its largest normal Lyapunov exponent "
       "crosses zero (regula falsi to 1e-6 per orbit)"}};
  ojson pts = ojson::array();
  for (const MinDampingPoint& p : r.points) {
    ojson x;
    x["misalign_rotation_deg"] = rotation_deg(p.misalign_rotation);
    x["status"] = min_damping_status_token(p.status);
    x["status_text"] = min_damping_status_text(p.status);
    x["damping_gain_min"] = p.damping_gain_min ? ojson(*p.damping_gain_min) : ojson(nullptr);
    x["loss"] = p.loss.empty() ? ojson(nullptr) : ojson(p.loss);
    x["criticality"] = p.criticality.empty() ? ojson(nullptr) : ojson(p.criticality);
    x["max_multiplier_at_top"] = p.max_multiplier_at_top;
    x["target"] = p.branch.start;
    x["target_kind"] = p.torus_branch ? "invariant_torus" : "periodic_response";
    x["branch_points"] = p.torus_branch ? p.torus_branch->points.size() : p.branch.points.size();
    x["stop_reason"] = p.branch.stop_reason;
    pts.push_back(std::move(x));
  }
  j["points"] = std::move(pts);
  j["units"] = {{"damping_gain_*", "N m s/rad"}, {"misalign_rotation_deg", "deg, about n in the body frame C"}};
  return j;
}

void write_min_damping_csv(std::ostream& out, const MinDampingResult& r) {
  out << "misalign_rotation_deg,damping_gain_min_N_m_s_per_rad,status,loss,max_multiplier_at_top\n";
  for (const MinDampingPoint& p : r.points) {
    out << fmt::format("{},{},{},{},{}\n", rotation_deg(p.misalign_rotation),
                       p.damping_gain_min ? fmt::format("{}", *p.damping_gain_min) : std::string(),
                       min_damping_status_token(p.status), p.loss, p.max_multiplier_at_top);
  }
}

std::string min_damping_text(const MinDampingResult& r) {
  std::string s =
      fmt::format("minimum damping gain keeping the target stable, k_d searched in [{:.4g}, {:.4g}] N m s/rad{}\n",
                  r.gain_from, r.gain_to, r.autonomous ? " (sun on the normal: equilibria)" : "");
  s += "  rotation[deg]  k_d,min[N m s/rad]  lost by          status\n";
  for (const MinDampingPoint& p : r.points) {
    std::string k;
    if (p.damping_gain_min)
      k = fmt::format("{:.6g}", *p.damping_gain_min);
    else if (p.status == MinDampingStatus::stable_over_range)
      k = fmt::format("<= {:.4g}", r.gain_from);
    else if (p.status == MinDampingStatus::unstable_at_top)
      k = fmt::format("> {:.4g}", r.gain_to);
    else
      k = "-";
    s += fmt::format("  {:>13.4g}  {:<18}  {:<15}  {}\n", p.misalign_rotation * constants::deg_per_rad, k,
                     p.loss.empty() ? "-" : p.loss, min_damping_status_text(p.status));
  }
  if (!r.points.empty()) s += fmt::format("  target: {}\n", r.points.front().branch.start);
  return s;
}

}  // namespace sailcone::output
