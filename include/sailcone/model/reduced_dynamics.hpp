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
// reduced_dynamics_tangents differentiates these rates exactly (forward mode, by hand), for the
// variational equations of the periodic engine.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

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

/// The derivatives of ReducedRates along N directions of some state: column j is the rate of
/// change of the rates when the inputs change along direction j.
template <int N>
struct ReducedRateTangents {
  Eigen::Matrix<double, 3, N> n_dot_L;         ///< [1/s per unit of the direction]
  Eigen::Matrix<double, 3, N> omega_BL_dot_L;  ///< [rad/s^2 per unit of the direction]
};

/// The derivatives of reduced_dynamics(k, omega_n, n_L, omega_BL_L, tau_L, frame_rate,
/// frame_acceleration) given the inputs' derivatives along N directions (k and the frame's
/// motion held fixed): d_omega_n [rad/s], d_n [-], d_omega [rad/s], d_tau [N m] per unit.
template <int N>
[[nodiscard]] ReducedRateTangents<N> reduced_dynamics_tangents(
    const Coefficients& k, double omega_n, const Eigen::Vector3d& n, const Eigen::Vector3d& w, double frame_rate,
    double frame_acceleration, const Eigen::Matrix<double, 1, N>& d_omega_n, const Eigen::Matrix<double, 3, N>& d_n,
    const Eigen::Matrix<double, 3, N>& d_w, const Eigen::Matrix<double, 3, N>& d_tau) {
  using Block = Eigen::Matrix<double, 3, N>;
  const Eigen::Vector3d o{0.0, 0.0, 1.0};
  const double w_o = frame_rate;
  const double c = o.dot(n);
  const Eigen::Matrix<double, 1, N> d_c = o.transpose() * d_n;
  const Eigen::Vector3d n_dot = w.cross(n);
  ReducedRateTangents<N> t;
  // d(w x n) = dw x n + w x dn
  for (int j = 0; j < N; ++j) t.n_dot_L.col(j) = d_w.col(j).cross(n) + w.cross(d_n.col(j));
  const Block d_h =
      k.inertia_transverse * (d_w - w_o * (n * d_c + c * d_n)) + k.inertia_normal * (n * d_omega_n + omega_n * d_n);
  Block o_cross_dh;
  for (int j = 0; j < N; ++j) o_cross_dh.col(j) = o.cross(d_h.col(j));
  t.omega_BL_dot_L =
      (d_tau - w_o * o_cross_dh - k.inertia_normal * (n_dot * d_omega_n + omega_n * t.n_dot_L)) / k.inertia_transverse +
      w_o * (n * (o.transpose() * t.n_dot_L) + o.dot(n_dot) * d_n + n_dot * d_c + c * t.n_dot_L);
  if (frame_acceleration != 0.0) t.omega_BL_dot_L += frame_acceleration * (n * d_c + c * d_n);
  return t;
}

}  // namespace sailcone::model
