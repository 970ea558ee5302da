// The quasi-periodic response's plots: the path block is the last window's samples in the
// azimuthal view (radius beta, angle phi) with the reference marked and the zoom framing both;
// the error block is the last window's pointing error in degrees against orbits, with the
// last two windows' mean and maximum drawn at the values the document states; the title says
// it is a long simulation, not a torus, and names the Lyapunov verdict.
#include "sailcone/plot/quasi_periodic_plot.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "sailcone/constants.hpp"
#include "support/plot_script.hpp"

namespace sailcone::plot {
namespace {

using test::block_rows;

sim::Sample sample_at(double t_orbits, double beta, double phi) {
  sim::Sample x{};
  x.t_orbits = t_orbits;
  x.beta = beta;
  x.phi = phi;
  return x;
}

QuasiPeriodicResponse three_samples() {
  QuasiPeriodicResponse q{};
  q.reference_L = Eigen::Vector3d(0.0, 0.0, 1.0);  // beta = 0: the origin of the view
  q.windows = {{120.0, 140.0, 0.05, 0.07, 0.02}, {140.0, 160.0, 0.0501, 0.0702, 0.0201}};
  // The window's samples count orbits from the window's start.
  q.last_window = {sample_at(0.0, 0.1, 0.0), sample_at(10.0, 0.2, constants::pi / 2), sample_at(20.0, 0.1, 0.0)};
  q.last_window_error = {0.01, 0.02, 0.03};
  q.pointing_error_mean = 0.02;
  q.pointing_error_max = 0.03;
  q.lyapunov_exponent = 6.3e-4;
  q.lyapunov_orbits = 60;
  q.verdict = QuasiPeriodicVerdict::stable;
  return q;
}

TEST(QuasiPeriodicPlot, ThePathIsTheLastWindowInTheAzimuthalViewWithTheReference) {
  const std::string s = quasi_periodic_path_script(three_samples(), "Fig. 10", "p.png", "p.svg");
  const auto path = block_rows(s, "path");
  ASSERT_EQ(path.size(), 3u);
  EXPECT_NEAR(path[0][0], 0.1, 1e-15);  // beta cos phi
  EXPECT_NEAR(path[0][1], 0.0, 1e-15);
  EXPECT_NEAR(path[1][0], 0.0, 1e-15);
  EXPECT_NEAR(path[1][1], 0.2, 1e-15);  // beta sin phi
  const auto ref = block_rows(s, "ref");
  ASSERT_EQ(ref.size(), 1u);
  EXPECT_NEAR(ref[0][0], 0.0, 1e-15);
  EXPECT_NEAR(ref[0][1], 0.0, 1e-15);
  // A square zoom around path and reference: x in [0, 0.1], y in [0, 0.2] -> half 0.1 * 1.15.
  double lo = 0.0, hi = 0.0;
  const auto at = s.find("set xrange [");
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(std::sscanf(s.c_str() + at, "set xrange [%lf:%lf]", &lo, &hi), 2);
  EXPECT_NEAR(lo, 0.05 - 0.115, 1e-12);
  EXPECT_NEAR(hi, 0.05 + 0.115, 1e-12);
  EXPECT_NE(s.find("orbits 140-160 of the long simulation, no torus"), std::string::npos);
  EXPECT_NE(s.find("set output 'p.png'"), std::string::npos);
  EXPECT_NE(s.find("set output 'p.svg'"), std::string::npos);
}

TEST(QuasiPeriodicPlot, TheTorussCircleIsDrawnAtItsNodesInTheSameView) {
  QuasiPeriodicResponse q = three_samples();
  periodic::InvariantTorus t;
  t.termination = periodic::TorusTermination::converged;
  t.stable = true;
  // beta 0.1 at phi 0, pi/2, pi: in the view (beta cos phi, beta sin phi), with n = (-sin b sin f, sin b cos f, cos b).
  for (double f : {0.0, constants::pi / 2, constants::pi}) {
    t.n_L.emplace_back(-std::sin(0.1) * std::sin(f), std::sin(0.1) * std::cos(f), std::cos(0.1));
  }
  q.torus = t;
  const std::string s = quasi_periodic_path_script(q, "Fig. 10", "p.png", "p.svg");
  const auto c = block_rows(s, "circle");
  ASSERT_EQ(c.size(), 4u);  // closed
  EXPECT_EQ(c[3], c[0]);
  EXPECT_NEAR(c[0][0], 0.1, 1e-15);
  EXPECT_NEAR(c[0][1], 0.0, 1e-15);
  EXPECT_NEAR(c[1][0], 0.0, 1e-15);
  EXPECT_NEAR(c[1][1], 0.1, 1e-15);
  EXPECT_NEAR(c[2][0], -0.1, 1e-15);
  EXPECT_NE(s.find("invariant torus at whole orbits (3 nodes, stable)"), std::string::npos);
  EXPECT_NE(s.find("the torus's circle at whole orbits"), std::string::npos);
  // Without a torus, no circle.
  EXPECT_EQ(quasi_periodic_path_script(three_samples(), "Fig. 10", "p.png", "p.svg").find("$circle"),
            std::string::npos);
}

TEST(QuasiPeriodicPlot, TheErrorIsInDegreesWithTheStatedMeanAndMaximum) {
  const std::string s = quasi_periodic_error_script(three_samples(), "Fig. 10", "e.png", "e.svg");
  const auto e = block_rows(s, "error");
  ASSERT_EQ(e.size(), 3u);
  EXPECT_DOUBLE_EQ(e[1][0], 150.0);
  EXPECT_NEAR(e[1][1], 0.02 * constants::deg_per_rad, 1e-12);
  const auto mean = block_rows(s, "mean");
  ASSERT_EQ(mean.size(), 2u);
  EXPECT_DOUBLE_EQ(mean[0][0], 140.0);
  EXPECT_DOUBLE_EQ(mean[1][0], 160.0);
  EXPECT_NEAR(mean[0][1], 0.02 * constants::deg_per_rad, 1e-12);
  const auto max = block_rows(s, "max");
  ASSERT_EQ(max.size(), 2u);
  EXPECT_NEAR(max[1][1], 0.03 * constants::deg_per_rad, 1e-12);
  EXPECT_NE(s.find("stable: largest Lyapunov exponent 0.00063 per orbit over 60 orbits"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::plot
