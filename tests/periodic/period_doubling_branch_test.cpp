// Branch switching at a period doubling (issue 27, items 3, 5 and 6 for period doubling), on the
// shipped case that has one (analysis/period-doubling-slow-spin.json). Independent checks: the
// period-T response's real multiplier on either side of the located point, solved at fixed
// gains; the full simulator (sim::simulate, the body-frame attitude equations, not the reduced
// forced system) kicked off the period-T response on either side; and the simulator's attractor
// against the doubled branch's response at the same gain.
#include "sailcone/periodic/period_doubling_branch.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/continuation.hpp"
#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/output/periodic_output.hpp"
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

/// The simulator from `z0` kicked by 0.1 deg, for `orbits` whole orbits: n_L at the last three.
std::array<Eigen::Vector3d, 3> simulate_from(double k_d, const periodic::ReducedState& z0, double orbits) {
  const auto spec = config::parse_simulation(config::with_parameter(slow_spin(), test::damping_gain_key, k_d), "kick");
  const Eigen::Vector3d axis = z0.n_L.cross(Eigen::Vector3d(0.3, -0.5, 0.8)).normalized();
  const Eigen::Vector3d n = Eigen::AngleAxisd(0.1 * constants::rad_per_deg, axis) * z0.n_L;
  const sim::State x0 = sim::initial_state(spec.plant, std::atan2(std::hypot(n.x(), n.y()), n.z()),
                                           std::atan2(-n.x(), n.y()), z0.omega_BL_L, z0.omega_n);
  sim::IntegrationOptions io;
  io.duration_orbits = orbits;
  io.samples_per_orbit = 1.0;
  const auto tr = sim::simulate(spec.plant, x0, io);
  const std::size_t k = tr.samples.size();
  return {tr.samples[k - 3].snapshot.n_L, tr.samples[k - 2].snapshot.n_L, tr.samples[k - 1].snapshot.n_L};
}

TEST(PeriodDoublingBranch, TheSlowSpinCasesDoublingIsSubcriticalAndItsBranchIsWhereTheSimulationGoes) {
  ContinuationOptions o;
  o.parameter = test::damping_gain_key;
  o.from = 1e-3;
  o.to = test::statistical_scale == 1 ? 2e-4 : 6.5e-4;  // past the fold either way; shorter under the sanitizers
  o.switch_at_period_doubling = true;
  const ContinuationResult r = continue_response(config::SimulationDocument(slow_spin(), "pd"), o);
  ASSERT_EQ(r.bifurcations.size(), 1u) << r.stop_reason;
  const Bifurcation& pd = r.bifurcations.front();
  ASSERT_EQ(pd.type, "period_doubling");
  const double p = pd.parameter;
  // The number the shipped config's description states.
  EXPECT_NEAR(p, 7.142e-4, 1e-7);
  // Independent: the period-T response solved at fixed gains 0.1 % either side has its real
  // multiplier above -1 on the stable side and below it past the point.
  const auto above = periodic::refine_periodic_orbit(slow_spin_system(1.001 * p), pd.nodes);
  const auto below = periodic::refine_periodic_orbit(slow_spin_system(0.999 * p), pd.nodes);
  ASSERT_TRUE(above.converged() && below.converged());
  EXPECT_GT(flip_multiplier(above), -1.0);
  EXPECT_LT(flip_multiplier(below), -1.0);
  // Hard: c < 0, so the doubled response is born on the stable side (the gain above the point),
  // unstable, and turns back at a fold into the stable one the simulation jumps to.
  ASSERT_TRUE(pd.period_doubling_coefficient);
  EXPECT_LT(*pd.period_doubling_coefficient, 0.0);
  EXPECT_EQ(pd.criticality, "subcritical");
  ASSERT_EQ(r.doubled_branches.size(), 1u);
  ASSERT_TRUE(r.doubled_branches.front().branch) << r.doubled_branches.front().failure;
  const periodic::DoubledBranch& d = *r.doubled_branches.front().branch;
  EXPECT_GT(d.start_parameter, p);
  ASSERT_GE(d.branch.points.size(), 3u);
  const periodic::BranchPoint& first = d.branch.points.front();
  EXPECT_EQ(first.orbit.subharmonic, 2);
  // Born from the multiplier at -1: as a response of period 2 T its square is near +1, and it is
  // unstable (the subcritical side).
  EXPECT_NEAR(first.orbit.max_multiplier_modulus, 1.0, 0.05);
  EXPECT_NE(first.orbit.verdict, equilibria::Verdict::stable);
  ASSERT_FALSE(d.branch.bifurcations.empty());
  const periodic::Bifurcation& fold = d.branch.bifurcations.front();
  EXPECT_EQ(fold.type, "fold");
  EXPECT_GT(fold.parameter, p);
  EXPECT_LT(fold.parameter, 1.01 * p);  // a hysteresis window of 0.5 %
  const periodic::BranchPoint& last = d.branch.points.back();
  EXPECT_EQ(last.orbit.verdict, equilibria::Verdict::stable);
  EXPECT_NEAR(last.parameter, o.to, 1e-12);
  EXPECT_EQ(d.branch.stop_reason, "reached the end");

  SAILCONE_RELEASE_ONLY("the simulations (hundreds of orbits of the full simulator)");
  // The full simulator kicked 0.1 deg off the period-T response: 10 % above the point the kick
  // decays; 10 % below, the state leaves for the doubled response, a large one (hard).
  const periodic::ReducedState z_above =
      periodic::refine_periodic_orbit(slow_spin_system(1.1 * p), pd.nodes).nodes.front();
  const auto ends_above = simulate_from(1.1 * p, z_above, 150.0);
  EXPECT_LT(angle_between(ends_above[2], z_above.n_L), 0.05 * constants::rad_per_deg);
  const double k_below = 0.9 * p;
  const periodic::ReducedState z_below =
      periodic::refine_periodic_orbit(slow_spin_system(k_below), pd.nodes).nodes.front();
  const auto ends_below = simulate_from(k_below, z_below, 400.0);
  EXPECT_GT(angle_between(ends_below[2], ends_below[1]), 10.0 * constants::rad_per_deg);  // two halves apart
  EXPECT_LT(angle_between(ends_below[2], ends_below[0]), 1e-5);                           // period 2 T
  // ... and it is the doubled branch's response there, solved at that gain from the branch's
  // nearest point: the simulator at whole orbits is at one of its two nodes at orbit angle 0.
  std::size_t nearest = 0;
  for (std::size_t i = 0; i < d.branch.points.size(); ++i) {
    if (d.branch.points[i].orbit.verdict == equilibria::Verdict::stable &&
        std::abs(d.branch.points[i].parameter - k_below) < std::abs(d.branch.points[nearest].parameter - k_below))
      nearest = i;
  }
  periodic::PeriodicOptions two;
  two.subharmonic = 2;
  const auto doubled =
      periodic::refine_periodic_orbit(slow_spin_system(k_below), d.branch.points[nearest].orbit.nodes, two);
  ASSERT_TRUE(doubled.converged());
  EXPECT_EQ(doubled.verdict, equilibria::Verdict::stable);
  const std::size_t half = doubled.nodes.size() / 2;
  const double to_doubled = std::min(angle_between(ends_below[2], doubled.nodes.front().n_L),
                                     angle_between(ends_below[2], doubled.nodes[half].n_L));
  EXPECT_LT(to_doubled, 1e-5);
}

