#include "sailcone/numeric/stability.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/model/reduced_dynamics.hpp"
#include "sailcone/numeric/sphere_roots.hpp"

namespace sailcone::numeric {

using equilibria::Verdict;

std::vector<model::Branch> kink_branches(const model::Potential& u, const Eigen::Vector3d& n, double kink_tolerance) {
  std::vector<model::Branch> out{model::Branch{}};
  for (std::size_t i = 0; i < u.count; ++i) {
    const model::PotentialTerm& t = u.terms[i];
    if (t.kind != model::TermKind::signed_quadratic || t.gain == 0.0) continue;
    if (std::abs(t.axis_L.dot(n)) > kink_tolerance) continue;
    std::vector<model::Branch> next;
    for (const model::Branch& b : out) {
      for (int s : {+1, -1}) {
        model::Branch c = b;
        c.sign[i] = s;
        next.push_back(c);
      }
    }
    out = std::move(next);
  }
  return out;
}

HessianResult hessian_stability(const model::Potential& u, const Eigen::Vector3d& n, double torque_scale) {
  const auto [e1, e2] = tangent_basis(n);
  const auto branches = kink_branches(u, n);
  double worst = std::numeric_limits<double>::infinity();
  for (const model::Branch& b : branches) {
    const Eigen::Matrix3d h = u.sphere_hessian(n, b);
    Eigen::Matrix2d t;
    t << e1.dot(h * e1), e1.dot(h * e2), e2.dot(h * e1), e2.dot(h * e2);
    const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(t).eigenvalues();
    worst = std::min(worst, ev.minCoeff());
  }
  const double tol = hessian_marginal_tolerance * torque_scale;
  const Verdict v = worst > tol ? Verdict::stable : (worst < -tol ? Verdict::unstable : Verdict::marginal);
  return {v, worst, branches.size()};
}

Eigen::Matrix4d damped_linearization(const model::Coefficients& k, double omega_n, const model::Potential& src,
                                     const model::Branch& branch, const Eigen::Vector3d& n0, double k_d) {
  // Plain variables, not a structured binding: the lambda below captures them.
  const auto basis = tangent_basis(n0);
  const Eigen::Vector3d e1 = basis.first;
  const Eigen::Vector3d e2 = basis.second;
  auto rates = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& w) {
    const Eigen::Vector3d tau = src.torque(n, branch) - k_d * w;
    const model::ReducedRates r = model::reduced_dynamics(k, omega_n, n, w, tau);
    Eigen::Matrix<double, 4, 1> out;
    out << e1.dot(r.n_dot_L), e2.dot(r.n_dot_L), e1.dot(r.omega_BL_dot_L), e2.dot(r.omega_BL_dot_L);
    return out;
  };
  // The rates are polynomial (degree <= 3) in the state on a fixed branch, so central
  // differences are accurate to rounding plus O(h^2) of the cubic terms.
  const double hn = 1e-6;
  const double hw = 1e-6 * k.orbit_rate;
  Eigen::Matrix4d a;
  for (int c = 0; c < 4; ++c) {
    Eigen::Vector3d dn = Eigen::Vector3d::Zero(), dw = Eigen::Vector3d::Zero();
    const Eigen::Vector3d e = (c % 2 == 0) ? e1 : e2;
    double h = 0.0;
    if (c < 2) {
      dn = hn * e;
      h = hn;
    } else {
      dw = hw * e;
      h = hw;
    }
    a.col(c) = (rates(n0 + dn, dw) - rates(n0 - dn, -dw)) / (2.0 * h);
  }
  return a;
}

EigenResult eigen_stability(const model::Coefficients& k, double omega_n, const model::Potential& src,
                            const Eigen::Vector3d& n, double k_d) {
  EigenResult res{};
  res.max_real_part = -std::numeric_limits<double>::infinity();
  const auto branches = kink_branches(src, n);
  res.branches = branches.size();
  double tol = eigen_marginal_tolerance;
  for (const model::Branch& b : branches) {
    const Eigen::Matrix4d a = damped_linearization(k, omega_n, src, b, n, k_d) / k.orbit_rate;
    // Rounding in the eigenvalues scales with the matrix: a damping far stronger than the
    // inertia (k_d >> I_T omega_o) cannot resolve a slow mode's sign below this.
    tol = std::max(tol, 256.0 * std::numeric_limits<double>::epsilon() * a.norm());
    const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(a, false).eigenvalues();
    double m = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i) m = std::max(m, ev[i].real());
    if (m > res.max_real_part) {
      res.max_real_part = m;
      for (int i = 0; i < 4; ++i) res.eigenvalues[static_cast<std::size_t>(i)] = ev[i];
    }
  }
  res.verdict =
      res.max_real_part < -tol ? Verdict::stable : (res.max_real_part > tol ? Verdict::unstable : Verdict::marginal);
  return res;
}

}  // namespace sailcone::numeric
