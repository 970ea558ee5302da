#include "sailcone/control/potential_control.hpp"

#include <Eigen/Geometry>

namespace sailcone::control {

model::PotentialTerm control_term(const Eigen::Vector3d& n_o_L, double k_n) {
  return {model::TermKind::signed_quadratic, n_o_L.normalized(), k_n};
}

Eigen::Vector3d control_torque_L(const Eigen::Vector3d& n_L, const Eigen::Vector3d& n_o_L, double k_n) {
  return model::term_torque(control_term(n_o_L, k_n), n_L);
}

Eigen::Matrix3d control_torque_jacobian_L(const Eigen::Vector3d& n_L, const Eigen::Vector3d& n_o_L, double k_n) {
  return model::term_torque_jacobian(control_term(n_o_L, k_n), n_L);
}

}  // namespace sailcone::control
