// The fold curve of periodic responses (periodic/cycle_fold_curve), driven by a plant setter
// with no config behind it (the sun offset in radians): Fig. 8's case, whose target's response
// folds twice as the spin set point error grows (at 2.2042 and 2.1344 with the sun 40 deg off
// the normal: three responses between them, a hysteresis loop). Followed in (set point error,
// sun offset), the two folds are one curve that turns at a cusp near 56 deg, above which the
// loop is gone. Reference values: independent one-parameter continuations (api/continuation,
// which locates a fold where the branch tangent's parameter component changes sign).
#include "sailcone/periodic/cycle_fold_curve.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>
#include <vector>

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

constexpr const char* kKey = "simulation.imperfections.spin_setpoint_error";

/// The folds a one-parameter run in the set point error finds at a sun offset [deg].
std::vector<double> folds_at(double sun_offset_deg, std::vector<ReducedState>* nodes = nullptr, double from = 2.0,
                             double to = 2.4) {
  nlohmann::json j = test::shipped_config("fig8-robust-sun-offset-spin-error.json");
  j["simulation"]["imperfections"]["sun_offset_deg"] = sun_offset_deg;
  ContinuationOptions o;
  o.parameter = kKey;
  o.from = from;
  o.to = to;
  o.start_at_target = true;
  o.max_points = 400;
  o.max_step = 0.05;
  const ContinuationResult r = continue_response(config::SimulationDocument(j, "fig8"), o);
  std::vector<double> f;
  for (const Bifurcation& b : r.bifurcations) {
    if (b.type != "fold") continue;
    f.push_back(b.parameter);
    if (nodes && nodes->empty()) *nodes = r.points[b.point - 1].orbit.nodes;
  }
  return f;
}

ForcedPlantAt2 setter() {
  const sim::Plant base =
      config::parse_simulation(test::shipped_config("fig8-robust-sun-offset-spin-error.json"), "fig8").plant;
  return [base](double error, double sun_offset) {
    if (!(error > -1.0)) throw std::invalid_argument("spin_setpoint_error must be > -1");
    sim::Plant p = base;
    p.imperfections.spin_setpoint_error = error;
    p.imperfections.sun_offset = sun_offset;
    return p;
  };
}

TEST(CycleFoldCurve, TheTwoFoldsOfFig8sLoopAreOneCurveThroughACusp) {
  std::vector<ReducedState> nodes;
  // Under the sanitizers: the first fold only, from just below it, and two points each way.
  const bool full = test::statistical_scale == 1;
  const std::vector<double> f40 = full ? folds_at(40.0, &nodes) : folds_at(40.0, &nodes, 2.19, 2.215);
  ASSERT_EQ(f40.size(), full ? 2u : 1u);
  CycleFoldCurveOptions o;
  o.p1_min = 2.0;
  o.p1_max = 2.4;
  o.p2_min = 35.0 * constants::rad_per_deg;
  o.p2_max = 70.0 * constants::rad_per_deg;
  o.max_points = full ? 200 : 2;
  const ForcedPlantAt2 plant_at = setter();
  const CycleFoldCurve c = continue_cycle_fold_curve(plant_at, nodes, f40[0], 40.0 * constants::rad_per_deg, o);
  // Every point is a fold: a Floquet multiplier at +1.
  for (const CycleFoldCurvePoint& p : c.points) {
    double nearest = 1e9;
    for (const auto& m : p.multipliers) nearest = std::min(nearest, std::abs(m - 1.0));
    EXPECT_LT(nearest, 1e-6) << p.p1 << " " << p.p2;
  }
  // The start, corrected onto the fold system at 40 deg: the one-parameter run's fold.
  const auto start = std::find_if(c.points.begin(), c.points.end(),
                                  [](const CycleFoldCurvePoint& p) { return p.p2 == 40.0 * constants::rad_per_deg; });
  ASSERT_NE(start, c.points.end());
  EXPECT_NEAR(start->p1, f40[0], 1e-7);
  if (!full) return;  // the whole curve: in Release
  EXPECT_EQ(c.stop_reason, "one end: reached the parameters' box; the other: reached the parameters' box");
  ASSERT_EQ(c.codim2.size(), 1u);
  const Codim2Point& cusp = c.codim2.front();
  EXPECT_EQ(cusp.type, "cusp");
  // Two folds at 50 deg, none at 60 (the one-parameter runs): the cusp is between.
  EXPECT_EQ(folds_at(60.0).size(), 0u);
  EXPECT_GT(cusp.p2 * constants::deg_per_rad, 50.0);
  EXPECT_LT(cusp.p2 * constants::deg_per_rad, 60.0);
  EXPECT_NEAR(cusp.p2 * constants::deg_per_rad, 56.06, 0.03);
  // Located on the curve, not interpolated between its points (which put it at 56.054, 0.015 deg
  // short): one-parameter runs 0.01 deg below it find the two folds, 0.01 deg above it none.
  const double cusp_deg = cusp.p2 * constants::deg_per_rad;
  EXPECT_EQ(folds_at(cusp_deg - 0.01).size(), 2u) << cusp_deg;
  EXPECT_EQ(folds_at(cusp_deg + 0.01).size(), 0u) << cusp_deg;
  // At 40 and 50 deg the curve passes through both folds of the one-parameter run.
  for (const double deg : {40.0, 50.0}) {
    const std::vector<double> f = folds_at(deg);
    ASSERT_EQ(f.size(), 2u) << deg;
    std::vector<double> on_curve;
    for (std::size_t i = 1; i < c.points.size(); ++i) {
      const auto& a = c.points[i - 1];
      const auto& b = c.points[i];
      const double x = deg * constants::rad_per_deg;
      // Half-open brackets: the start (at 40 deg exactly) counts once.
      if (b.p2 == x) {
        on_curve.push_back(b.p1);
      } else if ((a.p2 - x) * (b.p2 - x) < 0.0) {
        on_curve.push_back(a.p1 + (x - a.p2) / (b.p2 - a.p2) * (b.p1 - a.p1));
      }
    }
    ASSERT_EQ(on_curve.size(), 2u) << deg;
    std::sort(on_curve.begin(), on_curve.end());
    std::vector<double> sorted = f;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < 2; ++k) {
      // Linear interpolation between curve points: to 2e-4 of the set point error.
      EXPECT_NEAR(on_curve[k], sorted[k], 2e-4) << deg;
    }
  }
}

