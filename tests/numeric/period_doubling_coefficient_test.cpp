// The period-doubling (flip) coefficient of a map. Reference values by hand: for the scalar map
// f(x) = -x + a x^2 + b x^3 the second iterate is x - 2 (b + a^2) x^3 + O(x^4), so c = b + a^2
// (the a^2 is the B term with its resolvent (A - I)^-1 = -1/2). The coefficient is a normal-form
// invariant: the same map seen through a near-identity change of coordinates, with a second,
// contracting direction mixed in, has the same c. And its sign is checked against the cycle of
// period two itself, found by Newton on f(f(y)) = y: it exists past the point (multiplier below
// -1) when c > 0 and before it when c < 0, with |y|^2 = alpha / c to first order.
#include "sailcone/numeric/period_doubling_coefficient.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace sailcone::numeric {
namespace {

using Vec = Eigen::VectorXd;

constexpr double qa = 0.8, qb = -0.3;  // c = qb + qa^2 = 0.34

/// f on y1 (the unfolding -(1 + alpha) y1), y2 -> y2 / 3 + y1^2 (a curved centre manifold), and
/// the whole seen through h(y) = (y1 + 0.5 y2^2 + 0.4 y1 y2, y2 + 0.7 y1^2).
Vec mapped(const Vec& y, double alpha, double sign_b = 1.0) {
  const auto h = [](Vec x) {
    x(0) += 0.5 * x(1) * x(1) + 0.4 * x(0) * x(1);
    x(1) += 0.7 * x(0) * x(0);
    return x;
  };
  // Into a new vector, not in place on a copy: GCC 12 at -O1 saw the copy as uninitialized.
  const auto h_inverse = [](const Vec& x) {
    Vec u(2);
    u(1) = x(1) - 0.7 * x(0) * x(0);
    // x0 = u + 0.5 y2^2 + 0.4 u y2 for the known y2: u = (x0 - 0.5 y2^2) / (1 + 0.4 y2).
    u(0) = (x(0) - 0.5 * u(1) * u(1)) / (1.0 + 0.4 * u(1));
    return u;
  };
  const Vec x = h(y);
  Vec fx(2);
  fx(0) = -(1.0 + alpha) * x(0) + qa * x(0) * x(0) + sign_b * qb * x(0) * x(0) * x(0);
  fx(1) = x(1) / 3.0 + x(0) * x(0);
  return h_inverse(fx);
}

TEST(PeriodDoublingCoefficient, TheScalarMapGivesItsCubicPlusTheSquareOfItsQuadratic) {
  const PointMap f = [](const Vec& y) { return Vec::Constant(1, -y(0) + qa * y(0) * y(0) + qb * y(0) * y(0) * y(0)); };
  const auto r = period_doubling_coefficient(f, -Eigen::MatrixXd::Identity(1, 1));
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->multiplier, -1.0, 1e-15);
  EXPECT_NEAR(r->coefficient, qb + qa * qa, 1e-6);  // differences of a cubic: rounding only
  EXPECT_EQ(r->criticality, "supercritical");
  // No real negative multiplier: nothing to compute.
  const Eigen::MatrixXd positive = Eigen::Vector2d(0.5, 2.0).asDiagonal();
  EXPECT_FALSE(period_doubling_coefficient([&](const Vec& y) { return Vec(positive * y); }, positive));
}

TEST(PeriodDoublingCoefficient, ANearIdentityChangeOfCoordinatesLeavesItUnchanged) {
  const PointMap p = [](const Vec& y) { return mapped(y, 0.0); };
  // The Jacobian at 0: h and its inverse are the identity there.
  Eigen::MatrixXd a(2, 2);
  a << -1.0, 0.0, 0.0, 1.0 / 3.0;
  const auto r = period_doubling_coefficient(p, a);
  ASSERT_TRUE(r);
  // The y2 equation (y2 -> y2 / 3 + y1^2) and the coordinates change B and C; c stays.
  EXPECT_NEAR(r->coefficient, qb + qa * qa, 1e-4);  // h^2 truncation: the inverse is not polynomial
}

