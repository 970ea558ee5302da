// The attitude simulator against the paper's simulations (Figs. 5-7) and two invariants:
// V of Eq. (53) conserved without damping or spin control, and the decay of a small offset
// at the rate of the damped linearization's slowest eigenvalue (numeric/stability).
#include "sailcone/sim/simulator.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <boost/numeric/odeint.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/torques.hpp"
#include "sailcone/numeric/stability.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone::sim {
namespace {

constexpr double pi = constants::pi;

Plant damped_paper_plant(double k_d) {
  const auto k = config::default_case().coefficients;
  Plant p{k, axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.controls.damping_gain = k_d;
  return p;
}

TEST(Simulator, VIsConservedWithoutDampingAndSpinControl) {
  // Eq. (53): V = 1/2 I_T |^L omega_B|^2 + V_2(n) at fixed omega_n. Relative drift measured
  // against omega_o^2 I_n, the scale of V's variations; <= 1e-8 over 3 orbits.
  const Plant p = damped_paper_plant(0.0);
  const auto& k = p.coefficients;
  const double w_n = -1.036 * k.orbit_rate;
  const State x0 = initial_state(p, 1.0, 0.7, Eigen::Vector3d(0.3, -0.2, 0.0) * k.orbit_rate, w_n);
  IntegrationOptions o;
  o.duration_orbits = 3.0;
  o.samples_per_orbit = 50.0;
  o.relative_tolerance = 1e-12;
  o.absolute_tolerance = 1e-14;
  const Trajectory tr = simulate(p, x0, o);
  const auto u = model::effective_potential_terms(k, model::o_hat_L, w_n);
  auto energy = [&](const Sample& s) {
    return 0.5 * k.inertia_transverse * s.snapshot.omega_BL_L.squaredNorm() + u.value(s.snapshot.n_L);
  };
  const double v0 = energy(tr.samples.front());
  double drift = 0.0, swing = 0.0;
  for (const Sample& s : tr.samples) {
    drift = std::max(drift, std::abs(energy(s) - v0));
    swing = std::max(swing, std::abs(u.value(s.snapshot.n_L) - u.value(tr.samples.front().snapshot.n_L)));
    EXPECT_NEAR(s.snapshot.omega_n, w_n, 1e-12 * k.orbit_rate);  // Eq. (10): no normal torque
  }
  EXPECT_LE(drift, 1e-8 * k.torque_scale());
  RecordProperty("relative_drift", fmt::format("{:.3e}", drift / k.torque_scale()));
  EXPECT_GT(swing, 1e-2 * k.torque_scale());  // the attitude really moved
}

TEST(Simulator, SmallOffsetDecaysAtTheLinearizationsRate) {
  // III.A.1- at omega_no/omega_o = -1.036 with k_d = 3e-3 (Fig. 6's end state, off every
  // kink): the pointing error decays as exp(sigma t), sigma the largest real part of the
  // damped linearization (numeric/stability), within 5 %.
  const Plant p = damped_paper_plant(3e-3);
  const auto& k = p.coefficients;
  const double w_n = -1.036 * k.orbit_rate;
  const double beta_eq = 2.0604401121835068;  // tools/paper_example_reference.py
  const Eigen::Vector3d n_eq = model::normal_from_angles(beta_eq, 0.0);
  const auto ev = numeric::eigen_stability(k, w_n, model::environment_potential(k, model::o_hat_L), n_eq, 3e-3);
  ASSERT_EQ(ev.verdict, equilibria::Verdict::stable);
  ASSERT_EQ(ev.branches, 1u);
  const double sigma = ev.max_real_part * k.orbit_rate;  // [1/s]
  const State x0 = initial_state(p, beta_eq + 1e-4, 1e-4, Eigen::Vector3d::Zero(), w_n);
  IntegrationOptions o;
  o.duration_orbits = 8.0;
  o.samples_per_orbit = 200.0;
  o.relative_tolerance = 1e-12;
  o.absolute_tolerance = 1e-15;
  const Trajectory tr = simulate(p, x0, o);
  // Least-squares slope of the log pointing error after the faster modes died; the
  // oscillation of a complex pair averages out over whole periods.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t m = 0;
  for (const Sample& s : tr.samples) {
    if (s.t_orbits < 3.0) continue;
    const double err = std::atan2(s.snapshot.n_L.cross(n_eq).norm(), s.snapshot.n_L.dot(n_eq));
    const double y = std::log(err);
    sx += s.t;
    sy += y;
    sxx += s.t * s.t;
    sxy += s.t * y;
    ++m;
  }
  const double mm = static_cast<double>(m);
  const double slope = (mm * sxy - sx * sy) / (mm * sxx - sx * sx);
  EXPECT_NEAR(slope, sigma, 0.05 * std::abs(sigma));
}

struct FigureRun {
  double beta0, phi0, spin_ratio, k_n, orbits;
  double beta_end, phi_end;  // the paper's stated end state
};

Sample run_figure(const FigureRun& f) {
  Plant p = damped_paper_plant(3e-3);
  const auto& k = p.coefficients;
  if (f.k_n > 0.0) {
    p.controls.potential_gain = f.k_n;
    p.controls.target_L = model::normal_from_angles(0.524, pi);
  }
  IntegrationOptions o;
  o.duration_orbits = f.orbits;
  o.samples_per_orbit = 20.0;
  return simulate(p, initial_state(p, f.beta0, f.phi0, Eigen::Vector3d::Zero(), f.spin_ratio * k.orbit_rate), o)
      .samples.back();
}

/// A plant whose motion crosses every kind of break the integrator has to handle: the shadow
/// (the sun 80 deg off the normal, the orbit at 700 km), and the kinks of |n.v|, |n.s| and,
/// with the control potential on, |n.n_o| (docs/corrections.md §11).
Plant kinked_plant() {
  Plant p = damped_paper_plant(3e-3);
  p.orbit.shadow = true;
  p.orbit.semi_major_axis = 7078e3;
  p.orbit.body_radius = 6378e3;
  p.imperfections.sun_offset = 80.0 * pi / 180.0;
  p.controls.potential_gain = 1e-4;
  p.controls.target_L = model::normal_from_angles(pi / 2.0 - 0.05, 0.0);
  return p;
}

TEST(Simulator, ARunAcrossKinksAndTheShadowMeetsItsTolerance) {
  // The simulator steps with RKF78, whose error estimate does not see a kink or a jump, and
  // redoes with dopri5 any step that crosses a kink; it ends its steps on the shadow's ends.
  // The reference: dopri5 alone at 1e-13 (its error estimate sees every kink and jump: its
  // steps shrink there), through odeint directly on the same right-hand side. Two orbits
  // from a start that tumbles through the kinks.
  const Plant p = kinked_plant();
  const double w_o = p.coefficients.orbit_rate;
  const State x0 = initial_state(p, 1.0, pi / 2.0 + 0.02, Eigen::Vector3d(0.3, 0.0, 0.2) * w_o, 0.5 * w_o);
  IntegrationOptions o;
  o.duration_orbits = 2.0;
  o.samples_per_orbit = 10.0;
  const Trajectory run = simulate(p, x0, o);
  AttitudeDynamics dyn(p);
  const model::Coefficients& k = p.coefficients;
  State x = x0;
  int kink_changes = 0;
  unsigned sides = dyn.kink_sides(x, 0.0);
  bool dark_seen = false;
  namespace odeint = boost::numeric::odeint;
  const double t1 = 2.0 * 2.0 * pi / k.orbit_rate;
  odeint::integrate_adaptive(
      odeint::make_controlled(1e-15, 1e-13, odeint::runge_kutta_dopri5<State>()),
      [&](const State& s, State& ds, double t) { dyn(s, ds, t); }, x, 0.0, t1, 1.0,
      [&](const State& s, double t) {
        const unsigned now = dyn.kink_sides(s, t);
        kink_changes += now != sides ? 1 : 0;
        sides = now;
        dark_seen = dark_seen || dyn.snapshot(s, t).in_shadow;
      });
  ASSERT_GE(kink_changes, 3) << "the path must cross kinks for the check to mean anything";
  ASSERT_TRUE(dark_seen);
  const State& got = run.samples.back().state;
  double q_err = 0.0, w_err = 0.0;
  for (std::size_t i = 0; i < 4; ++i) q_err = std::max(q_err, std::abs(got[i] - x[i]));
  for (std::size_t i = 4; i < 7; ++i) w_err = std::max(w_err, std::abs(got[i] - x[i]) / w_o);
  // The run's tolerances are 1e-10 relative per step; two orbits of a tumbling start.
  // Measured: 1.2e-9 and 2.4e-9; 4e-7 and 1e-6 with the steps across kinks not redone.
  EXPECT_LT(q_err, 1e-8);
  EXPECT_LT(w_err, 1e-8);
}

TEST(Simulator, Fig5ConvergesToIAfromNearIB) {
  // Fig. 5: omega_no/omega_o = 1.5, start 0.001 rad from beta = pi, reaches beta = 0 in
  // about 14 orbits (k_d = 3e-3). The offset direction is not given (docs/corrections.md §15): beta.
  const Sample s = run_figure({pi - 0.001, 0.0, 1.5, 0.0, 14.0, 0.0, 0.0});
  EXPECT_NEAR(s.beta, 0.0, 0.01);
}

TEST(Simulator, Fig6LeavesTheUnstableOrbitRaiserForIIIA1) {
  // Fig. 6: from 0.01 rad off III.A.2+ (beta 0.524, phi pi) at -1.036 to beta = 2.06, phi = 0
  // in about 8 orbits.
  const Sample s = run_figure({0.524 + 0.01, pi, -1.036, 0.0, 12.0, 2.06, 0.0});
  EXPECT_NEAR(s.beta, 2.06, 0.01);
  EXPECT_NEAR(s.phi, 0.0, 0.01);
  // The end state is the equilibrium the analysis engine calls the only stable one there.
  const auto k = config::default_case().coefficients;
  const auto eqs = numeric::numerical_equilibria(k, model::SunDirection::orbit_normal, -1.036 * k.orbit_rate, 3e-3);
  bool matched = false;
  for (const auto& e : eqs) {
    if ((e.n_L - s.snapshot.n_L).norm() < 1e-3) matched = e.eigen.verdict == equilibria::Verdict::stable;
  }
  EXPECT_TRUE(matched);
}

TEST(Simulator, Fig7PotentialControlHoldsTheOrbitRaiser) {
  // Fig. 7: k_n = 1e-4 toward III.A.2+ (0.524, pi), start near III.A.1- (2.06, 0): reaches
  // beta = 0.524, phi = pi. The start offset is -0.01 rad in beta (docs/corrections.md §15): with +0.01 the
  // same run ends at the controlled system's other stable equilibrium (beta 2.186, phi pi),
  // the one min-gain lists (docs/corrections.md §13).
  const Sample s = run_figure({2.0604401 - 0.01, 0.0, -1.036, 1e-4, 10.0, 0.524, pi});
  EXPECT_NEAR(s.beta, 0.524, 0.01);
  EXPECT_NEAR(std::abs(s.phi), pi, 0.01);
  const Sample other = run_figure({2.0604401 + 0.01, 0.0, -1.036, 1e-4, 10.0, 2.186, pi});
  EXPECT_NEAR(other.beta, 2.1859, 0.01);
}

TEST(Simulator, ANonFiniteStateStopsTheRunWithItsTime) {
  // Reliability catalogue: damping_gain 1e30 or ^L omega_B = [1e300, 0, 0] gave an all-NaN
  // trajectory; the run must stop and say when.
  for (const bool huge_rate : {false, true}) {
    Plant p = damped_paper_plant(huge_rate ? 3e-3 : 1e30);
    const Eigen::Vector3d w = huge_rate ? Eigen::Vector3d(1e300, 0.0, 0.0) : Eigen::Vector3d::Zero();
    const State x0 = initial_state(p, 0.5, 0.0, w, 1.5 * p.coefficients.orbit_rate);
    IntegrationOptions o;
    o.duration_orbits = 2.0;
    o.samples_per_orbit = 100.0;
    try {
      (void)simulate(p, x0, o);
      FAIL() << "no throw";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("simulate: the state became non-finite at t = ", 0), 0u) << e.what();
    }
  }
}

TEST(Simulator, TheCostOfAFastSpinIsEstimatedAndBoundedBeforeItStarts) {
  // Issue 13 item 15: initial.spin_ratio 1e6 ran for hours. The step follows the body's
  // turning, so the cost grows with the spin; the pilot extrapolates it to within a factor
  // of 1.5 (measured: 13.8 evaluations per 0.02 orbit per unit of spin ratio).
  Plant p = damped_paper_plant(3e-3);
  const double w_o = p.coefficients.orbit_rate;
  IntegrationOptions o;
  o.duration_orbits = 0.5;
  for (const double ratio : {1000.0, 3000.0}) {
    const State x0 = initial_state(p, 0.5, 0.0, Eigen::Vector3d::Zero(), ratio * w_o);
    const CostEstimate c = estimate_cost(p, x0, o);
    const Trajectory tr = simulate(p, x0, o);
    EXPECT_GT(c.rhs_evaluations, tr.rhs_calls / 1.5) << ratio;
    EXPECT_LT(c.rhs_evaluations, tr.rhs_calls * 1.5) << ratio;
    EXPECT_NEAR(c.body_turn_rate, ratio * w_o, 1e-6 * ratio * w_o);
    EXPECT_GT(c.seconds, 0.0);
  }
  // The paper's spins cost little: far below the default bound.
  const State slow = initial_state(p, 0.5, 0.0, Eigen::Vector3d::Zero(), 1.5 * w_o);
  o.duration_orbits = 20.0;
  EXPECT_LT(estimate_cost(p, slow, o).rhs_evaluations, 1e-3 * o.max_rhs_evaluations);
  // 1e6 omega_o for 20 orbits: ~1.4e10 evaluations, refused at once with the estimate.
  const State fast = initial_state(p, 0.5, 0.0, Eigen::Vector3d::Zero(), 1e6 * w_o);
  const CostEstimate big = estimate_cost(p, fast, o);
  EXPECT_GT(big.rhs_evaluations, 5e9);
  EXPECT_LT(big.rhs_evaluations, 4e10);
  try {
    (void)simulate(p, fast, o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("simulation.max_rhs_evaluations: this run needs about ", 0), 0u) << m;
    EXPECT_NE(m.find("over the limit 1e+09"), std::string::npos) << m;
  }
  // The bound is the caller's: a lower one refuses a cheaper run.
  o.duration_orbits = 0.5;
  o.max_rhs_evaluations = 1e4;
  const State mid = initial_state(p, 0.5, 0.0, Eigen::Vector3d::Zero(), 1000.0 * w_o);
  EXPECT_THROW((void)simulate(p, mid, o), std::invalid_argument);
}

TEST(Simulator, ACostThatGrowsDuringTheRunStopsWhenItsRateProjectsPastTheBound) {
  // Issue 32 item 12: the control torque turned 180 deg about n (misalign_rotation) makes the
  // spin control push the spin away from its set point; the pilot sees the slow start and
  // passes, then the spin runs away and the run stopped only after 4e9 evaluations (482 s).
  // The projection from the present rate stops it as soon as the rate says the bound will be
  // passed (with the default bound: 3.8 of 20 orbits, 8e7 evaluations, 9 s, measured).
  Plant p = damped_paper_plant(3e-3);
  const double w_o = p.coefficients.orbit_rate;
  p.controls.spin_gain = 0.01;
  p.controls.spin_setpoint = -1.036 * 1.5 * w_o;
  p.imperfections.misalign_rotation = constants::pi;
  IntegrationOptions o;
  o.duration_orbits = 20.0;
  o.max_rhs_evaluations = 1e6;
  const State x0 = initial_state(p, 0.534, constants::pi, Eigen::Vector3d::Zero(), -1.036 * w_o);
  ASSERT_LT(estimate_cost(p, x0, o).rhs_evaluations, o.max_rhs_evaluations);  // the pilot passes it
  try {
    (void)simulate(p, x0, o);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("simulation.max_rhs_evaluations: stopped at t = ", 0), 0u) << m;
    EXPECT_NE(m.find("at the present rate"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace sailcone::sim
