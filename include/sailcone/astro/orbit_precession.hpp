// sailcone — the secular J2 drift of an orbit's node, and the sun-synchronous inclination:
// dOmega/dt = -(3/2) n J2 (R/p)^2 cos i, n = sqrt(mu/a^3), p = a (1 - e^2) (the first-order
// secular rate; Vallado, Fundamentals of Astrodynamics, Sec. 9.6). A sun-synchronous orbit's
// node keeps pace with the mean sun: dOmega/dt = 360 deg per tropical year, so
// cos i = -(2/3) (dOmega/dt) a^(7/2) (1 - e^2)^2 / (J2 R^2 sqrt(mu)).
// Not in the paper (its orbits are circular, with the sun fixed along the orbit normal).
#pragma once

namespace sailcone::astro {

struct OrbitShape {
  double semi_major_axis;          ///< [m] a
  double eccentricity = 0.0;       ///< [-] e in [0, 1)
  double gravitational_parameter;  ///< [m^3/s^2] mu
  double body_radius;              ///< [m] R (the J2 reference radius)
  double j2;                       ///< [-]
};

/// [rad/s] secular rate of the right ascension of the ascending node at inclination i [rad].
[[nodiscard]] double nodal_precession_rate(const OrbitShape& o, double inclination);

/// [rad/s] the node rate of a sun-synchronous orbit: 2 pi per tropical year.
[[nodiscard]] double sun_synchronous_node_rate();

/// [rad/s] d(omega)/dt, the secular J2 rotation of the perigee in the orbit plane:
/// (3/4) n J2 (R/p)^2 (5 cos^2 i - 1) (Vallado, Eq. 9-41); zero at the critical 63.43 deg.
[[nodiscard]] double apsidal_precession_rate(const OrbitShape& o, double inclination);

/// [rad] the inclination (retrograde, > 90 deg) whose node rate is sun_synchronous_node_rate().
/// Throws std::invalid_argument naming `inclination` when no inclination achieves it (the orbit
/// is too high: |cos i| would exceed 1), with the altitude in the message.
[[nodiscard]] double sun_synchronous_inclination(const OrbitShape& o);

}  // namespace sailcone::astro
