#include "sailcone/output/quasi_periodic_output.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"

namespace sailcone::output {

namespace {
constexpr double to_deg = constants::deg_per_rad;

ojson torus_json(const periodic::InvariantTorus& t, const periodic::InvariantTorusOptions& o) {
  ojson j;
  j["method"] =
      "the invariant circle of the once-per-orbit map of the full rigid body, a graph over the spin angle theta about "
      "n (attitude R(a, b) R_c R_z(theta), y = (a, b, omega_A / omega_o)); trigonometric collocation at the nodes, "
      "Newton with central differences of the map; more nodes while the invariance error halfway between them is "
      "over off_node_tolerance. Stability: the normal Lyapunov exponents of the map linearized along the circle "
      "(QR, the tangent held first). Statistics: the per-orbit mean averaged over the circle map's iterates; the "
      "maximum and minimum over one orbit from each of 3 x nodes points of the circle";
  j["termination"] = to_string(t.termination);
  j["message"] = t.message;
  j["converged"] = t.termination == periodic::TorusTermination::converged;
  j["nodes"] = t.nodes;
  j["newton_iterations"] = t.newton_iterations;
  j["residual"] = t.residual;
  j["off_node_error"] = t.off_node_error;
  j["tolerance"] = o.tolerance;
  j["off_node_tolerance"] = o.off_node_tolerance;
  j["integrator_relative_tolerance"] = o.relative_tolerance;
  if (t.termination != periodic::TorusTermination::newton_failed) {
    j["rotation_number_turns_per_orbit"] = t.rotation_number;
    j["spin_frequency_rad_per_s"] = periodic::spin_frequency(t);
    j["tangent_exponent_per_orbit"] = t.tangent_exponent;
    j["normal_exponents_per_orbit"] = t.normal_exponents;
    ojson moduli = ojson::array();
    for (double e : t.normal_exponents) moduli.push_back(std::exp(e));
    j["normal_multiplier_moduli"] = std::move(moduli);
    j["stable"] = t.stable;
    j["pointing_error_mean_deg"] = t.pointing_error_mean * to_deg;
    j["pointing_error_max_deg"] = t.pointing_error_max * to_deg;
    j["pointing_error_peak_to_peak_deg"] = t.pointing_error_peak_to_peak * to_deg;
    ojson nodes = ojson::array();
    for (std::size_t i = 0; i < t.theta.size(); ++i) {
      nodes.push_back({{"theta_rad", t.theta[i]}, {"n_L", {t.n_L[i].x(), t.n_L[i].y(), t.n_L[i].z()}}});
    }
    j["circle"] = std::move(nodes);
  }
  j["rhs_evaluations"] = t.rhs_evaluations;
  return j;
}
}  // namespace

ojson quasi_periodic_document(const config::SimulationSpec& spec, const QuasiPeriodicResponse& r,
                              const QuasiPeriodicOptions& options) {
  ojson j = document_header("sailcone.quasi_periodic");
  j["case"] = case_json(spec.c);
  j["gain_convention"] = control::gain_convention;
  j["method"] = {
      {"summary", r.method},
      {"why_not_periodic", r.why},
      {"model",
       "the full rigid-body attitude dynamics of simulate (quaternion and body rates; Eqs. 1-10, 17, 19, 23, "
       "65, 66, 70 with the misalignment in the body frame)"},
      {"statistics",
       "pointing error from the reference in successive windows after the transient; converged when two successive "
       "windows' mean, maximum and peak-to-peak agree to the tolerance; reported over the last two windows"},
      {"lyapunov",
       "Benettin: a companion at lyapunov_separation in (q, omega / omega_o), renormalized every orbit, "
       "its quaternion kept unit; stable when the largest exponent is at most lyapunov_stable_limit"},
      {"transient_orbits", options.transient_orbits},
      {"window_orbits", options.window_orbits},
      {"max_windows", options.max_windows},
      {"tolerance_deg", options.tolerance * to_deg},
      {"lyapunov_orbits", options.lyapunov_orbits},
      {"lyapunov_separation", options.lyapunov_separation},
      {"lyapunov_stable_limit_per_orbit", options.lyapunov_stable_limit},
      {"samples_per_orbit", spec.integration.samples_per_orbit},
      {"integrator_relative_tolerance", spec.integration.relative_tolerance}};
  j["units"] = {{"pointing_error_*_deg", "deg"},
                {"lyapunov_exponent_per_orbit", "1/orbit"},
                {"lyapunov_exponent_per_second", "1/s"},
                {"windows.from_orbit", "orbits"}};
  j["reference_L"] = {r.reference_L.x(), r.reference_L.y(), r.reference_L.z()};
  j["reference_source"] = r.reference_source;
  j["converged"] = r.converged;
  j["verdict"] = to_string(r.verdict);
  j["pointing_error_mean_deg"] = r.pointing_error_mean * to_deg;
  j["pointing_error_max_deg"] = r.pointing_error_max * to_deg;
  j["pointing_error_peak_to_peak_deg"] = r.pointing_error_peak_to_peak * to_deg;
  j["lyapunov_exponent_per_orbit"] = r.lyapunov_exponent;
  j["lyapunov_exponent_first_half_per_orbit"] = r.lyapunov_exponent_first_half;
  j["lyapunov_exponent_per_second"] = r.lyapunov_exponent_per_second;
  ojson windows = ojson::array();
  for (const PointingWindow& w : r.windows) {
    windows.push_back({{"from_orbit", w.from_orbit},
                       {"to_orbit", w.to_orbit},
                       {"pointing_error_mean_deg", w.mean * to_deg},
                       {"pointing_error_max_deg", w.max * to_deg},
                       {"pointing_error_peak_to_peak_deg", w.peak_to_peak * to_deg}});
  }
  j["windows"] = std::move(windows);
  if (r.torus) j["torus"] = torus_json(*r.torus, options.torus_options);
  j["rhs_evaluations"] = r.rhs_evaluations;
  return j;
}

void write_quasi_periodic_csv(std::ostream& out, const QuasiPeriodicResponse& r) {
  out << "t_orbits,t_s,beta_rad,phi_rad,n_r,n_v,n_o,pointing_error_deg\n";
  for (std::size_t i = 0; i < r.last_window.size(); ++i) {
    const sim::Sample& s = r.last_window[i];
    const Eigen::Vector3d& n = s.snapshot.n_L;
    out << fmt::format("{},{},{},{},{},{},{},{}\n", s.t_orbits, s.t, s.beta, s.phi, n.x(), n.y(), n.z(),
                       r.last_window_error[i] * to_deg);
  }
}

std::string quasi_periodic_text(const QuasiPeriodicResponse& r) {
  std::string s = fmt::format(
      "quasi-periodic response ({}):\n  by a long simulation: {} windows of {:.0f} orbits "
      "after {:.0f}, {}\n",
      r.why.substr(0, r.why.find(':')), r.windows.size(),
      r.windows.empty() ? 0.0 : r.windows.front().to_orbit - r.windows.front().from_orbit, r.transient_orbits,
      r.converged ? fmt::format("converged to {:.3g} deg", r.tolerance * to_deg)
                  : fmt::format("NOT converged to {:.3g} deg", r.tolerance * to_deg));
  s += fmt::format("  pointing error [deg]: mean {:.4f}, max {:.4f}, peak-to-peak {:.4f} (from {})\n",
                   r.pointing_error_mean * to_deg, r.pointing_error_max * to_deg,
                   r.pointing_error_peak_to_peak * to_deg, r.reference_source);
  s += fmt::format("  largest Lyapunov exponent: {:.4g} per orbit ({:.4g} over the first half of {} orbits): {}\n",
                   r.lyapunov_exponent, r.lyapunov_exponent_first_half, r.lyapunov_orbits, to_string(r.verdict));
  if (r.torus) {
    const periodic::InvariantTorus& t = *r.torus;
    if (t.termination == periodic::TorusTermination::newton_failed) {
      s += fmt::format("  invariant torus: not found ({})\n", t.message);
    } else {
      s += fmt::format("  invariant torus: {} ({}); rotation number {:.6f} turns per orbit\n", to_string(t.termination),
                       t.message, t.rotation_number);
      s += fmt::format("    pointing error [deg]: mean {:.4f}, max {:.4f}, peak-to-peak {:.4f}\n",
                       t.pointing_error_mean * to_deg, t.pointing_error_max * to_deg,
                       t.pointing_error_peak_to_peak * to_deg);
      s += fmt::format("    largest normal Lyapunov exponent {:.4g} per orbit (multiplier modulus {:.4f}): {}\n",
                       t.normal_exponents.front(), std::exp(t.normal_exponents.front()),
                       t.stable ? "stable" : "unstable");
    }
  }
  return s;
}

}  // namespace sailcone::output
