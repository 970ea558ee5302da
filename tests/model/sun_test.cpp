// Sun direction table (config key `sun_direction`).
#include "sailcone/model/sun.hpp"

#include <gtest/gtest.h>

namespace sailcone::model {
namespace {

TEST(Sun, LabelsRoundTripAndVectors) {
  for (SunDirection s : {SunDirection::orbit_normal, SunDirection::anti_orbit_normal}) {
    EXPECT_EQ(sun_direction_from_label(sun_direction_label(s)), s);
  }
  EXPECT_FALSE(sun_direction_from_label("sideways").has_value());
  EXPECT_EQ(sun_vector_L(SunDirection::orbit_normal), Eigen::Vector3d(0, 0, 1));  // s = o (Eq. 20)
  EXPECT_EQ(sun_vector_L(SunDirection::anti_orbit_normal), Eigen::Vector3d(0, 0, -1));
}

}  // namespace
}  // namespace sailcone::model
