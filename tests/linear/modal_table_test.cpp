// The modal table (linear/modal_table) on models whose modes are known:
//  * x'' + 2 zeta w x' + w^2 x = 0 has lambda = w (-zeta +- i sqrt(1 - zeta^2)): natural
//    frequency w, damping ratio zeta, time to half amplitude ln 2 / (zeta w);
//  * the order is `damp`'s (by natural frequency); an unstable pole gets a doubling time;
//  * Floquet: mu = exp(lambda T) gives back lambda (principal branch).
#include "sailcone/linear/modal_table.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace sailcone::linear {
namespace {

TEST(ModalTable, ADampedOscillatorHasItsFrequencyAndDampingRatio) {
  const double w_o = 1e-3;
  const double w = 0.7 * w_o;
  const double zeta = 0.2;
  StateSpace s;
  s.A = Eigen::MatrixXd{{0.0, 1.0, 0.0, 0.0},
                        {-w * w, -2.0 * zeta * w, 0.0, 0.0},
                        {0.0, 0.0, 3.0 * w_o, 0.0},
                        {0.0, 0.0, 0.0, -0.1 * w_o}};
  s.orbit_rate = w_o;
  const std::vector<Mode> modes = modal_table(s);
  ASSERT_EQ(modes.size(), 4u);
  EXPECT_NEAR(modes[0].natural_frequency, 0.1 * w_o, 1e-15);
  EXPECT_NEAR(modes[0].damping_ratio, 1.0, 1e-12);
  EXPECT_NEAR(modes[1].natural_frequency, w, 1e-12 * w);
  EXPECT_NEAR(modes[2].natural_frequency, w, 1e-12 * w);
  EXPECT_LT(modes[1].eigenvalue.imag(), 0.0);  // the pair's lower half first
  EXPECT_NEAR(modes[1].damping_ratio, zeta, 1e-12);
  EXPECT_NEAR(modes[1].natural_frequency_per_orbit, 0.7, 1e-12);
  const double period = 2.0 * std::numbers::pi / w_o;
  EXPECT_NEAR(*modes[1].time_to_half_orbits, std::numbers::ln2 / (zeta * w) / period, 1e-10);
  EXPECT_FALSE(modes[1].time_to_double_orbits);
  EXPECT_NEAR(modes[3].damping_ratio, -1.0, 1e-12);
  EXPECT_NEAR(*modes[3].time_to_double_orbits, std::numbers::ln2 / (3.0 * w_o) / period, 1e-10);
}

TEST(ModalTable, FloquetExponentsAreTheLogarithmsOverThePeriod) {
  const double w_o = 1e-3;
  const double t = 2.0 * std::numbers::pi / w_o;
  const std::complex<double> lambda(-0.05 * w_o, 0.3 * w_o);
  const std::vector<Mode> m = floquet_table({std::exp(lambda * t), std::exp(std::conj(lambda) * t), -0.5}, t, w_o);
  ASSERT_EQ(m.size(), 3u);
  bool found = false;
  for (const Mode& x : m) {
    if (std::abs(x.eigenvalue - lambda) < 1e-15) found = true;
  }
  EXPECT_TRUE(found);
  for (const Mode& x : m) {
    if (x.multiplier->imag() == 0.0 && x.multiplier->real() < 0.0) {
      EXPECT_EQ(x.name, "period-doubling type (mu < 0)");
    }
  }
}

}  // namespace
}  // namespace sailcone::linear
