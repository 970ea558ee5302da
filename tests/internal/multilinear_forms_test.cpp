// The multilinear forms by differences: for g(y) = (y1^2 y2 + 3 y1 y2, y2^3 - y1^2) the second
// and third derivatives at 0 are known by hand, B(u, v) = (3 (u1 v2 + u2 v1), -2 u1 v1) and
// C(u, v, w) = (2 (u1 v1 w2 + u1 v2 w1 + u2 v1 w1), 6 u2 v2 w2), and the complex forms follow by
// multilinearity.
#include "sailcone/internal/multilinear_forms.hpp"

#include <complex>

#include <gtest/gtest.h>

namespace sailcone::internal {
namespace {

using Vec = Eigen::VectorXd;

Vec g(const Vec& y) {
  Vec r(2);
  r << y(0) * y(0) * y(1) + 3.0 * y(0) * y(1), y(1) * y(1) * y(1) - y(0) * y(0);
  return r;
}

Vec b_exact(const Vec& u, const Vec& v) {
  Vec r(2);
  r << 3.0 * (u(0) * v(1) + u(1) * v(0)), -2.0 * u(0) * v(0);
  return r;
}

Vec c_exact(const Vec& u, const Vec& v, const Vec& w) {
  Vec r(2);
  r << 2.0 * (u(0) * v(0) * w(1) + u(0) * v(1) * w(0) + u(1) * v(0) * w(0)), 6.0 * u(1) * v(1) * w(1);
  return r;
}

TEST(MultilinearForms, TheFormsOfAPolynomialAreItsDerivatives) {
  const MultilinearForms::Function f = g;
  const MultilinearForms d(f, 1e-3);
  Vec u(2), v(2);
  u << 0.3, -0.7;
  v << 1.1, 0.4;
  EXPECT_LT((d.b(u, v) - b_exact(u, v)).norm(), 1e-8);
  EXPECT_LT((d.c(u) - c_exact(u, u, u)).norm(), 1e-6);
  // q = a + i b: B(q, conj q) = B(a,a) + B(b,b); C(q,q,conj q) = C(a,a,a) + C(a,b,b) + i (C(a,a,b) + C(b,b,b)).
  Eigen::VectorXcd q(2);
  q << std::complex<double>(0.3, 1.1), std::complex<double>(-0.7, 0.4);
  const Vec a = q.real(), b = q.imag();
  EXPECT_LT((d.b(q, q.conjugate()).real() - (b_exact(a, a) + b_exact(b, b))).norm(), 1e-7);
  EXPECT_LT(d.b(q, q.conjugate()).imag().norm(), 1e-7);
  const Eigen::VectorXcd c = d.c_qqqbar(q);
  EXPECT_LT((c.real() - (c_exact(a, a, a) + c_exact(a, b, b))).norm(), 1e-5);
  EXPECT_LT((c.imag() - (c_exact(a, a, b) + c_exact(b, b, b))).norm(), 1e-5);
}

}  // namespace
}  // namespace sailcone::internal
