// sailcone — the Earth's rotation angle against the equinox: Greenwich mean sidereal time (IAU
// 1982, linear form), which places the NRLMSISE-00 sample points in longitude
// (atmosphere/orbit_density).
#pragma once

namespace sailcone::astro {

/// [rad] Greenwich mean sidereal angle at Julian date `jd` (UT1 ~ UTC), in [0, 2 pi):
/// 280.46061837 + 360.98564736629 (JD - 2451545.0) deg.
[[nodiscard]] double greenwich_mean_sidereal_angle(double jd);

}  // namespace sailcone::astro
