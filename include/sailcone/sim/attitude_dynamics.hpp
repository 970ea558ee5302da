// sailcone — full rigid-body attitude dynamics of the sailcraft in a circular orbit, for the
// simulator (Sec. V, Figs. 5-11). State: the attitude quaternion q_AC (body C to inertial A)
// and the body angular velocity ^A omega_C in C components. Eq. (1):
//   I dw/dt = tau - w x (I w),   dq/dt = 1/2 q (0, w).
// Inertial frame A: z_A along the orbit normal o, the orbit in the x-y plane; the LVLH
// frame L = (r, v, o) rotates at omega_o about o, starting with r = x_A. The sun is fixed in
// A at an angle `sun_offset` from o, tilted toward x_A (Fig. 8's RAAN offset; 0 is s = o).
// Torques from the actual vectors at each instant, all from model/: aerodynamic (17), solar
// (19), gravity gradient (21, with the full inertia tensor), spin control (65), damping (66)
// with ^L omega_B, and the control potential (70) toward a target n_o in L.
// Imperfections: a spin setpoint error (relative), and a misalignment of the control torque
// in the body frame: a rotation by `misalign_rotation` about n, then a tilt by
// `misalign_tilt` away from n (about the body x axis) (Fig. 10).
// Off the paper's circle (model/orbit_motion): an eccentric orbit (L turns at theta'(t), t = 0
// at perigee; the velocity direction, rho(r) v^2 and mu / r^3 vary), the sun's azimuth in the
// orbit plane, and the Earth's shadow (no solar torque in it).
#pragma once

#include <string_view>

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/orbit_motion.hpp"
#include "sailcone/model/time_breaks.hpp"

namespace sailcone::sim {

struct Controls {
  double spin_gain = 0.0;                   ///< [N m s] k_s of Eq. (65); 0 = off
  double spin_setpoint = 0.0;               ///< [rad/s] omega_no commanded
  double damping_gain = 0.0;                ///< [N m s/rad] k_d of Eq. (66); 0 = off
  double potential_gain = 0.0;              ///< [N m/rad] k_n of Eq. (70); 0 = off
  Eigen::Vector3d target_L{0.0, 0.0, 1.0};  ///< [-] n_o in L
};

struct Imperfections {
  double spin_setpoint_error = 0.0;  ///< [-] relative: the setpoint actually used is (1 + e) omega_no
  double misalign_rotation = 0.0;    ///< [rad] control torque rotated about n in the body frame
  double misalign_tilt = 0.0;        ///< [rad] then tilted away from n
  double sun_offset = 0.0;           ///< [rad] angle of the sun from the orbit normal
};

struct Plant {
  model::Coefficients coefficients;  ///< tau_am, tau_sm, omega_o (its I_n, I_T are not used here)
  Eigen::Matrix3d inertia_C;         ///< [kg m^2] about the c.m., body axes (z = n)
  Controls controls;
  Imperfections imperfections;
  model::OrbitMotion orbit;  ///< the paper's circle by default
};

/// [q_w, q_x, q_y, q_z, w_x, w_y, w_z]: q_AC and ^A omega_C [rad/s] in C.
using State = std::array<double, 7>;

/// Everything the right-hand side computes at one instant, in L components.
struct Snapshot {
  Eigen::Vector3d n_L;         ///< [-]
  Eigen::Vector3d omega_BL_L;  ///< [rad/s] ^L omega_B
  double omega_n;              ///< [rad/s] spin about n
  Eigen::Vector3d tau_aero_L;  ///< [N m]
  Eigen::Vector3d tau_solar_L;
  Eigen::Vector3d tau_gravity_L;
  Eigen::Vector3d tau_spin_L;       ///< Eq. (65), after misalignment
  Eigen::Vector3d tau_damping_L;    ///< Eq. (66), after misalignment
  Eigen::Vector3d tau_potential_L;  ///< Eq. (70), after misalignment
  Eigen::Vector3d s_L;              ///< [-] sun direction
  bool in_shadow = false;           ///< the solar torque is off
};

/// The rigid-body equations; counts its calls.
class AttitudeDynamics {
 public:
  explicit AttitudeDynamics(const Plant& plant);
  void operator()(const State& x, State& dxdt, double t);
  [[nodiscard]] Snapshot snapshot(const State& x, double t) const;
  [[nodiscard]] long calls() const { return calls_; }
  /// The side of the shadow the right-hand side takes the solar torque from, held for a
  /// piece of the integration that ends on a light switch (model/time_breaks); snapshots
  /// always take it from the geometry.
  void hold_light(model::Light light) { light_ = light; }
  /// The sides of the torques' kinks at (x, t) [s], one bit each (docs/corrections.md §11):
  /// n.v > 0, n.s > 0 and, with the control potential on, n.n_o > 0. Only the attitude
  /// (the quaternion) is read. Where these bits stay the same the right-hand side is smooth
  /// in x.
  [[nodiscard]] unsigned kink_sides(const State& x, double t) const;
  [[nodiscard]] const Plant& plant() const { return plant_; }

  /// R_LA (A to L components) at time t [s].
  [[nodiscard]] Eigen::Matrix3d lvlh_from_inertial(double t) const;

 private:
  Eigen::Vector3d body_torque(const Eigen::Matrix3d& r_ac, const Eigen::Vector3d& w_c, double t, model::Light light,
                              Snapshot* out) const;
  Plant plant_;
  Eigen::Matrix3d inertia_inv_;
  Eigen::Matrix3d misalign_;
  bool misaligned_ = false;  ///< misalign_ is not the identity
  Eigen::Vector3d sun_A_;
  long calls_ = 0;
  model::Light light_ = model::Light::geometry;
};

/// A state with n at (beta, phi) in L at t = 0 [rad], ^L omega_B given in L [rad/s], and
/// inertial spin omega_n [rad/s].
[[nodiscard]] State initial_state(const Plant& plant, double beta, double phi, const Eigen::Vector3d& omega_BL_L,
                                  double omega_n);

/// Throws input_error naming `key` unless `inertia_C` [kg m^2] is a rigid body's: symmetric,
/// positive definite, and its principal moments obey the triangle inequality.
void check_inertia(const Eigen::Matrix3d& inertia_C, std::string_view key);

/// Inertia diag(I_T, I_T, I_n).
[[nodiscard]] Eigen::Matrix3d axisymmetric_inertia(double inertia_normal, double inertia_transverse);

}  // namespace sailcone::sim
