// Loop margins (linear/margins) on loops whose margins are known in closed form:
//  * L(s) = k / (s + 1)^3: each pole adds -60 deg at w = sqrt(3), where |L| = k / 8, so the
//    gain margin is 8 / k there; |L| = 1 at w = sqrt(k^(2/3) - 1), with phase margin
//    180 - 3 atan(w); the balanced disk margin is 1 / max |1/(1 + L) - 1/2| (checked on a
//    dense grid independently);
//  * a second loop, and the MIMO disk margin of two decoupled loops is the smaller of theirs;
//  * k > 8 (closed loop unstable) puts the crossing beyond -1: Octave's rule then reports the
//    largest 1/|L| there, below 1.
#include "sailcone/linear/margins.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace sailcone::linear {
namespace {

/// k / (s + 1)^3 as a Jordan chain, the loop on input 0; optionally a decoupled second loop
/// k2 / (s + 2) on input 1.
StateSpace cubic_loop(double k, double k2 = 0.0) {
  const int n = k2 > 0.0 ? 4 : 3;
  const int m = k2 > 0.0 ? 2 : 1;
  StateSpace s;
  s.A_open = Eigen::MatrixXd::Zero(n, n);
  s.A_open << Eigen::Matrix3d{{-1, 1, 0}, {0, -1, 1}, {0, 0, -1}}, Eigen::MatrixXd::Zero(3, n - 3),
      Eigen::MatrixXd::Zero(n - 3, n);
  s.B = Eigen::MatrixXd::Zero(n, m);
  s.K = Eigen::MatrixXd::Zero(m, n);
  s.B(2, 0) = 1.0;
  s.K(0, 0) = k;
  if (k2 > 0.0) {
    s.A_open(3, 3) = -2.0;
    s.B(3, 1) = 1.0;
    s.K(1, 3) = k2;
  }
  s.A = s.A_open - s.B * s.K;
  s.C = Eigen::MatrixXd::Identity(n, n);
  s.D = Eigen::MatrixXd::Zero(n, m);
  s.orbit_rate = 1.0;
  for (int i = 0; i < m; ++i) s.inputs.push_back({fmt::format("u{}", i), "N m", ""});
  return s;
}

double grid_disk(double k) {
  double best = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double w = std::pow(10.0, -3.0 + 6.0 * i / 200000.0);
    const std::complex<double> l = k / std::pow(std::complex<double>(1.0, w), 3);
    best = std::max(best, std::abs(1.0 / (1.0 + l) - 0.5));
  }
  return 1.0 / best;
}

TEST(Margins, ThirdOrderLoopMatchesItsClosedForm) {
  const double k = 2.0;
  const Margins m = loop_margins(cubic_loop(k));
  ASSERT_TRUE(m.closed_loop_stable);
  ASSERT_EQ(m.loops.size(), 1u);
  const LoopMargin& l = m.loops.front();
  ASSERT_TRUE(l.gain_margin);
  EXPECT_NEAR(*l.gain_margin, 8.0 / k, 1e-10);
  EXPECT_NEAR(*l.gain_margin_frequency, std::sqrt(3.0), 1e-10);
  const double wc = std::sqrt(std::pow(k, 2.0 / 3.0) - 1.0);
  ASSERT_TRUE(l.phase_margin_frequency);
  EXPECT_NEAR(*l.phase_margin_frequency, wc, 1e-10);
  EXPECT_NEAR(l.phase_margin_deg, 180.0 - 3.0 * std::atan(wc) * 180.0 / std::numbers::pi, 1e-8);
  EXPECT_NEAR(l.disk.alpha, grid_disk(k), 1e-6 * grid_disk(k));
  // L(0) = k > 0: no real crossing at DC.
  ASSERT_TRUE(l.dc_gain);
  EXPECT_NEAR(*l.dc_gain, k, 1e-12);
  EXPECT_FALSE(l.dc_gain_margin);
  // One loop: the MIMO disk is the loop's.
  EXPECT_NEAR(m.mimo.alpha, l.disk.alpha, 1e-9);
  EXPECT_LT(m.mimo.gain_low, 1.0);
  EXPECT_GT(*m.mimo.gain_high, 1.0);
}

TEST(Margins, TheMimoDiskOfDecoupledLoopsIsTheSmallerOne) {
  const Margins m = loop_margins(cubic_loop(2.0, 5.0));
  ASSERT_EQ(m.loops.size(), 2u);
  // k2 / (s + 2): phase never reaches -180 deg, |L| = 1 at sqrt(21).
  EXPECT_FALSE(m.loops[1].gain_margin);
  EXPECT_NEAR(*m.loops[1].phase_margin_frequency, std::sqrt(21.0), 1e-9);
  EXPECT_NEAR(m.mimo.alpha, std::min(m.loops[0].disk.alpha, m.loops[1].disk.alpha), 1e-8);
}

TEST(Margins, AnUnstableLoopGetsOctavesGainMarginBelowOne) {
  const Margins m = loop_margins(cubic_loop(16.0));
  EXPECT_FALSE(m.closed_loop_stable);
  ASSERT_TRUE(m.loops.front().gain_margin);
  EXPECT_NEAR(*m.loops.front().gain_margin, 0.5, 1e-10);
}

TEST(Margins, ANegativeStaticGainIsARealCrossingAtDc) {
  // L(s) = -k / (s + 1)^3 (positive feedback at DC): 1 - g k = 0 at g = 1/k.
  StateSpace s = cubic_loop(-0.25);
  const Margins m = loop_margins(s);
  ASSERT_TRUE(m.loops.front().dc_gain_margin);
  EXPECT_NEAR(*m.loops.front().dc_gain_margin, 4.0, 1e-12);
}

TEST(Margins, NoLoopHasNoMargins) {
  StateSpace s = cubic_loop(2.0, 5.0);
  s.K.row(1).setZero();
  s.A = s.A_open - s.B * s.K;
  const Margins m = loop_margins(s);
  EXPECT_FALSE(m.loops[1].loop);
  EXPECT_FALSE(m.loops[1].gain_margin);
  EXPECT_DOUBLE_EQ(m.loops[1].phase_margin_deg, 180.0);
}

}  // namespace
}  // namespace sailcone::linear
