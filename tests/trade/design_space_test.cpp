// Design space (trade/design_space): decoding a point index, axis keys, density per point.
#include "sailcone/trade/design_space.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/atmosphere/atmosphere.hpp"
#include "trade/trade_fixture.hpp"

namespace sailcone::trade {
namespace {

TEST(DesignSpace, MixedRadixLastAxisFastest) {
  const config::TradeConfig tc = test::small_trade(6, 5);
  ASSERT_EQ(point_count(tc.spec), 30u);
  // Index 7 = altitude #1 (600 km), offset #2 (0.11 m): 7 = 1 * 5 + 2.
  const DesignPoint p = design_point(tc.spec, 7);
  EXPECT_DOUBLE_EQ(p.design.orbit.altitude, 600e3);
  EXPECT_NEAR(p.design.sailcraft.cm_offset, 0.11, 1e-15);
  EXPECT_EQ(p.coordinate[static_cast<std::size_t>(Axis::altitude)], 1u);
  EXPECT_EQ(p.coordinate[static_cast<std::size_t>(Axis::cm_offset)], 2u);
  EXPECT_DOUBLE_EQ(p.spin_ratio, -1.0);
  ASSERT_TRUE(p.target_beta);
  EXPECT_NEAR(*p.target_beta, 30.0 * 3.141592653589793 / 180.0, 1e-15);
  // The density comes from the model at the point's altitude, not the base's.
  atmosphere::AtmosphereSpec a;
  a.model = atmosphere::AtmosphereModel::harris_priester_orbit_average;
  EXPECT_DOUBLE_EQ(p.design.environment.density, atmosphere::atmosphere_density(a, 600e3));
  // The last point is the far corner.
  const DesignPoint last = design_point(tc.spec, 29);
  EXPECT_DOUBLE_EQ(last.design.orbit.altitude, 1000e3);
  EXPECT_DOUBLE_EQ(last.design.sailcraft.cm_offset, 0.2);
}

TEST(DesignSpace, AtmosphereAxis) {
  nlohmann::json j = test::small_trade_json(2, 2);
  j["trade"]["sweep"]["atmosphere"] = {"harris_priester_min", "harris_priester_max"};
  j["trade"]["sweep"]["cm_offset"] = 0.095;
  const config::TradeConfig tc = config::parse_trade(j, "t");
  ASSERT_EQ(point_count(tc.spec), 4u);
  // Axis order: altitude, then atmosphere (enum order), so index 1 = 500 km, maximum column.
  const DesignPoint p = design_point(tc.spec, 1);
  EXPECT_DOUBLE_EQ(p.design.orbit.altitude, 500e3);
  EXPECT_NEAR(p.design.environment.density, 2.042e-12, 1e-24);  // M&G Table 3.8, 500 km, max
  EXPECT_NEAR(design_point(tc.spec, 0).design.environment.density, 0.3916e-12, 1e-25);
}

TEST(DesignSpace, AxisKeysRoundTrip) {
  for (std::size_t i = 0; i < axis_count; ++i) {
    const Axis a = static_cast<Axis>(i);
    ASSERT_TRUE(axis_from_key(axis_key(a)));
    EXPECT_EQ(*axis_from_key(axis_key(a)), a);
  }
  EXPECT_FALSE(axis_from_key("altitude_km"));
}

}  // namespace
}  // namespace sailcone::trade
