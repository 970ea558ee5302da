// r_c <-> bus position (both directions) and the one density rule, against hand values.
#include "sailcone/model/design.hpp"

#include <gtest/gtest.h>

namespace sailcone::model {
namespace {

TEST(Design, BusPositionAndCmOffsetAreInverse) {
  // Paper example: 1.7 kg sail, 1.3 kg bus, r_c = 0.095 m -> d = 3.0 * 0.095 / 1.3 = 0.2192308 m.
  EXPECT_NEAR(bus_position_for_cm_offset(0.095, 1.7, 1.3), 0.28500 / 1.3, 1e-15);
  EXPECT_NEAR(cm_offset_for_bus_position(0.28500 / 1.3, 1.7, 1.3), 0.095, 1e-15);
  for (double r : {0.0, 1e-3, 0.5, 2.0}) {
    EXPECT_NEAR(cm_offset_for_bus_position(bus_position_for_cm_offset(r, 2.0, 0.7), 2.0, 0.7), r, 1e-15 * (1 + r));
  }
}

TEST(Design, DensityFromTheModelUnlessGiven) {
  Environment env{1.0, 4.56e-6,
                  atmosphere::AtmosphereSpec{atmosphere::AtmosphereModel::vallado, 6.0, false, nullptr, std::nullopt},
                  false};
  resolve_density(env, 700e3, "orbit.altitude");
  EXPECT_EQ(env.density, atmosphere::atmosphere_density(*env.atmosphere, 700e3));
  EXPECT_NE(env.density, 1.0);
  Environment given{5.19e-14, 4.56e-6,
                    atmosphere::AtmosphereSpec{atmosphere::AtmosphereModel::vallado, 6.0, false, nullptr, std::nullopt},
                    true};
  resolve_density(given, 700e3, "orbit.altitude");
  EXPECT_EQ(given.density, 5.19e-14);  // an explicit density overrides the model
  Environment none{2e-14, 4.56e-6, std::nullopt, true};
  resolve_density(none, 700e3, "orbit.altitude");
  EXPECT_EQ(none.density, 2e-14);
  try {
    Environment high{
        0.0, 4.56e-6,
        atmosphere::AtmosphereSpec{atmosphere::AtmosphereModel::vallado, 6.0, false, nullptr, std::nullopt}, false};
    resolve_density(high, 5000e3, "trade.sweep.altitude");
    FAIL() << "no error above the table";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("trade.sweep.altitude", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace sailcone::model
