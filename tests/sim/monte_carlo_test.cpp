// Monte Carlo runs: the same seed gives the same runs on any thread count, the draws follow
// their distributions, and the share that reached the target is counted from the end states.
#include "sailcone/sim/monte_carlo.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::sim {
namespace {

config::SimulationSpec shipped_fig8() {
  return config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/monte-carlo-fig8.json");
}

TEST(MonteCarlo, CancelStopsBeforeEveryRunIsMade) {
  // The hook is asked on the calling thread after each of its runs; answering true on the
  // second ask stops the study with far fewer than its 200 runs made.
  const auto spec = shipped_fig8();
  MonteCarloSpec mc = *spec.monte_carlo;
  IntegrationOptions io = spec.integration;
  io.duration_orbits = 1.0;
  const double w_n = spec.initial_spin_ratio * spec.c.coefficients.orbit_rate;
  std::size_t asked = 0, done_max = 0;
  EXPECT_THROW(
      (void)run_monte_carlo(
          spec.plant, spec.initial_beta, spec.initial_phi, spec.initial_omega_BL_L, w_n, io, spec.metrics, mc, 2,
          [&](std::size_t d, std::size_t) { done_max = std::max(done_max, d); }, [&] { return ++asked == 2; }),
      monte_carlo_cancelled);
  EXPECT_EQ(asked, 2u);
  // Far fewer than 200: the other worker keeps running until it next looks at the flag, so how
  // many it finishes meanwhile depends on the machine's load (more than 10 was seen under
  // `ctest -j2`); half the study is a bound no scheduling reaches.
  EXPECT_LT(done_max, 100u);
  EXPECT_EQ(mc.runs, 200u);
}

TEST(MonteCarlo, ARunThatFailsOnAWorkerThreadFailsTheStudyNamingTheRun) {
  // An exception on a worker thread used to end the process (std::terminate); it now
  // reaches the caller, with the run's index, whichever thread made the run.
  const auto spec = shipped_fig8();
  MonteCarloSpec mc = *spec.monte_carlo;
  mc.runs = 8;
  IntegrationOptions io = spec.integration;
  io.duration_orbits = 1.0;
  io.max_rhs_evaluations = 10.0;  // every run is refused by its cost bound
  const double w_n = spec.initial_spin_ratio * spec.c.coefficients.orbit_rate;
  for (const unsigned threads : {1u, 2u}) {
    try {
      (void)run_monte_carlo(spec.plant, spec.initial_beta, spec.initial_phi, spec.initial_omega_BL_L, w_n, io,
                            spec.metrics, mc, threads);
      FAIL() << "no throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("monte_carlo run ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find("simulation.max_rhs_evaluations"), std::string::npos) << e.what();
    }
  }
}

TEST(MonteCarlo, SameSeedSameRunsOnAnyThreadCount) {
  const auto spec = shipped_fig8();
  ASSERT_TRUE(spec.monte_carlo.has_value());
  MonteCarloSpec mc = *spec.monte_carlo;
  mc.runs = 12;
  IntegrationOptions io = spec.integration;
  io.duration_orbits = 3.0;
  const double w_n = spec.initial_spin_ratio * spec.c.coefficients.orbit_rate;
  const auto one = run_monte_carlo(spec.plant, spec.initial_beta, spec.initial_phi, spec.initial_omega_BL_L, w_n, io,
                                   spec.metrics, mc, 1);
  std::size_t calls_seen = 0;
  const auto two = run_monte_carlo(spec.plant, spec.initial_beta, spec.initial_phi, spec.initial_omega_BL_L, w_n, io,
                                   spec.metrics, mc, 2, [&](std::size_t done, std::size_t total) {
                                     EXPECT_LE(done, total);
                                     ++calls_seen;
                                   });
  EXPECT_EQ(calls_seen, 12u);
  ASSERT_EQ(one.runs.size(), two.runs.size());
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(one.runs[i].initial_beta, two.runs[i].initial_beta);
    EXPECT_EQ(one.runs[i].final_error, two.runs[i].final_error);  // bit for bit
    // Draws inside the configured ranges (degrees in the config).
    EXPECT_GE(one.runs[i].initial_beta, 11.5 * constants::pi / 180.0);
    EXPECT_LE(one.runs[i].initial_beta, 51.6 * constants::pi / 180.0);
    EXPECT_GE(one.runs[i].imperfections.spin_setpoint_error, 0.3);
    EXPECT_LE(one.runs[i].imperfections.sun_offset, 50.0 * constants::pi / 180.0);
  }
  EXPECT_EQ(one.rhs_calls, two.rhs_calls);
  std::size_t reached = 0;
  for (const auto& r : one.runs) reached += r.final_error <= mc.target_tolerance ? 1 : 0;
  EXPECT_DOUBLE_EQ(one.share_reached, static_cast<double>(reached) / 12.0);
}

}  // namespace
}  // namespace sailcone::sim
