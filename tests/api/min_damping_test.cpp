// The minimum damping gain under a control-torque misalignment (api/min_damping), against
// truths that do not use the shooting, Floquet or continuation code:
//  * sun on the normal: the eigenvalues of the reduced flow's linearization at the target
//    equilibrium (found by Newton on the right-hand side itself) cross the imaginary axis
//    where min-damping locates the Hopf point;
//  * sun off the normal: a 0.1 deg kick off the periodic target decays in a long simulation
//    just above the located Neimark-Sacker point and grows just below it;
//  * a boundary over rotations agrees with the single-rotation searches, and bad options are
//    refused naming them.
#include "sailcone/api/min_damping.hpp"
#include "sailcone/config/simulation_document.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "sailcone/internal/eigen_solvers.hpp"
#include "support/sanitizer_scale.hpp"

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/sim/simulator.hpp"

namespace sailcone {
namespace {

nlohmann::json fig7_misaligned(double rotation_deg, double sun_offset_deg = 0.0) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["simulation"]["imperfections"] = {{"misalign_rotation_deg", rotation_deg}, {"sun_offset_deg", sun_offset_deg}};
  return j;
}

nlohmann::json with_gain(nlohmann::json j, double k_d) {
  j["simulation"]["controls"]["damping_gain"] = k_d;
  return j;
}

/// The largest real part of the linearization's eigenvalues at the equilibrium of the
/// autonomous reduced flow near `z` (Newton on rate(x) = 0 in the tangent space; the
/// derivatives by central differences of ForcedSystem::rate). [rad of orbit angle]^-1.
double largest_real_part(const periodic::ForcedSystem& sys, periodic::ReducedState z) {
  const int d = sys.spin_controlled() ? 5 : 4;  // without spin control omega_n is conserved
  const double w_o = sys.coefficients().orbit_rate;
  Eigen::MatrixXd reduced;
  for (int it = 0; it < 40; ++it) {
    const Eigen::Vector3d& n = z.n_L;
    Eigen::Index least = 0;
    n.cwiseAbs().minCoeff(&least);
    const Eigen::Vector3d e1 = (Eigen::Vector3d::Unit(least) - n(least) * n).normalized();
    const Eigen::Vector3d e2 = n.cross(e1);
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(7, d);
    b.block<3, 1>(0, 0) = e1;
    b.block<3, 1>(0, 1) = e2;
    b.block<3, 1>(3, 2) = e1;
    b.block<3, 1>(3, 3) = e2;
    if (d == 5) b(6, 4) = 1.0;
    const periodic::Vector7 x = sys.to_vector(z);
    const periodic::Vector7 f = sys.rate(0.0, x);
    Eigen::MatrixXd jb(7, d);
    const double h = 1e-7;
    for (int k = 0; k < d; ++k)
      jb.col(k) = (sys.rate(0.0, x + h * b.col(k)) - sys.rate(0.0, x - h * b.col(k))) / (2.0 * h);
    reduced = b.transpose() * jb;
    if (f.norm() < 1e-14) break;
    const Eigen::VectorXd step = jb.colPivHouseholderQr().solve(-f);
    z.n_L = (n + step(0) * e1 + step(1) * e2).normalized();
    z.omega_BL_L = w_o * (step(2) * e1 + step(3) * e2);
    z.omega_BL_L -= z.n_L.dot(z.omega_BL_L) * z.n_L;
    if (d == 5) z.omega_n += w_o * step(4);
  }
  return Eigen::EigenSolver<Eigen::MatrixXd>(reduced, false).eigenvalues().real().maxCoeff();
}

TEST(MinDamping, TheHopfPointIsWhereTheLinearizationsEigenvaluesCrossTheImaginaryAxis) {
  // Fig. 7's case (potential control toward III.A.2+) with the control torque rotated -6 deg
  // about n and the sun on the normal: the target is an equilibrium; below k_min it is lost
  // through a Hopf point (the paper: "sensitive to torque misalignments at low damping gains").
  const nlohmann::json j = fig7_misaligned(-6.0);
  const MinDampingResult r = minimum_damping_gain(config::SimulationDocument(j, "fig7 -6"), {});
  ASSERT_TRUE(r.autonomous);
  ASSERT_EQ(r.points.size(), 1u);
  const MinDampingPoint& p = r.points.front();
  ASSERT_EQ(p.status, MinDampingStatus::located) << p.branch.stop_reason;
  ASSERT_TRUE(p.damping_gain_min);
  EXPECT_EQ(p.loss, "hopf");
  EXPECT_DOUBLE_EQ(r.gain_to, 10.0 * 3e-3);  // the default: 10 x the config's k_d
  EXPECT_DOUBLE_EQ(r.gain_from, r.gain_to / 1000.0);
  // The independent crossing: bisection on the sign of the largest real part.
  const periodic::ReducedState seed = p.branch.points.back().orbit.nodes.front();
  auto real_part = [&](double k_d) {
    const auto spec = config::parse_simulation(with_gain(j, k_d), "eig");
    return largest_real_part(periodic::ForcedSystem(spec.plant), seed);
  };
  double lo = 0.9 * *p.damping_gain_min, hi = 1.1 * *p.damping_gain_min;
  ASSERT_GT(real_part(lo), 0.0);
  ASSERT_LT(real_part(hi), 0.0);
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (real_part(mid) > 0.0 ? lo : hi) = mid;
  }
  // Bisection leaves a bracket of 1/1024 of a continuation step (at most 0.1 of the range,
  // 2.9e-6 here); the interpolation of |mu| - 1 inside it is second order: 1/1000 of that.
  EXPECT_NEAR(*p.damping_gain_min, 0.5 * (lo + hi), 1e-3 * 0.1 * (r.gain_to - r.gain_from) / 1024.0);
  // The number itself (the new-user observation: 3e-3 loses the target, 5e-3 keeps it).
  EXPECT_GT(*p.damping_gain_min, 3e-3);
  EXPECT_LT(*p.damping_gain_min, 5e-3);
}

