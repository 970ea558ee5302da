// The min-gain plot: each branch that needs a gain is one curve of its k_min values, points
// where k_min = 0 leave a gap on the log axis and are drawn in the k_min = 0 strip beneath it
// instead (the stable branches are in the figure, not only a footnote); the target is marked
// with its k_min; the cone-angle view keeps only the orbit raisers, in degrees over their range.
#include "sailcone/plot/min_gain_plot.hpp"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "support/plot_script.hpp"

namespace sailcone::plot {
namespace {

using equilibria::EquilibriumType;

std::vector<control::BranchGainCurve> curves() {
  control::BranchGainCurve a{};
  a.type = EquilibriumType::iii_a_2;
  a.cos_beta_sign = +1;
  a.raises_orbit = true;
  a.spin_ratio = {-1.5, -1.0, -0.5};
  a.beta = {0.3, 0.5, 0.9};
  a.k_min = {2e-6, 0.0, 4e-6};
  a.k_min_hessian = a.k_min;
  control::BranchGainCurve b{};
  b.type = EquilibriumType::iii_a_1;
  b.cos_beta_sign = -1;
  b.raises_orbit = false;
  b.spin_ratio = {-1.5, -1.0};
  b.beta = {2.0, 2.1};
  b.k_min = {0.0, 0.0};
  b.k_min_hessian = b.k_min;
  return {a, b};
}

using test::block_lines;

TEST(MinGainPlot, CurvesGapsAndTheStableStrip) {
  const std::string s = min_gain_plot_script(curves(), GainAbscissa::spin_ratio, {}, "g.png", "g.svg");
  EXPECT_NE(s.find("$c0 << EOD\n-1.5 2e-06\n\n-0.5 4e-06\nEOD\n"), std::string::npos) << s;
  EXPECT_NE(s.find("title 'III.A.2+'"), std::string::npos);
  // The k_min axis runs to twice the largest k_min; the strip below 5e-5 of that holds k_min = 0.
  EXPECT_NE(s.find("set yrange [2.666666666666666"), std::string::npos) << s;
  // III.A.2+ is stable without control at one spin: drawn there in the strip.
  const auto free0 = block_lines(s, "c0_free");
  ASSERT_EQ(free0.size(), 3u);
  EXPECT_TRUE(free0[0].empty());
  const double y = std::stod(free0[1].substr(free0[1].find(' ') + 1));
  EXPECT_GT(y, 8e-6 * 5e-5 / 15.0);
  EXPECT_LT(y, 8e-6 * 5e-5);
  // III.A.1- needs no gain anywhere: it is a curve of the strip alone, said to be stable.
  EXPECT_EQ(s.find("$c1 << EOD"), std::string::npos);
  EXPECT_EQ(block_lines(s, "c1_free").size(), 2u);
  EXPECT_NE(s.find("title 'III.A.1− (stable, k_{min} = 0)'"), std::string::npos);
  const std::string c = min_gain_plot_script(curves(), GainAbscissa::cone_angle, {}, "g.png", "g.svg");
  EXPECT_NE(c.find("$c0 << EOD\n17.188733853924695 2e-06\n\n51.56620156177409 4e-06\nEOD\n"), std::string::npos) << c;
  EXPECT_EQ(c.find("III.A.1"), std::string::npos);  // not an orbit raiser
  // The cone-angle axis spans the data (17-52 deg, padded), not 0-180 deg.
  EXPECT_NE(c.find("set xrange [16.1"), std::string::npos) << c;
  EXPECT_NE(c.find(":52.5"), std::string::npos);
}

TEST(MinGainPlot, TheTargetIsMarkedWithItsGain) {
  MinGainPlotOptions o;
  o.target = MinGainPlotTarget{"III.A.2+", -1.036, 0.5236, 3.82e-6};
  o.title = "case_1";
  const std::string s = min_gain_plot_script(curves(), GainAbscissa::spin_ratio, o, "g.png", "g.svg");
  EXPECT_EQ(block_lines(s, "target"), std::vector<std::string>{"-1.036 3.82e-06"});
  EXPECT_NE(s.find("III.A.2+: k_{min} = 3.82e-06 N m/rad"), std::string::npos);
  EXPECT_NE(s.find("case\\\\_1"), std::string::npos);
  const std::string c = min_gain_plot_script(curves(), GainAbscissa::cone_angle, o, "g.png", "g.svg");
  EXPECT_NEAR(std::stod(block_lines(c, "target")[0]), 0.5236 * 180.0 / M_PI, 1e-9);
}

TEST(MinGainPlot, NothingToDrawSaysSo) {
  std::vector<control::BranchGainCurve> none = curves();
  none.erase(none.begin());
  const std::string s = min_gain_plot_script(none, GainAbscissa::cone_angle, {}, "g.png", "g.svg");
  EXPECT_NE(s.find("no branch in the range"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::plot
