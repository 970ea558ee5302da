// The invariant torus of a quasi-periodic response. Independent checks: the interpolant
// reproduces trigonometric polynomials; a point of the computed circle off the nodes, run by the
// ordinary simulator (its own tolerances) for several orbits, stays on the circle; as the tilt
// vanishes the circle's normal exponents are ln|mu| of the periodic engine's Floquet
// multipliers (another integrator, another state, exact variational equations), and the circle
// shrinks to the periodic response; on Fig. 10 (rotation and tilt) the torus's statistics are
// the long simulation's.
#include "sailcone/periodic/invariant_torus.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/api/quasi_periodic_response.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/sim/metrics.hpp"
#include "support/sanitizer_scale.hpp"

namespace sailcone::periodic {
namespace {

constexpr double torus_deg = constants::pi / 180.0;

config::SimulationSpec torus_case(const std::string& name) {
  return config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name);
}

TEST(InvariantTorus, TheInterpolantReproducesTrigonometricPolynomialsAndTheirSlopes) {
  const int m = 9;  // degree 4
  const auto f = [](double t) { return 0.3 + std::cos(t) - 0.7 * std::sin(2.0 * t) + 0.2 * std::cos(4.0 * t); };
  const auto df = [](double t) { return -std::sin(t) - 1.4 * std::cos(2.0 * t) - 0.8 * std::sin(4.0 * t); };
  Eigen::VectorXd values(m);
  for (int j = 0; j < m; ++j) values(j) = f(2.0 * constants::pi * j / m);
  Eigen::VectorXd w, dw;
  for (double t : {0.0, 0.1, 1.234, 3.0, 5.9, -2.0}) {
    trig_weights(m, t, w, dw);
    EXPECT_NEAR(w.dot(values), f(t), 1e-13) << t;
    EXPECT_NEAR(dw.dot(values), df(t), 1e-12) << t;
    EXPECT_NEAR(w.sum(), 1.0, 1e-14);
  }
  trig_weights(m, 2.0 * constants::pi * 3 / m, w, dw);  // at a node: the Kronecker delta
  for (int j = 0; j < m; ++j) EXPECT_NEAR(w(j), j == 3 ? 1.0 : 0.0, 1e-14);
}

TEST(InvariantTorus, TheWeightsRecurrencesHoldAtTheLargestNodeCount) {
  // The weights turn e^{i d} harmonic by harmonic: at 401 nodes (the most the options allow,
  // 200 harmonics) the rounding of that recurrence must stay far below the tolerances.
  const int m = 401;
  Eigen::VectorXd values(m);
  for (int j = 0; j < m; ++j) values(j) = std::cos(150.0 * 2.0 * constants::pi * j / m);
  Eigen::VectorXd w, dw;
  for (double t : {0.3, 2.0, -1.1}) {
    trig_weights(m, t, w, dw);
    EXPECT_NEAR(w.dot(values), std::cos(150.0 * t), 1e-11) << t;
    EXPECT_NEAR(dw.dot(values), -150.0 * std::sin(150.0 * t), 1e-8) << t;
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
  }
  trig_weights(m, 2.0 * constants::pi * 400 / m, w, dw);  // at a node: the Kronecker delta
  for (int j = 0; j < m; ++j) EXPECT_NEAR(w(j), j == 400 ? 1.0 : 0.0, 1e-12) << j;
}

TEST(InvariantTorus, OptionsAreCheckedNamingTheField) {
  InvariantTorusOptions o;
  o.nodes = 12;
  try {
    o.validate();
    FAIL() << "an even node count was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'nodes' must be odd, got 12"), std::string::npos) << e.what();
  }
  o = {};
  o.tolerance = std::nan("");
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

/// The state after a transient of `orbits` whole orbits (a point of the once-per-orbit map).
sim::State after_transient(const config::SimulationSpec& spec, double orbits) {
  sim::IntegrationOptions io = spec.integration;
  io.duration_orbits = orbits;
  io.samples_per_orbit = 1.0;
  return sim::simulate(spec.plant, spec.initial, io).samples.back().state;
}

