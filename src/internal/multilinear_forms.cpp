#include "sailcone/internal/multilinear_forms.hpp"

#include <complex>

#include <Eigen/Eigenvalues>

namespace sailcone::internal {

using Vec = Eigen::VectorXd;
using CVec = Eigen::VectorXcd;

CriticalPair critical_pair(const Eigen::MatrixXd& a, const CVec& eigenvector, std::complex<double> lambda) {
  CriticalPair r;
  r.q = eigenvector;
  r.q /= r.q.norm();
  const Eigen::EigenSolver<Eigen::MatrixXd> et(a.transpose());
  Eigen::Index kp = 0;
  for (Eigen::Index i = 1; i < a.rows(); ++i) {
    if (std::abs(et.eigenvalues()(i) - std::conj(lambda)) < std::abs(et.eigenvalues()(kp) - std::conj(lambda))) kp = i;
  }
  r.p = et.eigenvectors().col(kp);
  r.p /= std::conj(r.p.dot(r.q));  // Eigen's dot is conjugate-linear in its first argument: p.dot(q) = p^H q
  return r;
}

Vec MultilinearForms::b(const Vec& x) const {
  if (!g0_) g0_ = g_(Vec::Zero(x.size()));
  return (g_(h_ * x) + g_(-h_ * x) - 2.0 * *g0_) / (h_ * h_);
}

Vec MultilinearForms::c(const Vec& x) const {
  return (g_(2.0 * h_ * x) - 2.0 * g_(h_ * x) + 2.0 * g_(-h_ * x) - g_(-2.0 * h_ * x)) / (2.0 * h_ * h_ * h_);
}

Vec MultilinearForms::b(const Vec& u, const Vec& v) const {
  return 0.25 * (b(u + v) - b(u - v));
}

CVec MultilinearForms::b(const CVec& u, const CVec& v) const {
  const Vec ur = u.real(), ui = u.imag(), vr = v.real(), vi = v.imag();
  const Vec re = b(ur, vr) - b(ui, vi);
  const Vec im = b(ur, vi) + b(ui, vr);
  return re.cast<std::complex<double>>() + std::complex<double>(0.0, 1.0) * im.cast<std::complex<double>>();
}

CVec MultilinearForms::c_qqqbar(const CVec& q) const {
  const Vec a = q.real(), bb = q.imag();
  const Vec caaa = c(a), cbbb = c(bb), cp = c(a + bb), cm = c(a - bb);
  const Vec caab = (cp - cm - 2.0 * cbbb) / 6.0;
  const Vec cabb = (cp + cm - 2.0 * caaa) / 6.0;
  return (caaa + cabb).cast<std::complex<double>>() +
         std::complex<double>(0.0, 1.0) * (caab + cbbb).cast<std::complex<double>>();
}

}  // namespace sailcone::internal
