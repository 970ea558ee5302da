// sailcone — physical and numerical constants, SI units.
// The Earth values are the defaults of the `orbit` config object (issue: foundation).
#pragma once

#include <numbers>

namespace sailcone::constants {

inline constexpr double pi = std::numbers::pi;
/// [rad/deg] and [deg/rad]: config keys ending in _deg and printed angles.
inline constexpr double rad_per_deg = pi / 180.0;
inline constexpr double deg_per_rad = 180.0 / pi;

/// [m^3/s^2] Earth's gravitational parameter (EGM96/WGS-84 value).
inline constexpr double earth_mu = 3.986004418e14;
/// [m] Earth's equatorial radius (WGS-84).
inline constexpr double earth_radius = 6378137.0;
/// [-] Earth's second zonal harmonic J2 (EGM96), for the nodal precession of Sec. "mission geometry".
inline constexpr double earth_j2 = 1.08263e-3;
/// [s] the tropical year (365.2422 d): a sun-synchronous node turns 360 deg in it.
inline constexpr double tropical_year = 365.2422 * 86400.0;
/// [s] a day.
inline constexpr double day = 86400.0;
/// [N/m^2] solar radiation pressure at 1 AU on a perfectly absorbing surface.
inline constexpr double solar_pressure_1au = 4.56e-6;

/// Relative tolerance (of the torque scale omega_o^2 I_n) under which a stability
/// margin is called marginal rather than given a verdict.
inline constexpr double marginal_relative_tolerance = 1e-9;

/// [rad] peak-to-peak pointing error over a simulation's last orbits above which it still
/// oscillates (0.01 deg): below it the control torque's dominant frequency is not reported.
inline constexpr double steady_oscillation_threshold = 0.01 * rad_per_deg;

}  // namespace sailcone::constants
