// The multilinear forms by differences: for g(y) = (y1^2 y2 + 3 y1 y2, y2^3 - y1^2) the second
// and third derivatives at 0 are known by hand, B(u, v) = (3 (u1 v2 + u2 v1), -2 u1 v1) and
// C(u, v, w) = (2 (u1 v1 w2 + u1 v2 w1 + u2 v1 w1), 6 u2 v2 w2), and the complex forms follow by
// multilinearity.
#include "sailcone/internal/multilinear_forms.hpp"

#include <complex>
#include <utility>
#include <vector>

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

/// The stencils as written out, every value of g taken afresh: what the forms must equal, bit for
/// bit, however many of g's values they reuse.
struct Direct {
  double h;
  [[nodiscard]] Vec b(const Vec& x) const { return (g(h * x) + g(-h * x) - 2.0 * g(Vec::Zero(x.size()))) / (h * h); }
  [[nodiscard]] Vec b(const Vec& u, const Vec& v) const { return 0.25 * (b(u + v) - b(u - v)); }
  [[nodiscard]] Vec c(const Vec& x) const {
    return (g(2.0 * h * x) - 2.0 * g(h * x) + 2.0 * g(-h * x) - g(-2.0 * h * x)) / (2.0 * h * h * h);
  }
};

void expect_same_bits(const Eigen::VectorXcd& a, const Vec& re, const Vec& im) {
  ASSERT_EQ(a.size(), re.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a(i).real(), re(i)) << i;
    EXPECT_EQ(a(i).imag(), im(i)) << i;
  }
}

TEST(MultilinearForms, EachValueOfGIsTakenOnceAndTheFormsAreTheSameBits) {
  // The Neimark-Sacker coefficient's forms, in its order: B(q, conj q), B(q, q), C(q, q, conj q),
  // B(q, r1) with r1 real and B(conj q, r2). Written out they take g 81 times (each complex B
  // four real ones of two lines each, C four lines of four points, and g(0)); 41 arguments are
  // distinct, and each is evaluated once.
  std::size_t calls = 0;
  const MultilinearForms::Function counted = [&](const Vec& y) {
    ++calls;
    return g(y);
  };
  constexpr double h = 1e-3;
  const MultilinearForms d(counted, h);
  const Direct x{h};
  Eigen::VectorXcd q(2), r2(2);
  q << std::complex<double>(0.3, 1.1), std::complex<double>(-0.7, 0.4);
  r2 << std::complex<double>(0.2, -0.5), std::complex<double>(0.9, 0.6);
  Vec r1(2);
  r1 << -0.4, 0.8;
  const Vec a = q.real(), bb = q.imag();
  const Eigen::VectorXcd qb = q.conjugate();
  // B(u, v) for complex u = ur + i ui, v = vr + i vi: B(ur, vr) - B(ui, vi) + i (B(ur, vi) + B(ui, vr)).
  const auto direct_b = [&](const Eigen::VectorXcd& u, const Eigen::VectorXcd& v) {
    const Vec ur = u.real(), ui = u.imag(), vr = v.real(), vi = v.imag();
    return std::pair<Vec, Vec>{x.b(ur, vr) - x.b(ui, vi), x.b(ur, vi) + x.b(ui, vr)};
  };
  for (const auto& [u, v] : std::vector<std::pair<Eigen::VectorXcd, Eigen::VectorXcd>>{
           {q, qb}, {q, q}, {q, r1.cast<std::complex<double>>()}, {qb, r2}}) {
    const auto [re, im] = direct_b(u, v);
    expect_same_bits(d.b(u, v), re, im);
  }
  const Vec caaa = x.c(a), cbbb = x.c(bb), cp = x.c(a + bb), cm = x.c(a - bb);
  expect_same_bits(d.c_qqqbar(q), caaa + (cp + cm - 2.0 * caaa) / 6.0, (cp - cm - 2.0 * cbbb) / 6.0 + cbbb);
  EXPECT_EQ(d.evaluations(), 41u);
  EXPECT_EQ(calls, 41u);
}

}  // namespace
}  // namespace sailcone::internal
