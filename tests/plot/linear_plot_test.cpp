// The root-locus and Bode figures (plot/linear_plot): every eigenvalue of every gain is in the
// s-plane block, in units of omega_o, with log10 of its gain for the colour; the config's gain
// is marked in both panels and each crossing in the lower one; the Bode blocks hold each closed
// loop's magnitude in dB and a phase without 360-degree jumps.
#include "sailcone/plot/linear_plot.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/plot_script.hpp"

namespace sailcone::plot {
namespace {

RootLocusAnalysis locus() {
  RootLocusAnalysis a;
  a.target = "III.A.2+";
  a.orbit_rate = 1e-3;
  a.locus.gain = linear::Gain::potential_gain;
  a.locus.config_gain = 1e-4;
  for (double g : {1e-6, 1e-5, 1e-4}) {
    linear::LocusPoint p;
    p.gain = g;
    p.eigenvalues = {{-1e-4, -2e-3}, {-1e-4, 2e-3}};
    p.least_damping_ratio = 0.05;
    a.locus.points.push_back(p);
  }
  a.locus.crossings.push_back({3.8e-6, 0.0, "real", 1, 0});
  return a;
}

TEST(LinearPlot, TheRootLocusHoldsEveryEigenvalueAndMarksTheConfigAndTheCrossing) {
  const std::string s = root_locus_script(locus(), "Fig. 7", "a.png", "a.svg");
  const auto ev = test::block_rows(s, "ev");
  ASSERT_EQ(ev.size(), 6u);
  EXPECT_NEAR(ev[0][0], -0.1, 1e-12);
  EXPECT_NEAR(ev[0][1], -2.0, 1e-12);
  EXPECT_NEAR(ev[0][2], -6.0, 1e-12);
  EXPECT_EQ(test::block_rows(s, "config").size(), 2u);
  EXPECT_NE(s.find("at the config gain 0.0001"), std::string::npos);
  EXPECT_NE(s.find("real crossing 3.8e-06"), std::string::npos);
  EXPECT_NE(s.find("config 0.0001"), std::string::npos);
  EXPECT_NE(s.find("stability boundary"), std::string::npos);
}

TEST(LinearPlot, TheBodePhaseIsUnwrapped) {
  LinearEquilibrium e;
  e.id = "test";
  // L(s) = 8 / (s + 1)^3 on one input: the phase runs from 0 to -270 deg without a jump.
  linear::StateSpace& s = e.model;
  s.A_open = Eigen::Matrix3d{{-1, 1, 0}, {0, -1, 1}, {0, 0, -1}};
  s.B = Eigen::Vector3d(0, 0, 1);
  s.K = Eigen::RowVector3d(8, 0, 0);
  s.A = s.A_open - s.B * s.K;
  s.orbit_rate = 1.0;
  s.inputs = {{"tau_1", "N m", ""}};
  const std::string script = bode_script(e, "t", "b.png", "b.svg");
  const auto rows = test::block_rows(script, "l0");
  ASSERT_GT(rows.size(), 100u);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_LT(std::abs(rows[i][2] - rows[i - 1][2]), 90.0);
  EXPECT_NEAR(rows.front()[1], 20.0 * std::log10(8.0), 0.01);
  EXPECT_LT(rows.back()[2], -260.0);
}

}  // namespace
}  // namespace sailcone::plot
