#include "sailcone/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone::sim {

namespace {
double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}
Eigen::Vector3d control_torque(const Snapshot& s) {
  return s.tau_spin_L + s.tau_damping_L + s.tau_potential_L;
}
}  // namespace

std::vector<double> pointing_errors(const Trajectory& tr, const Eigen::Vector3d& reference_L) {
  std::vector<double> err(tr.samples.size());
  for (std::size_t i = 0; i < err.size(); ++i) err[i] = angle_between(tr.samples[i].snapshot.n_L, reference_L);
  return err;
}

RunMetrics run_metrics(const Plant& plant, const Trajectory& tr, const MetricsOptions& opt) {
  RunMetrics m{};
  const auto& k = plant.coefficients;
  const auto& S = tr.samples;
  m.rhs_calls = tr.rhs_calls;
  if (S.empty()) return m;
  const std::vector<double> err = pointing_errors(tr, opt.reference_L);
  for (double tol : opt.tolerances) {
    SettleTime st{tol, std::nullopt};
    std::size_t i = S.size();
    while (i > 0 && err[i - 1] <= tol) --i;
    if (i < S.size()) st.orbit = S[i].t_orbits;
    m.settle.push_back(st);
  }
  m.final_beta = S.back().beta;
  m.final_phi = S.back().phi;
  m.final_error = err.back();

  const double t_end = S.back().t_orbits;
  std::vector<double> window_err, window_ctrl;
  for (std::size_t i = 0; i < S.size(); ++i) {
    const double c = control_torque(S[i].snapshot).norm();
    const double e = (S[i].snapshot.tau_aero_L + S[i].snapshot.tau_solar_L + S[i].snapshot.tau_gravity_L).norm();
    m.peak_control_torque = std::max(m.peak_control_torque, c);
    m.mean_control_torque += c / static_cast<double>(S.size());
    m.peak_environment_torque = std::max(m.peak_environment_torque, e);
    m.mean_environment_torque += e / static_cast<double>(S.size());
    if (S[i].t_orbits >= t_end - opt.last_orbits) {
      window_err.push_back(err[i]);
      window_ctrl.push_back(c);
      m.steady_environment_torque += e;
    }
  }
  if (!window_ctrl.empty()) {
    double sum = 0.0;
    for (double c : window_ctrl) sum += c;
    m.steady_control_torque = sum / static_cast<double>(window_ctrl.size());
    m.steady_environment_torque /= static_cast<double>(window_ctrl.size());
  }
  if (!window_err.empty()) {
    double sum = 0.0;
    for (double e : window_err) sum += e;
    m.steady_mean_error = sum / static_cast<double>(window_err.size());
    const auto [lo, hi] = std::minmax_element(window_err.begin(), window_err.end());
    m.steady_ripple = *hi - *lo;
    // Dominant frequency of the control torque magnitude: the largest DFT bin of the
    // mean-removed window (a plain DFT; the window holds a few hundred samples).
    double mean = 0.0;
    for (double c : window_ctrl) mean += c / static_cast<double>(window_ctrl.size());
    const std::size_t n = window_ctrl.size();
    double best = 0.0;
    std::size_t best_bin = 0;
    for (std::size_t f = 1; f < n / 2; ++f) {
      std::complex<double> acc = 0.0;
      for (std::size_t j = 0; j < n; ++j) {
        acc += (window_ctrl[j] - mean) *
               std::polar(1.0, -2.0 * constants::pi * static_cast<double>(f * j) / static_cast<double>(n));
      }
      if (std::abs(acc) > best) {
        best = std::abs(acc);
        best_bin = f;
      }
    }
    const double span_orbits = S.back().t_orbits - (t_end - opt.last_orbits);
    m.control_dominant_frequency = span_orbits > 0.0 ? static_cast<double>(best_bin) / span_orbits : 0.0;
    m.steady_oscillation = m.steady_ripple >= constants::steady_oscillation_threshold;
  }

  // V of Eq. (53) at the current spin; conserved only without damping, spin and potential
  // control and with s fixed in L, but reported always.
  const Eigen::Vector3d s0 = S.front().snapshot.s_L;
  auto energy = [&](const Sample& s) {
    const auto u = model::effective_potential_terms(k, s0, s.snapshot.omega_n);
    return 0.5 * k.inertia_transverse * s.snapshot.omega_BL_L.squaredNorm() + u.value(s.snapshot.n_L);
  };
  const double v0 = energy(S.front());
  for (const Sample& s : S) m.energy_drift = std::max(m.energy_drift, std::abs(energy(s) - v0) / k.torque_scale());
  const Controls& c = plant.controls;
  const Imperfections& im = plant.imperfections;
  m.energy_conserved = c.damping_gain == 0.0 && c.spin_gain == 0.0 && c.potential_gain == 0.0 && im.sun_offset == 0.0 &&
                       im.misalign_rotation == 0.0 && im.misalign_tilt == 0.0 && !plant.orbit.varying_drag();

  // Which equilibrium it reached: the analysis engine at the final spin, with the control
  // potential if it is on. Meaningful when the sun is on the orbit normal.
  m.reached = "none";
  m.reached_distance = constants::pi;
  m.equilibria_exist = plant.imperfections.sun_offset == 0.0 && !plant.orbit.varying_drag();
  if (m.equilibria_exist) {
    std::vector<model::PotentialTerm> control;
    if (plant.controls.potential_gain > 0.0)
      control.push_back(control::control_term(plant.controls.target_L, plant.controls.potential_gain));
    const double k_d = plant.controls.damping_gain > 0.0 ? plant.controls.damping_gain : numeric::default_damping_gain;
    for (const auto& e : numeric::numerical_equilibria(k, model::SunDirection::orbit_normal, S.back().snapshot.omega_n,
                                                       k_d, {}, control)) {
      const double d = angle_between(e.n_L, S.back().snapshot.n_L);
      if (d < m.reached_distance) {
        m.reached_distance = d;
        // The signed id of every other document ("III.A.1-"; type I and II carry no sign).
        m.reached = e.type ? equilibria::signed_type_id(*e.type, e.cos_beta_sign) : "unclassified";
        m.reached_is_stable = e.eigen.verdict == equilibria::Verdict::stable;
      }
    }
    m.nearest = m.reached;
    if (m.reached_distance > 0.05) {
      m.reached = "none";
      m.reached_is_stable = false;
    }
  }
  return m;
}

}  // namespace sailcone::sim
