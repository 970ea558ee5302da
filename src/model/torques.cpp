#include "sailcone/model/torques.hpp"

#include <cmath>


namespace sailcone::model {

namespace {
double signed_square(double x, int forced_sign) {
  const double s = forced_sign != 0 ? static_cast<double>(forced_sign) : (x >= 0.0 ? 1.0 : -1.0);
  return s * x * x;
}
}  // namespace

Eigen::Vector3d normal_from_angles(double beta, double phi) {
  const double sb = std::sin(beta);
  return {-sb * std::sin(phi), sb * std::cos(phi), std::cos(beta)};
}

Eigen::Vector3d aero_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L) {
  return -k.tau_am * std::abs(v_hat_L.dot(n_L)) * v_hat_L.cross(n_L);
}

Eigen::Vector3d solar_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L,
                               const Eigen::Vector3d& s_L) {
  return -k.tau_sm * std::abs(s_L.dot(n_L)) * s_L.cross(n_L);
}

Eigen::Vector3d gravity_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L) {
  return 3.0 * k.tau_gm() * r_hat_L.dot(n_L) * r_hat_L.cross(n_L);
}

Eigen::Vector3d environment_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L,
                                     const Eigen::Vector3d& s_L) {
  return aero_torque_L(k, n_L) + solar_torque_L(k, n_L, s_L) + gravity_torque_L(k, n_L);
}

Eigen::Vector3d precession_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L,
                                    double omega_n) {
  const double h = omega_n * k.inertia_normal - k.orbit_rate * k.inertia_transverse * o_hat_L.dot(n_L);
  return h * k.orbit_rate * o_hat_L.cross(n_L);
}

Eigen::Vector3d equilibrium_residual_L(const Coefficients& k, const Eigen::Vector3d& n_L,
                                       double omega_n, const Eigen::Vector3d& s_L) {
  return environment_torque_L(k, n_L, s_L) - precession_torque_L(k, n_L, omega_n);
}

double effective_potential(const Coefficients& k, const Eigen::Vector3d& n_L, double omega_n,
                           const Eigen::Vector3d& s_L, KinkBranch branch) {
  const double nv = v_hat_L.dot(n_L);
  const double ns = s_L.dot(n_L);
  const double nr = r_hat_L.dot(n_L);
  const double no = o_hat_L.dot(n_L);
  const double w_o = k.orbit_rate;
  const double psi_a = 0.5 * k.tau_am * (1.0 - signed_square(nv, branch.sign_nv));
  const double psi_s = 0.5 * k.tau_sm * (1.0 - signed_square(ns, branch.sign_ns));
  const double psi_g = 1.5 * k.tau_gm() * nr * nr;  // ERRATA 7: 3/2, constant dropped
  return psi_a + psi_s + psi_g + 0.5 * w_o * w_o * k.inertia_transverse * no * no -
         w_o * omega_n * k.inertia_normal * no;
}

}  // namespace sailcone::model
