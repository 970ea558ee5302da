// Two-parameter continuation of Hopf points (issue 27 item 4): the Hopf curve of Fig. 7 rotated
// -6 deg in (k_d, misalignment rotation) against the boundary `min-damping` finds by separate
// one-parameter searches at fixed rotations (api/min_damping, the cross-check the issue keeps),
// and the refusals.
#include "sailcone/api/bifurcation_curve.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/continuation.hpp"
#include "sailcone/api/min_damping.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"
#include "support/sanitizer_scale.hpp"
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
  // The misaligned case has no symmetry and its branch no branch point.
  o.follow = "branch_point";
  EXPECT_EQ(message(o).rfind("follow: no branch_point point on", 0), 0u) << message(o);
  // The autonomous case has no Neimark-Sacker point or period doubling to follow: its responses
  // are equilibria.
  o.follow = "period_doubling";
  EXPECT_EQ(message(o).rfind("simulation.imperfections.sun_offset_deg: period_doubling curves need the forced case", 0),
            0u)
      << message(o);
  o.follow = "neimark_sacker";
  EXPECT_EQ(message(o).rfind("simulation.imperfections.sun_offset_deg: neimark_sacker curves need the forced case", 0),
            0u)
      << message(o);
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
  // K2 is checked as the config layer checks it, before any work (inside the tracers a refused
  // value would only be a failed step).
  o = fig7_hopf_curve();
  o.parameter2 = "simulation.imperfections.misalign_rotaton_deg";
  EXPECT_EQ(message(o),
            "simulation.imperfections.misalign_rotaton_deg: unknown key; did you mean "
            "'misalign_rotation_deg'?");
  o = fig7_hopf_curve();
  o.parameter2 = "simulation.imperfections.sun_offset_deg";
  o.from2 = 0.0;
  o.to2 = 200.0;
  EXPECT_EQ(message(o), "simulation.imperfections.sun_offset_deg: must be in [0, 180] [deg], got 200");
  o = fig7_hopf_curve();
  o.from = 6e-3;
  o.to = 5e-3;  // the target is stable over this range: no Hopf point on the way
  EXPECT_EQ(message(o).rfind("follow: no hopf point on", 0), 0u) << message(o);
}

}  // namespace
}  // namespace sailcone

