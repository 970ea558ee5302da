// Continuation of periodic responses (issue 12): the branch passes through the responses
// `periodic` finds at fixed parameter values, a Hopf point of the misaligned autonomous case
// is where a plain sweep sees the multipliers leave the unit circle, the kick test confirms
// the change of stability on either side, and bad parameters are refused naming them.
#include "sailcone/api/continuation.hpp"
#include "sailcone/api/equilibrium_diagram.hpp"
#include "sailcone/api/min_damping.hpp"
#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/config/simulation_document.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "sailcone/internal/eigen_solvers.hpp"
#include "support/shipped_config.hpp"

#include "support/sanitizer_scale.hpp"

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/sim/simulator.hpp"

namespace sailcone {
namespace {

using test::shipped_config;

/// Fig. 7's case with the control torque rotated -6 deg about n and the sun on the normal:
/// autonomous, not conservative.
nlohmann::json misaligned_fig7() {
  nlohmann::json j = shipped_config("fig7-potential-control.json");
  j["simulation"]["imperfections"] = {{"misalign_rotation_deg", -6.0}};
  return j;
}

TEST(Continuation, AMultiplierThroughPlusOneWithoutATurnIsABranchPointWhereTheDiagramHasOne) {
  // Fig. 7's potential-controlled case in sailcraft.cm_offset: an in-plane branch continuing
  // III.A.2- passes through a pitchfork near 0.1945 m (the reflection r -> -r is a symmetry
  // while the target is in the plane n.r = 0). The branch does not turn there, so it is a branch
  // point, not a fold; --all-branches (the equilibrium engine, numeric/equilibrium_branches)
  // finds the same point as a branch point with two branches leaving it.
  const config::SimulationDocument doc(shipped_config("fig7-potential-control.json"), "fig7");
  ContinuationOptions o;
  o.parameter = "sailcraft.cm_offset";
  o.from = 0.3;
  o.to = 0.1;
  o.start = "5";  // `sailcone periodic`'s list at 0.3 m: the second response continuing III.A.2-
  const ContinuationResult r = continue_response(doc, o);
  EXPECT_NE(r.start.find("III.A.2-"), std::string::npos) << r.start;
  ASSERT_EQ(r.bifurcations.size(), 1u) << r.stop_reason;
  const Bifurcation& bp = r.bifurcations.front();
  EXPECT_EQ(bp.type, "branch_point");
  // A real multiplier at +1 there, and the branch's parameter monotone through it.
  double nearest = 1e9;
  for (const auto& m : bp.multipliers) nearest = std::min(nearest, std::abs(m - 1.0));
  EXPECT_LT(nearest, 1e-6);
  for (std::size_t i = 1; i < r.points.size(); ++i) EXPECT_LT(r.points[i].parameter, r.points[i - 1].parameter) << i;

  SAILCONE_RELEASE_ONLY(
      "the whole diagram in EquilibriumDiagram.ABranchPointOfAShippedCaseIsWhereTheSimulationLeavesThePlane");
  ContinuationOptions all = o;
  all.start.clear();  // every equilibrium at 0.3 m
  all.max_points = 5000;
  const EquilibriumDiagramResult d = continue_all_branches(doc, all);
  double closest = 1e9;
  for (const numeric::BranchEvent& e : d.diagram.events) {
    if (e.type == "branch_point") closest = std::min(closest, std::abs(e.parameter - bp.parameter));
  }
  EXPECT_LT(closest, 1e-6 * bp.parameter);
}

TEST(Continuation, ABranchGoesOnWhereItsChartTurnsAndTurnsBackAtTheDragKinkInANonsmoothFold) {
  // The shipped fold's case in the misalignment's rotation. The stable equilibrium continued from
  // 0 deg loses stability in a Hopf point near -18.48 deg. Near -23.91 deg its n passes
  // |n_y| = |n_z|, where the shooting charts build their basis on another axis of L: the
  // continuation read the last tangent in the old basis there, turned back on itself and
  // reported folds that had no multiplier at +1, again and again at any step. Near -29.96 deg the
  // equilibrium reaches n.v = n_y = 0, the kink of the drag torque |n.v|, and meets there the
  // equilibrium of the far side (n_y > 0), which the branch then follows back: a nonsmooth fold.
  const nlohmann::json j = shipped_config("fold-target-off-plane.json");
  const config::SimulationDocument doc(j, "fold target off plane");
  ContinuationOptions o;
  o.parameter = "simulation.imperfections.misalign_rotation_deg";
  o.from = 0.0;
  o.to = -40.0;
  const ContinuationResult r = continue_response(doc, o);
  ASSERT_TRUE(r.autonomous);
  ASSERT_EQ(r.bifurcations.size(), 2u) << r.stop_reason;
  EXPECT_EQ(r.bifurcations[0].type, "hopf");
  EXPECT_NEAR(r.bifurcations[0].parameter, -18.477, 1e-3);
  const Bifurcation& nf = r.bifurcations[1];
  EXPECT_EQ(nf.type, "nonsmooth_fold");
  EXPECT_EQ(nf.kink, "n.v");
  for (const auto& m : nf.multipliers) EXPECT_GT(std::abs(m - 1.0), 0.1) << m;
  // The parameter only decreases up to the turn, through the change of basis, and then only
  // increases; the turn (between points turn - 1 and turn) is the branch's extreme.
  const std::size_t turn = nf.point;
  ASSERT_GT(turn, 2u);
  ASSERT_LT(turn + 1, r.points.size());
  bool basis_changed = false;
  for (std::size_t i = 1; i < turn; ++i) {
    EXPECT_LT(r.points[i].parameter, r.points[i - 1].parameter) << i;
    const Eigen::Vector3d& n0 = r.points[i - 1].orbit.nodes.front().n_L;
    const Eigen::Vector3d& n1 = r.points[i].orbit.nodes.front().n_L;
    if ((std::abs(n0.y()) < std::abs(n0.z())) != (std::abs(n1.y()) < std::abs(n1.z()))) basis_changed = true;
  }
  EXPECT_TRUE(basis_changed);
  for (std::size_t i = turn + 1; i < r.points.size(); ++i) EXPECT_GT(r.points[i].parameter, r.points[i - 1].parameter);
  EXPECT_LT(nf.parameter, std::min(r.points[turn - 1].parameter, r.points[turn].parameter));
  // Newton at fixed rotation, from the last point before the turn (n_y < 0) and the first after
  // it (n_y > 0): just short of the turn both sides have their equilibrium, near the kink and on
  // its own side of it; just past the turn neither Newton finds one near.
  const auto& near_side = r.points[turn - 1].orbit.nodes;
  const auto& far_side = r.points[turn].orbit.nodes;
  ASSERT_LT(near_side.front().n_L.y(), 0.0);
  ASSERT_GT(far_side.front().n_L.y(), 0.0);
  auto solve_at = [&](double rotation, const std::vector<periodic::ReducedState>& seed) {
    const auto spec = config::parse_simulation(config::with_parameter(j, o.parameter, rotation), "fixed rotation");
    return periodic::refine_periodic_orbit(periodic::ForcedSystem(spec.plant), seed);
  };
  const double short_of = nf.parameter + 0.02, past = nf.parameter - 0.02;
  const periodic::PeriodicOrbit a = solve_at(short_of, near_side), b = solve_at(short_of, far_side);
  ASSERT_TRUE(a.converged());
  ASSERT_TRUE(b.converged());
  EXPECT_LT(a.nodes.front().n_L.y(), 0.0);
  EXPECT_GT(b.nodes.front().n_L.y(), 0.0);
  EXPECT_LT((a.nodes.front().n_L - b.nodes.front().n_L).norm(), 0.02);
  for (const auto* seed : {&near_side, &far_side}) {
    const periodic::PeriodicOrbit gone = solve_at(past, *seed);
    EXPECT_TRUE(!gone.converged() || (gone.nodes.front().n_L - a.nodes.front().n_L).norm() > 0.05);
  }
}

TEST(Continuation, TheSunOffsetBranchPassesThroughTheFixedParameterResponses) {
  SAILCONE_RELEASE_ONLY(
      "the forced case's continuation in Continuation.AHopfPointIsWhereAPlainSweepSeesTheMultipliersLeaveTheCircle and BranchContinuation.*");
  const nlohmann::json j = shipped_config("fig8-robust-sun-offset-spin-error.json");
  ContinuationOptions o;
  o.parameter = "simulation.imperfections.sun_offset_deg";
  o.from = 40.0;
  o.to = test::statistical_scale == 1 ? 60.0 : 44.0;  // a shorter branch under the sanitizers
  const ContinuationResult r = continue_response(config::SimulationDocument(j, "fig8"), o);
  EXPECT_EQ(r.stop_reason, "reached the end");
  ASSERT_GE(r.points.size(), 3u);
  EXPECT_NEAR(r.points.front().parameter, 40.0, 1e-12);
  EXPECT_NEAR(r.points.back().parameter, o.to, 1e-9);
  EXPECT_NEAR(r.points.front().pointing_error_mean * constants::deg_per_rad, 4.1668,
              1e-3);  // the periodic response of Fig. 8
  EXPECT_TRUE(r.bifurcations.empty());
  // The last point against `periodic` run at 60 deg directly.
  const auto spec60 = config::parse_simulation(config::with_parameter(j, o.parameter, o.to), "fig8 at the end");
  PeriodicAnalysisOptions po;
  po.from_simulation = false;  // the continued equilibria are enough to meet the branch
  const PeriodicAnalysis a = periodic_responses(spec60, po);
  bool found = false;
  for (const PeriodicResponse& p : a.responses) {
    if ((p.orbit.nodes.front().n_L - r.points.back().orbit.nodes.front().n_L).norm() < 1e-7) {
      found = true;
      EXPECT_NEAR(p.pointing_error_mean, r.points.back().pointing_error_mean, 1e-8);
      EXPECT_EQ(p.orbit.verdict, r.points.back().orbit.verdict);
    }
  }
  EXPECT_TRUE(found);
  for (std::size_t i = 1; i < r.points.size(); ++i) EXPECT_GT(r.points[i].parameter, r.points[i - 1].parameter);
}

TEST(Continuation, AHopfPointIsWhereAPlainSweepSeesTheMultipliersLeaveTheCircle) {
  const nlohmann::json j = misaligned_fig7();
  ContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 3e-3;
  o.to = 5e-4;
  const ContinuationResult r = continue_response(config::SimulationDocument(j, "misaligned fig7"), o);
  ASSERT_TRUE(r.autonomous);
  ASSERT_EQ(r.bifurcations.size(), 1u);
  const Bifurcation& h = r.bifurcations.front();
  EXPECT_EQ(h.type, "hopf");
  // The plain sweep: the same response at fixed k_d on a fine grid, max |mu| through 1 by
  // linear interpolation.
  const auto& seed = r.points.front().orbit.nodes;
  double k_prev = 0.0, m_prev = 0.0, crossing = 0.0;
  for (int i = 0; i <= 40; ++i) {
    const double k_d = 1.70e-3 + 2.0e-6 * i;
    const auto spec = config::parse_simulation(config::with_parameter(j, o.parameter, k_d), "sweep");
    const periodic::ForcedSystem sys(spec.plant);
    const auto orbit = periodic::refine_periodic_orbit(sys, seed);
    ASSERT_TRUE(orbit.converged()) << k_d;
    const double m = orbit.max_multiplier_modulus;
    if (i > 0 && (m_prev - 1.0) * (m - 1.0) < 0.0) crossing = k_prev + (1.0 - m_prev) / (m - m_prev) * (k_d - k_prev);
    k_prev = k_d;
    m_prev = m;
  }
  ASSERT_GT(crossing, 0.0);
  // Located by bisection to 1/1024 of a continuation step (<= 0.1 of the range, 2.5e-4).
  EXPECT_NEAR(h.parameter, crossing, 2.5e-4 / 1024.0 + 1e-8);
  // A complex pair: the multipliers at the located point include one of modulus ~1 off the axis.
  bool pair = false;
  for (const auto& m : h.multipliers) pair |= std::abs(std::abs(m) - 1.0) < 1e-3 && std::abs(m.imag()) > 1e-3;
  EXPECT_TRUE(pair);
  // Either side of it, simulation agrees: a 0.1 deg kick decays above, grows below.
  for (const double k_d : {h.parameter * 1.1, h.parameter * 0.9}) {
    const auto spec = config::parse_simulation(config::with_parameter(j, o.parameter, k_d), "kick");
    const periodic::ForcedSystem sys(spec.plant);
    const auto orbit = periodic::refine_periodic_orbit(sys, seed);
    ASSERT_TRUE(orbit.converged());
    const auto& z0 = orbit.nodes.front();
    const Eigen::Vector3d axis = z0.n_L.cross(Eigen::Vector3d(0.3, -0.5, 0.8)).normalized();
    const Eigen::Vector3d n = Eigen::AngleAxisd(0.1 / constants::deg_per_rad, axis) * z0.n_L;
    const sim::State x0 = sim::initial_state(spec.plant, std::atan2(std::hypot(n.x(), n.y()), n.z()),
                                             std::atan2(-n.x(), n.y()), Eigen::Vector3d::Zero(), z0.omega_n);
    sim::IntegrationOptions io;
    io.duration_orbits = 30.0;
    io.samples_per_orbit = 1.0;
    const auto tr = sim::simulate(spec.plant, x0, io);
    const Eigen::Vector3d& end = tr.samples.back().snapshot.n_L;
    const double after = std::atan2(end.cross(z0.n_L).norm(), end.dot(z0.n_L));
    if (k_d > h.parameter)
      EXPECT_LT(after, 0.1 / constants::deg_per_rad) << k_d;
    else
      EXPECT_GT(after, 0.1 / constants::deg_per_rad) << k_d;
  }
}

TEST(Continuation, ANeimarkSackerPointsCoefficientPredictsTheTorusTheMapSettlesOn) {
  SAILCONE_RELEASE_ONLY(
      "the coefficient at this point is computed and checked supercritical in "
      "MinDamping.ANeimarkSackerPointOfTheForcedCaseIsWhereLongSimulationsChangeTheAttractor, its formula in "
      "NeimarkSackerCoefficient.*; here 1200 iterations of the period map");
  // Fig. 7's -6 deg misalignment with the sun 5 deg off the normal: the target's response is
  // lost through a Neimark-Sacker point as k_d falls. Its coefficient d < 0 says a small stable
  // invariant circle of the period map (a torus of the flow) is born: past the point the
  // iterates of the period map, started near the now unstable response, settle on a circle
  // whose radius grows like the square root of the distance, r = sqrt((|mu| - 1) / -d) in the
  // normal form's coordinate (y = z q + conj(z q), <q, q> = 1).
  nlohmann::json j = misaligned_fig7();
  j["simulation"]["imperfections"]["sun_offset_deg"] = 5.0;
  ContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 6e-3;
  o.to = 1e-3;
  o.start = "III.A.2+";
  const ContinuationResult r = continue_response(config::SimulationDocument(j, "fig7 -6, sun 5"), o);
  ASSERT_FALSE(r.autonomous);
  ASSERT_EQ(r.bifurcations.size(), 1u);
  const Bifurcation& ns = r.bifurcations.front();
  ASSERT_EQ(ns.type, "neimark_sacker");
  ASSERT_TRUE(ns.neimark_sacker_coefficient);
  const double d = *ns.neimark_sacker_coefficient;
  EXPECT_LT(d, 0.0);
  EXPECT_EQ(ns.criticality, "supercritical");
  EXPECT_TRUE(ns.resonance.empty());
  const auto& seed = r.points.back().orbit.nodes;
  auto circle = [&](double k_d, double& predicted) {
    const auto spec = config::parse_simulation(config::with_parameter(j, o.parameter, k_d), "past");
    const periodic::ForcedSystem sys(spec.plant);
    const periodic::PeriodicOrbit orbit = periodic::refine_periodic_orbit(sys, seed);
    EXPECT_TRUE(orbit.converged()) << k_d;
    EXPECT_GT(orbit.max_multiplier_modulus, 1.0) << k_d;
    // The normal form's radius at this distance, as a largest |y| on the circle.
    const Eigen::EigenSolver<Eigen::MatrixXd> es(orbit.monodromy);
    Eigen::Index k = 0;
    for (Eigen::Index i = 1; i < es.eigenvalues().size(); ++i) {
      if (std::abs(es.eigenvalues()(i)) > std::abs(es.eigenvalues()(k))) k = i;
    }
    Eigen::VectorXcd q = es.eigenvectors().col(k);
    q /= q.norm();
    const double rz = std::sqrt((std::abs(es.eigenvalues()(k)) - 1.0) / -d);
    predicted = rz * std::sqrt(2.0 * (1.0 + std::abs(q.transpose().dot(q.conjugate()))));
    // The period map iterated from a small displacement along the growing direction.
    Eigen::VectorXd y = 1e-4 * q.real() / q.real().norm();
    double largest = 0.0, smallest = 1e9;
    for (int i = 0; i < 600; ++i) {
      y = periodic::period_map(sys, orbit, y);
      if (i >= 450) {
        largest = std::max(largest, y.norm());
        smallest = std::min(smallest, y.norm());
      }
    }
    EXPECT_GT(smallest, 0.2 * largest) << "not a circle around the response at k_d " << k_d;
    return largest;
  };
  double p1 = 0.0, p2 = 0.0;
  const double near = circle(ns.parameter * (1.0 - 0.02), p1);
  const double far = circle(ns.parameter * (1.0 - 0.08), p2);
  EXPECT_NEAR(far / near, 2.0, 0.4);  // four times the distance, twice the radius
  EXPECT_NEAR(near / p1, 1.0, 0.3);
  EXPECT_NEAR(far / p2, 1.0, 0.3);
}

TEST(Continuation, ABranchEndsOnTheRangesEndAndNeverLeavesTheRange) {
  SAILCONE_RELEASE_ONLY(
      "the corrector and the range's end in Continuation.StartChoosesTheTargetInsteadOfTheSimulationsResponse");
  // Issue 32 items 2 and 9: continuing to a key's end of range (a gain to 0, the sun offset to
  // 0) once stepped past it (-6e-8: a bad-input refusal), and a branch in the potential gain
  // from 1e-4 to 0 reported points and bifurcations up to 9e-4. Every point, and every
  // bifurcation, is inside [min(from, to), max(from, to)], and a run that reaches the end
  // finishes on it exactly.
  struct Run {
    nlohmann::json config;
    std::string key;
    double from, to;
  };
  const std::vector<Run> runs{
      {shipped_config("fig8-robust-sun-offset-spin-error.json"), "simulation.imperfections.sun_offset_deg", 10.0, 0.0},
      {misaligned_fig7(), "simulation.controls.damping_gain", 3e-3, 0.0},
      {misaligned_fig7(), "simulation.controls.potential_gain", 1e-4, 0.0}};
  for (const Run& run : runs) {
    ContinuationOptions o;
    o.parameter = run.key;
    o.from = run.from;
    o.to = run.to;
    o.max_points = 400;
    const ContinuationResult r = continue_response(config::SimulationDocument(run.config, run.key), o);
    ASSERT_FALSE(r.points.empty()) << run.key;
    const double lo = std::min(run.from, run.to), hi = std::max(run.from, run.to);
    for (const BranchPoint& p : r.points) {
      EXPECT_GE(p.parameter, lo) << run.key;
      EXPECT_LE(p.parameter, hi) << run.key;
    }
    for (const auto& b : r.bifurcations) {
      EXPECT_GE(b.parameter, lo) << run.key << " " << b.type;
      EXPECT_LE(b.parameter, hi) << run.key << " " << b.type;
    }
    if (r.stop_reason == "reached the end") {
      EXPECT_EQ(r.points.back().parameter, run.to) << run.key;
    }
  }
}

TEST(Continuation, AnNrlmsise00CaseContinuesFromItsResponse) {
  // Issue 32 item 11: Fig. 7's design at mean activity with NRLMSISE-00's density along the
  // orbit failed with "Newton failed at the start of the branch" where `periodic` found the
  // response: a Newton at the options' own integrator tolerances stalls just above the matching
  // tolerance on the tabulated density profile. Started from that response (found here by the
  // periodic engine from the target equilibrium), the branch in k_d reaches its end.
#ifdef SAILCONE_SANITIZED_TESTS
  GTEST_SKIP()
      << "8 s in Release (NRLMSISE-00 along the orbit); the corrector's code paths run under the sanitizers in "
         "the other continuation tests";
#endif
  nlohmann::json j = shipped_config("fig7-potential-control.json");
  j["environment"] = {
      {"atmosphere", "nrlmsise00"}, {"solar_activity", {{"level", "mean"}}}, {"solar_pressure", 4.56e-6}};
  const config::SimulationSpec spec = config::parse_simulation(j, "fig7-msis");
  ASSERT_TRUE(spec.plant.orbit.varying_drag());
  const periodic::ForcedSystem sys(spec.plant);
  const periodic::PeriodicOrbit start = periodic::refine_periodic_orbit(
      sys, {{spec.plant.controls.target_L, Eigen::Vector3d::Zero(), -1.036 * sys.coefficients().orbit_rate}});
  ASSERT_TRUE(start.converged());
  ContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 3e-3;
  o.to = 2e-3;
  o.start_nodes = start.nodes;
  const ContinuationResult r = continue_response(config::SimulationDocument(j, "fig7-msis"), o);
  EXPECT_EQ(r.start, "the given response");
  EXPECT_EQ(r.stop_reason, "reached the end");
  ASSERT_GE(r.points.size(), 2u);
  EXPECT_EQ(r.points.back().parameter, 2e-3);
  for (const BranchPoint& p : r.points) EXPECT_FALSE(p.orbit.multipliers.empty());
}

TEST(Continuation, ALocatedPointReportsItsOwnMultipliers) {
  // The audit of issue 32: a located Neimark-Sacker point printed |mu| = 1.00002, the
  // multipliers of the bracket's end. At the located point the critical pair is on the unit
  // circle to the location's accuracy.
  ContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 3e-3;
  o.to = 5e-4;
  const ContinuationResult r = continue_response(config::SimulationDocument(misaligned_fig7(), "fig7 -6"), o);
  ASSERT_EQ(r.bifurcations.size(), 1u);
  double closest = 1e9;
  for (const auto& m : r.bifurcations.front().multipliers) closest = std::min(closest, std::abs(std::abs(m) - 1.0));
  EXPECT_LT(closest, 1e-6);
}

TEST(Continuation, ABranchTooLongForTheLimitIsRefusedFromItsFirstPoints) {
  // Issue 32 item 12: 1e4 points of step 1e-4 ran for many minutes with no bound. The first
  // points give the cost of a point; a branch whose points at least (1 / max_step) would need
  // more than simulation.max_rhs_evaluations stops after its fourth point with the estimate.
  nlohmann::json j = misaligned_fig7();
  j["simulation"]["max_rhs_evaluations"] = 1e7;
  ContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 3e-3;
  o.to = 1e-3;
  o.max_points = 10000;
  o.max_step = 1e-4;
  try {
    (void)continue_response(config::SimulationDocument(j, "t"), o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("simulation.max_rhs_evaluations: this branch needs about ", 0), 0u) << m;
    EXPECT_NE(m.find("at least 10000 points"), std::string::npos) << m;
    // Fields quoted, so that the CLI names its flags (--max-step, --max-points).
    EXPECT_NE(m.find("raise `max_step`, lower `max_points`"), std::string::npos) << m;
  }
  // A short branch runs, its progress reported in per mille and ending at 1000.
  o.max_points = 6;
  o.max_step = 0.1;
  std::size_t last = 0;
  o.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 1000u);
    EXPECT_GE(done, last);
    last = done;
  };
  (void)continue_response(config::SimulationDocument(j, "t"), o);
  EXPECT_EQ(last, 1000u);
}