double kick_distance_after(const nlohmann::json& j, double k_d, const std::vector<periodic::ReducedState>& seed,
                           double orbits, double* modulus) {
  const auto spec = config::parse_simulation(with_gain(j, k_d), "kick");
  const periodic::ForcedSystem sys(spec.plant);
  const auto orbit = periodic::refine_periodic_orbit(sys, seed);
  EXPECT_TRUE(orbit.converged()) << k_d;
  *modulus = orbit.max_multiplier_modulus;
  const auto& z0 = orbit.nodes.front();
  const Eigen::Vector3d axis = z0.n_L.cross(Eigen::Vector3d(0.3, -0.5, 0.8)).normalized();
  const Eigen::Vector3d n = Eigen::AngleAxisd(0.1 * constants::rad_per_deg, axis) * z0.n_L;
  const sim::State x0 = sim::initial_state(spec.plant, std::atan2(std::hypot(n.x(), n.y()), n.z()),
                                           std::atan2(-n.x(), n.y()), Eigen::Vector3d::Zero(), z0.omega_n);
  sim::IntegrationOptions io;
  io.duration_orbits = orbits;
  io.samples_per_orbit = 1.0;
  const auto tr = sim::simulate(spec.plant, x0, io);
  // At whole orbits the forced response is back at node 0: the distance from it.
  const Eigen::Vector3d& end = tr.samples.back().snapshot.n_L;
  return std::atan2(end.cross(z0.n_L).norm(), end.dot(z0.n_L));
}

TEST(MinDamping, ANeimarkSackerPointOfTheForcedCaseIsWhereLongSimulationsChangeTheAttractor) {
  // The same misalignment with the sun 5 deg off the normal: the target is an orbit-periodic
  // response, lost through a Neimark-Sacker point. Simulations started 0.1 deg off it settle
  // back onto it above the located gain and leave it below.
  const nlohmann::json j = fig7_misaligned(-6.0, 5.0);
  MinDampingOptions o;
  o.gain_to = 1e-2;
  o.gain_from = 1e-3;
  const MinDampingResult r = minimum_damping_gain(config::SimulationDocument(j, "fig7 -6, sun 5"), o);
  ASSERT_FALSE(r.autonomous);
  const MinDampingPoint& p = r.points.front();
  ASSERT_EQ(p.status, MinDampingStatus::located) << p.branch.stop_reason;
  EXPECT_EQ(p.loss, "neimark_sacker");
  EXPECT_EQ(p.criticality, "supercritical");  // d < 0 (Continuation.ANeimarkSacker...)
  const double k = *p.damping_gain_min;
  const auto& seed = p.branch.points.back().orbit.nodes;
  const double kick = 0.1 * constants::rad_per_deg;
  const double orbits = test::statistical_scale == 1 ? 60.0 : 30.0;
  double mu_above = 0.0, mu_below = 0.0;
  const double above = kick_distance_after(j, 1.1 * k, seed, orbits, &mu_above);
  const double below = kick_distance_after(j, 0.9 * k, seed, orbits, &mu_below);
  EXPECT_LT(mu_above, 1.0);
  EXPECT_GT(mu_below, 1.0);
  EXPECT_LT(above, 0.5 * kick) << "|mu| " << mu_above;
  EXPECT_GT(below, 2.0 * kick) << "|mu| " << mu_below;
}