namespace sailcone {
namespace {

TEST(BifurcationCurve, LowPotentialGainMakesTheTargetsHopfPointSubcriticalThroughABautinPoint) {
  // The target's Hopf point of Fig. 7 rotated -6 deg followed in (k_d, k_n): at the config's
  // k_n = 1e-4 it is supercritical (l1 < 0); the curve meets one generalized Hopf point, below
  // which l1 > 0 (Continuation.ASubcriticalHopfPointLetsTheSimulationLeave verifies the
  // subcritical side by simulation at k_n = 1.5e-5).
  BifurcationCurveOptions o = fig7_hopf_curve();
  o.parameter2 = "simulation.controls.potential_gain";
  o.from = 3e-2;
  o.to = 1e-5;
  o.from2 = 1e-5;
  o.to2 = 1e-3;
  o.max_points = 300;
  const config::SimulationDocument doc(test::shipped_config("fig7-misaligned-minus-6deg.json"), "fig7-6");
  const BifurcationCurveResult r = continue_bifurcation_curve(doc, o);
  ASSERT_EQ(r.curve.codim2.size(), 1u);
  const periodic::Codim2Point& gh = r.curve.codim2.front();
  EXPECT_EQ(gh.type, "generalized_hopf");
  EXPECT_GT(gh.p2, 1.5e-5);
  EXPECT_LT(gh.p2, 1e-4);
  for (const auto& p : r.curve.points) {
    ASSERT_TRUE(p.lyapunov_coefficient.has_value());
    // The sign of l1 is the side of the Bautin point (away from its immediate neighbourhood).
    if (std::abs(p.p2 - gh.p2) > 0.2 * gh.p2) {
      EXPECT_EQ(*p.lyapunov_coefficient > 0.0, p.p2 < gh.p2) << p.p2;
    }
  }
}

TEST(BifurcationCurve, TheBranchPointsOfFig7sPitchforkAreACurveInTheSymmetryPlane) {
  // Issue 27 item 4, branch-point curves: Fig. 7's potential-controlled case has a pitchfork of
  // its in-plane branch (continuing III.A.2-) at cm_offset 0.19445 m, a branch point of
  // `continue` (Continuation.AMultiplierThroughPlusOne...) because the reflection r -> -r is a
  // symmetry while the target lies in the plane n.r = 0. Followed in (cm_offset, potential
  // gain), every point is an equilibrium in that plane with a zero eigenvalue, the fold's
  // quadratic coefficient zero by the symmetry, and (checked at two points) a branch point of a
  // separate one-parameter run at its own gain.
  const config::SimulationDocument doc(test::shipped_config("fig7-potential-control.json"), "fig7");
  BifurcationCurveOptions o;
  o.parameter = "sailcraft.cm_offset";
  o.from = 0.3;
  o.to = 0.1;
  o.start = "5";
  o.parameter2 = "simulation.controls.potential_gain";
  o.follow = "branch_point";
  o.from2 = 2e-5;
  o.to2 = 5e-4;
  const BifurcationCurveResult r = continue_bifurcation_curve(doc, o);
  EXPECT_NEAR(r.start_p1, 0.1944515, 1e-6);  // --all-branches' branch point (EquilibriumDiagram: 0.19445)
  ASSERT_GE(r.curve.points.size(), 5u) << r.curve.stop_reason;
  for (const periodic::Codim2Point& c : r.curve.codim2) EXPECT_NE(c.type, "cusp") << c.p1 << " " << c.p2;
  for (const auto& p : r.curve.points) {
    // In the symmetry plane to the conditioning of a pitchfork: the equilibrium equations are
    // flat to second order in the symmetry-breaking direction, so Newton's residual of ~1e-11
    // leaves the point there to a few 1e-6 rad (measured: 5e-6 at most), and a with it.
    EXPECT_LT(std::abs(p.n_L.x()), 1e-5) << "n.r = 0 at " << p.p1 << " " << p.p2;
    ASSERT_TRUE(p.fold_coefficient.has_value());
    EXPECT_LT(std::abs(*p.fold_coefficient), 5e-5) << p.p1 << " " << p.p2;
    const double nearest = std::min_element(p.eigenvalues.begin(), p.eigenvalues.end(), [](auto a, auto b) {
                             return std::abs(a) < std::abs(b);
                           })->real();
    EXPECT_LT(std::abs(nearest), 1e-8) << p.p1 << " " << p.p2;
  }
  SAILCONE_RELEASE_ONLY("two more one-parameter continuations");
  for (const std::size_t i : {r.curve.points.size() / 4, 3 * r.curve.points.size() / 4}) {
    const auto& p = r.curve.points[i];
    ContinuationOptions co;
    co.parameter = o.parameter;
    co.from = 0.3;
    co.to = 0.1;
    co.start = "5";
    const ContinuationResult one = continue_response(doc.with(o.parameter2, p.p2), co);
    const auto bp = std::find_if(one.bifurcations.begin(), one.bifurcations.end(),
                                 [](const Bifurcation& b) { return b.type == "branch_point"; });
    ASSERT_NE(bp, one.bifurcations.end()) << p.p2;
    EXPECT_NEAR(bp->parameter, p.p1, 1e-6 * p.p1) << p.p2;
  }
}

/// The shipped fold (analysis/fold-target-off-plane.json): the `follow` point the one-parameter
/// run in cm_offset from `from` to `to` [m] finds on response `start` (empty: the one the
/// simulation settles on), followed in (cm_offset, parameter2) over [from2, to2].
BifurcationCurveOptions shipped_fold_curve(double from, double to, const std::string& start,
                                           const std::string& parameter2, const std::string& follow, double from2,
                                           double to2) {
  BifurcationCurveOptions o;
  o.parameter = "sailcraft.cm_offset";
  o.from = from;
  o.to = to;
  o.start = start;
  o.parameter2 = parameter2;
  o.follow = follow;
  o.from2 = from2;
  o.to2 = to2;
  return o;
}

/// That fold followed in (cm_offset, target phi) over phi in [from2, to2] [rad].
BifurcationCurveOptions shipped_fold_in_cm_and_target_phi(double from2, double to2) {
  return shipped_fold_curve(0.22, 0.18, "", "simulation.controls.target.phi", "fold", from2, to2);
}

/// From the stable equilibrium at 0.6 m (response 8 of `periodic` there), in (cm_offset,
/// misalignment rotation) over the whole circle.
BifurcationCurveOptions shipped_fold_in_cm_and_rotation(const std::string& follow) {
  BifurcationCurveOptions o =
      shipped_fold_curve(0.6, 0.1, "8", "simulation.imperfections.misalign_rotation_deg", follow, -179.0, 179.0);
  o.max_points = 2000;
  return o;
}

TEST(BifurcationCurve, TheFoldCurveEndsItsFoldsInACuspAtTheSymmetricTarget) {
  // Issue 27 item 4, fold curves: the shipped fold (analysis/fold-target-off-plane.json, target
  // at phi = 3.0) followed in (cm_offset, target phi). At phi = pi the reflection r -> -r is a
  // symmetry and the fold is a pitchfork, where the fold's quadratic coefficient vanishes: the
  // cusp, at phi = pi by symmetry and at the branch point of Fig. 7's case (phi = pi), which the
  // equilibrium-branch engine finds (EquilibriumDiagram tests: 0.19445 m). The curve is the
  // mirror image of itself about phi = pi.
  const config::SimulationDocument doc(test::shipped_config("fold-target-off-plane.json"), "fold");
  const BifurcationCurveOptions o = shipped_fold_in_cm_and_target_phi(2.9, 3.4);
  const BifurcationCurveResult r = continue_bifurcation_curve(doc, o);
  EXPECT_NEAR(r.start_p1, 0.21367, 1e-5);  // the one-parameter run's fold (EquilibriumDiagram: 0.21367)
  ASSERT_EQ(r.curve.codim2.size(), 1u);
  const periodic::Codim2Point& cusp = r.curve.codim2.front();
  EXPECT_EQ(cusp.type, "cusp");
  // Located on the curve, not interpolated between its points ~0.01 apart (which put it 1.2e-5
  // from pi): at pi to 1e-8, and at --all-branches' branch point of Fig. 7's case (an
  // independent engine, 0.1944515 to 1e-6 in the test of the branch-point curve above).
  EXPECT_NEAR(cusp.p2, constants::pi, 1e-8);
  EXPECT_NEAR(cusp.p1, 0.1944515, 2e-6);
  for (const auto& p : r.curve.points) {
    EXPECT_EQ(p.frequency, 0.0);
    ASSERT_TRUE(p.fold_coefficient.has_value());
    // A real eigenvalue on the axis: the fold.
    const double nearest = std::min_element(p.eigenvalues.begin(), p.eigenvalues.end(), [](auto a, auto b) {
                             return std::abs(a) < std::abs(b);
                           })->real();
    EXPECT_LT(std::abs(nearest), 1e-8) << p.p1 << " " << p.p2;
  }
  // Mirror symmetry: the two ends on the box's cm = 0.22 side are at phi and 2 pi - phi.
  EXPECT_NEAR(r.curve.points.front().p2 + r.curve.points.back().p2, 2.0 * constants::pi, 1e-4);
  // A point of the curve is a fold of the one-parameter run at its own phi.
  const auto mid = std::find_if(r.curve.points.begin(), r.curve.points.end(),
                                [](const auto& p) { return p.p2 > 3.03 && p.p2 < 3.1; });
  ASSERT_NE(mid, r.curve.points.end());
  ContinuationOptions co;
  co.parameter = "sailcraft.cm_offset";
  co.from = 0.22;
  co.to = 0.18;
  const ContinuationResult one = continue_response(doc.with("simulation.controls.target.phi", mid->p2), co);
  const auto fold = std::find_if(one.bifurcations.begin(), one.bifurcations.end(),
                                 [](const Bifurcation& b) { return b.type == "fold"; });
  ASSERT_NE(fold, one.bifurcations.end());
  EXPECT_NEAR(fold->parameter, mid->p1, 1e-6);
}

TEST(BifurcationCurve, TheShippedFoldInCmOffsetAndRotationMeetsAZeroHopfAndABogdanovTakensPoint) {
  // Issue 27 item 4, on a fold curve of equilibria: the shipped fold followed in (cm_offset,
  // misalignment rotation) from the stable equilibrium at 0.6 m (response 8 of `periodic` there).
  // Toward positive rotations the complex pair's real part changes sign on the curve (zero-Hopf);
  // toward negative ones a second real eigenvalue goes through zero where it meets the fold's
  // (Bogdanov-Takens). The minimally augmented fold function stays smooth there (the real
  // eigenvalue nearest zero, the augmenting function before it, did not, and the curve ended
  // 0.48 deg short), so the curve goes on to the box and the point is located on it. The
  // references are independent one-parameter runs in cm_offset at fixed rotations (multiple
  // shooting of the branch, its folds and Hopf points located on the way).
  SAILCONE_RELEASE_ONLY("eight continuations; hopf_curve's fold tracer runs under the sanitizers in the tests above");
  const nlohmann::json j = test::shipped_config("fold-target-off-plane.json");
  const config::SimulationDocument doc(j, "fold");
  const BifurcationCurveOptions o = shipped_fold_in_cm_and_rotation("fold");
  const BifurcationCurveResult r = continue_bifurcation_curve(doc, o);
  const auto find = [&](const std::string& type) {
    return std::find_if(r.curve.codim2.begin(), r.curve.codim2.end(), [&](const auto& c) { return c.type == type; });
  };
  const auto zh = find("zero_hopf"), bt = find("bogdanov_takens");
  ASSERT_NE(zh, r.curve.codim2.end());
  ASSERT_NE(bt, r.curve.codim2.end());
  EXPECT_EQ(r.curve.stop_reason, "one end: reached the parameters' box; the other: reached the parameters' box");
  // The one-parameter run's folds and Hopf points at a fixed rotation [deg].
  struct Found {
    std::optional<Bifurcation> fold, hopf;
  };
  const auto at_rotation = [&](double rotation) {
    ContinuationOptions co;
    co.parameter = o.parameter;
    co.from = o.from;
    co.to = o.to;
    co.start = o.start;
    const ContinuationResult one = continue_response(doc.with(o.parameter2, rotation), co);
    Found f;
    for (const Bifurcation& b : one.bifurcations) {
      if (b.type == "fold" && !f.fold) f.fold = b;
      if (b.type == "hopf" && !f.hopf) f.hopf = b;
    }
    return f;
  };
  const auto moduli = [](const Bifurcation& b) {
    std::vector<double> m;
    for (const auto& mu : b.multipliers) m.push_back(std::abs(mu));
    return m;
  };
  // Zero-Hopf near 26.25 deg: the fold's complex pair inside the unit circle at 25 deg, outside
  // at 27.5 deg.
  EXPECT_GT(zh->p2, 25.0);
  EXPECT_LT(zh->p2, 27.5);
  const Found z25 = at_rotation(25.0), z27 = at_rotation(27.5);
  ASSERT_TRUE(z25.fold && z27.fold);
  const auto pair_modulus = [](const Bifurcation& b) {
    for (const auto& mu : b.multipliers) {
      if (std::abs(mu.imag()) > 1e-6) return std::abs(mu);
    }
    return std::nan("");
  };
  EXPECT_LT(pair_modulus(*z25.fold), 1.0);
  EXPECT_GT(pair_modulus(*z27.fold), 1.0);
  // Bogdanov-Takens beyond -35.5 deg: there and at -34 deg each run finds a fold (a multiplier
  // at +1 and a second real one below it) and then a Hopf point, nearer the fold the nearer the
  // point; at -38 deg the fold's second real multiplier has passed +1 (its eigenvalue through
  // zero): the point lies between.
  EXPECT_LT(bt->p2, -35.5);
  EXPECT_GT(bt->p2, -38.0);
  const Found b34 = at_rotation(-34.0), b35 = at_rotation(-35.5), b38 = at_rotation(-38.0);
  ASSERT_TRUE(b34.fold && b34.hopf && b35.fold && b35.hopf && b38.fold);
  const double gap34 = std::abs(b34.hopf->parameter - b34.fold->parameter);
  const double gap35 = std::abs(b35.hopf->parameter - b35.fold->parameter);
  EXPECT_LT(gap35, gap34 / 3.0);
  const auto second_real = [&](const Bifurcation& b) {
    std::vector<double> m = moduli(b);
    std::sort(m.begin(), m.end(), [](double x, double y) { return std::abs(x - 1.0) < std::abs(y - 1.0); });
    return m.at(1);
  };
  EXPECT_LT(second_real(*b34.fold), second_real(*b35.fold));
  EXPECT_LT(second_real(*b35.fold), 1.0);
  EXPECT_GT(second_real(*b38.fold), 1.0);
  // Located, not stepped over: the second real multiplier is below +1 at 0.2 deg on one side of
  // it and above on the other (0.993 and 1.007 expected from the 0.932 at 1 deg).
  const Found near_a = at_rotation(bt->p2 + 0.2), near_b = at_rotation(bt->p2 - 0.2);
  ASSERT_TRUE(near_a.fold && near_b.fold);
  EXPECT_LT(second_real(*near_a.fold), 1.0);
  EXPECT_GT(second_real(*near_b.fold), 1.0);
  // And the curve passes through the one-parameter folds at -34 and -35.5 deg: its cm offset
  // there by quadratic interpolation in the rotation through the bracketing points and the next
  // (the curve takes steps of up to 5 deg here, where a chord is 1e-4 m off).
  for (const auto* f : {&b34, &b35}) {
    const double rot = f == &b34 ? -34.0 : -35.5;
    const auto& pts = r.curve.points;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      if ((pts[i - 1].p2 - rot) * (pts[i].p2 - rot) > 0.0) continue;
      const std::size_t k = i + 1 < pts.size() ? i - 1 : i - 2;
      const auto& a = pts[k];
      const auto& b = pts[k + 1];
      const auto& c = pts[k + 2];
      const double cm = a.p1 * (rot - b.p2) * (rot - c.p2) / ((a.p2 - b.p2) * (a.p2 - c.p2)) +
                        b.p1 * (rot - a.p2) * (rot - c.p2) / ((b.p2 - a.p2) * (b.p2 - c.p2)) +
                        c.p1 * (rot - a.p2) * (rot - b.p2) / ((c.p2 - a.p2) * (c.p2 - b.p2));
      EXPECT_NEAR(cm, f->fold->parameter, 1e-4) << rot;
      break;
    }
  }
}

TEST(BifurcationCurve, TheHopfCurveFromTheSameBranchEndsInTheBogdanovTakensPointOnTheFoldCurve) {
  // The Hopf point a one-parameter run in cm_offset finds at -34 deg, followed in (cm_offset,
  // rotation): its frequency goes to zero where it meets the fold curve of the test above (a
  // Bogdanov-Takens point: the two meet tangentially), and its first Lyapunov coefficient grows
  // like a power of 1/omega on the way; the sign it takes below 0.05 omega_o (there it flipped
  // at 0.03) is no generalized Hopf point.
  SAILCONE_RELEASE_ONLY("two curves; hopf_curve's tracer runs under the sanitizers in the tests above");
  nlohmann::json j = test::shipped_config("fold-target-off-plane.json");
  const BifurcationCurveResult fold =
      continue_bifurcation_curve(config::SimulationDocument(j, "fold"), shipped_fold_in_cm_and_rotation("fold"));
  j["simulation"]["imperfections"] = {{"misalign_rotation_deg", -34.0}};
  const BifurcationCurveResult hopf =
      continue_bifurcation_curve(config::SimulationDocument(j, "hopf"), shipped_fold_in_cm_and_rotation("hopf"));
  EXPECT_NEAR(hopf.start_p1, 0.30886, 1e-5);  // the one-parameter run's Hopf point at -34 deg
  const auto bt = std::find_if(hopf.curve.codim2.begin(), hopf.curve.codim2.end(),
                               [](const auto& c) { return c.type == "bogdanov_takens"; });
  ASSERT_NE(bt, hopf.curve.codim2.end()) << hopf.curve.stop_reason;
  for (const auto& c : hopf.curve.codim2) EXPECT_NE(c.type, "generalized_hopf") << c.p1 << " " << c.p2;
  const auto& end = bt->point == 0 ? hopf.curve.points.front() : hopf.curve.points.back();
  double pair = 1e9;  // the critical pair's frequency over omega_o: the eigenvalues' unit
  for (const auto& l : end.eigenvalues) {
    if (l.imag() > 0.0 && std::abs(l.real()) < 1e-6) pair = std::min(pair, l.imag());
  }
  EXPECT_LT(pair, 0.01);
  // The fold curve's Bogdanov-Takens point, located on it by its own test function (the product
  // of the eigenvalues other than the fold's), is where the Hopf curve ends: the Hopf curve stops
  // short of it, its pair's frequency gone to 0.0036 omega_o, so within 0.01 deg and 1e-4 m
  // (the Hopf curve's slope there is about 0.005 m/deg).
  const auto fbt = std::find_if(fold.curve.codim2.begin(), fold.curve.codim2.end(),
                                [](const auto& c) { return c.type == "bogdanov_takens"; });
  ASSERT_NE(fbt, fold.curve.codim2.end());
  EXPECT_NEAR(bt->p2, fbt->p2, 0.01);
  EXPECT_NEAR(bt->p1, fbt->p1, 1e-4);
  EXPECT_GT(bt->p2, fbt->p2);  // the Hopf curve's end is short of the point
  EXPECT_GT(bt->p2, -38.0);    // the one-parameter runs of the test above bracket it
}

TEST(BifurcationCurve, AFoldCurveOfResponsesGoesOnWhereItsNodesChartsChangeTheirBasis) {
  // The same fold with the sun 5 deg off the normal: a fold of periodic responses, followed in
  // (cm_offset, target phi) by the minimally augmented shooting system (periodic/cycle_fold_curve).
  // On the way the nodes' n pass where two of their components are equal in size, and their
  // charts change basis; the tracer read its last tangent and bordering vectors in the old basis
  // there, saw the tangent turn by the same angle at every step size, and stopped ("the corrector
  // failed at the smallest step") near (0.2158, 3.26). Now it reaches the box at both ends.
  SAILCONE_RELEASE_ONLY(
      "a fold curve of about seventy points; the carried charts run under the sanitizers in "
      "PeriodicOrbit.ChartCoordinatesInvertDisplacementsAndAreCarriedAcrossABasisJump and "
      "Continuation.ABranchGoesOnWhereItsChartTurnsAndTurnsBackAtTheDragKinkInANonsmoothFold");
  nlohmann::json j = test::shipped_config("fold-target-off-plane.json");
  j["simulation"]["imperfections"] = {{"sun_offset_deg", 5.0}};
  const config::SimulationDocument doc(j, "forced fold");
  BifurcationCurveOptions o = shipped_fold_in_cm_and_target_phi(2.0, 4.0);
  o.max_points = 300;
  const BifurcationCurveResult r = continue_bifurcation_curve(doc, o);
  ASSERT_TRUE(r.forced);
  const auto& pts = r.cycle_fold_curve.points;
  EXPECT_EQ(r.cycle_fold_curve.stop_reason,
            "one end: reached the parameters' box; the other: reached the parameters' box");
  std::size_t changed = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (!periodic::same_chart_axes(pts[i - 1].nodes, pts[i].nodes)) changed = changed ? changed : i;
  }
  ASSERT_GT(changed, 0u);
  ASSERT_LT(changed + 1, pts.size());
  // A point past the change is a fold of an independent one-parameter run at its own phi, and
  // every point has its multiplier at +1.
  const auto& past = pts[changed + 1];
  ContinuationOptions co;
  co.parameter = "sailcraft.cm_offset";
  co.from = 0.22;
  co.to = 0.18;
  const ContinuationResult one = continue_response(doc.with("simulation.controls.target.phi", past.p2), co);
  double nearest = 1e9;
  for (const Bifurcation& b : one.bifurcations) {
    if (b.type == "fold") nearest = std::min(nearest, std::abs(b.parameter - past.p1));
  }
  EXPECT_LT(nearest, 1e-6) << past.p1 << " " << past.p2;
  for (const auto& p : pts) {
    double at_one = 1e9;
    for (const auto& m : p.multipliers) at_one = std::min(at_one, std::abs(m - 1.0));
    EXPECT_LT(at_one, 1e-6) << p.p1 << " " << p.p2;
  }
}

}  // namespace
}  // namespace sailcone

