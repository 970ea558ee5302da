// The simulate config as a document (config/simulation_document): `with` changes one number and
// nothing else, `family` checks its key path once and gives the spec the full parse gives, and
// bad key paths are refused naming `parameter`.
#include "sailcone/config/simulation_document.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"

namespace sailcone::config {
namespace {

nlohmann::json fig7() {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json");
  return nlohmann::json::parse(in);
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no throw";
}

TEST(SimulationDocument, WithChangesOneNumberAndCreatesMissingObjects) {
  const SimulationDocument d(fig7(), "fig7");
  const SimulationDocument e = d.with("simulation.imperfections.misalign_rotation_deg", -6.0);
  EXPECT_EQ(e.json()["simulation"]["imperfections"]["misalign_rotation_deg"].get<double>(), -6.0);
  EXPECT_FALSE(d.json()["simulation"].contains("imperfections"));  // the original is untouched
  nlohmann::json diff = e.json();
  diff["simulation"].erase("imperfections");
  EXPECT_EQ(diff, d.json());
  EXPECT_NEAR(e.spec().plant.imperfections.misalign_rotation, -6.0 * constants::rad_per_deg, 1e-15);
}

TEST(SimulationDocument, TheFamilyGivesTheSpecOfTheFullParseAtEveryValue) {
  const SimulationDocument d(fig7(), "fig7");
  const SimulationFamily f = d.family("simulation.controls.damping_gain");
  for (const double k : {1e-3, 2e-3, 2e-3, 0.0, 5e-4}) {  // a repeated value comes from the cache
    const SimulationSpec s = f(k);
    const SimulationSpec full = d.with("simulation.controls.damping_gain", k).spec();
    EXPECT_EQ(s.plant.controls.damping_gain, k);
    EXPECT_EQ(s.plant.controls.damping_gain, full.plant.controls.damping_gain);
    EXPECT_EQ(s.plant.controls.potential_gain, full.plant.controls.potential_gain);
    EXPECT_EQ(s.c.coefficients.tau_am, full.c.coefficients.tau_am);
  }
  // A value the key's validation refuses is refused with the key's path.
  EXPECT_NE(refusal([&] { (void)f(-1.0); }).find("simulation.controls.damping_gain"), std::string::npos);
}

TEST(SimulationDocument, BadKeyPathsAreRefusedNamingParameter) {
  const SimulationDocument d(fig7(), "fig7");
  for (const char* path : {"", ".simulation", "simulation.", "simulation..controls", "description.x"}) {
    const std::string m = refusal([&] { (void)d.family(path); });
    EXPECT_EQ(m.rfind("parameter: ", 0), 0u) << path << ": " << m;
  }
  // A key that holds something other than a number.
  EXPECT_NE(refusal([&] { (void)d.family("description"); }).find("is not a number"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::config
