#include "sailcone/numeric/lyapunov_coefficient.hpp"

#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Dense>

namespace sailcone::numeric {

namespace {

using Vec = Eigen::VectorXd;
using CVec = Eigen::VectorXcd;

/// The symmetric multilinear forms of g at 0 from its values along lines.
class Derivatives {
 public:
  Derivatives(const VectorField& g, double h) : g_(g), h_(h) {}
  /// B(x, x) = d^2/ds^2 g(s x) at 0, by the 3-point stencil (g(0) = 0 need not hold exactly).
  [[nodiscard]] Vec b(const Vec& x) const {
    const Vec g0 = g_(Vec::Zero(x.size()));
    return (g_(h_ * x) + g_(-h_ * x) - 2.0 * g0) / (h_ * h_);
  }
  /// C(x, x, x) = d^3/ds^3 g(s x) at 0, by the 5-point stencil.
  [[nodiscard]] Vec c(const Vec& x) const {
    return (g_(2.0 * h_ * x) - 2.0 * g_(h_ * x) + 2.0 * g_(-h_ * x) - g_(-2.0 * h_ * x)) / (2.0 * h_ * h_ * h_);
  }
  /// B(u, v) by polarization.
  [[nodiscard]] Vec b(const Vec& u, const Vec& v) const { return 0.25 * (b(u + v) - b(u - v)); }
  /// B for complex arguments, bilinear (no conjugation).
  [[nodiscard]] CVec b(const CVec& u, const CVec& v) const {
    const Vec ur = u.real(), ui = u.imag(), vr = v.real(), vi = v.imag();
    const Vec re = b(ur, vr) - b(ui, vi);
    const Vec im = b(ur, vi) + b(ui, vr);
    return re.cast<std::complex<double>>() + std::complex<double>(0.0, 1.0) * im.cast<std::complex<double>>();
  }
  /// C(q, q, conj q) = C(a,a,a) + C(a,b,b) + i (C(a,a,b) + C(b,b,b)), q = a + i b, with the mixed
  /// terms by polarization of the cubic form.
  [[nodiscard]] CVec c_qqqbar(const CVec& q) const {
    const Vec a = q.real(), bb = q.imag();
    const Vec caaa = c(a), cbbb = c(bb), cp = c(a + bb), cm = c(a - bb);
    const Vec caab = (cp - cm - 2.0 * cbbb) / 6.0;
    const Vec cabb = (cp + cm - 2.0 * caaa) / 6.0;
    return (caaa + cabb).cast<std::complex<double>>() +
           std::complex<double>(0.0, 1.0) * (caab + cbbb).cast<std::complex<double>>();
  }

 private:
  const VectorField& g_;
  double h_;
};

}  // namespace

std::optional<HopfCoefficient> first_lyapunov_coefficient(const VectorField& g, int dim, double h) {
  const auto n = static_cast<Eigen::Index>(dim);
  // A = Dg(0) by central differences (a finer step than the higher derivatives need).
  Eigen::MatrixXd a(n, n);
  const double hj = 1e-6;
  for (Eigen::Index j = 0; j < n; ++j) {
    Vec e = Vec::Zero(n);
    e(j) = hj;
    a.col(j) = (g(e) - g(-e)) / (2.0 * hj);
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a);
  Eigen::Index k = -1;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> l = es.eigenvalues()(i);
    if (l.imag() <= 1e-12 * (1.0 + std::abs(l))) continue;
    if (k < 0 || std::abs(l.real()) < std::abs(es.eigenvalues()(k).real())) k = i;
  }
  if (k < 0) return std::nullopt;
  const std::complex<double> lambda = es.eigenvalues()(k);
  const double w = lambda.imag();
  const std::complex<double> iw(0.0, w);
  CVec q = es.eigenvectors().col(k);
  q /= q.norm();
  // p: A^T p = -i w p (the eigenvector of A^T for conj(lambda)), then <p, q> = p^H q = 1.
  const Eigen::EigenSolver<Eigen::MatrixXd> et(a.transpose());
  Eigen::Index kp = 0;
  for (Eigen::Index i = 1; i < n; ++i) {
    if (std::abs(et.eigenvalues()(i) - std::conj(lambda)) < std::abs(et.eigenvalues()(kp) - std::conj(lambda))) kp = i;
  }
  CVec p = et.eigenvectors().col(kp);
  p /= std::conj(p.dot(q));  // Eigen's dot is conjugate-linear in the first argument: p.dot(q) = p^H q
  const Derivatives d(g, h);
  const CVec qb = q.conjugate();
  const Vec bqqb = d.b(q, qb).real();  // real: B(q, conj q)
  const CVec bqq = d.b(q, q);
  const Eigen::MatrixXcd ac = a.cast<std::complex<double>>();
  const Vec r1 = a.fullPivLu().solve(bqqb);
  const CVec r2 = (iw * 2.0 * Eigen::MatrixXcd::Identity(n, n) - ac).fullPivLu().solve(bqq);
  const std::complex<double> sum =
      p.dot(d.c_qqqbar(q)) - 2.0 * p.dot(d.b(q, r1.cast<std::complex<double>>())) + p.dot(d.b(qb, r2));
  return HopfCoefficient{w, lambda.real(), sum.real() / (2.0 * w)};
}

}  // namespace sailcone::numeric