namespace sailcone {
namespace {

TEST(BifurcationCurve, TheNeimarkSackerCurveIsTheForcedCasesMinimumDampingBoundary) {
  SAILCONE_RELEASE_ONLY(
      "the Neimark-Sacker tracer in NeimarkSackerCurve.EveryPointSolvedAgainHasItsPairOnTheCircleAndTheVerdictChangesAcross"
      "It");
  // Fig. 10's case with the rotation alone (analysis/fig10-rotation-only.json; the sun 40 deg
  // off the normal: a forced case): the
  // target's response is lost through a Neimark-Sacker point as k_d falls (4.68e-3 at -6 deg,
  // MinDamping.Fig10sGainIs...). Followed in (k_d, rotation), the curve is the boundary
  // min-damping finds by separate one-parameter searches at fixed rotations: the cross-check.
  const config::SimulationDocument doc(test::shipped_config("fig10-rotation-only.json"), "fig10 rotation");
  BifurcationCurveOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 1e-2;
  o.to = 1e-3;
  o.parameter2 = "simulation.imperfections.misalign_rotation_deg";
  o.from2 = -9.0;
  o.to2 = -3.0;
  o.follow = "neimark_sacker";
  o.max_points = 60;
  const BifurcationCurveResult r = continue_bifurcation_curve(doc, o);
  EXPECT_TRUE(r.curve.points.empty());
  const periodic::NeimarkSackerCurve& c = r.neimark_sacker_curve;
  ASSERT_GE(c.points.size(), 10u) << c.stop_reason;
  for (const auto& p : c.points) {
    EXPECT_NEAR(std::abs(p.critical), 1.0, 1e-9);
    ASSERT_TRUE(p.coefficient.has_value());
  }
  MinDampingOptions mo;
  mo.gain_to = 1e-2;
  mo.gain_from = 1e-3;
  mo.rotations = {-8.0 * constants::rad_per_deg, -6.0 * constants::rad_per_deg, -4.0 * constants::rad_per_deg};
  const MinDampingResult m = minimum_damping_gain(doc, mo);
  for (const MinDampingPoint& p : m.points) {
    ASSERT_TRUE(p.damping_gain_min.has_value());
    EXPECT_EQ(p.loss, "neimark_sacker");
    std::optional<double> k;
    for (std::size_t i = 1; i < c.points.size() && !k; ++i) {
      const auto& a = c.points[i - 1];
      const auto& b = c.points[i];
      const double rot = p.misalign_rotation * constants::deg_per_rad;
      if ((a.p2 - rot) * (b.p2 - rot) <= 0.0 && a.p2 != b.p2) k = a.p1 + (rot - a.p2) / (b.p2 - a.p2) * (b.p1 - a.p1);
    }
    ASSERT_TRUE(k.has_value()) << p.misalign_rotation;
    EXPECT_NEAR(*k, *p.damping_gain_min, 1e-4 * *p.damping_gain_min) << p.misalign_rotation;
  }
}

}  // namespace
}  // namespace sailcone

