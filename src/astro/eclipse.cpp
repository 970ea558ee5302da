#include "sailcone/astro/eclipse.hpp"

#include <algorithm>
#include <cmath>

#include "sailcone/constants.hpp"

namespace sailcone::astro {

bool in_cylindrical_shadow(const Eigen::Vector3d& r_ECI, const Eigen::Vector3d& s_ECI, double R) {
  const double along = r_ECI.dot(s_ECI);
  return along < 0.0 && (r_ECI - along * s_ECI).squaredNorm() < R * R;
}

double cylindrical_eclipse_fraction(double a, double beta_sun, double R) {
  const double c = std::abs(std::cos(beta_sun));
  if (c == 0.0) return 0.0;
  const double x = std::sqrt(a * a - R * R) / (a * c);
  return x >= 1.0 ? 0.0 : std::acos(x) / constants::pi;
}

double sun_beta_angle(const Eigen::Vector3d& h_ECI, const Eigen::Vector3d& s_ECI) {
  return std::asin(std::clamp(h_ECI.dot(s_ECI), -1.0, 1.0));
}

Eigen::Vector3d orbit_normal_ECI(double inclination, double raan) {
  return {std::sin(inclination) * std::sin(raan), -std::sin(inclination) * std::cos(raan), std::cos(inclination)};
}

}  // namespace sailcone::astro
