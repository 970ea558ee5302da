// The invariant torus followed in a config key. Independent checks: as the tilt vanishes, the
// damping gain where the torus loses normal stability is the one where the periodic engine's
// response does (min-damping: another state, another integrator, exact variational equations,
// a Neimark-Sacker point located on a pseudo-arclength branch); the ordinary simulator, kicked
// off the torus, comes back above the located gain and leaves below it.
#include "sailcone/api/torus_continuation.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/min_damping.hpp"
#include "sailcone/constants.hpp"
#include "support/sanitizer_scale.hpp"

namespace sailcone {
namespace {

nlohmann::json fig10_torus_json() {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json");
  return nlohmann::json::parse(in);
}

TorusContinuationOptions damping_down(double from, double to, std::size_t points) {
  TorusContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = from;
  o.to = to;
  o.points = points;
  return o;
}

/// The largest distance from the torus over `orbits` once-per-orbit points of a run kicked by
/// `kick` in the body rates from the torus at spin angle 1 rad: the ordinary simulator, its own
/// tolerances.
double distance_after(const config::SimulationSpec& spec, const periodic::InvariantTorus& t, double kick, int orbits) {
  sim::State x = periodic::torus_state(t, 1.0);
  const double w_o = spec.plant.coefficients.orbit_rate;
  x[4] += kick * w_o;
  x[5] -= 0.5 * kick * w_o;
  sim::IntegrationOptions io = spec.integration;
  io.duration_orbits = orbits;
  io.samples_per_orbit = 1.0;
  const sim::State end = sim::simulate(spec.plant, x, io).samples.back().state;
  const sim::State on = periodic::torus_state(t, periodic::torus_angle(t, end));
  double d = 0.0;
  for (int i = 4; i < 7; ++i) {
    d = std::max(d, std::abs(end[static_cast<std::size_t>(i)] - on[static_cast<std::size_t>(i)]) / w_o);
  }
  return d;
}

TEST(TorusContinuation, OptionsAreCheckedNamingTheField) {
  TorusContinuationOptions o = damping_down(5e-3, 5e-3, 5);
  EXPECT_THROW(o.validate(), std::invalid_argument);  // from == to
  o = damping_down(5e-3, 1e-3, 1);
  try {
    o.validate();
    FAIL() << "one point was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'points' must be in [2, 2001], got 1"), std::string::npos) << e.what();
  }
  o = damping_down(5e-3, 1e-3, 5);
  o.parameter.clear();
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = damping_down(5e-3, -1e-3, 5);
  o.geometric = true;
  EXPECT_THROW(o.validate(), std::invalid_argument);  // a ratio needs two positive ends
  o = damping_down(5e-3, 1e-3, 5);
  o.max_arclength_points = 0;
  try {
    o.validate();
    FAIL() << "no arclength points were taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'max_arclength_points' must be in [1, 100000], got 0"), std::string::npos)
        << e.what();
  }
}

TEST(TorusContinuation, GeometricStepsAreAConstantRatio) {
  SAILCONE_RELEASE_ONLY("four tori");
  TorusContinuationOptions o = damping_down(8e-3, 1e-3, 4);
  o.geometric = true;
  const TorusContinuationResult r = continue_torus(config::SimulationDocument(fig10_torus_json(), "fig10"), o);
  ASSERT_EQ(r.points.size(), 4U);
  EXPECT_NEAR(r.points[1].parameter, 4e-3, 1e-15);  // 8e-3 * (1/8)^(1/3) = 4e-3
  EXPECT_NEAR(r.points[2].parameter, 2e-3, 1e-15);
  EXPECT_EQ(r.points[3].parameter, 1e-3);  // the end exactly
  EXPECT_EQ(r.stop_reason, "reached the end");
}

