// The Neimark-Sacker coefficient of a map. Reference values by hand: for the normal form
// zeta -> e^{i theta} zeta (1 + c |zeta|^2) on R^2 (zeta = y1 + i y2), with q = (1, -i)/sqrt 2 the
// map in z (y = z q + conj(z q)) is z -> e^{i theta} z + 2 e^{i theta} c z^2 conj(z), so
// g21 = 2! 1! 2 e^{i theta} c and d = 1/2 Re(e^{-i theta} g21) = 2 Re(c). The coefficient is a
// normal-form invariant: the same map seen through a near-identity change of coordinates, in
// two dimensions or with a third, contracting direction mixed in, has the same d (that tests the
// B terms and both resolvents, which vanish for the normal form itself).
#include "sailcone/numeric/neimark_sacker_coefficient.hpp"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>

namespace sailcone::numeric {
namespace {

using Vec = Eigen::VectorXd;

constexpr double theta = 1.1;
const std::complex<double> c(-0.3, 0.5);

/// The normal form on (y1, y2), and y3 -> y3 / 2 when there is a third component.
Vec normal_form(const Vec& y) {
  const std::complex<double> zeta(y(0), y(1));
  const std::complex<double> out = std::polar(1.0, theta) * zeta * (1.0 + c * std::norm(zeta));
  Vec r = y;
  r(0) = out.real();
  r(1) = out.imag();
  if (y.size() > 2) r(2) = 0.5 * y(2);
  return r;
}

Eigen::MatrixXd rotation(int n) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  a << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return a;
}

TEST(NeimarkSackerCoefficient, TheNormalFormGivesTwiceTheRealPartOfItsCubicCoefficient) {
  const auto r = neimark_sacker_coefficient(normal_form, rotation(2));
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->theta, theta, 1e-12);
  EXPECT_NEAR(r->modulus, 1.0, 1e-12);
  EXPECT_NEAR(r->coefficient, 2.0 * c.real(), 1e-6);  // differences of a cubic: truncation only
  EXPECT_EQ(r->criticality, "supercritical");
  EXPECT_TRUE(r->resonance.empty());
  // The opposite sign is subcritical.
  const auto flipped = neimark_sacker_coefficient(
      [](const Vec& y) {
        Vec m = normal_form(y);
        const Vec lin = rotation(2) * y;
        return Vec(2.0 * lin - m);  // cubic term negated
      },
      rotation(2));
  ASSERT_TRUE(flipped);
  EXPECT_NEAR(flipped->coefficient, -2.0 * c.real(), 1e-6);
  EXPECT_EQ(flipped->criticality, "subcritical");
}

TEST(NeimarkSackerCoefficient, ANearIdentityChangeOfCoordinatesLeavesItUnchanged) {
  // h(y) = y + quadratic terms, with an exact inverse (two triangular shears); the map seen
  // in the new coordinates is h^-1 o P o h, whose linear part is P's.
  for (const int n : {2, 3}) {
    const double a1 = 0.7, a2 = -0.4, a3 = 0.9, a4 = 0.6;
    // With a third component, y1 of the new map depends on y3 (the a4 term): its centre
    // manifold is curved, and the resolvents carry that into d.
    auto h = [&](Vec y) {
      y(0) += a1 * y(1) * y(1) + (y.size() > 2 ? a4 * y(1) * y(2) : 0.0);
      y(1) += a2 * y(0) * y(0);
      if (y.size() > 2) y(2) += a3 * y(0) * y(1);
      return y;
    };
    auto h_inverse = [&](Vec x) {
      if (x.size() > 2) x(2) -= a3 * x(0) * x(1);
      x(1) -= a2 * x(0) * x(0);
      x(0) -= a1 * x(1) * x(1) + (x.size() > 2 ? a4 * x(1) * x(2) : 0.0);
      return x;
    };
    const PointMap p = [&](const Vec& y) {
      Vec x = normal_form(h(y));
      return h_inverse(x);
    };
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    a.topLeftCorner(2, 2) = rotation(2);
    if (n == 3) a(2, 2) = 0.5;
    const auto r = neimark_sacker_coefficient(p, a);
    ASSERT_TRUE(r) << n;
    EXPECT_NEAR(r->coefficient, 2.0 * c.real(), 1e-5) << n;
  }
}

TEST(NeimarkSackerCoefficient, StrongResonancesAreNamedAndARealSpectrumHasNoPair) {
  for (const int k : {3, 4}) {
    const double t = 2.0 * M_PI / k;
    Eigen::MatrixXd a(2, 2);
    a << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
    const auto r = neimark_sacker_coefficient([&](const Vec& y) { return Vec(a * y); }, a);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->resonance, "1:" + std::to_string(k));
    EXPECT_EQ(r->criticality, "resonance 1:" + std::to_string(k));
  }
  const Eigen::MatrixXd real = Eigen::Vector2d(0.5, 2.0).asDiagonal();
  EXPECT_FALSE(neimark_sacker_coefficient([&](const Vec& y) { return Vec(real * y); }, real));
}

}  // namespace
}  // namespace sailcone::numeric
