// The cone and clock angles invert Eq. (14) over the whole sphere, both hemispheres and both
// signs of phi, and stay accurate at the poles (where acos loses half its digits); an offset in the
// tangent plane moves the normal by exactly that angle, along increasing beta at direction 0.
#include "sailcone/model/cone_clock.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace sailcone::model {
namespace {

TEST(ConeClock, InvertsEq14) {
  for (const double b : {1e-9, 0.5236, 1.5, 2.0604, M_PI - 1e-9}) {
    for (const double phi : {-3.0, -M_PI / 2, 0.0, 1.0, M_PI / 2, 3.0}) {
      // Eq. (14): n = (-sin b sin phi, sin b cos phi, cos b) in (r, v, o).
      const auto [b2, phi2] = cone_and_clock({-std::sin(b) * std::sin(phi), std::sin(b) * std::cos(phi), std::cos(b)});
      EXPECT_NEAR(b2, b, 1e-15 * (1.0 + b)) << b << " " << phi;
      EXPECT_NEAR(phi2, phi, 1e-12) << b << " " << phi;
    }
  }
}

TEST(ConeClock, AnOffsetInTheTangentPlaneMovesTheNormalByThatAngle) {
  const auto normal = [](double b, double p) {
    return Eigen::Vector3d(-std::sin(b) * std::sin(p), std::sin(b) * std::cos(p), std::cos(b));
  };
  for (const double b : {0.0, 0.3, 1.2, M_PI}) {
    for (const double dir : {0.0, 0.7, M_PI / 2, -2.0}) {
      const double off = 0.05;
      const Eigen::Vector3d n = offset_normal(b, 0.4, off, dir);
      EXPECT_NEAR(n.norm(), 1.0, 1e-15);
      EXPECT_NEAR(std::acos(std::clamp(n.dot(normal(b, 0.4)), -1.0, 1.0)), off, 1e-9) << b << " " << dir;
    }
  }
  // Direction 0 is increasing beta: the same clock angle, beta + offset.
  const auto [b1, p1] = cone_and_clock(offset_normal(1.2, 0.4, 0.05, 0.0));
  EXPECT_NEAR(b1, 1.25, 1e-12);
  EXPECT_NEAR(p1, 0.4, 1e-12);
  // Direction pi/2 is increasing phi (beta unchanged to second order in the offset).
  const auto [b2, p2] = cone_and_clock(offset_normal(1.2, 0.4, 1e-4, M_PI / 2));
  EXPECT_NEAR(b2, 1.2, 1e-8);
  EXPECT_NEAR(p2, 0.4 + 1e-4 / std::sin(1.2), 1e-10);
}

}  // namespace
}  // namespace sailcone::model
