#include "sailcone/internal/multilinear_forms.hpp"

#include <complex>

#include <Eigen/Eigenvalues>

#include "sailcone/internal/eigen_solvers.hpp"

namespace sailcone::internal {

using Vec = Eigen::VectorXd;
using CVec = Eigen::VectorXcd;

CriticalPair critical_pair(const Eigen::MatrixXd& a, const CVec& eigenvector, std::complex<double> lambda) {
  CriticalPair r;
  r.q = eigenvector;
  r.q /= r.q.norm();
  const Eigen::EigenSolver<Eigen::MatrixXd> et(Eigen::MatrixXd(a.transpose()));
  Eigen::Index kp = 0;
  for (Eigen::Index i = 1; i < a.rows(); ++i) {
    if (std::abs(et.eigenvalues()(i) - std::conj(lambda)) < std::abs(et.eigenvalues()(kp) - std::conj(lambda))) kp = i;
  }
  r.p = et.eigenvectors().col(kp);
  r.p /= std::conj(r.p.dot(r.q));  // Eigen's dot is conjugate-linear in its first argument: p.dot(q) = p^H q
  return r;
}

Vec MultilinearForms::at(const Vec& x) const {
  // Equal element by element, not bit by bit: a stencil of the zero vector meets g at -0, whose
  // value is g(0)'s (g adds its argument to a state).
  for (const auto& [arg, value] : memo_) {
    if (arg.size() == x.size() && (arg.array() == x.array()).all()) return value;
  }
  memo_.emplace_back(x, g_(x));
  return memo_.back().second;
}

Vec MultilinearForms::b(const Vec& x) const {
  const Vec g0 = at(Vec::Zero(x.size()));
  // Each g(...) is its own named value, so that the sums are formed as before, in this order.
  const Vec plus = at(h_ * x), minus = at(-h_ * x);
  return (plus + minus - 2.0 * g0) / (h_ * h_);
}

Vec MultilinearForms::c(const Vec& x) const {
  const Vec p2 = at(2.0 * h_ * x), p1 = at(h_ * x), m1 = at(-h_ * x), m2 = at(-2.0 * h_ * x);
  return (p2 - 2.0 * p1 + 2.0 * m1 - m2) / (2.0 * h_ * h_ * h_);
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