TEST(MinDamping, Fig10sGainIsJustAboveTheBoundaryOfItsMinus6DegreeRotation) {
  SAILCONE_RELEASE_ONLY("the boundary search in the other MinDamping tests");
  // Fig. 10's case (sun 40 deg off, spin set point 50 % high, k_d = 5e-3) with the rotation
  // alone (the engine refuses the tilt): at -6 deg the target needs k_d >= 4.68e-3, so the
  // figure's gain is only 7 % above the boundary: why a disturbance decays over tens of orbits.
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["simulation"]["imperfections"]["misalign_tilt_deg"] = 0.0;
  j["simulation"]["imperfections"]["misalign_rotation_deg"] = -6.0;
  const MinDampingResult r = minimum_damping_gain(config::SimulationDocument(j, "fig10 rotation"), {});
  const MinDampingPoint& p = r.points.front();
  ASSERT_EQ(p.status, MinDampingStatus::located) << p.branch.stop_reason;
  EXPECT_EQ(p.loss, "neimark_sacker");
  EXPECT_GT(*p.damping_gain_min, 4.6e-3);
  EXPECT_LT(*p.damping_gain_min, 5e-3);
}

TEST(MinDamping, Fig10sFullMisalignmentLosesItsTorusWhereTheTorusContinuationDoes) {
  SAILCONE_RELEASE_ONLY("a torus continuation");
  // With the tilt the target is the invariant torus; its loss is the torus continuation's first
  // stability change (api/torus_continuation, itself checked against the periodic engine and the
  // simulator), found here on other brackets: the same gain to the location's resolution.
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const config::SimulationDocument doc(j, "fig10");
  MinDampingOptions o;
  o.gain_from = 1e-3;
  o.gain_to = 5e-3;
  o.torus_points = 5;
  const MinDampingResult r = minimum_damping_gain(doc, o);
  ASSERT_EQ(r.points.size(), 1U);
  const MinDampingPoint& p = r.points.front();
  ASSERT_EQ(p.status, MinDampingStatus::located) << p.branch.stop_reason;
  ASSERT_TRUE(p.torus_branch.has_value());
  EXPECT_FALSE(r.autonomous);
  EXPECT_EQ(p.loss, "torus_neimark_sacker");
  EXPECT_EQ(p.torus_branch->stop_reason, "stopped at the first loss of stability");
  TorusContinuationOptions to;
  to.parameter = "simulation.controls.damping_gain";
  to.from = 5e-3;
  to.to = 5e-4;
  to.points = 10;
  const TorusContinuationResult c = continue_torus(doc, to);
  ASSERT_EQ(c.changes.size(), 1U);
  EXPECT_NEAR(*p.damping_gain_min, c.changes.front().parameter, 1e-5 * c.changes.front().parameter);
  EXPECT_LT(p.max_multiplier_at_top, 0.1);
  o.torus_points = 1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST(MinDamping, ABoundaryAgreesWithTheSingleRotationSearches) {
  SAILCONE_RELEASE_ONLY("the rotation sweep in MinDamping.ProgressCountsTheRotationsAndTheSweepIsTheCommandsFormula");
  const nlohmann::json j = fig7_misaligned(0.0);
  MinDampingOptions o;
  o.gain_to = 1e-2;
  o.gain_from = 1e-4;
  o.rotations = {-6.0 * constants::rad_per_deg, 0.0, 6.0 * constants::rad_per_deg};
  const MinDampingResult b = minimum_damping_gain(config::SimulationDocument(j, "boundary"), o);
  ASSERT_EQ(b.points.size(), 3u);
  // Under the sanitizers (5-10x slower) one single search is compared, not two.
  const std::vector<std::size_t> compared =
      test::statistical_scale == 1 ? std::vector<std::size_t>{0, 2} : std::vector<std::size_t>{0};
  EXPECT_EQ(b.points[1].status, MinDampingStatus::stable_over_range);  // perfect actuators
  EXPECT_FALSE(b.points[1].damping_gain_min);
  const double resolution = 0.1 * (o.gain_to - o.gain_from) / 1024.0;
  for (const std::size_t i : compared) {
    MinDampingOptions one = o;
    one.rotations.clear();
    const double deg = b.points[i].misalign_rotation * constants::deg_per_rad;
    const MinDampingResult s = minimum_damping_gain(config::SimulationDocument(fig7_misaligned(deg), "single"), one);
    ASSERT_EQ(b.points[i].status, MinDampingStatus::located) << deg;
    ASSERT_EQ(s.points.front().status, MinDampingStatus::located) << deg;
    EXPECT_NEAR(*b.points[i].damping_gain_min, *s.points.front().damping_gain_min, resolution) << deg;
  }
  // -6 deg needs more damping than +6 deg: the rotation's sign matters (docs/explanation/periodic.md).
  EXPECT_GT(*b.points[0].damping_gain_min, 2.0 * *b.points[2].damping_gain_min);
}

TEST(MinDamping, ProgressCountsTheRotationsAndTheSweepIsTheCommandsFormula) {
  // Issue 31 item 11: min-damping printed nothing until it finished; the progress hook is
  // called before each rotation and at the end (the CLI draws its bar from it).
  MinDampingOptions o;
  o.rotations = rotation_sweep(-6.0, 6.0, 3);
  ASSERT_EQ(o.rotations.size(), 3u);
  EXPECT_EQ(o.rotations[0], -6.0 * constants::rad_per_deg);
  EXPECT_EQ(o.rotations[1], 0.0);
  EXPECT_EQ(o.rotations[2], 6.0 * constants::rad_per_deg);
  EXPECT_THROW((void)rotation_sweep(0.0, 1.0, 1), std::invalid_argument);
  o.rotations.resize(2);
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  o.progress = [&](std::size_t done, std::size_t total) { calls.emplace_back(done, total); };
  (void)minimum_damping_gain(config::SimulationDocument(fig7_misaligned(0.0), "progress"), o);
  const std::vector<std::pair<std::size_t, std::size_t>> expected{{0, 2}, {1, 2}, {2, 2}};
  EXPECT_EQ(calls, expected);
}

TEST(MinDamping, BadOptionsAreRefusedNamingThem) {
  const nlohmann::json j = fig7_misaligned(-6.0);
  auto message = [&](const MinDampingOptions& o, const nlohmann::json& c) {
    try {
      (void)minimum_damping_gain(config::SimulationDocument(c, "t"), o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  MinDampingOptions o;
  o.gain_from = 2e-2;
  o.gain_to = 1e-2;
  EXPECT_EQ(message(o, j), "gain_from: must be below `gain_to` (0.01), got 0.02");
  o = {};
  o.gain_to = -1.0;
  EXPECT_EQ(message(o, j), "gain_to: must be a finite damping gain >= 0 N m s/rad, got -1");
  o = {};
  o.gain_to = std::nan("");
  EXPECT_EQ(message(o, j), "gain_to: must be a finite damping gain >= 0 N m s/rad, got nan");
  o = {};
  o.rotations = {4.0};
  EXPECT_EQ(message(o, j), "rotations: each rotation must be in [-180, 180] deg, got 229.1831180523293 deg");
  o = {};
  EXPECT_EQ(message(o, with_gain(j, 0.0)),
            "gain_to: the config's simulation.controls.damping_gain is 0, so give the top of the range (N m s/rad)");
  o.max_points = 1;
  EXPECT_EQ(message(o, j), "max_points: must be an integer in [2, 10000], got 1");
}

}  // namespace
}  // namespace sailcone