TEST(PeriodDoublingBranch, PastTheDoublingPeriodicFindsTheResponseOfPeriod2TTheSimulationSettlesOn) {
  // 10 % below the doubling the period-T response is unstable, so the simulation cannot settle
  // on it: `periodic` solves the response of period 2 T through the simulation's end state and
  // lists it as the one the simulation settles on (stable, its two nodes at orbit angle 0 apart),
  // while what follows responses of period T (continue, season) keeps starting on one of those.
  const double p = 7.1418e-4;  // PeriodDoublingBranch.TheSlowSpinCases...
  const config::SimulationDocument doc(config::with_parameter(slow_spin(), test::damping_gain_key, 0.9 * p), "0.9 p");
  const PeriodicAnalysis a = periodic_responses(doc.spec(), {});
  std::size_t doubled = a.responses.size();
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    const auto& r = a.responses[i];
    if (r.orbit.subharmonic == 2) doubled = i;
    if (r.orbit.subharmonic == 1) {
      EXPECT_NE(r.orbit.verdict, equilibria::Verdict::stable) << i;
    }
  }
  ASSERT_LT(doubled, a.responses.size());
  const PeriodicResponse& d = a.responses[doubled];
  EXPECT_EQ(d.orbit.verdict, equilibria::Verdict::stable);
  EXPECT_NE(std::find(d.found_from.begin(), d.found_from.end(), "simulation end state"), d.found_from.end());
  EXPECT_GT(angle_between(d.orbit.nodes.front().n_L, d.orbit.nodes[d.orbit.nodes.size() / 2].n_L),
            10.0 * constants::rad_per_deg);
  EXPECT_NEAR(d.orbit.period, 2.0 * a.period, 1e-9 * a.period);
  const auto settled = settled_response(a);
  ASSERT_TRUE(settled);
  EXPECT_EQ(a.responses[settled->first].orbit.subharmonic, 1);
  EXPECT_NE(output::periodic_text(a).find("(the simulation settles here)  (period 2 T)"), std::string::npos);
  // continue refuses it as a start, naming the way to its branch.
  ContinuationOptions o;
  o.parameter = test::damping_gain_key;
  o.from = 0.9 * p;
  o.to = 0.8 * p;
  o.start = std::to_string(doubled);
  try {
    (void)continue_response(doc, o);
    ADD_FAILURE() << "a start of period 2 T";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has period 2 T; continue follows responses of period T"), std::string::npos)
        << e.what();
  }
}

TEST(PeriodDoublingBranch, WithoutACoefficientThereIsNoSwitchAndTheReasonIsGiven) {
  periodic::Bifurcation fold;
  fold.type = "fold";
  std::string why;
  periodic::BranchOptions bo;
  bo.from = 0.0;
  bo.to = 1.0;
  const auto none =
      periodic::follow_doubled_branch([](double) -> sim::Plant { throw std::logic_error("not called"); }, bo, fold,
                                      Eigen::Vector3d::UnitY(), periodic::RhsBudget(1e6, "k", "t"), why);
  EXPECT_FALSE(none);
  EXPECT_NE(why.find("no normal-form coefficient"), std::string::npos) << why;
}

}  // namespace
}  // namespace sailcone
