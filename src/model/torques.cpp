#include "sailcone/model/torques.hpp"

#include <cmath>

#include "sailcone/model/potential.hpp"

namespace sailcone::model {

// Every torque here is the torque of a potential term (model/potential), so the vector
// torques, the potentials and the numerical engine share one physics.

Eigen::Vector3d normal_from_angles(double beta, double phi) {
  const double sb = std::sin(beta);
  return {-sb * std::sin(phi), sb * std::cos(phi), std::cos(beta)};
}

Eigen::Vector3d aero_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L) {
  return term_torque({TermKind::signed_quadratic, v_hat_L, k.tau_am}, n_L);
}

unsigned kink_sides(const Eigen::Vector3d& n_L, const Eigen::Vector3d& v_L, const Eigen::Vector3d& s_L,
                    const Eigen::Vector3d* target_L) {
  unsigned sides = n_L.dot(v_L) > 0.0 ? 1u : 0u;
  if (n_L.dot(s_L) > 0.0) sides |= 2u;
  if (target_L && n_L.dot(*target_L) > 0.0) sides |= 4u;
  return sides;
}

Eigen::Vector3d solar_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L, const Eigen::Vector3d& s_L) {
  return term_torque({TermKind::signed_quadratic, s_L, k.tau_sm}, n_L);
}

Eigen::Vector3d gravity_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L) {
  return term_torque({TermKind::quadratic, r_hat_L, 3.0 * k.tau_gm()}, n_L);
}

Eigen::Vector3d environment_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L, const Eigen::Vector3d& s_L) {
  return environment_potential(k, s_L).torque(n_L);
}

Eigen::Vector3d precession_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L, double omega_n) {
  const double h = omega_n * k.inertia_normal - k.orbit_rate * k.inertia_transverse * o_hat_L.dot(n_L);
  return h * k.orbit_rate * o_hat_L.cross(n_L);
}

Eigen::Vector3d equilibrium_residual_L(const Coefficients& k, const Eigen::Vector3d& n_L, double omega_n,
                                       const Eigen::Vector3d& s_L) {
  return environment_torque_L(k, n_L, s_L) - precession_torque_L(k, n_L, omega_n);
}

double effective_potential(const Coefficients& k, const Eigen::Vector3d& n_L, double omega_n,
                           const Eigen::Vector3d& s_L, KinkBranch branch) {
  Branch b;
  b.sign[aero_term] = branch.sign_nv;
  b.sign[solar_term] = branch.sign_ns;
  return effective_potential_terms(k, s_L, omega_n).value(n_L, b);
}

}  // namespace sailcone::model