TEST(Continuation, StartChoosesTheTargetInsteadOfTheSimulationsResponse) {
  // Issue 27 item 1: continuing Fig. 7 with the torque rotated -6 deg in damping_gain followed
  // the III.A.1+ response the simulation settles on, 99 deg from the target, and nothing let the
  // user pick the target. `start` names it by the id of the equilibrium it continues.
  const config::SimulationDocument doc(misaligned_fig7(), "fig7 -6");
  ContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 3e-3;
  o.to = 1e-2;
  o.max_points = 8;
  const ContinuationResult plain = continue_response(doc, o);
  EXPECT_NEAR(plain.points.front().pointing_error_mean * constants::deg_per_rad, 99.0208, 1e-3);
  o.start = "III.A.2+";
  const ContinuationResult target = continue_response(doc, o);
  // Named once: "continued from III.A.2+" beside found_from's "equilibrium III.A.2+ ..." said it twice.
  const std::size_t named = target.start.find("III.A.2+");
  ASSERT_NE(named, std::string::npos) << target.start;
  EXPECT_EQ(target.start.find("III.A.2+", named + 1), std::string::npos) << target.start;
  EXPECT_LT(target.points.front().pointing_error_mean, 1e-8);  // on the target itself
  // Unstable at 3e-3, stabilized by more damping: the Hopf point is min-damping's k_d,min for
  // the same target (an independent search, from the top of its range downward), to 1e-6.
  ASSERT_EQ(target.bifurcations.size(), 1u);
  EXPECT_EQ(target.bifurcations.front().type, "hopf");
  MinDampingOptions md;
  md.gain_to = 1e-2;
  const MinDampingResult m = minimum_damping_gain(doc, md);
  ASSERT_TRUE(m.points.front().damping_gain_min.has_value());
  EXPECT_NEAR(target.bifurcations.front().parameter / *m.points.front().damping_gain_min, 1.0, 1e-6);
  // The same response by its index in `sailcone periodic`'s list.
  o.start = "3";
  o.max_points = 2;
  const ContinuationResult by_index = continue_response(doc, o);
  EXPECT_EQ(by_index.points.front().orbit.nodes.front().n_L, target.points.front().orbit.nodes.front().n_L);
}

