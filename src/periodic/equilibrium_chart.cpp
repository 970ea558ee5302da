#include "sailcone/periodic/equilibrium_chart.hpp"

#include <Eigen/Dense>

#include "sailcone/numeric/sphere_roots.hpp"

namespace sailcone::periodic {

EquilibriumChart::EquilibriumChart(const ForcedSystem& sys, const Eigen::Vector3d& n0, double omega_n)
    : sys_(sys), n0_(n0.normalized()), omega_n_(omega_n) {
  std::tie(e1_, e2_) = numeric::tangent_basis(n0_);
}

ReducedState EquilibriumChart::state(const Eigen::Vector4d& y) const {
  const Eigen::Vector3d n = (n0_ + y(0) * e1_ + y(1) * e2_).normalized();
  const Eigen::Vector3d w = y(2) * e1_ + y(3) * e2_;
  const double w_o = sys_.coefficients().orbit_rate;
  return {n, (w - n.dot(w) * n) * w_o, omega_n_};
}

Eigen::Vector4d EquilibriumChart::field(const Eigen::Vector4d& y) const {
  const ReducedState z = state(y);
  const Vector7 x = sys_.to_vector(z);
  const Vector7 dx = sys_.rate(0.0, x);
  const Eigen::Vector3d n = x.segment<3>(0);
  const Eigen::Vector3d nd = dx.segment<3>(0), wd = dx.segment<3>(3);
  Eigen::Vector4d out;
  const double c = n.dot(n0_), cd = nd.dot(n0_);
  out(0) = (nd.dot(e1_) * c - n.dot(e1_) * cd) / (c * c);
  out(1) = (nd.dot(e2_) * c - n.dot(e2_) * cd) / (c * c);
  // omega . e_i = sum_j M_ij y_(2+j), M_ij = delta_ij - (n.e_i)(n.e_j): differentiated along
  // the motion, the rate of the omega coordinates.
  const Eigen::Vector2d ne(n.dot(e1_), n.dot(e2_));
  const Eigen::Vector2d nde(nd.dot(e1_), nd.dot(e2_));
  const Eigen::Matrix2d m = Eigen::Matrix2d::Identity() - ne * ne.transpose();
  const Eigen::Matrix2d md = -(nde * ne.transpose() + ne * nde.transpose());
  const Eigen::Vector2d yw = y.tail<2>();
  const Eigen::Vector2d wde(wd.dot(e1_), wd.dot(e2_));
  out.tail<2>() = m.fullPivLu().solve(wde - md * yw);
  return out;
}

Eigen::Matrix4d EquilibriumChart::jacobian(double step) const {
  Eigen::Matrix4d j;
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e(k) = step;
    j.col(k) = (field(e) - field(-e)) / (2.0 * step);
  }
  return j;
}

std::optional<Eigen::Vector3d> equilibrium_near(const ForcedSystem& sys, const Eigen::Vector3d& n_L, double omega_n) {
  Eigen::Vector3d n0 = n_L.normalized();
  for (int it = 0; it < 30; ++it) {
    const EquilibriumChart chart(sys, n0, omega_n);
    const Eigen::Vector4d f0 = chart.field(Eigen::Vector4d::Zero());
    const Eigen::Vector4d step = chart.jacobian().fullPivLu().solve(-f0);
    if (!step.allFinite()) return std::nullopt;
    n0 = chart.state(step).n_L;
    if (step.norm() < 1e-13 || f0.norm() < 1e-14) return n0;
  }
  return std::nullopt;
}

}  // namespace sailcone::periodic
