// sailcone — moment coefficients of the environmental torques.
// tau_am = 1/2 r_c rho C_D v^2 A_s (Eq. 17), tau_sm = r_c (1 - f_s) P A_s (Eq. 19),
// tau_gm = omega_o^2 (I_n - I_T) (Eq. 24), omega_o = sqrt(mu / a^3) (before Eq. 23).
// Inertia: thin uniform square plate plus point-mass bus, parallel-axis terms about the
// system c.m. (Sec. II.B).
#pragma once

#include "sailcone/model/design.hpp"

namespace sailcone::model {

/// Everything the equilibrium and stability analyses depend on.
struct Coefficients {
  double tau_am;              ///< [N m] aerodynamic moment coefficient, >= 0
  double tau_sm;              ///< [N m] solar moment coefficient, >= 0
  double inertia_normal;      ///< [kg m^2] I_n
  double inertia_transverse;  ///< [kg m^2] I_T
  double orbit_rate;          ///< [rad/s] omega_o

  /// [N m] tau_gm = omega_o^2 (I_n - I_T); negative for a prolate craft.
  [[nodiscard]] double tau_gm() const { return orbit_rate * orbit_rate * (inertia_normal - inertia_transverse); }
  /// [N m] omega_o^2 I_n, the scale all torques are compared with.
  [[nodiscard]] double torque_scale() const { return orbit_rate * orbit_rate * inertia_normal; }
};

/// Mass properties of the plate-plus-bus model (before any explicit override).
struct MassProperties {
  double total_mass;          ///< [kg]
  double bus_position;        ///< [m] bus distance from the sail plane along n
  double inertia_normal;      ///< [kg m^2] I_n about the system c.m.
  double inertia_transverse;  ///< [kg m^2] I_T about the system c.m.
};

/// Orbit quantities of a circular orbit.
struct OrbitState {
  double radius;      ///< [m] a
  double orbit_rate;  ///< [rad/s] omega_o
  double period;      ///< [s] 2 pi / omega_o
  double speed;       ///< [m/s] v = sqrt(mu / a), used as the speed relative to the atmosphere
};

[[nodiscard]] MassProperties plate_and_bus_mass_properties(const Sailcraft& craft);
[[nodiscard]] OrbitState circular_orbit(const astro::Orbit& orbit);
[[nodiscard]] Coefficients coefficients_from_design(const Design& design);

}  // namespace sailcone::model