TEST(CycleFoldCurve, RefusesBadOptionsAndAStartTheSetterRefuses) {
  CycleFoldCurveOptions o;
  o.max_points = 1;
  const std::vector<ReducedState> none;
  const ForcedPlantAt2 plant_at = setter();
  auto message = [&](const CycleFoldCurveOptions& opt, const std::vector<ReducedState>& n, double p1) {
    try {
      (void)continue_cycle_fold_curve(plant_at, n, p1, 0.7, opt);
    } catch (const input_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(o, none, 2.2), "max_points: must be in [2, 10000], got 1");
  o = CycleFoldCurveOptions{};
  EXPECT_EQ(message(o, none, 2.2), "start: no response nodes given");
  const std::vector<ReducedState> one{ReducedState{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 0.0}};
  EXPECT_EQ(message(o, one, -2.0), "start: the plant refuses (-2, 0.7)");
}

// Below the cusp (31.46 deg) the curve's other fold comes back up and stops near 31.78 deg: there
// the fold's response starts to cross the solar kink n.s = 0 (the sail edge-on to the sun twice an
// orbit), the shooting equations lose their smoothness, and the smooth fold condition cannot
// carry the curve on. The tracer says so (a grazing_solar point at that end, and its reason).
// Independent check, by the periodic engine alone: the end's response, solved again and sampled
// ten times as densely, is a fold and touches n.s = 0.
TEST(CycleFoldCurve, BelowTheCuspTheCurveEndsWhereItsResponseGrazesTheSolarKink) {
  SAILCONE_RELEASE_ONLY("a fold curve of about fifty points");
  std::vector<ReducedState> nodes;
  const std::vector<double> f40 = folds_at(40.0, &nodes);
  ASSERT_FALSE(f40.empty());
  CycleFoldCurveOptions o;
  o.p1_min = 2.0;
  o.p1_max = 2.4;
  o.p2_min = 31.0 * constants::rad_per_deg;
  o.p2_max = 41.0 * constants::rad_per_deg;
  o.max_points = 200;
  const ForcedPlantAt2 plant_at = setter();
  const CycleFoldCurve c = continue_cycle_fold_curve(plant_at, nodes, f40[0], 40.0 * constants::rad_per_deg, o);
  EXPECT_NE(c.stop_reason.find("grazes the solar kink n.s = 0"), std::string::npos) << c.stop_reason;
  const auto g =
      std::find_if(c.codim2.begin(), c.codim2.end(), [](const Codim2Point& p) { return p.type == "grazing_solar"; });
  ASSERT_NE(g, c.codim2.end());
  EXPECT_GT(g->p2 * constants::deg_per_rad, 31.70);
  EXPECT_LT(g->p2 * constants::deg_per_rad, 31.85);
  const auto cusp =
      std::find_if(c.codim2.begin(), c.codim2.end(), [](const Codim2Point& p) { return p.type == "cusp"; });
  ASSERT_NE(cusp, c.codim2.end());
  EXPECT_NEAR(cusp->p2 * constants::deg_per_rad, 31.46, 0.02);
  // The end point is the one next to the kink (the first or the last).
  const CycleFoldCurvePoint& end = g->point == 0 ? c.points.front() : c.points.back();
  ASSERT_TRUE(nearest_kink(end.kinks, 2e-3).has_value());
  // The end's response, solved again by the periodic engine alone at the end's parameters and
  // sampled ten times as densely: it is a fold (a multiplier at +1) and it touches n.s = 0.
  PeriodicOptions dense = o.solver;
  dense.samples = 3600;
  const ForcedSystem sys(plant_at(end.p1, end.p2));
  const PeriodicOrbit r = refine_periodic_orbit(sys, end.nodes, dense);
  ASSERT_TRUE(r.converged());
  double nearest_one = 1.0;
  for (const std::complex<double>& mu : r.multipliers) nearest_one = std::min(nearest_one, std::abs(mu - 1.0));
  EXPECT_LT(nearest_one, 1e-3);
  EXPECT_LT(std::abs(kink_extremes(sys, sample_response(sys, r, Eigen::Vector3d::UnitY(), dense)).min(1)), 5e-4);
  // And the curve's points come to the kink surface: n.s's least value falls toward zero over
  // the last ten points before the end.
  const std::size_t k = g->point;
  const CycleFoldCurvePoint& ten_before = k == 0 ? c.points[10] : c.points[c.points.size() - 11];
  EXPECT_GT(std::abs(ten_before.kinks.min(1)), std::abs(end.kinks.min(1)));
}

}  // namespace
}  // namespace sailcone::periodic
