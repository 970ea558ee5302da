// Two-parameter continuation of Hopf points (issue 27 item 4): the Hopf curve of Fig. 7 rotated
// -6 deg in (k_d, misalignment rotation) against the boundary `min-damping` finds by separate
// one-parameter searches at fixed rotations (api/min_damping, the cross-check the issue keeps),
// and the refusals.
#include "sailcone/api/bifurcation_curve.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sailcone/api/min_damping.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "support/shipped_config.hpp"

namespace sailcone {
namespace {

BifurcationCurveOptions fig7_hopf_curve() {
  BifurcationCurveOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 6e-3;
  o.to = 1e-3;
  o.start = "III.A.2+";
  o.parameter2 = "simulation.imperfections.misalign_rotation_deg";
  o.from2 = -8.0;
  o.to2 = -2.0;
  o.max_points = 60;
  return o;
}

/// The curve's k_d at a rotation, by linear interpolation between the points that bracket it.
std::optional<double> k_d_at(const periodic::HopfCurve& c, double rotation_deg) {
  for (std::size_t i = 1; i < c.points.size(); ++i) {
    const auto& a = c.points[i - 1];
    const auto& b = c.points[i];
    if ((a.p2 - rotation_deg) * (b.p2 - rotation_deg) <= 0.0 && a.p2 != b.p2) {
      return a.p1 + (rotation_deg - a.p2) / (b.p2 - a.p2) * (b.p1 - a.p1);
    }
  }
  return std::nullopt;
}

TEST(BifurcationCurve, TheHopfCurveIsTheMinimumDampingBoundary) {
  const config::SimulationDocument doc(test::shipped_config("fig7-misaligned-minus-6deg.json"), "fig7-6");
  const BifurcationCurveResult r = continue_bifurcation_curve(doc, fig7_hopf_curve());
  EXPECT_EQ(r.curve.stop_reason, "one end: reached the parameters' box; the other: reached the parameters' box");
  ASSERT_GE(r.curve.points.size(), 10u);
  // Supercritical all along (l1 < 0, shrinking toward the conservative case at no rotation):
  // no generalized Hopf point in the box, and no other codimension-two point.
  for (const auto& p : r.curve.points) {
    ASSERT_TRUE(p.lyapunov_coefficient.has_value());
    EXPECT_LT(*p.lyapunov_coefficient, 0.0);
    EXPECT_GT(p.frequency, 0.0);
  }
  EXPECT_TRUE(r.curve.codim2.empty());
  MinDampingOptions mo;
  mo.gain_to = 1e-2;
  mo.rotations = {-6.0 * constants::rad_per_deg, -4.0 * constants::rad_per_deg, -3.0 * constants::rad_per_deg};
#ifdef SAILCONE_SANITIZED_TESTS
  mo.rotations = {-4.0 * constants::rad_per_deg};  // each search is a continuation: one is enough there
#endif
  const MinDampingResult m = minimum_damping_gain(doc, mo);
  for (const MinDampingPoint& p : m.points) {
    ASSERT_TRUE(p.damping_gain_min.has_value());
    const auto k = k_d_at(r.curve, p.misalign_rotation * constants::deg_per_rad);
    ASSERT_TRUE(k.has_value()) << p.misalign_rotation;
    // 1e-9 to 2e-7 relative when written (the curve's points are 0.24 deg apart).
    EXPECT_NEAR(*k, *p.damping_gain_min, 1e-6 * *p.damping_gain_min) << p.misalign_rotation;
  }
}

TEST(BifurcationCurve, RefusesWhatItCannotFollowNamingTheField) {
  const config::SimulationDocument doc(test::shipped_config("fig7-misaligned-minus-6deg.json"), "fig7-6");
  auto message = [&](const BifurcationCurveOptions& o) {
    try {
      (void)continue_bifurcation_curve(doc, o);
    } catch (const input_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  BifurcationCurveOptions o = fig7_hopf_curve();
  o.follow = "fold";
  EXPECT_EQ(message(o).rfind("follow: only hopf curves are traced in two parameters", 0), 0u) << message(o);
  o.follow = "cusp";
  EXPECT_EQ(message(o).rfind("follow: must be one of fold, hopf, neimark_sacker, period_doubling, branch_point", 0),
            0u);
  o = fig7_hopf_curve();
  o.parameter2 = o.parameter;
  EXPECT_EQ(message(o).rfind("parameter2: must differ", 0), 0u);
  o = fig7_hopf_curve();
  o.parameter2 = "simulation.controls.potential_gain";
  o.from2.reset();
  o.to2.reset();
  o.parameter2 = "simulation.imperfections.spin_setpoint_error";  // not set in this config
  EXPECT_EQ(message(o).rfind("parameter2: simulation.imperfections.spin_setpoint_error is not set", 0), 0u);
  o = fig7_hopf_curve();
  o.from = 6e-3;
  o.to = 5e-3;  // the target is stable over this range: no Hopf point on the way
  EXPECT_EQ(message(o).rfind("follow: no hopf point on", 0), 0u) << message(o);
}

}  // namespace
}  // namespace sailcone