TEST(TorusContinuation, Fig10sTorusLosesStabilityThroughATorusNeimarkSackerPoint) {
  SAILCONE_RELEASE_ONLY("ten tori and their stability change, hundreds of orbit integrations each");
  const config::SimulationDocument doc(fig10_torus_json(), "fig10");
  const TorusContinuationResult r = continue_torus(doc, damping_down(5e-3, 5e-4, 10));
  EXPECT_EQ(r.stop_reason, "reached the end");
  ASSERT_EQ(r.points.size(), 10U);
  EXPECT_TRUE(r.points.front().torus.stable);
  EXPECT_FALSE(r.points.back().torus.stable);
  for (const TorusBranchPoint& p : r.points) {
    EXPECT_EQ(p.torus.termination, periodic::TorusTermination::converged) << p.parameter << " " << p.torus.message;
  }
  ASSERT_EQ(r.changes.size(), 1U);
  const TorusStabilityChange& c = r.changes.front();
  EXPECT_TRUE(c.loses);
  EXPECT_EQ(c.exponents_at_zero, 2);  // a complex pair of normal multipliers: a torus Neimark-Sacker point
  EXPECT_LE(std::abs(c.largest_exponent), 1e-6);
  EXPECT_GT(c.parameter, 1e-3);
  EXPECT_LT(c.parameter, 2e-3);

  // The simulator's verdict on both sides: kicked by 1e-4 (rates / omega_o), 40 orbits. The
  // normal multipliers' moduli there are about 0.9 and 1.1 per orbit.
  const config::SimulationFamily family = doc.family("simulation.controls.damping_gain");
  for (const double f : {0.8, 1.2}) {
    const double kd = f * c.parameter;
    const config::SimulationSpec s = family(kd);
    // From the branch's nearest torus (not from the change itself, where the torus is not
    // normally hyperbolic and the collocation is ill-conditioned).
    const TorusBranchPoint* near = &r.points.front();
    for (const TorusBranchPoint& p : r.points) {
      if (std::abs(p.parameter - kd) < std::abs(near->parameter - kd)) near = &p;
    }
    const periodic::InvariantTorus t = periodic::invariant_torus_from(s.plant, near->torus, r.reference_L);
    ASSERT_EQ(t.termination, periodic::TorusTermination::converged) << kd << " " << t.message;
    EXPECT_EQ(t.stable, f > 1.0);
    const double d = distance_after(s, t, 1e-4, 40);
    if (f < 1.0) {
      EXPECT_GT(d, 1e-3) << "k_d " << kd << ": the unstable torus should be left";
    } else {
      EXPECT_LT(d, 1e-5) << "k_d " << kd << ": the stable torus should be regained";
    }
  }
}

TEST(TorusContinuation, AsTheTiltVanishesTheStabilityChangeIsTheMinimumDampingGain) {
  SAILCONE_RELEASE_ONLY("a torus continuation and a min-damping search");
  nlohmann::json j = fig10_torus_json();
  j["simulation"]["imperfections"]["misalign_tilt_deg"] = 0.01;
  const TorusContinuationResult r =
      continue_torus(config::SimulationDocument(j, "fig10 small tilt"), damping_down(2e-3, 1e-3, 5));
  ASSERT_EQ(r.changes.size(), 1U);
  j["simulation"]["imperfections"]["misalign_tilt_deg"] = 0.0;
  MinDampingOptions mo;
  mo.gain_from = 1e-4;
  mo.gain_to = 5e-3;
  const MinDampingResult m = minimum_damping_gain(config::SimulationDocument(j, "fig10 rotation"), mo);
  ASSERT_EQ(m.points.front().status, MinDampingStatus::located);
  EXPECT_EQ(m.points.front().loss, "neimark_sacker");
  // Two engines: the torus's QR exponents (2e-5 per orbit) against the Neimark-Sacker point's
  // location on the periodic branch; the 0.01 deg tilt moves the boundary by far less.
  EXPECT_NEAR(r.changes.front().parameter, *m.points.front().damping_gain_min,
              1e-3 * *m.points.front().damping_gain_min);
}