TEST(InvariantTorus, Fig10sCircleIsInvariantUnderTheOrdinarySimulator) {
  SAILCONE_RELEASE_ONLY("hundreds of one-orbit integrations");
  const config::SimulationSpec spec = torus_case("fig10-torque-misalignment.json");
  const InvariantTorus t = invariant_torus(spec.plant, after_transient(spec, 40.0), spec.metrics.reference_L);
  ASSERT_EQ(t.termination, TorusTermination::converged) << t.message;
  EXPECT_LE(t.residual, 1e-9);
  EXPECT_LE(t.off_node_error, 1e-6);
  // The tilt makes the circle a real one: its normal moves with the spin angle.
  double spread = 0.0;
  for (const Eigen::Vector3d& n : t.n_L) spread = std::max(spread, std::acos(std::min(1.0, n.dot(t.n_L.front()))));
  EXPECT_GT(spread, 1e-3);
  // Off the nodes, with the simulation's own (looser) tolerances, 5 orbits: the state stays on K.
  sim::IntegrationOptions io = spec.integration;
  io.duration_orbits = 5.0;
  io.samples_per_orbit = 1.0;
  for (double theta : {0.37, 2.9, -1.7}) {
    const sim::State x = sim::simulate(spec.plant, torus_state(t, theta), io).samples.back().state;
    const sim::State on = torus_state(t, torus_angle(t, x));
    const double dq =
        std::min(std::abs(x[0] - on[0]) + std::abs(x[1] - on[1]) + std::abs(x[2] - on[2]) + std::abs(x[3] - on[3]),
                 std::abs(x[0] + on[0]) + std::abs(x[1] + on[1]) + std::abs(x[2] + on[2]) + std::abs(x[3] + on[3]));
    EXPECT_LT(dq, 1e-6) << theta;
    for (int i = 4; i < 7; ++i) {
      EXPECT_NEAR(x[static_cast<std::size_t>(i)], on[static_cast<std::size_t>(i)],
                  1e-6 * spec.plant.coefficients.orbit_rate)
          << theta << " " << i;
    }
  }
  EXPECT_TRUE(t.stable);
  EXPECT_LT(std::abs(t.tangent_exponent), 1e-3);  // not phase-locked: a rotation number off the rationals
  ASSERT_EQ(t.normal_exponents.size(), 5U);
}

TEST(InvariantTorus, NewtonFindsTheSameCircleFromAPoorGuess) {
  SAILCONE_RELEASE_ONLY("hundreds of one-orbit integrations");
  // From a settled state the fitted iterates already lie on the circle (the normal multipliers
  // are 0.1 per orbit), and Newton has nothing to do. From the config's initial state, 10
  // iterates (the first ones still far off) fitted by 7 harmonics' worth of 3 are a poor
  // guess: Newton must bring it to the same circle.
  const config::SimulationSpec spec = torus_case("fig10-torque-misalignment.json");
  const InvariantTorus settled = invariant_torus(spec.plant, after_transient(spec, 40.0), spec.metrics.reference_L);
  ASSERT_EQ(settled.termination, TorusTermination::converged) << settled.message;
  InvariantTorusOptions o;
  o.guess_orbits = 10;
  const InvariantTorus t = invariant_torus(spec.plant, spec.initial, spec.metrics.reference_L, o);
  ASSERT_EQ(t.termination, TorusTermination::converged) << t.message;
  EXPECT_GE(t.newton_iterations, 2);
  EXPECT_LE(t.residual, o.tolerance);
  // Another chart (centred on another state), the same circle: the same statistics, the same
  // rotation number and exponents. The maximum is over 33 orbits' samples, which fall on other
  // spin phases in the other chart: equal to the sampling's resolution (seen: 4e-6 rad). The
  // rotation number is an average over 40000 iterates (seen: 3e-8).
  EXPECT_NEAR(t.pointing_error_mean, settled.pointing_error_mean, 1e-8);
  EXPECT_NEAR(t.pointing_error_max, settled.pointing_error_max, 2e-5);
  EXPECT_NEAR(t.rotation_number, settled.rotation_number, 1e-6);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(t.normal_exponents[i], settled.normal_exponents[i], 1e-4) << i;
}

TEST(InvariantTorus, ATorusNewtonCannotReachIsAResultThatSaysSo) {
  // A residual below the map's own integration error: Newton stops, and the result says why
  // instead of throwing (the long simulation still answers in `periodic`).
  const config::SimulationSpec spec = torus_case("fig10-torque-misalignment.json");
  InvariantTorusOptions o;
  o.tolerance = 1e-14;
  o.off_node_tolerance = 1e-14;
  o.max_newton = 1;
  o.guess_orbits = 10;
  const InvariantTorus t = invariant_torus(spec.plant, spec.initial, spec.metrics.reference_L, o);
  EXPECT_EQ(t.termination, TorusTermination::newton_failed);
  EXPECT_NE(t.message.find("Newton stopped at a node residual"), std::string::npos) << t.message;
  EXPECT_GT(t.residual, o.tolerance);
  EXPECT_TRUE(t.y.empty());
  EXPECT_THROW((void)torus_state(t, 0.0), std::invalid_argument);
  EXPECT_STREQ(to_string(t.termination), "newton_failed");
}

