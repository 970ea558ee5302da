// The quasi-periodic response's long simulation (the torus's cross-check): its statistics and
// the largest Lyapunov exponent. Independent checks: on a config the periodic engine takes (Fig. 8: no tilt) the
// long simulation's statistics are the periodic response's; on Fig. 10 (rotation and tilt)
// the statistics converge window by window and the exponent is zero within its resolution.
#include "sailcone/api/quasi_periodic_response.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/constants.hpp"
#include "support/sanitizer_scale.hpp"

namespace sailcone {
namespace {

constexpr double qp_deg = constants::pi / 180.0;

config::SimulationSpec qp_shipped(const std::string& name) {
  return config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name);
}

TEST(QuasiPeriodic, OnAPeriodicCaseTheLongSimulationIsThePeriodicResponse) {
  // Fig. 8 (sun 40 deg off the normal, spin set-point error): the periodic engine's stable
  // response against the long simulation's last two windows, on the same 100 samples per orbit.
  const config::SimulationSpec spec = qp_shipped("fig8-robust-sun-offset-spin-error.json");
  ASSERT_EQ(quasi_periodic_reason(spec.plant), "");
  PeriodicAnalysisOptions po;
  po.from_equilibria = false;
  const PeriodicAnalysis pa = periodic_responses(spec, po);
  ASSERT_EQ(pa.responses.size(), 1U);
  const PeriodicResponse& p = pa.responses.front();
  QuasiPeriodicOptions o;
  o.lyapunov_orbits = 20;
  o.torus = false;  // the long simulation's own check (the torus's is in InvariantTorus.*)
  const QuasiPeriodicResponse q = quasi_periodic_response(spec, o);
  ASSERT_TRUE(q.converged);
  EXPECT_EQ(q.verdict, QuasiPeriodicVerdict::stable);
  // The sampled maximum and minimum of one period: the grid's 3.6 deg of orbit angle misses at
  // most ~1e-4 rad of a ripple this slow; the mean is exact to the quadrature.
  EXPECT_NEAR(q.pointing_error_mean, p.pointing_error_mean, 2e-4);
  EXPECT_NEAR(q.pointing_error_max, p.pointing_error_max, 2e-4);
  EXPECT_NEAR(q.pointing_error_peak_to_peak, p.pointing_error_peak_to_peak, 4e-4);
  // A stable periodic response: perturbations do not grow (the spin angle is neutral).
  EXPECT_LT(q.lyapunov_exponent, 0.02);
}

TEST(QuasiPeriodic, Fig10sFullMisalignmentConvergesAndIsStable) {
  // Fig. 10: the torque rotated 6 deg about n and tilted 6 deg away from it. The periodic
  // engine refuses the tilt, naming the key; the long simulation reports the steady ripple.
  const config::SimulationSpec spec = qp_shipped("fig10-torque-misalignment.json");
  const std::string why = quasi_periodic_reason(spec.plant);
  EXPECT_NE(why.find("simulation.imperfections.misalign_tilt_deg"), std::string::npos) << why;
  const QuasiPeriodicResponse q = quasi_periodic_response(spec);
  ASSERT_TRUE(q.converged);
  ASSERT_GE(q.windows.size(), 2U);
  EXPECT_NE(q.method.find("invariant torus"), std::string::npos);
  EXPECT_NE(q.method.find("long simulation"), std::string::npos);
  const PointingWindow& a = q.windows[q.windows.size() - 2];
  const PointingWindow& b = q.windows.back();
  EXPECT_LE(std::abs(a.mean - b.mean), q.tolerance);
  EXPECT_LE(std::abs(a.peak_to_peak - b.peak_to_peak), q.tolerance);
  // The paper's "ripple of about 10 deg peak to peak" is not reproduced (docs/explanation/
  // validation.md: its misalignment's axes are not given); the simulate run of this config
  // shows 4.16 deg offset and 1.36 deg p-p over its last 3 of 20 orbits, and the converged
  // windows are that response.
  EXPECT_NEAR(q.pointing_error_mean / qp_deg, 4.16, 0.05);
  EXPECT_NEAR(q.pointing_error_peak_to_peak / qp_deg, 1.36, 0.1);
  EXPECT_EQ(q.verdict, QuasiPeriodicVerdict::stable);
  EXPECT_LT(std::abs(q.lyapunov_exponent), 0.02);
  EXPECT_FALSE(q.last_window.empty());
  EXPECT_EQ(q.last_window.size(), q.last_window_error.size());
}

TEST(QuasiPeriodic, AsTheTiltVanishesTheResponseIsTheRotationOnlyPeriodicOne) {
  // Fig. 10 with a tilt of 0.01 deg: still refused by the periodic engine (any tilt makes the
  // torque turn with the spin), so this runs the quasi-periodic path; its statistics must be the
  // periodic engine's response of the same config with no tilt, to the tilt's size.
  nlohmann::json j = nlohmann::json::parse(
      std::ifstream(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json"));
  j["simulation"]["imperfections"]["misalign_tilt_deg"] = 0.01;
  const config::SimulationSpec tilted = config::parse_simulation(j, "tilted");
  ASSERT_NE(quasi_periodic_reason(tilted.plant), "");
  j["simulation"]["imperfections"]["misalign_tilt_deg"] = 0.0;
  const config::SimulationSpec untilted = config::parse_simulation(j, "untilted");
  PeriodicAnalysisOptions po;
  po.from_equilibria = false;
  const PeriodicAnalysis pa = periodic_responses(untilted, po);
  ASSERT_EQ(pa.responses.size(), 1U);
  QuasiPeriodicOptions o;
  o.lyapunov_orbits = 10;
  o.torus = false;
  const QuasiPeriodicResponse q = quasi_periodic_response(tilted, o);
  ASSERT_TRUE(q.converged);
  EXPECT_NEAR(q.pointing_error_mean, pa.responses[0].pointing_error_mean, 3e-4);
  EXPECT_NEAR(q.pointing_error_peak_to_peak, pa.responses[0].pointing_error_peak_to_peak, 6e-4);
}

TEST(QuasiPeriodic, ConvergenceIsTestedNotAssumed) {
  // A tolerance no simulation meets: every window runs and the verdict says not converged.
  config::SimulationSpec spec = qp_shipped("fig10-torque-misalignment.json");
  QuasiPeriodicOptions o;
  o.tolerance = 1e-9;
  o.max_windows = 3;
  o.window_orbits = 5;
  o.lyapunov_orbits = 4;
  o.torus = false;
  const QuasiPeriodicResponse q = quasi_periodic_response(spec, o);
  EXPECT_FALSE(q.converged);
  EXPECT_EQ(q.windows.size(), 3U);
  EXPECT_EQ(q.verdict, QuasiPeriodicVerdict::not_converged);
  // Without a transient, the first windows are still settling: they differ by more than the
  // default tolerance, so the default gate would not have passed them.
  o = {};
  o.transient_orbits = 0;
  o.window_orbits = 2;
  o.max_windows = 2;
  o.lyapunov_orbits = 2;
  o.torus = false;
  const QuasiPeriodicResponse early = quasi_periodic_response(spec, o);
  EXPECT_FALSE(early.converged);
}

TEST(QuasiPeriodic, BadOptionsAreRefusedNamingTheField) {
  const config::SimulationSpec spec = qp_shipped("fig10-torque-misalignment.json");
  QuasiPeriodicOptions o;
  o.window_orbits = 2.5;
  try {
    (void)quasi_periodic_response(spec, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("whole orbits, got 40 and 2.5"), std::string::npos) << e.what();
  }
  o = {};
  o.tolerance = std::nan("");
  EXPECT_THROW((void)quasi_periodic_response(spec, o), std::invalid_argument);
  o = {};
  o.max_windows = 1;
  try {
    (void)quasi_periodic_response(spec, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'max_windows' must be in [2, 1000], got 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sailcone
