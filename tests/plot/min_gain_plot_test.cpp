// The min-gain plot: each branch that needs a gain is one curve of its k_min values, points
// where k_min = 0 leave a gap (a log axis cannot hold them), branches stable without control
// are named in the note, and the cone-angle view keeps only the orbit raisers.
#include "sailcone/plot/min_gain_plot.hpp"

#include <gtest/gtest.h>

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

TEST(MinGainPlot, CurvesGapsAndTheStableNote) {
  const std::string s = min_gain_plot_script(curves(), GainAbscissa::spin_ratio, "g.png", "g.svg");
  EXPECT_NE(s.find("$c0 << EOD\n-1.5 2e-06\n\n-0.5 4e-06\nEOD\n"), std::string::npos) << s;
  EXPECT_NE(s.find("title 'III.A.2+'"), std::string::npos);
  EXPECT_EQ(s.find("$c1"), std::string::npos);  // III.A.1- needs no gain anywhere
  EXPECT_NE(s.find("stable without control: III.A.1−"), std::string::npos);
  // Four decades below the largest k_min, to twice it.
  EXPECT_NE(s.find("set yrange [4e-10:8e-06]"), std::string::npos);
  const std::string c = min_gain_plot_script(curves(), GainAbscissa::cone_angle, "g.png", "g.svg");
  EXPECT_NE(c.find("$c0 << EOD\n0.3 2e-06\n\n0.9 4e-06\nEOD\n"), std::string::npos) << c;
  EXPECT_EQ(c.find("III.A.1"), std::string::npos);  // not an orbit raiser
}

TEST(MinGainPlot, NothingToDrawSaysSo) {
  std::vector<control::BranchGainCurve> none = curves();
  none.erase(none.begin());
  const std::string s = min_gain_plot_script(none, GainAbscissa::cone_angle, "g.png", "g.svg");
  EXPECT_NE(s.find("no branch needs a gain"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::plot
