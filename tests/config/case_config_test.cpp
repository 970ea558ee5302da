// Config parsing and validation: every bad value is refused with the key path, the
// allowed range and the value received.
#include "sailcone/config/case_config.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace sailcone::config {
namespace {

using nlohmann::json;

json paper_json() {
  return json::parse(embedded_default_config());
}

std::string error_of(const json& j) {
  try {
    (void)parse_case(j, "test");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Config, EmbeddedDefaultIsTheShippedPaperExample) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/paper-example.json");
  ASSERT_TRUE(in);
  EXPECT_EQ(json::parse(in), paper_json());
  const Case c = default_case();
  EXPECT_EQ(c.source, model::CoefficientSource::physical);
  ASSERT_TRUE(c.design.has_value());
  EXPECT_EQ(c.design->sailcraft.sail_area, 40.0);
  EXPECT_EQ(c.design->orbit.altitude, 700e3);
}

TEST(Config, CoefficientsWinOverPhysicalKeys) {
  json j = paper_json();
  j["coefficients"] = {
      {"tau_am", 1e-6}, {"tau_sm", 2e-6}, {"inertia_normal", 10.0}, {"inertia_transverse", 6.0}, {"orbit_rate", 1e-3}};
  const Case c = parse_case(j, "test");
  EXPECT_EQ(c.source, model::CoefficientSource::coefficients);
  EXPECT_EQ(c.coefficients.tau_am, 1e-6);
  EXPECT_EQ(c.coefficients.inertia_normal, 10.0);
  EXPECT_TRUE(c.design.has_value());
  // Coefficients alone are a complete case.
  json only;
  only["coefficients"] = j["coefficients"];
  EXPECT_EQ(parse_case(only, "test").source, model::CoefficientSource::coefficients);
}

TEST(Config, BusPositionGivesTheCmOffset) {
  json j = paper_json();
  j["sailcraft"].erase("cm_offset");
  j["sailcraft"]["bus_position"] = 0.095 * 3.0 / 1.3;
  const Case c = parse_case(j, "test");
  EXPECT_NEAR(c.design->sailcraft.cm_offset, 0.095, 1e-15);
  EXPECT_TRUE(c.cm_offset_from_bus_position);
}

struct BadCase {
  std::string name;
  std::function<void(json&)> edit;
  std::string expected;
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

class ConfigBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(ConfigBad, IsRefusedWithKeyRangeAndValue) {
  json j = paper_json();
  GetParam().edit(j);
  EXPECT_EQ(error_of(j), GetParam().expected);
}

const BadCase bad_cases[] = {
    {"unknown_key", [](json& j) { j["sailcraft"]["sail_are"] = 1.0; },
     "sailcraft.sail_are: unknown key; did you mean 'sail_area'?"},
    {"unknown_top", [](json& j) { j["enviroment"] = json::object(); },
     "enviroment: unknown key; did you mean 'environment'?"},
    {"wrong_type", [](json& j) { j["sailcraft"]["sail_mass"] = "heavy"; },
     "sailcraft.sail_mass: must be a number [kg], got a string \"heavy\""},
    {"bool_type", [](json& j) { j["orbit"]["altitude"] = true; },
     "orbit.altitude: must be a number [m], got a boolean true"},
    {"neg_mass", [](json& j) { j["sailcraft"]["sail_mass"] = -1; }, "sailcraft.sail_mass: must be > 0 [kg], got -1"},
    {"zero_bus", [](json& j) { j["sailcraft"]["bus_mass"] = 0; }, "sailcraft.bus_mass: must be > 0 [kg], got 0"},
    {"zero_area", [](json& j) { j["sailcraft"]["sail_area"] = 0.0; }, "sailcraft.sail_area: must be > 0 [m^2], got 0"},
    {"fs_high", [](json& j) { j["sailcraft"]["specular_fraction"] = 1.3; },
     "sailcraft.specular_fraction: must be in [0, 1], got 1.3"},
    {"fs_low", [](json& j) { j["sailcraft"]["specular_fraction"] = -0.1; },
     "sailcraft.specular_fraction: must be in [0, 1], got -0.1"},
    {"alt_zero", [](json& j) { j["orbit"]["altitude"] = 0; }, "orbit.altitude: must be > 0 [m], got 0"},
    {"alt_neg", [](json& j) { j["orbit"]["altitude"] = -5e3; }, "orbit.altitude: must be > 0 [m], got -5000"},
    {"neg_inertia", [](json& j) { j["sailcraft"]["inertia_normal"] = -2.0; },
     "sailcraft.inertia_normal: must be > 0 [kg m^2], got -2"},
    {"neg_density", [](json& j) { j["environment"]["density"] = -1e-12; },
     "environment.density: must be >= 0 [kg/m^3], got -1e-12"},
    {"missing_key", [](json& j) { j["sailcraft"].erase("sail_area"); },
     "sailcraft.sail_area: required key is missing (must be > 0 [m^2])"},
    {"missing_object", [](json& j) { j.erase("orbit"); }, "orbit: required object is missing"},
    {"not_object", [](json& j) { j["orbit"] = 7; }, "orbit: must be an object, got a number"},
    {"both_offsets", [](json& j) { j["sailcraft"]["bus_position"] = 0.2; },
     "sailcraft: give either cm_offset or bus_position, not both (got cm_offset = 0.095 m, "
     "bus_position = 0.2 m)"},
    {"triangle",
     [](json& j) {
       j["sailcraft"]["inertia_normal"] = 30.0;
       j["sailcraft"]["inertia_transverse"] = 10.0;
     },
     "sailcraft: inertia_normal must be <= 2 * inertia_transverse (triangle inequality of a "
     "rigid body), got I_n = 30 kg m^2, I_T = 10 kg m^2"},
    {"description_type", [](json& j) { j["description"] = 3; }, "description: must be a string, got a number"},
    {"coeff_missing",
     [](json& j) {
       j["coefficients"] = {{"tau_am", 1e-6}};
     },
     "coefficients.tau_sm: required key is missing (must be >= 0 [N m])"},
    {"coeff_neg_rate",
     [](json& j) {
       j["coefficients"] = {{"tau_am", 1e-6},
                            {"tau_sm", 1e-6},
                            {"inertia_normal", 10.0},
                            {"inertia_transverse", 6.0},
                            {"orbit_rate", -1e-3}};
     },
     "coefficients.orbit_rate: must be > 0 [rad/s], got -0.001"},
    {"coeff_unknown",
     [](json& j) {
       j["coefficients"] = {{"tau_gm", 1e-6}};
     },
     "coefficients.tau_gm: unknown key; did you mean 'tau_am'?"},
    {"huge_cd", [](json& j) { j["sailcraft"]["drag_coefficient"] = 1e300; },
     "sailcraft.drag_coefficient: must be in [0, 10], got 1e+300"},
    {"derived_overflow",
     [](json& j) {
       j["sailcraft"]["sail_area"] = 1e300;
       j["sailcraft"]["sail_mass"] = 1e300;
     },
     "sailcraft: the physical inputs give a derived inertia_normal of inf, outside its valid range (finite, > 0)"},
    {"sun_value", [](json& j) { j["sun_direction"] = "sideways"; },
     "sun_direction: must be one of \"orbit_normal\", \"anti_orbit_normal\", got \"sideways\""},
    {"sun_type", [](json& j) { j["sun_direction"] = 1; },
     "sun_direction: must be one of \"orbit_normal\", \"anti_orbit_normal\", got a number"},
};

INSTANTIATE_TEST_SUITE_P(Catalogue, ConfigBad, ::testing::ValuesIn(bad_cases),
                         [](const auto& info) { return info.param.name; });

TEST(Config, TopLevelMustBeAnObject) {
  EXPECT_EQ(error_of(json::array({1, 2})), "test: the config must be a JSON object, got an array");
}

TEST(Config, FileErrorsNameThePath) {
  const auto dir = std::filesystem::temp_directory_path() / "sailcone_config_test";
  std::filesystem::create_directories(dir);
  auto message = [](const std::string& p) {
    try {
      (void)load_case_file(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message((dir / "missing.json").string()),
            "config: cannot read '" + (dir / "missing.json").string() + "': no such file");
  EXPECT_EQ(message(dir.string()), "config: cannot read '" + dir.string() + "': not a regular file");
  const auto bad = dir / "bad.json";
  std::ofstream(bad) << "{ \"sailcraft\": ";
  EXPECT_EQ(message(bad.string()).rfind("config: sailcraft: '" + bad.string() + "' is not valid JSON: ", 0), 0u)
      << message(bad.string());
  const auto empty = dir / "empty.json";
  std::ofstream(empty) << "";
  EXPECT_EQ(message(empty.string()).rfind("config: '" + empty.string() + "' is not valid JSON", 0), 0u);
  const auto nan = dir / "nan.json";
  std::ofstream(nan) << "{\"orbit\": {\"altitude\": NaN}}";
  EXPECT_EQ(message(nan.string()).rfind("config: orbit.altitude: '" + nan.string() + "' is not valid JSON", 0), 0u)
      << message(nan.string());
  const auto inf = dir / "inf.json";
  std::ofstream(inf) << R"({"coefficients": {"tau_am": 1e400, "tau_sm": 0, "inertia_normal": 1,
                            "inertia_transverse": 1, "orbit_rate": 1e-3}})";
  const std::string inf_msg = message(inf.string());
  EXPECT_FALSE(inf_msg.empty());
  EXPECT_EQ(inf_msg,
            "config: coefficients.tau_am: the number 1e400 is outside the range of a double (magnitude at most "
            "about 1.8e308) ('" +
                inf.string() + "' line 1, column 29)");
  std::filesystem::remove_all(dir);
}

TEST(Config, NearestKey) {
  EXPECT_EQ(nearest_key("altitud", {"altitude", "body_radius"}), "altitude");
  EXPECT_EQ(nearest_key("CD", {"drag_coefficient", "cm_offset"}), "cm_offset");
}

TEST(Config, CoefficientsWhoseScaleOverflowsAreRefused) {
  // Reliability catalogue: orbit_rate 1e200 made omega_o^2 I_n infinite (margins -nan and I.B
  // called stable); 1e-200 made it zero (null ratios). Both are refused where the case is made.
  json j = {{"coefficients",
             {{"tau_am", 1.2e-5},
              {"tau_sm", 9.4e-6},
              {"inertia_normal", 11.3},
              {"inertia_transverse", 5.7},
              {"orbit_rate", 1e200}}}};
  EXPECT_EQ(error_of(j).rfind("coefficients: these coefficients give omega_o^2 I_n = inf N m", 0), 0u) << error_of(j);
  j["coefficients"]["orbit_rate"] = 1e-200;
  EXPECT_EQ(error_of(j).rfind("coefficients: these coefficients give omega_o^2 I_n = 0 N m", 0), 0u) << error_of(j);
  j["coefficients"]["orbit_rate"] = 1e-3;
  j["coefficients"]["tau_am"] = 1e300;
  j["coefficients"]["inertia_normal"] = 1e-300;
  j["coefficients"]["inertia_transverse"] = 0.6e-300;
  EXPECT_NE(error_of(j).find("tau_am / (omega_o^2 I_n) = inf, which must be finite"), std::string::npos) << error_of(j);
}

}  // namespace
}  // namespace sailcone::config

