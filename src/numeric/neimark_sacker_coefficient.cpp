#include "sailcone/numeric/neimark_sacker_coefficient.hpp"

#include <cmath>
#include <complex>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/internal/multilinear_forms.hpp"

namespace sailcone::numeric {

std::optional<NeimarkSackerCoefficient> neimark_sacker_coefficient(const PointMap& map, const Eigen::MatrixXd& a,
                                                                   double h) {
  using CVec = Eigen::VectorXcd;
  using Vec = Eigen::VectorXd;
  const Eigen::Index n = a.rows();
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a);
  Eigen::Index k = -1;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> m = es.eigenvalues()(i);
    if (m.imag() <= 1e-12 * (1.0 + std::abs(m))) continue;
    if (k < 0 || std::abs(std::abs(m) - 1.0) < std::abs(std::abs(es.eigenvalues()(k)) - 1.0)) k = i;
  }
  if (k < 0) return std::nullopt;
  const std::complex<double> mu = es.eigenvalues()(k);
  NeimarkSackerCoefficient r;
  r.theta = std::arg(mu);
  r.modulus = std::abs(mu);
  const std::complex<double> e1 = std::polar(1.0, r.theta);  // on the circle, as the formula has it
  for (int j = 1; j <= 4; ++j) {
    if (std::abs(std::pow(e1, j) - 1.0) < 1e-3) r.resonance = fmt::format("1:{}", j);
  }
  // q: A q = mu q; p: A^T p = conj(mu) p; <q, q> = <p, q> = 1.
  const auto [q, p] = internal::critical_pair(a, es.eigenvectors().col(k), mu);
  const internal::MultilinearForms d(map, h);
  const CVec qb = q.conjugate();
  const Vec bqqb = d.b(q, qb).real();  // real: B(q, conj q)
  const CVec bqq = d.b(q, q);
  const Eigen::MatrixXcd ac = a.cast<std::complex<double>>();
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  const Vec r1 = (id - a).fullPivLu().solve(bqqb);
  const CVec r2 = (e1 * e1 * Eigen::MatrixXcd::Identity(n, n) - ac).fullPivLu().solve(bqq);
  const std::complex<double> sum =
      p.dot(d.c_qqqbar(q)) + 2.0 * p.dot(d.b(q, r1.cast<std::complex<double>>())) + p.dot(d.b(qb, r2));
  r.coefficient = 0.5 * (std::conj(e1) * sum).real();
  r.criticality = !r.resonance.empty()             ? "resonance " + r.resonance
                  : std::abs(r.coefficient) < 1e-8 ? "degenerate"
                  : r.coefficient < 0.0            ? "supercritical"
                                                   : "subcritical";
  return r;
}

}  // namespace sailcone::numeric
