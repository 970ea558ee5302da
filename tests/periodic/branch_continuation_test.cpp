// The continuation engine on its own (periodic/branch_continuation): driven by a plant setter
// with no config behind it, it follows the same branch as the config-driven façade, it refuses
// to follow before a start, and a setter that refuses a value is a failed step, not a point.
#include "sailcone/periodic/branch_continuation.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/continuation.hpp"
#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "support/sanitizer_scale.hpp"

namespace sailcone::periodic {
namespace {

nlohmann::json fig8() {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json");
  return nlohmann::json::parse(in);
}

TEST(BranchContinuation, APlantSetterInRadiansFollowsTheBranchTheConfigFollowsInDegrees) {
  SAILCONE_RELEASE_ONLY("the plant setters in the other BranchContinuation tests");
  const nlohmann::json j = fig8();
  const config::SimulationSpec spec = config::parse_simulation(j, "fig8");
  // The engine's own parameter: the sun offset in radians, set on the plant directly.
  BranchOptions o;
  o.parameter = "sun offset [rad]";
  o.from = 40.0 * constants::rad_per_deg;
  o.to = 43.0 * constants::rad_per_deg;
  o.max_points = 50;
  const PlantAt plant_at = [&spec](double offset) {
    sim::Plant p = spec.plant;
    p.imperfections.sun_offset = offset;
    return p;
  };
  BranchContinuation engine(plant_at, o);
  EXPECT_FALSE(engine.autonomous());  // the sun 40 deg off the normal
  PeriodicAnalysisOptions po;
  po.from_simulation = false;  // the continued equilibria suffice for a start (and are cheap)
  const PeriodicAnalysis a = periodic_responses(
      config::parse_simulation(config::with_parameter(j, "simulation.imperfections.sun_offset_deg", 40.0), "fig8"), po);
  ASSERT_FALSE(a.responses.empty());
  ASSERT_TRUE(engine.start(a.responses.front().orbit.nodes));
  const RhsBudget budget(1e10, "simulation.max_rhs_evaluations", "the test");
  const Branch b = engine.follow(a.responses.front().reference_L, budget);
  EXPECT_EQ(b.stop_reason, "reached the end");
  ASSERT_GE(b.points.size(), 2u);
  EXPECT_NEAR(b.points.back().parameter, o.to, 1e-12);

  // The façade, the same key in degrees through the config: the same end response.
  ContinuationOptions co;
  co.parameter = "simulation.imperfections.sun_offset_deg";
  co.from = 40.0;
  co.to = 43.0;
  co.max_points = 50;
  co.start_nodes = a.responses.front().orbit.nodes;
  const ContinuationResult r = continue_response(config::SimulationDocument(j, "fig8"), co);
  ASSERT_FALSE(r.points.empty());
  // Node 0 of both ends agrees to the shooting tolerance (1e-9 of a unit vector, with margin).
  EXPECT_LT((r.points.back().orbit.nodes.front().n_L - b.points.back().orbit.nodes.front().n_L).norm(), 1e-7);
  EXPECT_NEAR(r.points.back().pointing_error_mean, b.points.back().pointing_error_mean, 1e-8);
}

TEST(BranchContinuation, FollowBeforeAStartIsALogicError) {
  const config::SimulationSpec spec = config::parse_simulation(fig8(), "fig8");
  BranchOptions o;
  o.from = 0.7;
  o.to = 0.8;
  BranchContinuation engine([&spec](double) { return spec.plant; }, o);
  const RhsBudget budget(1e10, "simulation.max_rhs_evaluations", "the test");
  EXPECT_THROW((void)engine.follow(Eigen::Vector3d::UnitZ(), budget), std::logic_error);
}

TEST(BranchContinuation, ASetterThatRefusesTheValuesPastTheStartEndsTheBranchThere) {
  const nlohmann::json j = fig8();
  const config::SimulationSpec spec = config::parse_simulation(j, "fig8");
  const double from = 40.0 * constants::rad_per_deg;
  BranchOptions o;
  o.from = from;
  o.to = 45.0 * constants::rad_per_deg;
  o.max_points = 20;
  // Only values within 1e-3 rad of the start are valid: every step is refused.
  BranchContinuation engine(
      [&spec, from](double offset) {
        if (std::abs(offset - from) > 1e-3) throw input_error("offset: out of range");
        sim::Plant p = spec.plant;
        p.imperfections.sun_offset = offset;
        return p;
      },
      o);
  PeriodicAnalysisOptions po;
  po.from_simulation = false;
  const PeriodicAnalysis a = periodic_responses(spec, po);
  ASSERT_FALSE(a.responses.empty());
  ASSERT_TRUE(engine.start(a.responses.front().orbit.nodes));
  const RhsBudget budget(1e10, "simulation.max_rhs_evaluations", "the test");
  const Branch b = engine.follow(a.responses.front().reference_L, budget);
  for (const BranchPoint& p : b.points) EXPECT_LE(std::abs(p.parameter - from), 1e-3 + 1e-12);
  EXPECT_NE(b.stop_reason, "reached the end");
}

}  // namespace
}  // namespace sailcone::periodic
