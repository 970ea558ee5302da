#include "sailcone/numeric/period_doubling_coefficient.hpp"

#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/internal/multilinear_forms.hpp"

namespace sailcone::numeric {

std::optional<PeriodDoublingCoefficient> period_doubling_coefficient(const PointMap& map, const Eigen::MatrixXd& a,
                                                                     double h) {
  using Vec = Eigen::VectorXd;
  const Eigen::Index n = a.rows();
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a);
  Eigen::Index k = -1;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> m = es.eigenvalues()(i);
    if (m.real() >= 0.0 || std::abs(m.imag()) > 1e-12 * (1.0 + std::abs(m))) continue;
    if (k < 0 || std::abs(m.real() + 1.0) < std::abs(es.eigenvalues()(k).real() + 1.0)) k = i;
  }
  if (k < 0) return std::nullopt;
  PeriodDoublingCoefficient r;
  r.multiplier = es.eigenvalues()(k).real();
  // A real eigenvalue's eigenvector is real up to a complex factor: take its real direction.
  const Eigen::VectorXcd qc = es.eigenvectors().col(k);
  Eigen::Index big = 0;
  qc.cwiseAbs().maxCoeff(&big);
  Vec q = (qc * std::conj(qc(big)) / std::abs(qc(big))).real();
  q.normalize();
  // p: A^T p = mu p, scaled to <p, q> = 1 (the left eigenvector of the same real eigenvalue).
  const Eigen::EigenSolver<Eigen::MatrixXd> left(Eigen::MatrixXd(a.transpose()));
  Eigen::Index kl = 0;
  for (Eigen::Index i = 1; i < n; ++i) {
    if (std::abs(left.eigenvalues()(i) - es.eigenvalues()(k)) < std::abs(left.eigenvalues()(kl) - es.eigenvalues()(k)))
      kl = i;
  }
  const Eigen::VectorXcd pc = left.eigenvectors().col(kl);
  pc.cwiseAbs().maxCoeff(&big);
  Vec p = (pc * std::conj(pc(big)) / std::abs(pc(big))).real();
  p /= p.dot(q);
  const internal::MultilinearForms d(map, h);
  const Vec bqq = d.b(q);
  const Vec resolved = (a - Eigen::MatrixXd::Identity(n, n)).fullPivLu().solve(bqq);
  r.coefficient = p.dot(d.c(q)) / 6.0 - 0.5 * p.dot(d.b(q, resolved));
  r.criticality = std::abs(r.coefficient) < 1e-8 ? "degenerate" : r.coefficient > 0.0 ? "supercritical" : "subcritical";
  r.eigenvector = q;
  return r;
}

}  // namespace sailcone::numeric