namespace sailcone {
namespace {

/// The shipped fold's case with the cm offset set [m].
config::SimulationDocument fold_case_at_cm(double cm) {
  nlohmann::json j = test::shipped_config("fold-target-off-plane.json");
  j["sailcraft"]["cm_offset"] = cm;
  return config::SimulationDocument(j, "fold target off plane");
}

/// The nonsmooth fold at -29.95 deg in the misalignment rotation (Continuation tests) followed in
/// (rotation, cm offset).
BifurcationCurveOptions nonsmooth_fold_in_rotation_and_cm(const std::string& follow) {
  BifurcationCurveOptions o;
  o.parameter = "simulation.imperfections.misalign_rotation_deg";
  o.from = 0.0;
  o.to = -40.0;
  o.parameter2 = "sailcraft.cm_offset";
  o.from2 = 0.1;
  o.to2 = 0.6;
  o.follow = follow;
  return o;
}

/// The rotation [deg] on a nonsmooth-fold curve at a cm offset [m], by linear interpolation.
double rotation_on(const periodic::HopfCurve& c, double cm) {
  for (std::size_t i = 1; i < c.points.size(); ++i) {
    const auto& a = c.points[i - 1];
    const auto& b = c.points[i];
    if ((a.p2 - cm) * (b.p2 - cm) <= 0.0 && a.p2 != b.p2) return a.p1 + (cm - a.p2) / (b.p2 - a.p2) * (b.p1 - a.p1);
  }
  return std::nan("");
}

TEST(BifurcationCurve, TheNonsmoothFoldIsACurveOfBoundaryEquilibriaThatBecomesABorderCrossing) {
  // Issue 27 items 2 and 4 (the kinks as piecewise-smooth events, in two parameters): the shipped
  // fold's case turns back at the drag kink n.v = 0 near -29.95 deg of rotation (a nonsmooth fold:
  // the equilibria of the two sides meet on the kink). Followed in (rotation, cm offset) it is a
  // curve of boundary equilibria. Feigin's condition on the one-sided Jacobians names each point:
  // a nonsmooth fold above cm = 0.1544 m, a border crossing below (det J- changes sign there: a
  // boundary fold).
  const BifurcationCurveResult r =
      continue_bifurcation_curve(fold_case_at_cm(0.22), nonsmooth_fold_in_rotation_and_cm("nonsmooth_fold"));
  EXPECT_EQ(r.curve.stop_reason, "one end: reached the parameters' box; the other: reached the parameters' box");
  ASSERT_GE(r.curve.points.size(), 10u);
  ASSERT_EQ(r.curve.codim2.size(), 1u);
  const periodic::Codim2Point& bf = r.curve.codim2.front();
  EXPECT_EQ(bf.type, "boundary_fold");
  EXPECT_NEAR(bf.p2, 0.15439, 1e-4);
  for (const auto& p : r.curve.points) {
    EXPECT_NEAR(p.n_L.y(), 0.0, 1e-9);  // on the kink n.v = n_y = 0
    EXPECT_EQ(p.border, p.p2 > bf.p2 ? "nonsmooth_fold" : "border_crossing") << p.p2;
    ASSERT_EQ(p.eigenvalues.size(), 4u);
    ASSERT_EQ(p.eigenvalues_negative_side.size(), 4u);
  }
}

TEST(BifurcationCurve, TheNonsmoothFoldCurveAgreesWithNewtonAtFixedParametersAndMeetsTheSmoothFoldCurve) {
  // The curve of the test above, checked by independent computations:
  //  * at cm 0.17 m (a nonsmooth fold), multiple-shooting Newton at fixed parameters from the
  //    one-parameter branch's points on each side of the kink finds an equilibrium on each side
  //    0.01 deg short of the curve, and neither 0.01 deg past it;
  //  * at cm 0.12 m (a border crossing), the one-parameter branch crosses the kink without
  //    turning there, at the curve's rotation;
  //  * the smooth fold curve from the one-parameter run's fold at cm 0.14 m (the side n_y < 0,
  //    reached after the crossing) ends where its equilibrium reaches the kink: at the boundary
  //    fold of this curve, to 1e-5 in both parameters (two tracers, two augmenting functions).
  SAILCONE_RELEASE_ONLY("three continuations and a second curve; the nonsmooth-fold tracer runs in the test above");
  const BifurcationCurveResult r =
      continue_bifurcation_curve(fold_case_at_cm(0.22), nonsmooth_fold_in_rotation_and_cm("nonsmooth_fold"));
  ASSERT_EQ(r.curve.codim2.size(), 1u);
  const periodic::Codim2Point& bf = r.curve.codim2.front();
  const std::string key = "simulation.imperfections.misalign_rotation_deg";
  ContinuationOptions co;
  co.parameter = key;
  co.from = 0.0;
  co.to = -40.0;
  // A nonsmooth fold at 0.17 m.
  {
    const double cm = 0.17, rho = rotation_on(r.curve, cm);
    const config::SimulationDocument doc = fold_case_at_cm(cm);
    const ContinuationResult one = continue_response(doc, co);
    const auto nf = std::find_if(one.bifurcations.begin(), one.bifurcations.end(),
                                 [](const Bifurcation& b) { return b.type == "nonsmooth_fold"; });
    ASSERT_NE(nf, one.bifurcations.end());
    EXPECT_NEAR(nf->parameter, rho, 2e-3);  // the one-parameter run locates its turn to about 1e-3 deg
    const auto& near_side = one.points[nf->point - 1].orbit.nodes;
    const auto& far_side = one.points[nf->point].orbit.nodes;
    const auto solve_at = [&](double rotation, const std::vector<periodic::ReducedState>& seed) {
      return periodic::refine_periodic_orbit(periodic::ForcedSystem(doc.with(key, rotation).spec().plant), seed);
    };
    const periodic::PeriodicOrbit a = solve_at(rho + 0.01, near_side), b = solve_at(rho + 0.01, far_side);
    ASSERT_TRUE(a.converged() && b.converged());
    EXPECT_LT(a.nodes.front().n_L.y() * b.nodes.front().n_L.y(), 0.0);  // one on each side of the kink
    EXPECT_LT((a.nodes.front().n_L - b.nodes.front().n_L).norm(), 0.02);
    for (const auto* seed : {&near_side, &far_side}) {
      const periodic::PeriodicOrbit gone = solve_at(rho - 0.01, *seed);
      EXPECT_TRUE(!gone.converged() || (gone.nodes.front().n_L - a.nodes.front().n_L).norm() > 0.05);
    }
  }
  // A border crossing at 0.12 m: the branch (after its smooth fold at -34.67 deg, on its way
  // back) changes the sign of n_y between two points whose rotations bracket the curve's, and
  // goes on in the same direction: no turn there.
  {
    const double cm = 0.12, rho = rotation_on(r.curve, cm);
    const ContinuationResult one = continue_response(fold_case_at_cm(cm), co);
    bool crossed = false;
    for (std::size_t i = 1; i < one.points.size() && !crossed; ++i) {
      const double y0 = one.points[i - 1].orbit.nodes.front().n_L.y(), y1 = one.points[i].orbit.nodes.front().n_L.y();
      if (y0 * y1 >= 0.0) continue;
      crossed = true;
      EXPECT_GE(rho, std::min(one.points[i - 1].parameter, one.points[i].parameter));
      EXPECT_LE(rho, std::max(one.points[i - 1].parameter, one.points[i].parameter));
      ASSERT_GE(i, 2u);
      ASSERT_LT(i + 1, one.points.size());
      const double step = one.points[i].parameter - one.points[i - 1].parameter;
      EXPECT_GT(step * (one.points[i - 1].parameter - one.points[i - 2].parameter), 0.0);
      EXPECT_GT(step * (one.points[i + 1].parameter - one.points[i].parameter), 0.0);
    }
    EXPECT_TRUE(crossed);
    for (const Bifurcation& b : one.bifurcations) {
      if (b.type == "nonsmooth_fold") {
        EXPECT_GT(std::abs(b.parameter - rho), 0.5) << b.parameter;
      }
    }
  }
  // The smooth fold curve ends on the kink, at the boundary fold.
  const BifurcationCurveResult fold =
      continue_bifurcation_curve(fold_case_at_cm(0.14), nonsmooth_fold_in_rotation_and_cm("fold"));
  EXPECT_NEAR(fold.start_p1, -31.0152, 1e-3);
  const auto end = std::find_if(fold.curve.codim2.begin(), fold.curve.codim2.end(),
                                [](const auto& c) { return c.type == "boundary_fold"; });
  ASSERT_NE(end, fold.curve.codim2.end()) << fold.curve.stop_reason;
  EXPECT_NE(fold.curve.stop_reason.find("reaches the kink n.v = 0"), std::string::npos) << fold.curve.stop_reason;
  EXPECT_NEAR(end->p1, bf.p1, 1e-5);
  EXPECT_NEAR(end->p2, bf.p2, 1e-5);
}

TEST(BifurcationCurve, NonsmoothFoldCurvesNeedTheAutonomousCase) {
  nlohmann::json j = test::shipped_config("fold-target-off-plane.json");
  j["simulation"]["imperfections"]["sun_offset_deg"] = 5.0;
  BifurcationCurveOptions o = nonsmooth_fold_in_rotation_and_cm("nonsmooth_fold");
  o.to = -1.0;
  try {
    (void)continue_bifurcation_curve(config::SimulationDocument(j, "sun off"), o);
    FAIL() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nonsmooth-fold curves of equilibria (the sun on the normal)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sailcone