namespace {

nlohmann::json atmosphere_case(const nlohmann::json& environment) {
  nlohmann::json j = nlohmann::json::parse(sailcone::config::embedded_default_config());
  j["environment"] = environment;
  return j;
}

TEST(ConfigAtmosphere, ModelGivesTheDensityAtTheAltitude) {
  // 700 km: Vallado's 700 km row, 3.614e-14 kg/m^3 exactly.
  const auto c = sailcone::config::parse_case(atmosphere_case({{"atmosphere", "vallado"}}), "t");
  EXPECT_DOUBLE_EQ(c.design->environment.density, 3.614e-14);
  EXPECT_FALSE(c.design->environment.density_explicit);
  ASSERT_TRUE(c.design->environment.atmosphere);
}

TEST(ConfigAtmosphere, ExplicitDensityOverrides) {
  const auto c = sailcone::config::parse_case(atmosphere_case({{"atmosphere", "vallado"}, {"density", 1e-13}}), "t");
  EXPECT_DOUBLE_EQ(c.design->environment.density, 1e-13);
  EXPECT_TRUE(c.design->environment.density_explicit);
}

TEST(ConfigAtmosphere, BadValuesNameTheKey) {
  const auto message = [](const nlohmann::json& env) {
    try {
      (void)sailcone::config::parse_case(atmosphere_case(env), "t");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"atmosphere", "msis"}}),
            "environment.atmosphere: must be one of \"vallado\", \"harris_priester_min\", \"harris_priester_max\", "
            "\"harris_priester_orbit_average\", \"nrlmsise00\", got \"msis\"");
  EXPECT_EQ(message(nlohmann::json::object()),
            "environment.density: required key is missing (must be >= 0 [kg/m^3]; or name a model in "
            "environment.atmosphere: \"vallado\", \"harris_priester_min\", \"harris_priester_max\", "
            "\"harris_priester_orbit_average\", \"nrlmsise00\")");
  EXPECT_EQ(message({{"atmosphere", "harris_priester_orbit_average"}, {"harris_priester_exponent", 7}}),
            "environment.harris_priester_exponent: must be in [2, 6], got 7");
  EXPECT_EQ(message({{"atmosphere", "vallado"}, {"harris_priester_exponent", 4}}),
            "environment.harris_priester_exponent: applies only to \"harris_priester_orbit_average\", got "
            "atmosphere \"vallado\"");
  EXPECT_EQ(message({{"atmosphere", "vallado"}, {"extrapolate_above_table", 1}}),
            "environment.extrapolate_above_table: must be true or false, got a number");
  EXPECT_EQ(message({{"atmosfere", "vallado"}}), "environment.atmosfere: unknown key; did you mean 'atmosphere'?");
  nlohmann::json high = atmosphere_case({{"atmosphere", "harris_priester_max"}});
  high["orbit"]["altitude"] = 1.5e6;
  try {
    (void)sailcone::config::parse_case(high, "t");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "orbit.altitude: the harris_priester_max atmosphere is tabulated for altitudes in [100, 1000] km, got "
              "1500 km (set environment.extrapolate_above_table to continue the top band)");
  }
  high["environment"]["extrapolate_above_table"] = true;
  EXPECT_GT(sailcone::config::parse_case(high, "t").design->environment.density, 0.0);
}

}  // namespace
