// Period-doubling curves in two parameters (periodic/period_doubling_curve, through the façade
// `continue --parameter2 K2 --follow period_doubling`) on the shipped case that has a doubling
// (analysis/period-doubling-slow-spin.json), in (k_d, sun offset). Independent checks: each
// checked point solved again on its own has a real multiplier at -1 and the period-T response
// changes verdict across it; a separate one-parameter continuation in k_d at a curve point's
// sun offset locates its doubling at the curve's k_d; and past the generalized period doubling
// the flip is soft: the branch of period 2T is born on the unstable side, stable, with its two
// halves apart by a distance growing like the square root of the distance to the point, and the
// full simulator kicked off the period-T response settles on it.
#include "sailcone/periodic/period_doubling_curve.hpp"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/bifurcation_curve.hpp"
#include "sailcone/api/continuation.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/sim/simulator.hpp"
#include "support/sanitizer_scale.hpp"
#include "support/slow_spin_case.hpp"

namespace sailcone {
namespace {

using test::angle_between;
using test::flip_multiplier;
using test::half_gap;
using test::slow_spin;
using test::slow_spin_system;

constexpr const char* sun = "simulation.imperfections.sun_offset_deg";

BifurcationCurveResult the_curve() {
  BifurcationCurveOptions o;
  o.parameter = test::damping_gain_key;
  o.from = 1e-3;
  o.to = 2e-4;
  o.parameter2 = sun;
  o.follow = "period_doubling";
  o.from2 = test::statistical_scale == 1 ? 35.0 : 39.0;  // a shorter piece under the sanitizers
  o.to2 = test::statistical_scale == 1 ? 42.0 : 40.2;
  return continue_bifurcation_curve(config::SimulationDocument(slow_spin(), "pd"), o);
}

TEST(PeriodDoublingCurve, EveryPointHasItsMultiplierAtMinusOneAndTheOneParameterRunAgrees) {
  const BifurcationCurveResult r = the_curve();
  const periodic::PeriodDoublingCurve& c = r.period_doubling_curve;
  ASSERT_GE(c.points.size(), 5u) << c.stop_reason;
  EXPECT_NEAR(r.start_p1, 7.142e-4, 1e-7);  // PeriodDoublingBranch.*
  const std::size_t step = test::statistical_scale == 1 ? 3 : c.points.size() / 2;
  for (std::size_t i = 0; i < c.points.size(); i += step) {
    const periodic::PeriodDoublingCurvePoint& p = c.points[i];
    EXPECT_NEAR(p.critical, -1.0, 1e-7) << i;
    // Solved again on its own: the multiplier at -1; and 3 % of k_d either side, the real
    // multiplier either side of -1 (the period-T response changes verdict across the curve).
    const auto here = periodic::refine_periodic_orbit(slow_spin_system(p.p1, p.p2), p.nodes);
    ASSERT_TRUE(here.converged()) << i;
    EXPECT_NEAR(flip_multiplier(here), -1.0, 1e-6) << i;
    const auto above = periodic::refine_periodic_orbit(slow_spin_system(1.03 * p.p1, p.p2), p.nodes);
    const auto below = periodic::refine_periodic_orbit(slow_spin_system(0.97 * p.p1, p.p2), p.nodes);
    ASSERT_TRUE(above.converged() && below.converged()) << i;
    EXPECT_GT(flip_multiplier(above), -1.0) << i;
    EXPECT_LT(flip_multiplier(below), -1.0) << i;
    ASSERT_TRUE(p.coefficient) << i;
    EXPECT_EQ(p.criticality, *p.coefficient > 0.0 ? "supercritical" : "subcritical") << i;
  }
  // The generalized period doubling: c changes sign between 39 and 39.3 deg.
  ASSERT_FALSE(c.codim2.empty()) << c.stop_reason;
  const periodic::Codim2Point& gpd = c.codim2.front();
  EXPECT_EQ(gpd.type, "generalized_period_doubling");
  EXPECT_GT(gpd.p2, 39.0);
  EXPECT_LT(gpd.p2, 39.3);

  SAILCONE_RELEASE_ONLY("a second one-parameter continuation");
  // A curve point against an independent one-parameter run at its sun offset: the doubling
  // located by bisection there is the curve's k_d.
  const periodic::PeriodDoublingCurvePoint& q = c.points[c.points.size() / 3];
  ContinuationOptions one;
  one.parameter = test::damping_gain_key;
  one.from = 1.2e-3;
  one.to = 2e-4;
  const ContinuationResult run = continue_response(config::SimulationDocument(slow_spin(q.p2), "at p2"), one);
  ASSERT_EQ(run.bifurcations.size(), 1u);
  EXPECT_EQ(run.bifurcations.front().type, "period_doubling");
  EXPECT_NEAR(run.bifurcations.front().parameter, q.p1, 1e-5 * q.p1) << q.p2;
}

TEST(PeriodDoublingCurve, PastTheGeneralizedPointTheFlipIsSoftAsTheSimulatorShows) {
  // At 37 deg (c > 0): the doubled branch is born below the point, stable, and its halves grow
  // like the square root of the distance.
  ContinuationOptions o;
  o.parameter = test::damping_gain_key;
  o.from = 1.2e-3;
  o.to = test::statistical_scale == 1 ? 2e-4 : 8e-4;  // shorter under the sanitizers, past 2 % either way
  o.switch_at_period_doubling = true;
  const ContinuationResult r = continue_response(config::SimulationDocument(slow_spin(37.0), "37 deg"), o);
  ASSERT_EQ(r.bifurcations.size(), 1u);
  const Bifurcation& pd = r.bifurcations.front();
  EXPECT_EQ(pd.criticality, "supercritical");
  ASSERT_TRUE(pd.period_doubling_coefficient);
  EXPECT_GT(*pd.period_doubling_coefficient, 0.0);
  ASSERT_EQ(r.doubled_branches.size(), 1u);
  ASSERT_TRUE(r.doubled_branches.front().branch) << r.doubled_branches.front().failure;
  const periodic::DoubledBranch& d = *r.doubled_branches.front().branch;
  const double p = pd.parameter;
  EXPECT_LT(d.start_parameter, p);
  EXPECT_EQ(d.branch.points.front().orbit.verdict, equilibria::Verdict::stable);
  // Along the branch, within 2 % of the point: its two halves apart by g growing like the square
  // root of the distance delta, the log-slope of g against delta between the nearest and the
  // farthest point 1/2 (the next order, g = a sqrt(delta) (1 + k sqrt(delta)), moves it to about
  // 0.47 here; a jump would give about 0 and a linear growth 1).
  double nearest_delta = 1.0, farthest_delta = 0.0, nearest_gap = 0.0, farthest_gap = 0.0;
  for (const periodic::BranchPoint& b : d.branch.points) {
    const double delta = (p - b.parameter) / p;
    if (!(delta > 0.0 && delta < 0.02)) continue;
    EXPECT_EQ(b.orbit.verdict, equilibria::Verdict::stable) << b.parameter;
    const double g = half_gap(b.orbit);
    if (delta < nearest_delta) {
      nearest_delta = delta;
      nearest_gap = g;
    }
    if (delta > farthest_delta) {
      farthest_delta = delta;
      farthest_gap = g;
    }
  }
  ASSERT_GT(farthest_delta, 8.0 * nearest_delta);
  const double slope = std::log(farthest_gap / nearest_gap) / std::log(farthest_delta / nearest_delta);
  EXPECT_NEAR(slope, 0.5, 0.05) << nearest_delta << " " << farthest_delta;
  EXPECT_LT(nearest_gap, 0.1);
  periodic::PeriodicOptions two;
  two.subharmonic = 2;
  auto nearest_point = [&](double k) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < d.branch.points.size(); ++i) {
      if (std::abs(d.branch.points[i].parameter - k) < std::abs(d.branch.points[best].parameter - k)) best = i;
    }
    return d.branch.points[best].orbit.nodes;
  };