TEST(Continuation, AStartThatIsNotThereIsRefusedWithTheList) {
  const config::SimulationDocument doc(misaligned_fig7(), "fig7 -6");
  ContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 3e-3;
  o.to = 1e-2;
  auto message = [&](const std::string& start) {
    ContinuationOptions x = o;
    x.start = start;
    try {
      (void)continue_response(doc, x);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  const std::string missing = message("II.A");
  EXPECT_EQ(
      missing.rfind("start: no response 'II.A' at simulation.controls.damping_gain = 0.003; the responses there", 0),
      0u)
      << missing;
  EXPECT_NE(missing.find("3 (III.A.2+)"), std::string::npos) << missing;
  EXPECT_NE(message("42").find("no response '42'"), std::string::npos);
  // The perturbation splits III.A.1+ in two: the id is ambiguous, the index decides.
  EXPECT_EQ(message("III.A.1+"),
            "start: 'III.A.1+' names 2 responses at simulation.controls.damping_gain = 0.003 (indices 0, 1); give the "
            "index");
  o.start_at_target = true;
  EXPECT_EQ(message("III.A.2+").rfind("start: give one way to choose the start", 0), 0u);
}

TEST(Continuation, BadParametersAreRefusedNamingThem) {
  const nlohmann::json j = misaligned_fig7();
  ContinuationOptions o;
  o.parameter = "simulation.controls.dampng_gain";
  o.from = 3e-3;
  o.to = 1e-3;
  auto message = [&](const ContinuationOptions& x) {
    try {
      (void)continue_response(config::SimulationDocument(j, "t"), x);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_EQ(message(o), "simulation.controls.dampng_gain: unknown key; did you mean 'damping_gain'?");
  o.parameter = "simulation.controls.target";
  EXPECT_EQ(message(o), "parameter: 'simulation.controls.target' is not a number in the config (it is an object)");
  o.parameter = "simulation.controls.damping_gain";
  o.to = -1.0;
  EXPECT_EQ(message(o).rfind("simulation.controls.damping_gain: must be >= 0", 0), 0u) << message(o);
  o.to = o.from;
  EXPECT_EQ(message(o).rfind("to: must differ from `from`", 0), 0u);
  o.to = 1e-3;
  o.max_points = 1;
  EXPECT_EQ(message(o), "max_points: must be an integer in [2, 10000], got 1");
  o.max_points = 10;
  o.max_step = 0.0;
  EXPECT_EQ(message(o), "max_step: must be in [0.0001, 1] (a fraction of |to - from|), got 0");
  o.max_step = std::nan("");
  EXPECT_EQ(message(o), "max_step: must be in [0.0001, 1] (a fraction of |to - from|), got nan");
  o.max_step = 0.1;
  o.parameter = "a..b";
  EXPECT_EQ(message(o), "parameter: 'a..b' is not a key path (keys joined by '.')");
}

TEST(Continuation, TheHopfPointsCriticalityIsWhatTheSimulationShows) {
  // Issue 27 item 5: at the Hopf point of Fig. 7 rotated -6 deg (III.A.1+ continued, k_d
  // falling) the first Lyapunov coefficient says supercritical (l1 < 0): below the point the
  // full simulator settles on a small oscillation whose amplitude grows like the square root of
  // the distance to it (a 4 x larger distance, 1 % against 0.25 % below, gives a 2 x larger
  // amplitude), where a
  // subcritical point would let the state leave the neighbourhood.
  const config::SimulationDocument doc(shipped_config("fig7-misaligned-minus-6deg.json"), "fig7-6");
  ContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 3e-3;
  o.to = 5e-4;
  const ContinuationResult r = continue_response(doc, o);
  ASSERT_EQ(r.bifurcations.size(), 1u);
  const Bifurcation& h = r.bifurcations.front();
  ASSERT_EQ(h.type, "hopf");
  ASSERT_TRUE(h.lyapunov_coefficient.has_value());
  EXPECT_EQ(h.criticality, "supercritical");
  EXPECT_LT(*h.lyapunov_coefficient, 0.0);
  const Eigen::Vector3d n_eq = r.points[h.point].orbit.nodes.front().n_L;
  const double beta = std::atan2(std::hypot(n_eq.x(), n_eq.y()), n_eq.z());
  const double phi = std::atan2(-n_eq.x(), n_eq.y());
  // Started 0.1 rad off (about the cycle's size, so that it is reached in a few hundred orbits
  // although the growth rate vanishes at the point), beta's peak-to-peak over the last 20 of
  // 600 orbits.
  auto amplitude = [&](double eps) {
    const config::SimulationSpec spec = doc.with(o.parameter, h.parameter * (1.0 - eps))
                                            .with("simulation.initial.beta", beta + 0.1)
                                            .with("simulation.initial.phi", phi)
                                            .with("simulation.duration_orbits", 600.0)
                                            .with("simulation.samples_per_orbit", 40.0)
                                            .spec();
    const sim::Trajectory t = sim::simulate(spec.plant, spec.initial, spec.integration);
    double lo = 10.0, hi = -10.0;
    for (const sim::Sample& s : t.samples) {
      if (s.t_orbits < 580.0) continue;
      lo = std::min(lo, s.beta);
      hi = std::max(hi, s.beta);
    }
    return hi - lo;
  };
#ifdef SAILCONE_SANITIZED_TESTS
  // Two 600-orbit simulations take 20 s under the sanitizers; the coefficient's code paths ran
  // above, and the simulator's run in its own tests. Release checks the law.
  (void)amplitude;
  GTEST_SKIP() << "the square-root law is checked in Release";
#endif
  const double a1 = amplitude(0.0025), a4 = amplitude(0.01);
  EXPECT_GT(a1, 1e-4) << "an oscillation below the point";
  EXPECT_LT(a4, 0.5) << "bounded: the state stays near the equilibrium";
  // 0.0916 and 0.187 rad when written: the ratio 2.05 (at 1 % and 4 % below the point the
  // cycle is already 0.19 and 0.33 rad, and the ratio 1.74: the cubic normal form holds near it).
  EXPECT_NEAR(a4 / a1, 2.0, 0.2) << "amplitudes " << a1 << " and " << a4 << " rad";
}

TEST(Continuation, ASubcriticalHopfPointLetsTheSimulationLeave) {
  // Issue 27 item 5, the hard loss of stability: the Hopf curve of Fig. 7 rotated -6 deg in
  // (k_d, potential gain) has a generalized Hopf point near k_n = 2.4e-5 N m/rad
  // (`continue --parameter2 simulation.controls.potential_gain`); below it the Hopf point of the
  // target is subcritical. At k_n = 1.5e-5: l1 > 0; then no small stable oscillation is born.
  // Past the point (1 % below it in k_d) the full simulator, started 0.1 rad off as in the
  // supercritical test above, leaves the neighbourhood; before it (0.5 % above) a start 0.1 rad
  // off comes back, and one 0.4 rad off does not: the unstable cycle between them (bistability).
  nlohmann::json j = shipped_config("fig7-misaligned-minus-6deg.json");
  j["simulation"]["controls"]["potential_gain"] = 1.5e-5;
  j["simulation"]["controls"]["damping_gain"] = 6e-3;
  const config::SimulationDocument doc(j, "subcritical");
  // The target's response (III.A.2+ at zero pointing error: the other III.A.2+ is a saddle).
  PeriodicAnalysisOptions po;
  po.from_simulation = false;
  const PeriodicAnalysis pa = periodic_responses(doc.spec(), po);
  std::size_t target = pa.responses.size();
  for (std::size_t i = 0; i < pa.responses.size(); ++i) {
    if (pa.responses[i].continues == "III.A.2+" && pa.responses[i].pointing_error_mean < 1e-3) target = i;
  }
  ASSERT_LT(target, pa.responses.size());
  ContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 6e-3;
  o.to = 1e-4;
  o.start = std::to_string(target);
  const ContinuationResult r = continue_response(doc, o);
  ASSERT_EQ(r.bifurcations.size(), 1u);
  const Bifurcation& h = r.bifurcations.front();
  ASSERT_EQ(h.type, "hopf");
  EXPECT_EQ(h.criticality, "subcritical");
  ASSERT_TRUE(h.lyapunov_coefficient.has_value());
  EXPECT_GT(*h.lyapunov_coefficient, 0.0);
  const Eigen::Vector3d n_eq = r.points[h.point].orbit.nodes.front().n_L;
  const double beta = std::atan2(std::hypot(n_eq.x(), n_eq.y()), n_eq.z());
  const double phi = std::atan2(-n_eq.x(), n_eq.y());
  // The largest angle from the equilibrium over the last 20 of 600 orbits.
  auto deviation = [&](double factor, double offset) {
    const config::SimulationSpec spec = doc.with(o.parameter, h.parameter * factor)
                                            .with("simulation.initial.beta", beta + offset)
                                            .with("simulation.initial.phi", phi)
                                            .with("simulation.duration_orbits", 600.0)
                                            .with("simulation.samples_per_orbit", 40.0)
                                            .spec();
    const sim::Trajectory t = sim::simulate(spec.plant, spec.initial, spec.integration);
    double worst = 0.0;
    for (const sim::Sample& s : t.samples) {
      if (s.t_orbits < 580.0) continue;
      worst = std::max(worst, std::atan2(s.snapshot.n_L.cross(n_eq).norm(), s.snapshot.n_L.dot(n_eq)));
    }
    return worst;
  };
  SAILCONE_RELEASE_ONLY("the coefficient's code paths ran above; the simulator's run in its own tests");
  // Measured when written: 2.015 rad (the state went to another equilibrium); 0.039 rad (from
  // 0.1: dying out, slowly so near the point); 2.015 rad. A start 0.2 rad off at 0.2 % above the
  // point stays at 0.22 rad after 600 orbits: the unstable cycle is there, and it grows with the
  // distance to the point.
  const double past = deviation(0.99, 0.1);
  const double back_small = deviation(1.005, 0.1);
  const double back_large = deviation(1.005, 0.4);
  EXPECT_GT(past, 0.5) << "past a subcritical point the state leaves (supercritical: a 0.19 rad cycle)";
  EXPECT_LT(back_small, 0.07) << "before it a disturbance inside the unstable cycle dies out";
  EXPECT_GT(back_large, 0.5) << "and a large one does not: the unstable cycle between";
}

}  // namespace
}  // namespace sailcone
