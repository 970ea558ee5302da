#include "sailcone/numeric/lyapunov_coefficient.hpp"

#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Dense>

#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/internal/multilinear_forms.hpp"

namespace sailcone::numeric {

namespace {

using Vec = Eigen::VectorXd;
using CVec = Eigen::VectorXcd;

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
  // q: A q = i w q; p: A^T p = -i w p; <q, q> = <p, q> = 1.
  const auto [q, p] = internal::critical_pair(a, es.eigenvectors().col(k), lambda);
  const internal::MultilinearForms d(g, h);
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
