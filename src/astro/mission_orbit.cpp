#include "sailcone/astro/mission_orbit.hpp"

#include <cmath>
#include <stdexcept>
#include <string_view>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/eclipse.hpp"
#include "sailcone/astro/orbit.hpp"
#include "sailcone/astro/orbit_precession.hpp"
#include "sailcone/astro/solar_ephemeris.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone::astro {

double mean_sun_right_ascension(double jd) {
  const double L = mean_sun_longitude_deg(jd);
  return (L < 0.0 ? L + 360.0 : L) * constants::rad_per_deg;
}

double raan_from_ltan(double ltan_hours, double jd) {
  const double raan = mean_sun_right_ascension(jd) + (ltan_hours - 12.0) * 15.0 * constants::rad_per_deg;
  return std::fmod(raan + 4.0 * constants::pi, 2.0 * constants::pi);
}

MissionOrbit mission_orbit(const Orbit& o) {
  if (!o.placement) {
    throw input_error(
        "orbit: not placed among the seasons (give orbit.inclination_deg or inclination, "
        "raan_deg or ltan_hours, and epoch)");
  }
  const OrbitPlacement& pl = *o.placement;
  MissionOrbit m;
  m.altitude = o.altitude;
  m.inclination = pl.inclination;
  m.raan_at_epoch = pl.raan ? *pl.raan : raan_from_ltan(*pl.ltan_hours, pl.epoch_jd);
  m.epoch_jd = pl.epoch_jd;
  m.gravitational_parameter = o.gravitational_parameter;
  m.body_radius = o.body_radius;
  m.j2 = constants::earth_j2;
  m.eccentricity = o.eccentricity;
  m.argument_of_perigee_at_epoch = o.argument_of_perigee;
  return m;
}

SeasonGeometry season_geometry(const MissionOrbit& o, double jd, std::string_view key) {
  const SunPosition sun = sun_position(jd, key);
  const double a = o.body_radius + o.altitude;
  const OrbitShape shape{a, o.eccentricity, o.gravitational_parameter, o.body_radius, o.j2};
  SeasonGeometry g;
  g.raan = std::fmod(o.raan_at_epoch + nodal_precession_rate(shape, o.inclination) * (jd - o.epoch_jd) * constants::day,
                     2.0 * constants::pi);
  if (g.raan < 0.0) g.raan += 2.0 * constants::pi;
  g.h_ECI = orbit_normal_ECI(o.inclination, g.raan);
  g.s_ECI = sun.s_ECI;
  g.beta = sun_beta_angle(g.h_ECI, g.s_ECI);
  g.sun_angle_to_orbit_normal = constants::pi / 2 - g.beta;
  // The sun's azimuth in the orbit plane, from the node x = (cos raan, sin raan, 0).
  const Eigen::Vector3d x(std::cos(g.raan), std::sin(g.raan), 0.0);
  const Eigen::Vector3d y = g.h_ECI.cross(x);
  g.sun_azimuth = std::atan2(g.s_ECI.dot(y), g.s_ECI.dot(x));
  g.argument_of_perigee = std::fmod(
      o.argument_of_perigee_at_epoch +
          (o.eccentricity > 0.0 ? apsidal_precession_rate(shape, o.inclination) * (jd - o.epoch_jd) * constants::day
                                : 0.0),
      2.0 * constants::pi);
  if (g.argument_of_perigee < 0.0) g.argument_of_perigee += 2.0 * constants::pi;
  const double two_pi = 2.0 * constants::pi;
  auto wrap = [&](double u) {
    const double w = std::fmod(u, two_pi);
    return w < 0.0 ? w + two_pi : w;
  };
  g.eclipse_entry = g.eclipse_exit = std::nan("");
  if (o.eccentricity == 0.0) {
    g.eclipse_fraction = cylindrical_eclipse_fraction(a, g.beta, o.body_radius);
    if (g.eclipse_fraction > 0.0) {
      // Centred on the anti-sun direction's projection, half the fraction either side.
      const double centre = g.sun_azimuth + constants::pi, half = constants::pi * g.eclipse_fraction;
      g.eclipse_entry = wrap(centre - half);
      g.eclipse_exit = wrap(centre + half);
    }
  } else {
    // The share of the anomalistic period in shadow: uniform in mean anomaly.
    constexpr int samples = 3600;
    int dark = 0;
    bool was = false, first_in = false;
    for (int i = 0; i < samples; ++i) {
      const double m = 2.0 * constants::pi * (i + 0.5) / samples;
      const double big_e = eccentric_anomaly(m, o.eccentricity);
      const double q = std::sqrt(1.0 - o.eccentricity * o.eccentricity);
      const double nu = std::atan2(q * std::sin(big_e), std::cos(big_e) - o.eccentricity);
      const double r = a * (1.0 - o.eccentricity * std::cos(big_e));
      const double u = g.argument_of_perigee + nu;
      const Eigen::Vector3d r_ECI = r * (std::cos(u) * x + std::sin(u) * y);
      const bool in = in_cylindrical_shadow(r_ECI, g.s_ECI, o.body_radius);
      if (in) ++dark;
      // The transitions, to the sample spacing (0.1 deg of mean anomaly).
      if (i > 0 && in != was) (in ? g.eclipse_entry : g.eclipse_exit) = wrap(u);
      was = in;
      if (i == 0) first_in = in;
    }
    g.eclipse_fraction = static_cast<double>(dark) / samples;
    if (dark > 0 && dark < samples && was != first_in) {
      // The last sample and the first straddle a transition at perigee.
      (first_in ? g.eclipse_entry : g.eclipse_exit) = wrap(g.argument_of_perigee);
    }
  }
  return g;
}

}  // namespace sailcone::astro
