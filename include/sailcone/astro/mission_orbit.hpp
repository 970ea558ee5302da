// sailcone — a mission's circular orbit among the sun and the seasons: the node placed by its
// right ascension at an epoch or by its local time (LTAN, against the mean sun), drifting with J2
// (astro/orbit_precession); at any date, the sun's angle to the orbit normal, its beta angle
// (to the orbit plane) and the cylindrical eclipse fraction (astro/eclipse) from the
// low-precision ephemeris (astro/solar_ephemeris). The paper's geometry is the special case of
// a sun along the orbit normal (angle 0). An eccentric orbit's perigee turns in its plane with
// J2 as well; its eclipse fraction is the share of the anomalistic period in shadow.
#pragma once

#include <string_view>

#include <Eigen/Core>

#include "sailcone/astro/orbit.hpp"

namespace sailcone::astro {

struct MissionOrbit {
  double altitude;                            ///< [m] of the circular orbit
  double inclination;                         ///< [rad]
  double raan_at_epoch;                       ///< [rad] right ascension of the ascending node at the epoch
  double epoch_jd;                            ///< [d] Julian date (UTC) of the epoch
  double gravitational_parameter;             ///< [m^3/s^2]
  double body_radius;                         ///< [m]
  double j2;                                  ///< [-]
  double eccentricity = 0.0;                  ///< [-]
  double argument_of_perigee_at_epoch = 0.0;  ///< [rad]
};

/// The mission orbit of a placed orbit (config `orbit.inclination_deg`, `raan_deg` or
/// `ltan_hours`, `epoch`); throws std::invalid_argument when the orbit is not placed.
[[nodiscard]] MissionOrbit mission_orbit(const Orbit& o);

/// [rad] The mean sun's right ascension at `jd`: its mean longitude L = 280.460 + 0.9856474 n
/// [deg] (local mean solar time is measured from it).
[[nodiscard]] double mean_sun_right_ascension(double jd);

/// [rad] The node's right ascension for a local time of the ascending node `ltan_hours` [h]
/// at `jd`: the mean sun's plus (LTAN - 12 h) x 15 deg/h (noon: the node toward the sun).
[[nodiscard]] double raan_from_ltan(double ltan_hours, double jd);

struct SeasonGeometry {
  double raan;                       ///< [rad] at the date, after the J2 drift since the epoch
  Eigen::Vector3d h_ECI;             ///< [-] orbit normal
  Eigen::Vector3d s_ECI;             ///< [-] sun direction
  double sun_angle_to_orbit_normal;  ///< [rad] in [0, pi]; 0 is the paper's geometry
  double beta;                       ///< [rad] sun angle from the orbit plane, pi/2 minus the above
  double eclipse_fraction;           ///< [-] cylindrical shadow, of one orbit
  double sun_azimuth;                ///< [rad] the sun's projection on the orbit plane, from the node
  /// [rad] Where each orbit enters and leaves the shadow, as arguments of latitude from the node
  /// in [0, 2 pi); NaN when it has no eclipse.
  double eclipse_entry;
  double eclipse_exit;
  double argument_of_perigee;  ///< [rad] at the date, after the J2 drift
};

/// The geometry of the orbit at Julian date `jd` (the ephemeris' range applies; `key` names the
/// date's config key in the message when it is outside).
[[nodiscard]] SeasonGeometry season_geometry(const MissionOrbit& o, double jd, std::string_view key = "date");

}  // namespace sailcone::astro
