// sailcone — rigid-body attitude dynamics of the axisymmetric sailcraft in L, reduced to the
// sail normal n and the tip/tilt rate omega_BL = ^L omega_B (transverse to n) at constant
// inertial spin omega_n (no torque along n; Eqs. 1-10). From Eq. (1) written in L:
//   h = I_T (omega_o o + omega_BL - omega_o (o.n) n) + I_n omega_n n          (Eq. 7)
//   dn/dt = omega_BL x n
//   I_T d(omega_BL)/dt = tau - omega_o o x h - I_n omega_n dn/dt
//                        + I_T omega_o ((o.dn/dt) n + (o.n) dn/dt)
// At omega_BL = 0 the right-hand side is tau minus the precession torque of Eq. (16).
// On an eccentric orbit L turns at a varying rate theta' (model/orbit_motion): omega_o above
// becomes theta', and d(theta' o)/dt adds -theta'' (o - (o.n) n) to d(omega_BL)/dt.
#pragma once

#include <Eigen/Core>

#include "sailcone/model/coefficients.hpp"

namespace sailcone::model {

struct ReducedRates {
  Eigen::Vector3d n_dot_L;         ///< [1/s] dn/dt in L
  Eigen::Vector3d omega_BL_dot_L;  ///< [rad/s^2] d(omega_BL)/dt in L
};

/// Time derivatives for the state (n_L, omega_BL_L) under the transverse torque tau_L [N m]
/// at inertial spin omega_n [rad/s].
[[nodiscard]] ReducedRates reduced_dynamics(const Coefficients& k, double omega_n, const Eigen::Vector3d& n_L,
                                            const Eigen::Vector3d& omega_BL_L, const Eigen::Vector3d& tau_L);

/// The same with L turning at frame_rate [rad/s] with frame_acceleration [rad/s^2] (k's orbit
/// rate is not used).
[[nodiscard]] ReducedRates reduced_dynamics(const Coefficients& k, double omega_n, const Eigen::Vector3d& n_L,
                                            const Eigen::Vector3d& omega_BL_L, const Eigen::Vector3d& tau_L,
                                            double frame_rate, double frame_acceleration);

}  // namespace sailcone::model
