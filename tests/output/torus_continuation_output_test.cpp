// The documents of a torus continuation, from a result built by hand: every point and every
// stability change in the JSON and the CSV, in their units (deg, 1/orbit), and the summary.
#include "sailcone/output/torus_continuation_output.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/cases.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::output {
namespace {

TorusContinuationResult two_tori() {
  TorusContinuationResult r;
  for (int i = 0; i < 2; ++i) {
    periodic::InvariantTorus t;
    t.termination = periodic::TorusTermination::converged;
    t.nodes = 11;
    t.stable = i == 0;
    t.normal_exponents = {i == 0 ? -0.1 : 0.2, -0.5, -1.0, -1.0, -2.0};
    t.pointing_error_mean = 0.07 + 0.01 * i;
    t.pointing_error_max = 0.08 + 0.01 * i;
    t.pointing_error_peak_to_peak = 0.02;
    t.rotation_number = -1.38;
    r.points.push_back({2e-3 - 1e-3 * i, t});
  }
  r.changes.push_back({1.5e-3, true, 2, 1e-8});
  r.stop_reason = "reached the end";
  r.reference_L = Eigen::Vector3d(0.0, 0.0, 1.0);
  r.start.why = "simulation.imperfections.misalign_tilt_deg: a tilt";
  return r;
}

TEST(TorusContinuationOutput, TheDocumentHasEveryPointAndChangeInItsUnits) {
  TorusContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 2e-3;
  o.to = 1e-3;
  o.points = 2;
  const TorusContinuationResult r = two_tori();
  config::SimulationSpec spec{};
  spec.c = paper_example();
  const auto j = nlohmann::json::parse(torus_continuation_document(spec, o, r).dump());
  EXPECT_EQ(j["schema"], "sailcone.torus_continuation");
  ASSERT_EQ(j["points"].size(), 2U);
  EXPECT_NEAR(j["points"][1]["pointing_error_mean_deg"].get<double>(), 0.08 * constants::deg_per_rad, 1e-12);
  EXPECT_FALSE(j["points"][1]["stable"].get<bool>());
  ASSERT_EQ(j["stability_changes"].size(), 1U);
  EXPECT_EQ(j["stability_changes"][0]["type"], "torus_neimark_sacker");
  EXPECT_TRUE(j["stability_changes"][0]["loses_stability"].get<bool>());
  std::ostringstream csv;
  write_torus_continuation_csv(csv, r);
  std::istringstream lines(csv.str());
  std::string header, row0, row1;
  std::getline(lines, header);
  std::getline(lines, row0);
  std::getline(lines, row1);
  EXPECT_EQ(header.rfind("parameter,pointing_error_mean_deg,", 0), 0U);
  EXPECT_NE(row1.find(fmt::format(",{},0,11", std::exp(0.2))), std::string::npos) << row1;
  const std::string text = torus_continuation_text(o, r);
  EXPECT_NE(text.find("torus_neimark_sacker at simulation.controls.damping_gain = 0.0015"), std::string::npos) << text;
  EXPECT_NE(text.find("loses stability"), std::string::npos);
}

TEST(TorusContinuationOutput, FoldsOfToriAreListedWhereArclengthStepsWereTaken) {
  TorusContinuationOptions o;
  o.parameter = "simulation.imperfections.spin_setpoint_error";
  o.from = 2.13;
  o.to = 2.21;
  o.points = 3;
  TorusContinuationResult r = two_tori();
  config::SimulationSpec spec{};
  spec.c = paper_example();
  // Natural steps only: no folds block, and the text says nothing of them.
  auto j = nlohmann::json::parse(torus_continuation_document(spec, o, r).dump());
  EXPECT_FALSE(j.contains("folds"));
  EXPECT_EQ(torus_continuation_text(o, r).find("fold"), std::string::npos);
  r.arclength_from = 1;
  r.folds.push_back({2.2041583917, 2e-7, 0});
  TorusStabilityChange c{};
  c.parameter = 2.2041583917;
  c.loses = true;
  c.at_fold = true;
  r.changes = {c};
  j = nlohmann::json::parse(torus_continuation_document(spec, o, r).dump());
  ASSERT_EQ(j["folds"].size(), 1U);
  EXPECT_EQ(j["folds"][0]["parameter"].get<double>(), 2.2041583917);
  EXPECT_EQ(j["folds"][0]["after_point"].get<std::size_t>(), 0U);
  EXPECT_EQ(j["pseudo_arclength_from_point"].get<std::size_t>(), 1U);
  EXPECT_EQ(j["stability_changes"][0]["type"], "torus_fold");
  const std::string text = torus_continuation_text(o, r);
  EXPECT_NE(text.find("fold of tori at simulation.imperfections.spin_setpoint_error = 2.204158392"), std::string::npos)
      << text;
  EXPECT_NE(text.find("torus_fold at"), std::string::npos) << text;
}

}  // namespace
}  // namespace sailcone::output
