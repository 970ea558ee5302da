#include "sailcone/model/mission_orbit.hpp"

#include <cmath>
#include <string_view>

#include "sailcone/constants.hpp"
#include "sailcone/model/calendar.hpp"
#include "sailcone/model/eclipse.hpp"
#include "sailcone/model/orbit_precession.hpp"
#include "sailcone/model/solar_ephemeris.hpp"

namespace sailcone::model {

double mean_sun_right_ascension(double jd) {
  const double L = std::fmod(280.460 + 0.9856474 * (jd - j2000), 360.0);
  return (L < 0.0 ? L + 360.0 : L) * constants::rad_per_deg;
}

double raan_from_ltan(double ltan_hours, double jd) {
  const double raan = mean_sun_right_ascension(jd) + (ltan_hours - 12.0) * 15.0 * constants::rad_per_deg;
  return std::fmod(raan + 4.0 * constants::pi, 2.0 * constants::pi);
}

SeasonGeometry season_geometry(const MissionOrbit& o, double jd, std::string_view key) {
  const SunPosition sun = sun_position(jd, key);
  const double a = o.body_radius + o.altitude;
  const OrbitShape shape{a, 0.0, o.gravitational_parameter, o.body_radius, o.j2};
  SeasonGeometry g;
  g.raan = std::fmod(o.raan_at_epoch + nodal_precession_rate(shape, o.inclination) * (jd - o.epoch_jd) * constants::day,
                     2.0 * constants::pi);
  if (g.raan < 0.0) g.raan += 2.0 * constants::pi;
  g.h_ECI = orbit_normal_ECI(o.inclination, g.raan);
  g.s_ECI = sun.s_ECI;
  g.beta = sun_beta_angle(g.h_ECI, g.s_ECI);
  g.sun_angle_to_orbit_normal = constants::pi / 2 - g.beta;
  g.eclipse_fraction = cylindrical_eclipse_fraction(a, g.beta, o.body_radius);
  return g;
}

}  // namespace sailcone::model