TEST(InvariantTorus, AsTheTiltVanishesTheNormalExponentsAreTheFloquetMultipliers) {
  SAILCONE_RELEASE_ONLY("hundreds of one-orbit integrations");
  config::SimulationSpec spec = torus_case("fig10-torque-misalignment.json");
  spec.plant.imperfections.misalign_tilt = 0.0;  // the periodic engine's case
  PeriodicAnalysisOptions po;
  po.from_equilibria = false;
  const PeriodicAnalysis pa = periodic_responses(spec, po);
  ASSERT_EQ(pa.responses.size(), 1U);
  const PeriodicResponse& p = pa.responses.front();
  std::vector<double> ln_mu;
  for (const std::complex<double>& mu : p.orbit.multipliers) ln_mu.push_back(std::log(std::abs(mu)));
  std::sort(ln_mu.begin(), ln_mu.end(), std::greater<>());
  ASSERT_EQ(ln_mu.size(), 5U);

  spec.plant.imperfections.misalign_tilt = 1e-4 * torus_deg;
  const InvariantTorus t = invariant_torus(spec.plant, after_transient(spec, 40.0), spec.metrics.reference_L);
  ASSERT_EQ(t.termination, TorusTermination::converged) << t.message;
  for (std::size_t i = 0; i < 5; ++i) {
    // The map's central differences do not limit this (steps 1e-4 to 1e-6 give the same
    // exponents to 1e-7); the QR iteration does: a complex pair's two exponents converge as
    // 1/L, 2e-4 apart from ln|mu| after 4000 iterates, 2e-5 after the default 40000.
    EXPECT_NEAR(t.normal_exponents[i], ln_mu[i], 6e-5) << i;
  }
  EXPECT_NEAR(t.pointing_error_mean, p.pointing_error_mean, 1e-5);
  EXPECT_NEAR(t.pointing_error_max, p.pointing_error_max, 2e-4);  // 100 samples per orbit against the exact maximum
}

TEST(InvariantTorus, Fig10sStatisticsAreTheLongSimulations) {
  SAILCONE_RELEASE_ONLY("hundreds of one-orbit integrations and a long simulation");
  const config::SimulationSpec spec = torus_case("fig10-torque-misalignment.json");
  const QuasiPeriodicResponse q = quasi_periodic_response(spec);
  ASSERT_TRUE(q.converged);
  ASSERT_TRUE(q.torus.has_value());
  const InvariantTorus& t = *q.torus;
  ASSERT_EQ(t.termination, TorusTermination::converged) << t.message;
  EXPECT_NEAR(t.pointing_error_mean, q.pointing_error_mean, 1e-4);
  // The torus's extremes are over every spin phase, the long simulation's over the phases its
  // 40 orbits met: never larger, and close.
  EXPECT_GE(t.pointing_error_max, q.pointing_error_max - 1e-6);
  EXPECT_NEAR(t.pointing_error_max, q.pointing_error_max, 2e-4);
  EXPECT_NEAR(t.pointing_error_peak_to_peak, q.pointing_error_peak_to_peak, 4e-4);
  EXPECT_TRUE(t.stable);
  EXPECT_EQ(q.verdict, QuasiPeriodicVerdict::stable);
}

TEST(InvariantTorus, ANonAxisymmetricBodysTorusIsTheLongSimulations) {
  SAILCONE_RELEASE_ONLY("a long simulation and a torus of 23 nodes");
  // Fig. 8 (no tilt) with transverse inertias 5 % apart: the spin angle enters the inertia, the
  // response is quasi-periodic, and the same graph over the spin angle holds (23 nodes here).
  config::SimulationSpec spec = torus_case("fig8-robust-sun-offset-spin-error.json");
  const double it = spec.plant.inertia_C(0, 0);
  spec.plant.inertia_C(0, 0) = 1.05 * it;
  spec.plant.inertia_C(1, 1) = 0.95 * it;
  const QuasiPeriodicResponse q = quasi_periodic_response(spec);
  ASSERT_TRUE(q.converged);
  ASSERT_TRUE(q.torus.has_value());
  const InvariantTorus& t = *q.torus;
  ASSERT_EQ(t.termination, TorusTermination::converged) << t.message;
  EXPECT_GT(t.nodes, 11);  // 11 nodes leave an error between them over 1e-6
  EXPECT_NEAR(t.pointing_error_mean, q.pointing_error_mean, 1e-4);
  EXPECT_NEAR(t.pointing_error_max, q.pointing_error_max, 2e-4);
  EXPECT_TRUE(t.stable);
}

