// Contours by marching squares: a plane's level line is exact, a cell with a missing corner
// yields nothing (no stray line through an empty cell), a saddle gives two segments, and the
// levels are round numbers that include zero.
#include "sailcone/plot/contours.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace sailcone::plot {
namespace {

TEST(Contours, LevelLineOfAPlaneIsExact) {
  // z = x + 2 y on a non-uniform grid: the 1.5 contour is the line x + 2 y = 1.5.
  const std::vector<double> x{0.0, 0.3, 1.0, 2.0}, y{0.0, 0.5, 1.0};
  std::vector<std::vector<double>> z(x.size(), std::vector<double>(y.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = 0; j < y.size(); ++j) z[i][j] = x[i] + 2.0 * y[j];
  }
  const auto seg = contour_segments(x, y, z, 1.5);
  ASSERT_FALSE(seg.empty());
  for (const auto& s : seg) {
    EXPECT_NEAR(s.x0 + 2.0 * s.y0, 1.5, 1e-12);
    EXPECT_NEAR(s.x1 + 2.0 * s.y1, 1.5, 1e-12);
  }
  EXPECT_TRUE(contour_segments(x, y, z, 100.0).empty());
}

TEST(Contours, MissingCornersYieldNoSegment) {
  const std::vector<double> x{0.0, 1.0, 2.0}, y{0.0, 1.0};
  std::vector<std::vector<double>> z{{0.0, 0.0}, {1.0, NAN}, {2.0, 2.0}};
  // Both cells touch the NaN at (1, 1): nothing is drawn anywhere.
  EXPECT_TRUE(contour_segments(x, y, z, 0.5).empty());
  z[1][1] = 1.0;
  EXPECT_EQ(contour_segments(x, y, z, 0.5).size(), 1u);
  EXPECT_THROW((void)contour_segments(x, {0.0}, z, 0.5), std::invalid_argument);
}

TEST(Contours, SaddleGivesTwoSegments) {
  const std::vector<double> x{0.0, 1.0}, y{0.0, 1.0};
  const std::vector<std::vector<double>> z{{1.0, 0.0}, {0.0, 1.0}};
  EXPECT_EQ(contour_segments(x, y, z, 0.5).size(), 2u);
}

void expect_levels(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12 * std::abs(want[i]) + 1e-300) << i;
}

TEST(Contours, RoundLevels) {
  expect_levels(linear_levels(-2.4, 3.4, 6), {-2.0, -1.0, 0.0, 1.0, 2.0, 3.0});
  EXPECT_EQ(linear_levels(-2.4, 3.4, 6)[2], 0.0);  // zero exactly, for the zero contour
  expect_levels(linear_levels(0.013, 0.061, 5), {0.02, 0.03, 0.04, 0.05, 0.06});
  EXPECT_TRUE(linear_levels(1.0, 1.0).empty());
  expect_levels(decade_levels(3e-6, 4e-4), {5e-6, 1e-5, 2e-5, 5e-5, 1e-4, 2e-4});
  expect_levels(decade_levels(2e-9, 2e-3), {1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3});  // powers of ten only
  EXPECT_TRUE(decade_levels(0.0, 1.0).empty());
}

}  // namespace
}  // namespace sailcone::plot