/// The cycle of period two of mapped(., alpha) near 0 by Newton on f(f(y)) - y from y0, with
/// the Jacobian by central differences; nullopt when Newton falls back onto the fixed point.
std::optional<Vec> two_cycle(double alpha, double sign_b, Vec y) {
  const auto g = [&](const Vec& x) { return Vec(mapped(mapped(x, alpha, sign_b), alpha, sign_b) - x); };
  for (int it = 0; it < 60; ++it) {
    Eigen::Matrix2d j;
    for (int k = 0; k < 2; ++k) {
      Vec e = Vec::Zero(2);
      e(k) = 1e-7;
      j.col(k) = (g(y + e) - g(y - e)) / 2e-7;
    }
    const Vec step = j.fullPivLu().solve(g(y));
    y -= step;
    if (step.norm() < 1e-14) break;
  }
  if (g(y).norm() > 1e-11 || y.norm() < 1e-6) return std::nullopt;
  return y;
}

TEST(PeriodDoublingCoefficient, ItsSignSaysOnWhichSideTheCycleOfPeriodTwoIsAndItsSizeThere) {
  // Two maps with c > 0, the cubic of either sign (c = 0.34 and 0.94); c < 0 is the next test.
  for (const double sign_b : {1.0, -1.0}) {
    const double c_expected = sign_b * qb + qa * qa;
    const PointMap p = [&](const Vec& y) { return mapped(y, 0.0, sign_b); };
    Eigen::MatrixXd a(2, 2);
    a << -1.0, 0.0, 0.0, 1.0 / 3.0;
    const auto r = period_doubling_coefficient(p, a);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->coefficient, c_expected, 1e-4);
    // alpha > 0: the multiplier -(1 + alpha) below -1. With c > 0 the cycle is there.
    const double alpha = 1e-4;
    const double amplitude = std::sqrt(alpha / c_expected);
    const Vec guess = amplitude * r->eigenvector;
    const auto past = two_cycle(alpha, sign_b, guess);
    ASSERT_TRUE(past) << sign_b;
    // The cycle's y1 against the normal form's sqrt(alpha / c), to first order in alpha.
    EXPECT_NEAR(std::abs(mapped(*past, alpha, sign_b)(0) - (*past)(0)) / 2.0, amplitude, 0.05 * amplitude);
  }
}

TEST(PeriodDoublingCoefficient, ANegativeCoefficientPutsTheCycleBeforeThePoint) {
  // A cubic strong enough to beat the quadratic: c = -1.5 + 0.64 < 0.
  const auto f = [](const Vec& y, double alpha) {
    const double x = y(0);
    return Vec::Constant(1, -(1.0 + alpha) * x + qa * x * x - 1.5 * x * x * x);
  };
  const auto r = period_doubling_coefficient([&](const Vec& y) { return f(y, 0.0); }, -Eigen::MatrixXd::Identity(1, 1));
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->coefficient, -1.5 + qa * qa, 1e-6);
  EXPECT_EQ(r->criticality, "subcritical");
  // The cycle: x and f(x) = x' with f(x') = x. Before the point (alpha < 0) it exists, past it not.
  const auto cycle_size = [&](double alpha) -> double {
    double x = std::sqrt(std::abs(alpha / r->coefficient));
    for (int it = 0; it < 80; ++it) {
      const auto g = [&](double s) { return f(f(Vec::Constant(1, s), alpha), alpha)(0) - s; };
      const double d = (g(x + 1e-8) - g(x - 1e-8)) / 2e-8;
      x -= g(x) / d;
    }
    const double gx = f(f(Vec::Constant(1, x), alpha), alpha)(0) - x;
    return std::abs(gx) < 1e-12 && std::abs(x) > 1e-6 && std::abs(f(Vec::Constant(1, x), alpha)(0) - x) > 1e-6 ? x
                                                                                                               : 0.0;
  };
  EXPECT_GT(std::abs(cycle_size(-1e-4)), 1e-3);
  EXPECT_EQ(cycle_size(1e-4), 0.0);
}

}  // namespace
}  // namespace sailcone::numeric
