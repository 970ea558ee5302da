// sailcone — the orbit about a spherical body: the paper's circle (Sec. II, a circular orbit at
// `altitude`) or an ellipse of the same semi-major axis, optionally placed among the seasons
// (astro/mission_orbit), and Kepler's equation for the ellipse.
#pragma once

#include <optional>
#include <string>

namespace sailcone::astro {

/// Where the orbit lies among the seasons (astro/mission_orbit): its plane at the epoch.
struct OrbitPlacement {
  double inclination;                ///< [rad] (computed when sun_synchronous)
  bool sun_synchronous = false;      ///< the config asked for it (`inclination: "sun_synchronous"`)
  std::optional<double> raan;        ///< [rad] right ascension of the node at the epoch, or
  std::optional<double> ltan_hours;  ///< [h] its local time against the mean sun
  double epoch_jd;                   ///< [d] Julian date (UTC)
  std::string epoch;                 ///< the config's ISO 8601 text
};

/// The orbit about a spherical body: the paper's circle, or an ellipse of the same
/// semi-major axis (the coefficients are those of the circle at `altitude`).
struct Orbit {
  double altitude;                          ///< [m] above the body's reference radius; for e > 0, a - R
  double gravitational_parameter;           ///< [m^3/s^2] mu
  double body_radius;                       ///< [m] R
  double eccentricity = 0.0;                ///< [-] e in [0, 0.5)
  double argument_of_perigee = 0.0;         ///< [rad] from the node
  std::optional<OrbitPlacement> placement;  ///< when the config places the orbit (mission geometry)
};

/// [rad] E from M [rad] and e in [0, 1) (Newton, to round-off).
[[nodiscard]] double eccentric_anomaly(double mean_anomaly, double eccentricity);

}  // namespace sailcone::astro
