// The Neimark-Sacker curve engine on its own (periodic/neimark_sacker_curve), driven by a plant
// setter with no config behind it (the rotation in radians): Fig. 10's forced case with the
// rotation alone (analysis/fig10-rotation-only.json; the tilt makes the response
// quasi-periodic), where the target's response is
// lost through a Neimark-Sacker point as k_d falls (MinDamping.Fig10sGainIs...). Every curve
// point, solved again on its own, has a pair on the unit circle, and the verdict changes across
// the curve; the start and the options are refused where they are not a Neimark-Sacker point.
#include "sailcone/periodic/neimark_sacker_curve.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/continuation.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "support/sanitizer_scale.hpp"
#include "support/shipped_config.hpp"

namespace sailcone::periodic {
namespace {

struct Fig10Start {
  sim::Plant plant;
  double k_d;                       ///< [N m s/rad] the located point
  std::vector<ReducedState> nodes;  ///< a response just before it
};

/// The one-parameter run in k_d at -6 deg: the Neimark-Sacker point and a response near it.
const Fig10Start& fig10_start() {
  static const Fig10Start s = [] {
    const nlohmann::json j = test::shipped_config("fig10-rotation-only.json");
    ContinuationOptions o;
    o.parameter = "simulation.controls.damping_gain";
    o.from = 6e-3;
    o.to = 1e-3;
    o.start_at_target = true;
    o.stop_at_first_bifurcation = true;
    const ContinuationResult r = continue_response(config::SimulationDocument(j, "fig10 rotation"), o);
    EXPECT_FALSE(r.autonomous);
    EXPECT_EQ(r.bifurcations.size(), 1u);
    EXPECT_EQ(r.bifurcations.front().type, "neimark_sacker");
    const std::size_t k = r.bifurcations.front().point - 1;
    return Fig10Start{config::parse_simulation(j, "fig10 rotation").plant, r.bifurcations.front().parameter,
                      r.points[k].orbit.nodes};
  }();
  return s;
}

/// (k_d [N m s/rad], rotation [rad]) set on the plant directly.
ForcedPlantAt2 setter(const sim::Plant& base) {
  return [base](double k_d, double rotation) {
    if (!(k_d > 0.0)) throw std::invalid_argument("k_d must be > 0");
    sim::Plant p = base;
    p.controls.damping_gain = k_d;
    p.imperfections.misalign_rotation = rotation;
    return p;
  };
}

NeimarkSackerCurveOptions box() {
  NeimarkSackerCurveOptions o;
  o.p1_min = 1e-3;
  o.p1_max = 1e-2;
  o.p2_min = -8.0 * constants::rad_per_deg;
  o.p2_max = -4.0 * constants::rad_per_deg;
  o.max_points = 40;
  o.coefficient = false;  // criticality along the curve: BifurcationCurve.* through the façade
  return o;
}

TEST(NeimarkSackerCurve, EveryPointSolvedAgainHasItsPairOnTheCircleAndTheVerdictChangesAcrossIt) {
  const Fig10Start& s = fig10_start();
  const ForcedPlantAt2 plant_at = setter(s.plant);
  NeimarkSackerCurveOptions o = box();
  // Under the sanitizers a short piece of it (each point is several shooting solves).
  if (test::statistical_scale != 1) {
    o.p2_min = -6.4 * constants::rad_per_deg;
    o.p2_max = -5.6 * constants::rad_per_deg;
  }
  const NeimarkSackerCurve c =
      continue_neimark_sacker_curve(plant_at, s.nodes, s.k_d, -6.0 * constants::rad_per_deg, o);
  EXPECT_EQ(c.stop_reason, "one end: reached the parameters' box; the other: reached the parameters' box");
  ASSERT_GE(c.points.size(), test::statistical_scale == 1 ? 5u : 2u);
  // Both ends on the box's rotation sides (the boundary is a graph k_d(rotation) here).
  const double lo = std::min(c.points.front().p2, c.points.back().p2);
  const double hi = std::max(c.points.front().p2, c.points.back().p2);
  EXPECT_NEAR(lo, o.p2_min, 1e-12);
  EXPECT_NEAR(hi, o.p2_max, 1e-12);
  const std::size_t stride = test::statistical_scale == 1 ? 1 : 4;
  for (std::size_t i = 0; i < c.points.size(); i += stride) {
    const NeimarkSackerCurvePoint& p = c.points[i];
    EXPECT_NEAR(std::abs(p.critical), 1.0, 1e-9) << i;
    EXPECT_GT(p.theta, 0.0);
    EXPECT_LT(p.theta, constants::pi);
    // Solved again from the curve's own nodes: the pair is on the circle (to the shooting's
    // accuracy), and 3 % of k_d either side it is inside (stable) above, outside below.
    const ForcedSystem sys(plant_at(p.p1, p.p2));
    const PeriodicOrbit on = refine_periodic_orbit(sys, p.nodes);
    ASSERT_TRUE(on.converged()) << i;
    double nearest = 1e9;
    for (const auto& m : on.multipliers) nearest = std::min(nearest, std::abs(std::abs(m) - 1.0));
    EXPECT_LT(nearest, 1e-7) << i;
    const PeriodicOrbit above = refine_periodic_orbit(ForcedSystem(plant_at(1.03 * p.p1, p.p2)), p.nodes);
    const PeriodicOrbit below = refine_periodic_orbit(ForcedSystem(plant_at(0.97 * p.p1, p.p2)), p.nodes);
    ASSERT_TRUE(above.converged() && below.converged()) << i;
    EXPECT_LT(above.max_multiplier_modulus, 1.0) << i;
    EXPECT_GT(below.max_multiplier_modulus, 1.0) << i;
  }
  // Consecutive points no farther apart than the longest step (0.05 of each side, scaled).
  for (std::size_t i = 1; i < c.points.size(); ++i) {
    const double d1 = (c.points[i].p1 - c.points[i - 1].p1) / (1e-2 - 1e-3);
    const double d2 = (c.points[i].p2 - c.points[i - 1].p2) / (o.p2_max - o.p2_min);
    EXPECT_LE(std::hypot(d1, d2), 0.05 * 1.05) << i;
  }
}

TEST(NeimarkSackerCurve, TheStrongResonancesAreWhereThePairIsAQuarterAThirdAndAHalfOfATurnRound) {
  // Farther along (larger rotations need larger k_d), the critical pair turns round the circle:
  // the curve passes the strong resonances 1:4 (multipliers +-i), 1:3 (e^{+-2 pi i / 3}) and 1:2
  // (both at -1; the pair goes through -1 on the circle, so only the follower's continuity tells
  // it from a turn back), where the Neimark-Sacker normal form no longer holds. Each is found
  // between two curve points (1:4 and 1:3 then located on the curve); solved again there, the
  // response's pair is on the circle at that argument. A one-parameter run in k_d at fixed
  // rotations finds the pair's argument nearest pi (3.1408 rad) at -37.15 deg.
  SAILCONE_RELEASE_ONLY(
      "the tracer and its codimension-two tests along the curve in "
      "NeimarkSackerCurve.EveryPointSolvedAgainHasItsPairOnTheCircleAndTheVerdictChangesAcrossIt");
  const Fig10Start& s = fig10_start();
  const ForcedPlantAt2 plant_at = setter(s.plant);
  NeimarkSackerCurveOptions o = box();
  o.p1_max = 3e-2;
  o.p2_min = -38.0 * constants::rad_per_deg;
  o.p2_max = -6.0 * constants::rad_per_deg;
  o.max_points = 200;
  const NeimarkSackerCurve c =
      continue_neimark_sacker_curve(plant_at, s.nodes, s.k_d, -6.0 * constants::rad_per_deg, o);
  ASSERT_EQ(c.codim2.size(), 3u);
  const std::vector<std::pair<std::string, double>> expected{{"resonance_1_4", constants::pi / 2.0},
                                                             {"resonance_1_3", 2.0 * constants::pi / 3.0},
                                                             {"resonance_1_2", constants::pi}};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const auto& [type, theta] = expected[k];
    const Codim2Point& x = c.codim2[k];
    ASSERT_EQ(x.type, type);
    const NeimarkSackerCurvePoint& a = c.points[x.point - 1];
    const NeimarkSackerCurvePoint& b = c.points[x.point];
    // 1:3 and 1:4: theta passes; 1:2: theta reaches pi from below on both sides (the pair's
    // member with Im > 0 is the other one past it).
    if (k < 2) {
      EXPECT_LT((a.theta - theta) * (b.theta - theta), 0.0) << type;
    }
    const PeriodicOrbit at = refine_periodic_orbit(ForcedSystem(plant_at(x.p1, x.p2)), a.nodes);
    ASSERT_TRUE(at.converged()) << type;
    std::complex<double> pair = 0.0;
    for (const auto& m : at.multipliers) {
      if (std::abs(m.imag()) > 1e-9 && std::abs(std::abs(m) - 1.0) < std::abs(std::abs(pair) - 1.0)) pair = m;
    }
    // 1:4 and 1:3 are located on the curve (regula falsi along the chord, each iterate corrected
    // onto |mu| = 1): there to 1e-6. 1:2 by linear interpolation of Im mu between points up to 0.3
    // rad of the pair's turn apart.
    const double tol_modulus = k < 2 ? 1e-6 : 1e-3, tol_arg = k < 2 ? 1e-6 : 5e-3;
    EXPECT_NEAR(std::abs(pair), 1.0, tol_modulus) << type;
    EXPECT_NEAR(std::abs(std::arg(pair)), theta, tol_arg) << type;
  }
  EXPECT_NEAR(c.codim2[0].p2 * constants::deg_per_rad, -24.6, 0.5);
  EXPECT_NEAR(c.codim2[2].p2 * constants::deg_per_rad, -37.15, 0.05);
}

TEST(NeimarkSackerCurve, RefusesAStartThatIsNotAPointAndBadOptions) {
  // The options and the start's parameters are checked before any response is solved.
  const sim::Plant plant =
      config::parse_simulation(test::shipped_config("fig10-rotation-only.json"), "fig10 rotation").plant;
  const ForcedPlantAt2 plant_at = setter(plant);
  const std::vector<ReducedState> nodes{ReducedState{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 0.0}};
  const double k_d = 4.684e-3;
  auto message = [&](const NeimarkSackerCurveOptions& o, double p1) {
    try {
      (void)continue_neimark_sacker_curve(plant_at, nodes, p1, -6.0 * constants::rad_per_deg, o);
    } catch (const input_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  NeimarkSackerCurveOptions o = box();
  o.max_step = 2.0;
  EXPECT_EQ(message(o, k_d), "max_step: must be in [1e-4, 1], got 2");
  o = box();
  o.p2_max = o.p2_min;
  EXPECT_NE(message(o, k_d).find("p1_min < p1_max and p2_min < p2_max"), std::string::npos);
  o = box();
  o.tolerance = std::nan("");
  EXPECT_EQ(message(o, k_d), "tolerance: must be in [1e-13, 1e-3], got nan");
  // A k_d the setter refuses: named as the start's parameters.
  EXPECT_EQ(message(box(), -1.0),
            fmt::format("start: the plant refuses ({}, {})", -1.0, -6.0 * constants::rad_per_deg));
}

}  // namespace
}  // namespace sailcone::periodic
