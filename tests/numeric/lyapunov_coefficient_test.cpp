// The first Lyapunov coefficient against fields whose normal form is known by hand: the Hopf
// normal form itself (cubic terms only), and a pair slaved to a stable mode through quadratic
// terms (where l1 comes only from the B-terms of the formula, through the centre manifold).
#include "sailcone/numeric/lyapunov_coefficient.hpp"

#include <gtest/gtest.h>

namespace sailcone::numeric {
namespace {

TEST(LyapunovCoefficient, TheNormalFormsCubicTermIsRecoveredWithItsSign) {
  // x' = -w y + s x r^2, y' = w x + s y r^2. With q = (1, -i)/sqrt 2, z = (x + i y)/sqrt 2 obeys
  // z' = i w z + 2 s z |z|^2, so G21 = 4 s and l1 = G21 / (2 w) = 2 s / w (Kuznetsov Eq. 3.20).
  for (const double s : {-1.0, 0.3}) {
    const double w = 2.0;
    const VectorField g = [&](const Eigen::VectorXd& v) {
      const double r2 = v.squaredNorm();
      Eigen::VectorXd d(2);
      d << -w * v(1) + s * v(0) * r2, w * v(0) + s * v(1) * r2;
      return d;
    };
    const auto c = first_lyapunov_coefficient(g, 2);
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(c->frequency, w, 1e-9);
    EXPECT_NEAR(c->real_part, 0.0, 1e-9);
    EXPECT_NEAR(c->lyapunov_coefficient, 2.0 * s / w, 1e-5) << s;
  }
}

TEST(LyapunovCoefficient, AQuadraticCouplingToAStableModeActsThroughTheCentreManifold) {
  // x' = -w y + x u, y' = w x + y u, u' = -m u + (x^2 + y^2): on the centre manifold
  // u = r^2 / m exactly to second order (r^2 is constant to that order), so the pair sees the
  // cubic s = 1/m: l1 = 2 / (m w) > 0, subcritical. No cubic term in the field at all.
  const double w = 2.0, m = 0.5;
  const VectorField g = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd d(3);
    d << -w * v(1) + v(0) * v(2), w * v(0) + v(1) * v(2), -m * v(2) + v(0) * v(0) + v(1) * v(1);
    return d;
  };
  const auto c = first_lyapunov_coefficient(g, 3);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->lyapunov_coefficient, 2.0 / (m * w), 1e-5);
  // Without a complex pair there is no Hopf point.
  const VectorField real = [](const Eigen::VectorXd& v) { return Eigen::VectorXd(-v); };
  EXPECT_FALSE(first_lyapunov_coefficient(real, 2).has_value());
}

}  // namespace
}  // namespace sailcone::numeric
