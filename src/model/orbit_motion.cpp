#include "sailcone/model/orbit_motion.hpp"

#include <cmath>

#include "sailcone/astro/mission_orbit.hpp"
#include "sailcone/model/torques.hpp"

namespace sailcone::model {

OrbitMotion orbit_motion(const Design& d) {
  OrbitMotion o;
  o.eccentricity = d.orbit.eccentricity;
  o.argument_of_perigee = d.orbit.argument_of_perigee;
  o.shadow = d.environment.shadow;
  o.semi_major_axis = d.orbit.body_radius + d.orbit.altitude;
  o.body_radius = d.orbit.body_radius;
  if (!d.environment.density_explicit) o.atmosphere = d.environment.atmosphere;
  o.reference_density = d.environment.density;
  o.density_profile = density_profile_at(d, std::nullopt);
  return o;
}

std::shared_ptr<const atmosphere::OrbitDensityProfile> density_profile_at(const Design& d, std::optional<double> jd) {
  const Environment& env = d.environment;
  if (!env.atmosphere || env.density_explicit || env.atmosphere->model != atmosphere::AtmosphereModel::nrlmsise00)
    return nullptr;
  const atmosphere::DensityOrbitGeometry g = atmosphere::density_orbit_geometry(d.orbit, jd);
  const std::optional<double> date = d.orbit.placement ? std::optional<double>(g.jd) : std::nullopt;
  const atmosphere::SolarActivitySpec given =
      env.atmosphere->solar_activity ? *env.atmosphere->solar_activity : atmosphere::SolarActivitySpec{};
  return std::make_shared<const atmosphere::OrbitDensityProfile>(
      atmosphere::nrlmsise00_orbit_profile(g, given.at(date, "environment.solar_activity.profile")));
}

double place_sun(OrbitMotion& o, const astro::SeasonGeometry& g) {
  o.sun_azimuth = g.sun_azimuth;
  o.argument_of_perigee = g.argument_of_perigee;
  return g.sun_angle_to_orbit_normal;
}

namespace {
/// ratio^variation. The variation is 1 but while a continuation turns the profile on: pow(x, 1)
/// is x to the bit, and taking it by pow was a tenth of the right-hand side's time on the
/// NRLMSISE-00 cases.
double density_power(double ratio, double variation) {
  return variation == 1.0 ? ratio : std::pow(ratio, variation);
}
}  // namespace

OrbitPoint orbit_point(const OrbitMotion& o, double m, double n) {
  OrbitPoint p{};
  const double e = o.eccentricity;
  if (e == 0.0) {
    // The circle: nothing varies (kept free of the general formulas' round-off).
    p.true_anomaly = m;
    p.latitude_argument = o.argument_of_perigee == 0.0 ? m : o.argument_of_perigee + m;
    p.frame_rate = n;
    p.frame_acceleration = 0.0;
    p.radius_ratio = 1.0;
    p.v_hat_L = v_hat_L;
    p.aero_scale = o.density_profile && o.reference_density > 0.0
                       ? density_power(o.density_profile->at(m) / o.reference_density, o.density_variation)
                       : 1.0;
    p.gravity_scale = 1.0;
    return p;
  }
  const double big_e = astro::eccentric_anomaly(m, e);
  const double q = std::sqrt(1.0 - e * e);
  const double nu = std::atan2(q * std::sin(big_e), std::cos(big_e) - e);
  const double c = std::cos(nu), s = std::sin(nu);
  const double one_ec = 1.0 + e * c;
  p.true_anomaly = nu;
  p.latitude_argument = o.argument_of_perigee + nu;
  p.frame_rate = n * one_ec * one_ec / (q * q * q);
  p.frame_acceleration = -2.0 * n * n * e * s * one_ec * one_ec * one_ec / std::pow(q, 6);
  p.radius_ratio = q * q / one_ec;
  // v = sqrt(mu / p) (e sin nu, 1 + e cos nu); v^2 a / mu = (1 + 2 e cos nu + e^2) / (1 - e^2).
  const double v2 = (1.0 + 2.0 * e * c + e * e) / (q * q);
  p.v_hat_L = Eigen::Vector3d(e * s, one_ec, 0.0).normalized();
  double rho_ratio = 1.0;
  if (o.density_profile && o.reference_density > 0.0) {
    rho_ratio = density_power(o.density_profile->at(m) / o.reference_density, o.density_variation);
  } else if (o.atmosphere && o.reference_density > 0.0) {
    const double r = p.radius_ratio * o.semi_major_axis;
    rho_ratio =
        atmosphere::atmosphere_density(*o.atmosphere, r - o.body_radius, "orbit.eccentricity") / o.reference_density;
  }
  p.aero_scale = rho_ratio * v2;
  p.gravity_scale = 1.0 / (p.radius_ratio * p.radius_ratio * p.radius_ratio);
  return p;
}

Eigen::Vector3d sun_A(const OrbitMotion& o, double d) {
  if (o.sun_azimuth == 0.0) return {std::sin(d), 0.0, std::cos(d)};
  return {std::sin(d) * std::cos(o.sun_azimuth), std::sin(d) * std::sin(o.sun_azimuth), std::cos(d)};
}

Eigen::Vector3d sun_L(const Eigen::Vector3d& s, double theta) {
  // R_LA: L's axes r = (cos theta, sin theta, 0), o x r = (-sin theta, cos theta, 0), o.
  const double c = std::cos(theta), sn = std::sin(theta);
  if (s.y() == 0.0) return {c * s.x(), -sn * s.x(), s.z()};
  return {c * s.x() + sn * s.y(), -sn * s.x() + c * s.y(), s.z()};
}

bool in_shadow(const OrbitMotion& o, const OrbitPoint& p, const Eigen::Vector3d& s_L) {
  if (!o.shadow || s_L.x() >= 0.0) return false;
  const double r = p.radius_ratio * o.semi_major_axis;
  const double across = std::sqrt(std::max(0.0, 1.0 - s_L.x() * s_L.x()));
  return r * across < o.body_radius;
}

}  // namespace sailcone::model
