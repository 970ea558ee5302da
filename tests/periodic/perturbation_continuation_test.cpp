// The continuation in the perturbation (periodic/perturbation_continuation): its points on the
// way are Newton alone (converge_nodes), which finds refine_periodic_orbit's nodes to the bit
// without the monodromy and the samples; the response it ends on is solved on the plant
// itself, so its own samples are sample_response's there (what the season trade reuses).
// The case is Fig. 8's (Sec. V.D: sun 40 deg off the normal, spin set point error 50 %),
// continued from the control target III.A.2 at beta = 0.524 rad; equality is to the bit.
#include "sailcone/periodic/perturbation_continuation.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"

namespace sailcone::periodic {
namespace {

sim::Plant fig8_plant() {
  return config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) +
                                      "/analysis/fig8-robust-sun-offset-spin-error.json")
      .plant;
}

ReducedState target_start(const sim::Plant& p) {
  return {p.controls.target_L, Eigen::Vector3d::Zero(), p.controls.spin_setpoint};
}

void expect_same_nodes(const std::vector<ReducedState>& a, const std::vector<ReducedState>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(a[i].n_L(c), b[i].n_L(c)) << "node " << i;
      EXPECT_EQ(a[i].omega_BL_L(c), b[i].omega_BL_L(c)) << "node " << i;
    }
    EXPECT_EQ(a[i].omega_n, b[i].omega_n) << "node " << i;
  }
}

TEST(PerturbationContinuation, NewtonAloneFindsTheRefinedNodesToTheBitWithoutTheMonodromy) {
  // Halfway to Fig. 8's perturbation, as the continuation's points on the way are.
  const ForcedSystem sys(scaled_perturbation(fig8_plant(), 0.5));
  const std::vector<ReducedState> start{target_start(fig8_plant())};
  const PeriodicOrbit full = refine_periodic_orbit(sys, start);
  const PeriodicOrbit alone = converge_nodes(sys, start);
  ASSERT_TRUE(full.converged());
  ASSERT_TRUE(alone.converged());
  expect_same_nodes(alone.nodes, full.nodes);
  EXPECT_EQ(alone.newton_residual, full.newton_residual);
  EXPECT_EQ(full.multipliers.size(), 5u);
  EXPECT_EQ(alone.monodromy.size(), 0);
  EXPECT_TRUE(alone.multipliers.empty());
  EXPECT_TRUE(alone.samples.empty());
  EXPECT_THROW((void)converge_nodes(sys, {}), input_error);
}

TEST(PerturbationContinuation, TheResponseItEndsOnCarriesSampleResponsesSamplesOnThePlant) {
  const sim::Plant plant = fig8_plant();
  const ContinuedResponse c = continue_from_unperturbed(plant, target_start(plant));
  ASSERT_TRUE(c.orbit.has_value()) << c.reason;
  EXPECT_EQ(c.reached, 1.0);
  EXPECT_EQ(c.orbit->multipliers.size(), 5u);
  // The same numbers as integrating the period again on ForcedSystem(plant), bit for bit.
  const Eigen::Vector3d reference = plant.controls.target_L;
  const std::vector<ResponseSample> own = referenced_samples(*c.orbit, reference);
  const std::vector<ResponseSample> again = sample_response(ForcedSystem(plant), *c.orbit, reference);
  ASSERT_EQ(own.size(), again.size());
  ASSERT_EQ(own.size(), PeriodicOptions{}.samples);
  for (std::size_t i = 0; i < own.size(); ++i) {
    EXPECT_EQ(own[i].t, again[i].t) << i;
    EXPECT_EQ(own[i].pointing_error, again[i].pointing_error) << i;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(own[i].n_L(k), again[i].n_L(k)) << i;
  }
  // And the same response as Newton straight on the plant from the continuation's nodes.
  const PeriodicOrbit direct = refine_periodic_orbit(ForcedSystem(plant), c.orbit->nodes);
  ASSERT_TRUE(direct.converged());
  EXPECT_EQ(direct.verdict, c.orbit->verdict);
}

TEST(PerturbationContinuation, LambdaOutsideTheUnitIntervalIsRefusedByName) {
  try {
    (void)scaled_perturbation(fig8_plant(), 1.5);
    FAIL() << "lambda 1.5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lambda: must be in [0, 1], got 1.5"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)scaled_perturbation(fig8_plant(), std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace sailcone::periodic
