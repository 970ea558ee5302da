// Every periodic response of a simulate config (issue 12): Fig. 8's set, tied to the paper's
// equilibria; with the sun on the normal the responses are the equilibria themselves.
#include "sailcone/api/periodic_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone {
namespace {

constexpr double deg = 180.0 / constants::pi;

config::SimulationSpec shipped(const std::string& name) {
  return config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name);
}

bool from_simulation(const PeriodicResponse& r) {
  return std::find(r.found_from.begin(), r.found_from.end(), "simulation end state") != r.found_from.end();
}

TEST(PeriodicAnalysis, Fig8TheSimulationSettlesOnTheContinuedTarget) {
  const auto spec = shipped("fig8-robust-sun-offset-spin-error.json");
  const PeriodicAnalysis a = periodic_responses(spec);
  EXPECT_FALSE(a.autonomous);
  EXPECT_NEAR(a.period, 2.0 * constants::pi / spec.c.coefficients.orbit_rate, 1e-9);
  const auto settled = std::find_if(a.responses.begin(), a.responses.end(), from_simulation);
  ASSERT_NE(settled, a.responses.end());
  // The response the simulation reaches is the one continued from III.A.2 (cos b > 0), the
  // controlled target of Fig. 7, and no other start reaches the same response.
  ASSERT_TRUE(settled->continues.has_value());
  EXPECT_EQ(*settled->continues, "III.A.2+");
  EXPECT_EQ(settled->found_from.size(), 2u);
  EXPECT_EQ(settled->orbit.verdict, equilibria::Verdict::stable);
  EXPECT_NEAR(settled->pointing_error_mean * deg, 4.1668, 1e-3);
  EXPECT_NEAR(settled->pointing_error_peak_to_peak * deg, 0.9946, 1e-3);
  EXPECT_EQ(settled->samples.size(), 360u);
  // Every response is distinct, converged, and either stable or not; none has NaN.
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    EXPECT_TRUE(a.responses[i].orbit.converged());
    EXPECT_TRUE(std::isfinite(a.responses[i].pointing_error_max));
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT((a.responses[i].orbit.nodes.front().n_L - a.responses[j].orbit.nodes.front().n_L).norm(), 1e-6);
    }
  }
  EXPECT_EQ(a.responses.size() + a.lost.size(), 10u);  // the unperturbed controlled case has 10 equilibria
}

TEST(PeriodicAnalysis, WithTheSunOnTheNormalTheResponsesAreTheEquilibria) {
  const auto spec = shipped("fig7-potential-control.json");
  PeriodicAnalysisOptions o;
  o.from_simulation = false;
  const PeriodicAnalysis a = periodic_responses(spec, o);
  EXPECT_TRUE(a.autonomous);
  const auto& c = spec.plant.controls;
  const auto eqs = numeric::numerical_equilibria(spec.c.coefficients, model::SunDirection::orbit_normal, c.spin_setpoint,
                                                 c.damping_gain, {}, {control::control_term(c.target_L, c.potential_gain)});
  ASSERT_EQ(a.responses.size(), eqs.size());
  EXPECT_TRUE(a.lost.empty());
  for (const PeriodicResponse& r : a.responses) {
    EXPECT_LT(r.pointing_error_peak_to_peak, 1e-8);  // constant in L
    ASSERT_TRUE(r.continues_n_L.has_value());
    EXPECT_LT((r.orbit.nodes.front().n_L - *r.continues_n_L).norm(), 1e-9);
    // The Floquet verdict is the numerical engine's eigenvalue verdict.
    const auto e = std::min_element(eqs.begin(), eqs.end(), [&](const auto& x, const auto& y) {
      return (x.n_L - *r.continues_n_L).norm() < (y.n_L - *r.continues_n_L).norm();
    });
    EXPECT_EQ(r.orbit.verdict, e->eigen.verdict) << *r.continues;
  }
}

TEST(PeriodicAnalysis, ATorqueTiltIsRefusedNamingTheKey) {
  const auto spec = shipped("fig10-torque-misalignment.json");
  try {
    (void)periodic_responses(spec);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("simulation.imperfections.misalign_tilt_deg:", 0), 0u) << e.what();
  }
}

TEST(PeriodicAnalysis, ScaledPerturbationScalesEveryImperfection) {
  auto p = shipped("fig8-robust-sun-offset-spin-error.json").plant;
  p.imperfections.misalign_rotation = 0.1;
  const sim::Plant h = scaled_perturbation(p, 0.5);
  EXPECT_DOUBLE_EQ(h.imperfections.sun_offset, 0.5 * p.imperfections.sun_offset);
  EXPECT_DOUBLE_EQ(h.imperfections.spin_setpoint_error, 0.25);
  EXPECT_DOUBLE_EQ(h.imperfections.misalign_rotation, 0.05);
  EXPECT_THROW((void)scaled_perturbation(p, 1.5), std::invalid_argument);
  p.imperfections.sun_offset = constants::pi;  // sun against the normal: its own unperturbed case
  EXPECT_DOUBLE_EQ(scaled_perturbation(p, 0.0).imperfections.sun_offset, constants::pi);
}

}  // namespace
}  // namespace sailcone