  SAILCONE_RELEASE_ONLY("the simulation (hundreds of orbits of the full simulator)");
  // The full simulator 4 % below the point, kicked 0.1 deg off the period-T response: it settles
  // on the doubled response of the branch that grew from the point (the soft loss), at one of its
  // two nodes at orbit angle 0, with their separation one orbit apart.
  const double k = p * (1.0 - 0.04);
  const periodic::ReducedState z0 = periodic::refine_periodic_orbit(slow_spin_system(k, 37.0), pd.nodes).nodes.front();
  const auto spec =
      config::parse_simulation(config::with_parameter(slow_spin(37.0), test::damping_gain_key, k), "kick");
  const Eigen::Vector3d axis = z0.n_L.cross(Eigen::Vector3d(0.3, -0.5, 0.8)).normalized();
  const Eigen::Vector3d n = Eigen::AngleAxisd(0.1 * constants::rad_per_deg, axis) * z0.n_L;
  sim::IntegrationOptions io;
  io.duration_orbits = 600;
  io.samples_per_orbit = 1.0;
  const auto tr = sim::simulate(spec.plant,
                                sim::initial_state(spec.plant, std::atan2(std::hypot(n.x(), n.y()), n.z()),
                                                   std::atan2(-n.x(), n.y()), z0.omega_BL_L, z0.omega_n),
                                io);
  const std::size_t last = tr.samples.size() - 1;
  const Eigen::Vector3d& e0 = tr.samples[last].snapshot.n_L;
  const auto doubled = periodic::refine_periodic_orbit(slow_spin_system(k, 37.0), nearest_point(k), two);
  ASSERT_TRUE(doubled.converged());
  const double gap = angle_between(doubled.nodes.front().n_L, doubled.nodes[doubled.nodes.size() / 2].n_L);
  EXPECT_LT(angle_between(e0, tr.samples[last - 2].snapshot.n_L), 1e-5);         // period 2 T
  EXPECT_NEAR(angle_between(e0, tr.samples[last - 1].snapshot.n_L), gap, 1e-4);  // its two halves
  EXPECT_LT(std::min(angle_between(e0, doubled.nodes.front().n_L),
                     angle_between(e0, doubled.nodes[doubled.nodes.size() / 2].n_L)),
            1e-5);
}

TEST(PeriodDoublingCurve, IsRefusedWhereThereIsNoDoublingAndBranchPointCurvesOfResponsesAreNotTraced) {
  BifurcationCurveOptions o;
  o.parameter = test::damping_gain_key;
  o.from = 1e-3;
  o.to = 8e-4;  // the doubling is at 7.14e-4: not in this range
  o.parameter2 = sun;
  o.follow = "period_doubling";
  o.from2 = 35.0;
  o.to2 = 42.0;
  try {
    (void)continue_bifurcation_curve(config::SimulationDocument(slow_spin(), "pd"), o);
    ADD_FAILURE() << "no doubling in the range";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("follow: no period_doubling point"), std::string::npos) << e.what();
  }
  SAILCONE_RELEASE_ONLY("a second one-parameter continuation");
  o.follow = "branch_point";
  try {
    (void)continue_bifurcation_curve(config::SimulationDocument(slow_spin(), "pd"), o);
    ADD_FAILURE() << "branch-point curves";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("branch-point curves of periodic responses (the forced case"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sailcone
