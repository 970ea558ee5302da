// The torus continuation's diagram: one row per torus, and at a located stability change a row
// between its two tori carrying both the stable and the unstable mean (the styles meet there).
#include "sailcone/plot/torus_continuation_plot.hpp"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sailcone/constants.hpp"
#include "support/plot_script.hpp"

namespace sailcone::plot {
namespace {

TEST(TorusContinuationPlot, AStabilityChangeIsARowWhereBothStylesMeet) {
  TorusContinuationResult r;
  for (int i = 0; i < 2; ++i) {
    periodic::InvariantTorus t;
    t.stable = i == 0;
    t.normal_exponents = {i == 0 ? -0.1 : 0.1};
    t.pointing_error_mean = 0.1 + 0.1 * i;
    t.pointing_error_max = 0.3;
    t.pointing_error_peak_to_peak = 0.1;
    r.points.push_back({2.0 - i, t});
  }
  r.changes.push_back({1.5, true, 2, 0.0});
  const std::string s = torus_continuation_script(r, "k", "Fig. 10", "c.png", "c.svg");
  // Parsed with strtod, which reads gnuplot's NaN.
  std::vector<std::vector<double>> rows;
  for (const std::string& line : test::block_lines(s, "t")) {
    std::vector<double> row;
    const char* p = line.c_str();
    char* end = nullptr;
    for (double v = std::strtod(p, &end); end != p; v = std::strtod(p, &end)) {
      row.push_back(v);
      p = end;
    }
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 3U);
  EXPECT_NEAR(rows[0][1], 0.1 * constants::deg_per_rad, 1e-12);
  EXPECT_TRUE(std::isnan(rows[0][2]));
  EXPECT_DOUBLE_EQ(rows[1][0], 1.5);  // the change, between its tori
  EXPECT_NEAR(rows[1][1], 0.15 * constants::deg_per_rad, 1e-12);
  EXPECT_NEAR(rows[1][2], 0.15 * constants::deg_per_rad, 1e-12);
  EXPECT_NEAR(rows[1][5], 1.0, 1e-15);
  EXPECT_TRUE(std::isnan(rows[2][1]));
  EXPECT_NE(s.find("torus NS"), std::string::npos);
  EXPECT_NE(s.find("set output 'c.svg'"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::plot