// Fig. 8's response folds twice in the spin set point error (2.2042 and 2.1344 with the sun 40
// deg off: periodic/cycle_fold_curve), a hysteresis loop. A small tilt (0.5 deg) makes each
// response a torus, and the folds folds of tori. Natural steps cannot pass them; the
// pseudo-arclength steps do, and trace the loop: stable, a fold, the saddle branch back, a
// second fold, stable again. Independent checks: the folds lie within the tilt's shift of the
// periodic engine's; on the near side of the first fold two tori exist near it (one stable, one
// not), on the far side Newton finds none there; and the ordinary simulator started on the
// stable torus stays on the near side and leaves on the far side.
TEST(TorusContinuation, PseudoArclengthPassesTheFoldsOfToriOfFig8sHysteresis) {
  SAILCONE_RELEASE_ONLY("about fifteen tori and the folds' location");
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["simulation"]["imperfections"]["misalign_tilt_deg"] = 0.5;
  const config::SimulationDocument doc(j, "fig8 tilted 0.5 deg");
  TorusContinuationOptions o;
  o.parameter = "simulation.imperfections.spin_setpoint_error";
  o.from = 2.13;
  o.to = 2.21;
  o.points = 3;  // natural steps of 0.04: the arclength's largest
  // The folds and the stability signs do not need the default statistics: 8000 iterates give the
  // exponents to about 1e-4 per orbit (their sign away from the folds), 50 samples an orbit the means.
  o.start.torus_options.lyapunov_iterates = 8000;
  o.start.torus_options.samples_per_orbit = 50.0;
  const TorusContinuationResult r = continue_torus(doc, o);
  EXPECT_EQ(r.stop_reason, "reached the end");
  ASSERT_TRUE(r.arclength_from.has_value());
  ASSERT_LT(*r.arclength_from, r.points.size());
  ASSERT_EQ(r.folds.size(), 2u);
  // [-] The periodic folds (tilt 0) are 2.2042 and 2.1344 to 1e-4; the 0.5 deg tilt moves them
  // by less than 2e-4 (measured 4e-5 and 1.4e-4).
  EXPECT_NEAR(r.folds[0].parameter, 2.2042, 3e-4);
  EXPECT_NEAR(r.folds[1].parameter, 2.1344, 3e-4);
  EXPECT_LT(r.folds[0].tangent_parameter, 1e-6);
  ASSERT_EQ(r.changes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(r.changes[i].at_fold) << i;
    EXPECT_EQ(r.changes[i].parameter, r.folds[i].parameter) << i;
  }
  EXPECT_TRUE(r.changes[0].loses);
  EXPECT_FALSE(r.changes[1].loses);
  // Up to the first fold, back to the second, up to the end: and the saddle branch between
  // them is unstable, every point of it.
  const std::size_t f0 = r.folds[0].after_point, f1 = r.folds[1].after_point;
  ASSERT_LT(f0, f1);
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    const double dp = r.points[i].parameter - r.points[i - 1].parameter;
    if (i == f0 + 1 || i == f1 + 1) continue;  // the fold lies between: either sign
    if (i <= f0 || i > f1 + 1) {
      EXPECT_GT(dp, 0.0) << i;
    } else {
      EXPECT_LT(dp, 0.0) << i;
    }
  }
  // The points next to a fold have their exponent within its resolution of zero.
  for (std::size_t i = f0 + 2; i + 1 < f1; ++i) EXPECT_FALSE(r.points[i].torus.stable) << i;
  EXPECT_TRUE(r.points.front().torus.stable);
  EXPECT_TRUE(r.points.back().torus.stable);

  // Near the first fold: a stable point before it and a saddle point after it.
  const TorusBranchPoint& below = r.points[f0 - 1];
  const TorusBranchPoint& saddle = r.points[f0 + 2];
  ASSERT_TRUE(below.torus.stable);
  ASSERT_FALSE(saddle.torus.stable);
  ASSERT_LT(r.folds[0].parameter - below.parameter, 0.02);
  ASSERT_LT(r.folds[0].parameter - saddle.parameter, 0.02);
  const config::SimulationFamily family = doc.family(o.parameter);
  const double near_side = r.folds[0].parameter - 2e-3, far_side = r.folds[0].parameter + 2e-3;
  const config::SimulationSpec at_near = family(near_side), at_far = family(far_side);
  const periodic::InvariantTorus t_stable =
      periodic::invariant_torus_from(at_near.plant, below.torus, r.reference_L, o.start.torus_options);
  const periodic::InvariantTorus t_saddle =
      periodic::invariant_torus_from(at_near.plant, saddle.torus, r.reference_L, o.start.torus_options);
  ASSERT_EQ(t_stable.termination, periodic::TorusTermination::converged) << t_stable.message;
  ASSERT_EQ(t_saddle.termination, periodic::TorusTermination::converged) << t_saddle.message;
  EXPECT_TRUE(t_stable.stable);
  EXPECT_FALSE(t_saddle.stable);
  EXPECT_GT(std::abs(t_saddle.pointing_error_mean - t_stable.pointing_error_mean), 1e-3);  // two tori, not one
  const periodic::InvariantTorus t_far =
      periodic::invariant_torus_from(at_far.plant, below.torus, r.reference_L, o.start.torus_options);
  // None there: Newton fails, or converges on a torus far from the fold's (the other stable one).
  if (t_far.termination != periodic::TorusTermination::newton_failed) {
    EXPECT_GT(std::abs(t_far.pointing_error_mean - below.torus.pointing_error_mean), 3.0 * constants::rad_per_deg);
  }
  // The simulator from the stable torus: it stays on the near side; on the far side the torus it
  // sat on is gone, and it goes (far from the fold's, beyond 3 deg in the distance measure).
  EXPECT_LT(distance_after(at_near, t_stable, 0.0, 60), 1e-3);
  EXPECT_GT(distance_after(at_far, t_stable, 0.0, 60), 0.05);

  // min-damping's way (stop at the first loss) stops at the first fold, on the arclength steps too.
  o.stop_at_first_loss = true;
  const TorusContinuationResult first = continue_torus(doc, o);
  EXPECT_EQ(first.stop_reason, "stopped at the first loss of stability");
  ASSERT_EQ(first.changes.size(), 1u);
  EXPECT_TRUE(first.changes[0].at_fold);
  EXPECT_NEAR(first.changes[0].parameter, r.folds[0].parameter, 1e-9);
}

}  // namespace
}  // namespace sailcone
