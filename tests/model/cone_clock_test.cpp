// The cone and clock angles invert Eq. (14) over the whole sphere, both hemispheres and both
// signs of phi, and stay accurate at the poles (where acos loses half its digits).
#include "sailcone/model/cone_clock.hpp"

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

}  // namespace
}  // namespace sailcone::model
