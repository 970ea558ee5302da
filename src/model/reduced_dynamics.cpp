#include "sailcone/model/reduced_dynamics.hpp"

#include <Eigen/Geometry>

namespace sailcone::model {

ReducedRates reduced_dynamics(const Coefficients& k, double omega_n, const Eigen::Vector3d& n, const Eigen::Vector3d& w,
                              const Eigen::Vector3d& tau) {
  return reduced_dynamics(k, omega_n, n, w, tau, k.orbit_rate, 0.0);
}

ReducedRates reduced_dynamics(const Coefficients& k, double omega_n, const Eigen::Vector3d& n, const Eigen::Vector3d& w,
                              const Eigen::Vector3d& tau, double w_o, double w_o_dot) {
  const Eigen::Vector3d o{0.0, 0.0, 1.0};
  const double c = o.dot(n);
  const Eigen::Vector3d h = k.inertia_transverse * (w_o * o + w - w_o * c * n) + k.inertia_normal * omega_n * n;
  ReducedRates r;
  r.n_dot_L = w.cross(n);
  r.omega_BL_dot_L = (tau - w_o * o.cross(h) - k.inertia_normal * omega_n * r.n_dot_L) / k.inertia_transverse +
                     w_o * (o.dot(r.n_dot_L) * n + c * r.n_dot_L);
  if (w_o_dot != 0.0) r.omega_BL_dot_L -= w_o_dot * (o - c * n);
  return r;
}

}  // namespace sailcone::model
