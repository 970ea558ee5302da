// sailcone — the control potential of Sec. V.C and its gain convention.
//   Psi_c = k_p (1 - sgn(n.n_o)(n.n_o)^2)            (Eq. 68)
//   tau_c2 = k_n (n x n_o) |n.n_o|                   (Eq. 70)
// tau_c2 is the torque of Psi_c only for k_n = 2 k_p (docs/corrections.md §9: Eq. 69 lacks the 2).
// sailcone's user-facing "potential gain" is the torque gain k_n [N m/rad]; k_p [N m] is
// accepted only under an explicit name and converted. In potential-term form tau_c2 is a
// signed quadratic term about n_o with gain k_n (model/potential).
#pragma once

#include <string_view>

#include <Eigen/Core>

#include "sailcone/model/potential.hpp"

namespace sailcone::control {

/// Stated in every output that carries a potential gain.
inline constexpr std::string_view gain_convention =
    "potential gain = k_n, the torque gain of Eq. (70): tau_c2 = k_n (n x n_o)|n.n_o| [N m/rad]; "
    "the potential of Eq. (68) then has k_p = k_n / 2 (docs/corrections.md §9)";

/// [N m/rad] k_n from the potential coefficient k_p [N m] of Eq. (68).
[[nodiscard]] constexpr double kn_from_kp(double k_p) {
  return 2.0 * k_p;
}
/// [N m] k_p from k_n.
[[nodiscard]] constexpr double kp_from_kn(double k_n) {
  return 0.5 * k_n;
}

/// tau_c2 toward the target n_o (unit, L components) as a potential term.
[[nodiscard]] model::PotentialTerm control_term(const Eigen::Vector3d& n_o_L, double k_n);

/// [N m] Eq. (70).
[[nodiscard]] Eigen::Vector3d control_torque_L(const Eigen::Vector3d& n_L, const Eigen::Vector3d& n_o_L, double k_n);
/// [N m] d(control_torque_L)/d(n_L) in R^3 (the variational equations of the periodic engine).
[[nodiscard]] Eigen::Matrix3d control_torque_jacobian_L(const Eigen::Vector3d& n_L, const Eigen::Vector3d& n_o_L,
                                                        double k_n);

}  // namespace sailcone::control
