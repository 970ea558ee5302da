// The flat-plate solar force (consistent with Eq. 19) and the raise/lower rule (docs/corrections.md §12).
#include "sailcone/model/solar_force.hpp"

#include <gtest/gtest.h>

#include "sailcone/model/torques.hpp"

namespace sailcone::model {
namespace {

TEST(SolarForce, PerfectSailFacingTheSunMatchesSecI) {
  // Sec. I: a perfect 40 m^2 sail at 1 AU produces about 3.6e-4 N; on 3 kg, 0.12 mm/s^2.
  const Eigen::Vector3d f = solar_force_L(o_hat_L, o_hat_L, 4.56e-6, 40.0, 1.0);
  EXPECT_NEAR(f.norm(), 3.648e-4, 1e-7);
  EXPECT_NEAR(f.norm() / 3.0, 1.2e-4, 0.05e-4);
  EXPECT_LT(f.z(), 0.0);  // pushed away from the sun
}

TEST(SolarForce, RaisingFollowsTheForceNotTheLabel) {
  // docs/corrections.md §12: with s = o the in-plane thrust is along +v iff cos b cos phi < 0.
  for (double beta : {0.3, 1.2, 2.0, 2.8}) {
    for (double phi : {0.0, 3.14159265358979}) {
      const Eigen::Vector3d n = normal_from_angles(beta, phi);
      const int expected = std::cos(beta) * std::cos(phi) < 0 ? 1 : -1;
      EXPECT_EQ(along_track_thrust_sign(n, o_hat_L, 0.45), expected) << beta << " " << phi;
    }
  }
  EXPECT_EQ(along_track_thrust_sign(normal_from_angles(1.0, 1.5707963267948966), o_hat_L, 0.45), 0);  // III.B
}

}  // namespace
}  // namespace sailcone::model