// The time average over the torus (torus_time_average) iterates the same circle map from the
// nodes' stored advances as the torus's own statistics: given the per-orbit pointing-error mean
// it gives the torus's mean (to rounding); a constant averages to itself; and a torus that did not
// converge has no circle map and is refused.
TEST(InvariantTorus, ATimeAverageOverTheTorusIsItsOwnStatisticsBirkhoffAverage) {
  SAILCONE_RELEASE_ONLY("hundreds of one-orbit integrations and a long simulation");
  const config::SimulationSpec spec = torus_case("fig10-torque-misalignment.json");
  const QuasiPeriodicResponse q = quasi_periodic_response(spec);
  ASSERT_TRUE(q.torus.has_value());
  const InvariantTorus& t = *q.torus;
  ASSERT_EQ(t.termination, TorusTermination::converged) << t.message;
  ASSERT_EQ(t.spin_advance.size(), t.y.size());
  const InvariantTorusOptions o;
  const TorusAverage mean = torus_time_average(spec.plant, t, o, [&](const sim::Trajectory& tr) {
    std::vector<double> err = sim::pointing_errors(tr, q.reference_L);
    double sum = 0.0;
    for (std::size_t i = 1; i < err.size(); ++i) sum += err[i];
    return sum / static_cast<double>(err.size() - 1);
  });
  // Not to the bit: the chart is rebuilt from the stored quaternion, so the orbits start within
  // rounding of the statistics' own.
  EXPECT_NEAR(mean.value, t.pointing_error_mean, 1e-12);
  EXPECT_GT(mean.rhs_evaluations, 0);
  const TorusAverage one = torus_time_average(spec.plant, t, o, [](const sim::Trajectory&) { return 1.0; });
  EXPECT_NEAR(one.value, 1.0, 1e-12);
  // The cone angle's time average lies within its range over the torus, near the target's 0.524 rad.
  EXPECT_GT(t.cone_mean, 0.4);
  EXPECT_LT(t.cone_mean, 0.65);

  InvariantTorus failed = t;
  failed.termination = TorusTermination::newton_failed;
  EXPECT_THROW((void)torus_time_average(spec.plant, failed, o, [](const sim::Trajectory&) { return 1.0; }),
               std::invalid_argument);
  InvariantTorus no_advances = t;
  no_advances.spin_advance.clear();
  try {
    (void)torus_time_average(spec.plant, no_advances, o, [](const sim::Trajectory&) { return 1.0; });
    ADD_FAILURE() << "a torus without its advances was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("torus_time_average"), std::string::npos) << e.what();
  }
}

// The pseudo-arclength step and tangent refuse, before any work, a torus without an odd node
// count and a tangent of the wrong size, naming the function.
TEST(InvariantTorus, TheArclengthStepRefusesAMalformedTorusOrTangent) {
  const config::SimulationSpec spec = torus_case("fig10-torque-misalignment.json");
  const TorusFamily family{[&](double) { return spec.plant; }, [&](double) { return spec.metrics.reference_L; }};
  InvariantTorus t;
  t.y.assign(11, Eigen::Matrix<double, 5, 1>::Zero());
  t.orbit_rate = spec.plant.coefficients.orbit_rate;
  const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(10);
  try {
    (void)torus_arclength_step(family, t, 0.0, wrong, 0.1, 1.0, false);
    ADD_FAILURE() << "a tangent of 10 components was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("torus_arclength_step: the tangent must have 5M + 1 = 56 components, got 10"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)torus_branch_tangent(family, t, 0.0, 1.0, wrong), std::invalid_argument);
  t.y.resize(10);
  EXPECT_THROW((void)torus_arclength_step(family, t, 0.0, Eigen::VectorXd::Zero(51), 0.1, 1.0, false),
               std::invalid_argument);
  EXPECT_EQ(torus_branch_point(InvariantTorus{}, 3.0, 2.0).size(), 1);
  EXPECT_EQ(torus_branch_point(InvariantTorus{}, 3.0, 2.0)(0), 1.5);
}

}  // namespace
}  // namespace sailcone::periodic
