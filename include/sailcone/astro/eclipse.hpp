// sailcone — the Earth's shadow, cylindrical: a point r is in shadow when it is behind the
// Earth (r . s < 0) and within R of the Earth-sun line. For a circular orbit of radius a whose
// plane the sun makes an angle beta_s with, the shadowed fraction of the orbit is
// (1/pi) arccos( sqrt(a^2 - R^2) / (a cos beta_s) ) when that argument is below 1, else 0
// (the satellite at angle u from the sun's projection is shadowed when cos u < 0 and
// a^2 (1 - cos^2 u cos^2 beta_s) < R^2). Not in the paper, whose sun never sets.
#pragma once

#include <Eigen/Core>

namespace sailcone::astro {

/// Whether the point `r_ECI` [m] is in the cylindrical shadow of a body of radius `R` [m] lit
/// from the unit direction `s_ECI`.
[[nodiscard]] bool in_cylindrical_shadow(const Eigen::Vector3d& r_ECI, const Eigen::Vector3d& s_ECI, double R);

/// [-] The shadowed fraction of a circular orbit of radius `a` [m] > R, with the sun at
/// `beta_sun` [rad] from the orbit plane.
[[nodiscard]] double cylindrical_eclipse_fraction(double a, double beta_sun, double R);

/// [rad] The sun's angle from the orbit plane, for the orbit normal `h_ECI` (unit) and sun
/// direction `s_ECI` (unit): asin(h . s). The angle to the orbit normal is pi/2 minus it.
[[nodiscard]] double sun_beta_angle(const Eigen::Vector3d& h_ECI, const Eigen::Vector3d& s_ECI);

/// [-] The unit orbit normal of inclination i and right ascension of the node raan [rad].
[[nodiscard]] Eigen::Vector3d orbit_normal_ECI(double inclination, double raan);

}  // namespace sailcone::astro
