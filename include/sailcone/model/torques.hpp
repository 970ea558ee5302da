// sailcone — the one place where the environmental torques and their potential live.
// Vector forms in LVLH components (r, v, o) = (x, y, z):
//   aerodynamic   tau_a = -tau_am |v.n| v x n                       (Eq. 17)
//   solar         tau_s = -tau_sm |s.n| s x n                       (Eq. 19)
//   gravity grad. tau_g = 3 omega_o^2 (I_n - I_T)(r.n) r x n        (Eq. 23, docs/corrections.md §2)
//   precession    (omega_n I_n - omega_o I_T o.n) omega_o o x n     (Eqs. 13, 16)
// An attitude is an equilibrium in L when the transverse balance
//   tau_a + tau_s + tau_g = precession torque                       (Eq. 16)
// holds. The same balance is the stationarity of the effective potential at fixed omega_n
//   U(n) = Psi_a + Psi_s + Psi_g + 1/2 omega_o^2 I_T (o.n)^2 - omega_o omega_n I_n (o.n)
// which is V_2 of Eq. (34) with docs/corrections.md §7-8 (Psi_g with 3/2, Eq. 40 with omega_o^2),
// up to a constant. The torques are those of the potential terms of model/potential.hpp
// (one physics); the precession torque is written out here and the tests hold it against
// the spin terms of U. The closed forms (equilibria/) are a separate derivation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sailcone/model/coefficients.hpp"

namespace sailcone::model {

/// The LVLH unit vectors in LVLH components.
inline const Eigen::Vector3d r_hat_L{1.0, 0.0, 0.0};
inline const Eigen::Vector3d v_hat_L{0.0, 1.0, 0.0};
inline const Eigen::Vector3d o_hat_L{0.0, 0.0, 1.0};

/// n in L from the cone angle beta and clock angle phi (Eq. 14).
[[nodiscard]] Eigen::Vector3d normal_from_angles(double beta /*[rad]*/, double phi /*[rad]*/);

/// [N m] Eq. (17).
[[nodiscard]] Eigen::Vector3d aero_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L);
/// [N m] Eq. (19); s_L is the sailcraft-to-sun unit vector in L.
[[nodiscard]] Eigen::Vector3d solar_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L,
                                             const Eigen::Vector3d& s_L);
/// [N m] Eq. (23).
[[nodiscard]] Eigen::Vector3d gravity_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L);
/// [N m] sum of Eqs. (17), (19), (23).
[[nodiscard]] Eigen::Vector3d environment_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L,
                                                   const Eigen::Vector3d& s_L);
/// [N m] the transverse torque needed to hold n fixed in L at inertial spin omega_n
/// [rad/s], right-hand side of Eq. (16) in vector form.
[[nodiscard]] Eigen::Vector3d precession_torque_L(const Coefficients& k, const Eigen::Vector3d& n_L, double omega_n);
/// [N m] environment minus precession torque: zero at an equilibrium in L.
[[nodiscard]] Eigen::Vector3d equilibrium_residual_L(const Coefficients& k, const Eigen::Vector3d& n_L, double omega_n,
                                                     const Eigen::Vector3d& s_L);

/// Which side of a kink the sign(.) terms of Eqs. (35)-(36) take. 0 means "the actual
/// sign of n.v (n.s)"; +1 / -1 force one branch, for one-sided curvature on a kink
/// (docs/corrections.md §11).
struct KinkBranch {
  int sign_nv = 0;  ///< branch of sign(n.v) in Psi_a
  int sign_ns = 0;  ///< branch of sign(n.s) in Psi_s
};

/// The sides of the torques' kinks at n_L, one bit each (docs/corrections.md §11): n.v > 0
/// (bit 1, v_L the drag's direction), n.s > 0 (bit 2), and, when `target_L` is given (the
/// control potential on, Eq. 70), n.n_o > 0 (bit 4). Where these bits stay the same the
/// torques are smooth in n: an integrator compares them before and after a step.
[[nodiscard]] unsigned kink_sides(const Eigen::Vector3d& n_L, const Eigen::Vector3d& v_L, const Eigen::Vector3d& s_L,
                                  const Eigen::Vector3d* target_L);

/// [N m] the effective potential U(n) above, at spin omega_n [rad/s].
[[nodiscard]] double effective_potential(const Coefficients& k, const Eigen::Vector3d& n_L, double omega_n,
                                         const Eigen::Vector3d& s_L, KinkBranch branch = {});

}  // namespace sailcone::model
