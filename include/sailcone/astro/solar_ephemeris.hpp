// sailcone — the sun's direction at a date: the low-precision formulae of the Astronomical
// Almanac (section C, "Sun"; good to 0.01 deg in right ascension and declination between 1950
// and 2050): mean longitude L = 280.460 + 0.9856474 n, mean anomaly g = 357.528 + 0.9856003 n
// [deg], n = JD - 2451545.0; ecliptic longitude lambda = L + 1.915 sin g + 0.020 sin 2g,
// obliquity epsilon = 23.439 - 4e-7 n; distance 1.00014 - 0.01671 cos g - 0.00014 cos 2g [AU].
// The direction is in the Earth-centred inertial frame of the equator and equinox of date.
// Not in the paper, whose sun is fixed along the orbit normal.
#pragma once

#include <string_view>

#include <Eigen/Core>

namespace sailcone::astro {

struct SunPosition {
  double right_ascension;  ///< [rad] in [0, 2 pi)
  double declination;      ///< [rad]
  double distance;         ///< [AU]
  Eigen::Vector3d s_ECI;   ///< [-] unit vector toward the sun, equator and equinox of date
};

/// The first and last Julian dates the formulae are stated for (1950-01-01, 2050-01-01).
inline constexpr double ephemeris_first_jd = 2433282.5;
inline constexpr double ephemeris_last_jd = 2469807.5;

/// The sun at Julian date `jd` (UTC used for TT). Throws std::invalid_argument naming `key`
/// (the config key the date came from), the range and the date outside it.
[[nodiscard]] SunPosition sun_position(double jd, std::string_view key = "epoch");

/// [deg] The mean sun's mean longitude at `jd` (the almanac's L = 280.460 + 0.9856474 n, n
/// days from J2000), not reduced below 0: the one definition the ephemeris and the mean sun of
/// local time (astro/mission_orbit) share.
[[nodiscard]] double mean_sun_longitude_deg(double jd);

}  // namespace sailcone::astro
