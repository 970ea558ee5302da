// The mission-geometry keys of the case config (orbit.eccentricity, argument_of_perigee_deg,
// inclination_deg or inclination: "sun_synchronous", raan_deg or ltan_hours, epoch;
// environment.shadow): what they give, and every bad value refused with its key, the range and
// the value received.
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/config/case_config.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::config {
namespace {

using nlohmann::json;

json placed_config() {
  json j = json::parse(embedded_default_config());
  j["orbit"] = {{"altitude", 700e3}, {"inclination", "sun_synchronous"}, {"ltan_hours", 18.0}, {"epoch", "2027-03-20"}};
  return j;
}

std::string placed_error_of(const json& j) {
  try {
    (void)parse_case(j, "test");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MissionOrbitConfig, SunSynchronousInclinationIsComputed) {
  const Case c = parse_case(placed_config(), "t");
  ASSERT_TRUE(c.design->orbit.placement);
  const auto& p = *c.design->orbit.placement;
  EXPECT_TRUE(p.sun_synchronous);
  // cos i = -(2/3) (n_dot a^(7/2)) / (J2 R^2 sqrt(mu)), n_dot = 360 deg / 365.2422 d: 98.188 deg at 700 km.
  EXPECT_NEAR(p.inclination * constants::deg_per_rad, 98.188, 5e-4);
  EXPECT_EQ(p.ltan_hours, 18.0);
  EXPECT_FALSE(p.raan);
  EXPECT_EQ(p.epoch_jd, astro::julian_date(2027, 3, 20));
  EXPECT_TRUE(c.design->environment.shadow);  // a placed orbit's sun can set
}

TEST(MissionOrbitConfig, UnplacedOrbitIsThePapers) {
  const Case c = parse_case(json::parse(embedded_default_config()), "t");
  EXPECT_FALSE(c.design->orbit.placement);
  EXPECT_EQ(c.design->orbit.eccentricity, 0.0);
  EXPECT_FALSE(c.design->environment.shadow);
}

TEST(MissionOrbitConfig, BadValuesNameTheKeyRangeAndValue) {
  struct Case_ {
    std::function<void(json&)> edit;
    std::string expected;
  };
  const std::vector<Case_> cases{
      {[](json& j) { j["orbit"]["eccentricity"] = 0.5; }, "orbit.eccentricity: must be in [0, 0.5), got 0.5"},
      {[](json& j) { j["orbit"]["eccentricity"] = -0.1; }, "orbit.eccentricity: must be in [0, 0.5), got -0.1"},
      {[](json& j) {
         j["environment"] = {{"atmosphere", "vallado"}};
         j["orbit"]["eccentricity"] = 0.2;
       },
       "orbit.eccentricity: puts the perigee inside the body"},
      {[](json& j) {
         j["environment"] = {{"atmosphere", "harris_priester_max"}};
         j["orbit"]["altitude"] = 300e3;
         j["orbit"]["eccentricity"] = 0.04;  // perigee 33 km
       },
       "orbit.eccentricity: puts the perigee at 32.9 km, below the floor of the \"harris_priester_max\" atmosphere table (100 km)"},
      {[](json& j) {
         j["environment"] = {{"atmosphere", "vallado"}};
         j["orbit"]["eccentricity"] = 0.05;
       },
       "orbit.eccentricity: puts the apogee at 1053.9 km, above the top of the \"vallado\" atmosphere table"},
      {[](json& j) { j["orbit"]["eccentricity"] = 0.01; },
       "orbit.eccentricity: an eccentric orbit (got 0.01) needs the density"},
      {[](json& j) { j["orbit"]["epoch"] = "2027-02-30"; }, "orbit.epoch"},
      {[](json& j) { j["orbit"]["epoch"] = "2051-01-01"; }, "orbit.epoch"},
      {[](json& j) { j["orbit"]["epoch"] = 2027; }, "orbit.epoch: must be an ISO 8601 UTC date string, got a number"},
      {[](json& j) { j["orbit"].erase("epoch"); }, "orbit.epoch: required key is missing"},
      {[](json& j) { j["orbit"]["raan_deg"] = 10.0; }, "orbit: give either raan_deg or ltan_hours, not both"},
      {[](json& j) { j["orbit"].erase("ltan_hours"); }, "orbit.ltan_hours: required key is missing"},
      {[](json& j) { j["orbit"]["ltan_hours"] = 24.0; }, "orbit.ltan_hours: must be in [0, 24) [h], got 24"},
      {[](json& j) { j["orbit"]["inclination"] = "polar"; }, "orbit.inclination: must be \"sun_synchronous\""},
      {[](json& j) { j["orbit"]["inclination_deg"] = 98.0; }, "orbit: give either inclination_deg or inclination"},
      {[](json& j) {
         j["orbit"].erase("inclination");
         j["orbit"]["inclination_deg"] = 181.0;
       },
       "orbit.inclination_deg: must be in [0, 180] [deg], got 181"},
      {[](json& j) { j["orbit"]["altitude"] = 6500e3; },
       "orbit.inclination: \"sun_synchronous\" needs an orbit below "},
      {[](json& j) { j["orbit"]["inclinaton_deg"] = 98.0; }, "did you mean 'inclination_deg'"},
      {[](json& j) { j["environment"]["shadow"] = "conical"; },
       "environment.shadow: must be \"none\" or \"cylindrical\", got \"conical\""},
  };
  for (const auto& c : cases) {
    json j = placed_config();
    c.edit(j);
    const std::string e = placed_error_of(j);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "expected: " << c.expected << "\n     got: " << e;
  }
}

TEST(MissionOrbitConfig, PlacedSimulationTakesItsSunFromTheEpoch) {
  json j = placed_config();
  j["simulation"] = {{"initial", {{"beta", 0.5}, {"spin_ratio", -1.0}}}, {"duration_orbits", 1}};
  const SimulationSpec s = parse_simulation(j, "t");
  // Near the March equinox a dawn-dusk orbit's normal is its inclination's complement off the sun: about 8 deg.
  EXPECT_NEAR(s.plant.imperfections.sun_offset * constants::deg_per_rad, 8.08, 0.01);
  EXPECT_TRUE(s.plant.orbit.shadow);
  j["simulation"]["imperfections"] = {{"sun_offset_deg", 10.0}};
  try {
    (void)parse_simulation(j, "t");
    FAIL() << "a placed orbit with sun_offset_deg was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.imperfections.sun_offset_deg: the orbit is placed"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sailcone::config
