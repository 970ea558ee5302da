#include "sailcone/atmosphere/orbit_density.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/mission_orbit.hpp"
#include "sailcone/astro/orbit.hpp"
#include "sailcone/astro/sidereal_time.hpp"
#include "sailcone/astro/solar_ephemeris.hpp"
#include "sailcone/atmosphere/nrlmsise00.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::atmosphere {

namespace {

constexpr double two_pi = 2.0 * constants::pi;

double wrap_two_pi(double x) {
  x = std::fmod(x, two_pi);
  return x < 0.0 ? x + two_pi : x;
}

int day_of_year(double jd) {
  const std::string date = astro::iso8601_utc(jd);
  const int year = std::stoi(date.substr(0, 4));
  return static_cast<int>(std::floor(jd + 0.5) - std::floor(astro::julian_date(year, 1, 1) + 0.5)) + 1;
}

}  // namespace

DensityOrbitGeometry density_orbit_geometry(const astro::Orbit& o, std::optional<double> jd) {
  DensityOrbitGeometry g{};
  g.semi_major_axis = o.body_radius + o.altitude;
  g.eccentricity = o.eccentricity;
  g.argument_of_perigee = o.argument_of_perigee;
  g.gravitational_parameter = o.gravitational_parameter;
  g.body_radius = o.body_radius;
  if (o.placement) {
    const astro::MissionOrbit mo = astro::mission_orbit(o);
    const double at = jd.value_or(mo.epoch_jd);
    const astro::SeasonGeometry s = astro::season_geometry(mo, at, "orbit.epoch");
    g.inclination = mo.inclination;
    g.raan = s.raan;
    g.argument_of_perigee = s.argument_of_perigee;
    g.jd = at;
    g.paper_geometry = false;
  } else {
    // The paper's sun on the orbit normal: a polar orbit whose node is 90 deg east of the sun
    // (local time 18 h at the ascending node), at the March equinox.
    g.inclination = constants::pi / 2.0;
    g.jd = paper_geometry_jd;
    g.raan = wrap_two_pi(astro::sun_position(g.jd).right_ascension + constants::pi / 2.0);
    g.paper_geometry = true;
  }
  return g;
}

double OrbitDensityProfile::at(double m) const {
  const auto n = log_density.size();
  const double x = wrap_two_pi(m) / two_pi * static_cast<double>(n);
  const auto i = std::min(static_cast<std::size_t>(x), n - 1);
  const double w = x - static_cast<double>(i);
  const double a = log_density[i], b = log_density[(i + 1) % n];
  return std::exp(a + w * (b - a));
}

OrbitDensityProfile nrlmsise00_orbit_profile(const DensityOrbitGeometry& g, const SolarActivity& act,
                                             std::size_t samples) {
  OrbitDensityProfile p;
  p.activity = act;
  p.log_density.resize(samples);
  const double n = std::sqrt(g.gravitational_parameter / (g.semi_major_axis * g.semi_major_axis * g.semi_major_axis));
  const double sun_ra = astro::sun_position(g.jd).right_ascension;
  const int doy = day_of_year(g.jd);
  const double ci = std::cos(g.inclination), si = std::sin(g.inclination);
  const double co = std::cos(g.raan), so = std::sin(g.raan);
  const double q = std::sqrt(1.0 - g.eccentricity * g.eccentricity);
  Nrlmsise00Input in{doy, 0.0, 0.0, 0.0, 0.0, 0.0, act.f107a, act.f107, act.ap, std::nullopt};
  double sum = 0.0;
  p.min = INFINITY;
  p.max = 0.0;
  for (std::size_t k = 0; k < samples; ++k) {
    const double m = two_pi * static_cast<double>(k) / static_cast<double>(samples);
    const double big_e = astro::eccentric_anomaly(m, g.eccentricity);
    const double nu = g.eccentricity == 0.0 ? m : std::atan2(q * std::sin(big_e), std::cos(big_e) - g.eccentricity);
    const double r = g.semi_major_axis * (1.0 - g.eccentricity * std::cos(big_e));
    const double u = g.argument_of_perigee + nu;
    const double cu = std::cos(u), su = std::sin(u);
    const double x = co * cu - so * su * ci, y = so * cu + co * su * ci, z = su * si;
    const double jd = g.jd + m / n / 86400.0;
    const double ra = std::atan2(y, x);
    in.altitude = r - g.body_radius;
    in.latitude = std::asin(std::clamp(z, -1.0, 1.0));
    double lon = wrap_two_pi(ra - astro::greenwich_mean_sidereal_angle(jd));
    if (lon > constants::pi) lon -= two_pi;
    in.longitude = lon;
    in.local_solar_time = std::fmod(12.0 + wrap_two_pi(ra - sun_ra) * 12.0 / constants::pi, 24.0);
    in.ut_seconds = (jd + 0.5 - std::floor(jd + 0.5)) * 86400.0;
    const double rho = nrlmsise00(in).drag_density;
    p.log_density[k] = std::log(rho);
    sum += rho;
    p.min = std::min(p.min, rho);
    p.max = std::max(p.max, rho);
  }
  p.mean = sum / static_cast<double>(samples);
  return p;
}

}  // namespace sailcone::atmosphere
