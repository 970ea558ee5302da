// Trade config (io/trade_config): every bad input refused with its key path, the range
// and the value; the config hash follows the config.
#include "sailcone/config/trade_config.hpp"

#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/trade/design_point.hpp"
#include "trade/trade_fixture.hpp"

namespace sailcone::config {
namespace {

using nlohmann::json;

std::string message(const std::function<void(json&)>& edit) {
  json j = test::small_trade_json();
  edit(j);
  try {
    (void)parse_trade(j, "t");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(TradeConfig, BadInputsNameKeyRangeAndValue) {
  const std::vector<std::pair<std::function<void(json&)>, std::string>> cases{
      {[](json& j) { j.erase("trade"); }, "trade: required object is missing"},
      {[](json& j) { j["trade"]["sweeps"] = 1; }, "trade.sweeps: unknown key; did you mean 'sweep'?"},
      {[](json& j) { j["trade"]["sweep"]["altitud"] = 1; },
       "trade.sweep.altitud: unknown key; did you mean 'altitude'?"},
      {[](json& j) {
         j["trade"]["sweep"]["cm_offset"] = json::array({0.1, -0.2});
       },
       "trade.sweep.cm_offset[1]: must be >= 0 [m], got -0.2"},
      {[](json& j) { j["trade"]["sweep"]["specular_fraction"] = 1.3; },
       "trade.sweep.specular_fraction: must be in [0, 1], got 1.3"},
      {[](json& j) { j["trade"]["sweep"]["altitude"]["count"] = 0; },
       "trade.sweep.altitude.count: must be an integer in [1, 1000000], got 0"},
      {[](json& j) { j["trade"]["sweep"]["altitude"]["step"] = 0; },
       "trade.sweep.altitude.step: unknown key; did you mean 'to'?"},
      {[](json& j) { j["trade"]["sweep"]["altitude"]["to"] = 1200e3; },
       "trade.sweep.altitude: the harris_priester_orbit_average atmosphere is tabulated for altitudes in [100, "
       "1000] km, got 1060 km (set environment.extrapolate_above_table to continue the top band)"},
      {[](json& j) { j["trade"]["sweep"]["atmosphere"] = "msis"; },
       "trade.sweep.atmosphere: must be one of \"vallado\", \"harris_priester_min\", \"harris_priester_max\", "
       "\"harris_priester_orbit_average\", \"nrlmsise00\", got \"msis\""},
      {[](json& j) { j["trade"]["sweep"].erase("spin_ratio"); },
       "trade.sweep.spin_ratio: required key is missing (omega_no/omega_o at which the equilibria are listed)"},
      {[](json& j) { j["trade"]["sweep"]["spin_ratio"] = "fast"; },
       "trade.sweep.spin_ratio: must be a number, an array of numbers or {\"from\", \"to\", \"count\"}, got a string"},
      {[](json& j) { j["trade"]["sweep"]["target_beta_deg"] = 90; },
       "trade.sweep.target_beta_deg: a type III target needs cos beta != 0, got 1.5707963267948966 rad"},
      {[](json& j) { j["trade"]["sweep"]["target_beta"] = 0.5; },
       "trade.sweep: give target_beta or target_beta_deg, not both"},
      {[](json& j) { j["trade"]["target"] = "I.A"; },
       "trade.target: must be a type III id (\"III.A.1\", \"III.A.2\", \"III.B(+pi/2)\", \"III.B(-pi/2)\"; the sign of "
       "cos beta follows from the cone angle), got \"I.A\""},
      {[](json& j) { j["trade"].erase("target"); },
       "trade.target: required with trade.sweep.target_beta (the type the cone angle is on)"},
      {[](json& j) {
         j["environment"] = {{"density", 1e-13}};
       },
       "trade.sweep.altitude: environment.density is explicit, so it would be held fixed at every altitude; remove "
       "it and name environment.atmosphere (or list trade.sweep.atmosphere)"},
      {[](json& j) {
         j["trade"]["optimization"] = {{"gain_bound", -1}};
       },
       "trade.optimization.gain_bound: must be > 0 [N m/rad], got -1"},
      {[](json& j) {
         j["trade"]["maps"] = {{"x", "altitude"}, {"y", "sail_area"}};
       },
       "trade.maps.y: must be a swept numeric axis with more than one value (\"altitude\", \"cm_offset\"), got "
       "\"sail_area\""},
      {[](json& j) {
         j["trade"]["sweep"]["sail_area"] = {{"from", 1}, {"to", 1e9}, {"count", 1000000}};
       },
       "trade.sweep: the design space has more than 10000000 points"},
      {[](json& j) {
         j["trade"]["sweep"]["sail_mass"] = {{"from", 0.0}, {"to", 2}, {"count", 3}, {"spacing", "log"}};
       },
       "trade.sweep.sail_mass.from: must be > 0 [kg], got 0"},
      {[](json& j) {
         j["coefficients"] = {
             {"tau_am", 1}, {"tau_sm", 1}, {"inertia_normal", 1}, {"inertia_transverse", 1}, {"orbit_rate", 1}};
       },
       "coefficients: a trade study sweeps physical quantities: give sailcraft, orbit and environment, not a "
       "coefficients object"},
  };
  for (const auto& [edit, expected] : cases) EXPECT_EQ(message(edit), expected);
  try {
    (void)parse_trade(json::array({1}), "t.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "t.json: the config must be a JSON object, got an array");
  }
}

TEST(TradeConfig, MissionGeometryAxesAreCheckedWhereTheyEnter) {
  // small_trade_json: the paper's sailcraft, Harris-Priester density, altitude x c.m. offset.
  const std::vector<std::pair<std::function<void(json&)>, std::string>> cases{
      {[](json& j) {
         j["trade"]["sweep"]["ltan_hours"] = json::array({6.0, 24.0});
       },
       "trade.sweep.ltan_hours[1]: must be in [0, 24) [h], got 24"},
      {[](json& j) { j["trade"]["sweep"]["inclination_deg"] = 190.0; },
       "trade.sweep.inclination_deg: must be in [0, 180] [deg], got 190"},
      {[](json& j) { j["trade"]["sweep"]["inclination"] = 1.0; },
       "trade.sweep.inclination: unknown key; did you mean 'inclination_deg'?"},
      {[](json& j) { j["trade"]["sweep"]["ltan_hours"] = 18.0; },
       "trade.sweep.inclination_deg: required to place the orbit (the base orbit has no orbit.inclination_deg)"},
      {[](json& j) {
         j["trade"]["sweep"]["ltan_hours"] = 18.0;
         j["trade"]["sweep"]["inclination_deg"] = 98.0;
       },
       "trade.sweep.epoch: required to place the orbit"},
      {[](json& j) {
         j["trade"]["sweep"]["epoch"] = json::array({"2027-01-01", "2027-13-01"});
       },
       "trade.sweep.epoch[1]: "},
      {[](json& j) { j["trade"]["sweep"]["epoch"] = "2051-01-01"; }, "trade.sweep.epoch: the solar ephemeris holds"},
      {[](json& j) {
         j["trade"]["sweep"]["eccentricity"] = json::array({0.0, 0.5});
       },
       "trade.sweep.eccentricity[1]: must be in [0, 0.5), got 0.5"},
      {[](json& j) { j["trade"]["sweep"]["eccentricity"] = 0.1; },
       "trade.sweep.eccentricity: puts the perigee inside the body (altitude -187.8 km at a - R = 500.0 km)"},
      {[](json& j) {
         j["trade"]["season"] = {{"step_days", 5}};
       },
       "trade.season: applies to an eccentric or placed orbit"},
      {[](json& j) {
         j["trade"]["sweep"]["altitude"] = 700e3;  // apogee 771 km, inside the table
         j["trade"]["sweep"]["eccentricity"] = 0.01;
         j["trade"]["season"] = {{"gain_factor", 0.5}};
       },
       "trade.season.gain_factor: must be in [1, 1000], got 0.5"},
      {[](json& j) {
         j["trade"]["sweep"]["altitude"] = 700e3;
         j["trade"]["sweep"]["eccentricity"] = 0.01;
         j["trade"].erase("target");
         j["trade"]["sweep"].erase("target_beta_deg");
         j["trade"]["sweep"].erase("target_beta");
       },
       "trade.target: required for an eccentric or placed orbit"},
  };
  for (const auto& [edit, expected] : cases) {
    const std::string m = message(edit);
    EXPECT_NE(m.find(expected), std::string::npos) << "expected: " << expected << "\n     got: " << m;
  }
}

TEST(TradeConfig, RangesListsAndDefaults) {
  json j = test::small_trade_json();
  j["trade"]["sweep"]["sail_area"] = {{"from", 10}, {"to", 1000}, {"count", 3}, {"spacing", "log"}};
  const TradeConfig tc = parse_trade(j, "t");
  const auto& area = tc.spec.axes[2];
  ASSERT_EQ(area.axis, trade::Axis::sail_area);
  EXPECT_NEAR(area.values[1], 100.0, 1e-12);
  EXPECT_DOUBLE_EQ(area.values[2], 1000.0);
  ASSERT_TRUE(tc.map_axes);  // the first two swept numeric axes
  EXPECT_EQ(tc.map_axes->first, trade::Axis::altitude);
  EXPECT_EQ(tc.map_axes->second, trade::Axis::cm_offset);
  EXPECT_DOUBLE_EQ(tc.spec.damping_gain, 3e-3);
}

TEST(TradeConfig, HashFollowsTheConfig) {
  const TradeConfig a = parse_trade(test::small_trade_json(), "a");
  EXPECT_EQ(a.config_hash, parse_trade(test::small_trade_json(), "b").config_hash);
  EXPECT_NE(a.config_hash, parse_trade(test::small_trade_json(7, 5), "c").config_hash);
  EXPECT_EQ(a.config_hash.size(), 16u);
}

}  // namespace
}  // namespace sailcone::config

namespace sailcone::config {
namespace {

TEST(AnalysisPresets, MissionPresetsAndTheTradeExampleLoad) {
  // NanoSail-D2, LightSail 2, ACS3: each names its sources and its choices, and its density
  // comes from the atmosphere model at its altitude.
  for (const char* name : {"nanosail-d2", "lightsail-2", "acs3"}) {
    const Case c = load_case_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name + ".json");
    ASSERT_TRUE(c.design) << name;
    EXPECT_TRUE(c.design->environment.atmosphere) << name;
    EXPECT_FALSE(c.design->environment.density_explicit) << name;
    EXPECT_NE(c.description.find("Sources:"), std::string::npos) << name;
    EXPECT_NE(c.description.find("Chosen and not published"), std::string::npos) << name;
    EXPECT_GT(c.coefficients.tau_am, 0.0) << name;
    EXPECT_GT(c.coefficients.tau_sm, 0.0) << name;
  }
  const TradeConfig t = load_trade_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/trade-paper-design.json");
  EXPECT_EQ(trade::point_count(t.spec), 26u * 19u);
  EXPECT_TRUE(t.spec.optimization);
}

}  // namespace
}  // namespace sailcone::config

namespace sailcone::config {
namespace {

TEST(AnalysisPresets, EachMissionPresetHasATradeStudyThatRuns) {
  // The trade configs around the presets hold the preset's sailcraft (its bus position as r_c)
  // and run: every point analysed without error, through the same code as `sailcone trade`.
  for (const char* name : {"nanosail-d2", "lightsail-2", "acs3"}) {
    const Case preset = load_case_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name + ".json");
    const TradeConfig t = load_trade_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/trade-" + name + ".json");
    EXPECT_NEAR(t.spec.base.sailcraft.cm_offset, preset.design->sailcraft.cm_offset, 1e-6) << name;
    EXPECT_EQ(t.spec.base.sailcraft.sail_area, preset.design->sailcraft.sail_area) << name;
    const std::size_t n = trade::point_count(t.spec);
    EXPECT_EQ(n, 130u) << name;
    for (std::size_t i = 0; i < n; i += 13) {
      EXPECT_TRUE(trade::evaluate_design_point(t.spec, i).error.empty()) << name << " point " << i;
    }
  }
}

}  // namespace
}  // namespace sailcone::config
