#include "sailcone/periodic/hopf_criticality.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "sailcone/numeric/lyapunov_coefficient.hpp"
#include "sailcone/numeric/sphere_roots.hpp"

namespace sailcone::periodic {

namespace {

/// The field of the system in the chart at n0 (spin held).
class EquilibriumChart {
 public:
  EquilibriumChart(const ForcedSystem& sys, const Eigen::Vector3d& n0, double omega_n)
      : sys_(sys), n0_(n0.normalized()), omega_n_(omega_n) {
    std::tie(e1_, e2_) = numeric::tangent_basis(n0_);
  }
  [[nodiscard]] ReducedState state(const Eigen::Vector4d& y) const {
    const Eigen::Vector3d n = (n0_ + y(0) * e1_ + y(1) * e2_).normalized();
    const Eigen::Vector3d w = y(2) * e1_ + y(3) * e2_;
    const double w_o = sys_.coefficients().orbit_rate;
    return {n, (w - n.dot(w) * n) * w_o, omega_n_};
  }
  [[nodiscard]] Eigen::Vector4d field(const Eigen::Vector4d& y) const {
    const ReducedState z = state(y);
    const Vector7 x = sys_.to_vector(z);
    const Vector7 dx = sys_.rate(0.0, x);
    const Eigen::Vector3d n = x.segment<3>(0);
    const Eigen::Vector3d nd = dx.segment<3>(0), wd = dx.segment<3>(3);
    Eigen::Vector4d out;
    const double c = n.dot(n0_), cd = nd.dot(n0_);
    out(0) = (nd.dot(e1_) * c - n.dot(e1_) * cd) / (c * c);
    out(1) = (nd.dot(e2_) * c - n.dot(e2_) * cd) / (c * c);
    // omega . e_i = sum_j M_ij y_(2+j), M_ij = delta_ij - (n.e_i)(n.e_j).
    const Eigen::Vector2d ne(n.dot(e1_), n.dot(e2_));
    const Eigen::Vector2d nde(nd.dot(e1_), nd.dot(e2_));
    const Eigen::Matrix2d m = Eigen::Matrix2d::Identity() - ne * ne.transpose();
    const Eigen::Matrix2d md = -(nde * ne.transpose() + ne * nde.transpose());
    const Eigen::Vector2d yw = y.tail<2>();
    const Eigen::Vector2d wde(wd.dot(e1_), wd.dot(e2_));
    out.tail<2>() = m.fullPivLu().solve(wde - md * yw);
    return out;
  }

 private:
  const ForcedSystem& sys_;
  Eigen::Vector3d n0_, e1_, e2_;
  double omega_n_;
};

}  // namespace

std::optional<HopfCriticality> hopf_criticality(const sim::Plant& plant, const ReducedState& near) {
  const ForcedSystem sys(plant);
  if (!sys.autonomous()) return std::nullopt;
  // Newton for the equilibrium, the chart re-centred on each iterate.
  Eigen::Vector3d n0 = near.n_L.normalized();
  bool converged = false;
  for (int it = 0; it < 30 && !converged; ++it) {
    const EquilibriumChart chart(sys, n0, near.omega_n);
    const Eigen::Vector4d f0 = chart.field(Eigen::Vector4d::Zero());
    Eigen::Matrix4d j;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d e = Eigen::Vector4d::Zero();
      e(k) = 1e-7;
      j.col(k) = (chart.field(e) - chart.field(-e)) / 2e-7;
    }
    const Eigen::Vector4d step = j.fullPivLu().solve(-f0);
    if (!step.allFinite()) return std::nullopt;
    n0 = chart.state(step).n_L;
    converged = step.norm() < 1e-13 || f0.norm() < 1e-14;
  }
  if (!converged) return std::nullopt;
  const EquilibriumChart chart(sys, n0, near.omega_n);
  const numeric::VectorField g = [&chart](const Eigen::VectorXd& y) {
    return Eigen::VectorXd(chart.field(Eigen::Vector4d(y)));
  };
  const auto c = numeric::first_lyapunov_coefficient(g, 4, 1e-3);
  if (!c) return std::nullopt;
  const double w_o = sys.coefficients().orbit_rate;
  HopfCriticality out{c->frequency * w_o, c->real_part * w_o, c->lyapunov_coefficient, ""};
  out.criticality = std::abs(out.lyapunov_coefficient) < 1e-6
                        ? "degenerate"
                        : (out.lyapunov_coefficient < 0.0 ? "supercritical" : "subcritical");
  return out;
}

}  // namespace sailcone::periodic
