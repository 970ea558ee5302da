#include "sailcone/astro/orbit_precession.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone::astro {

double nodal_precession_rate(const OrbitShape& o, double inclination) {
  const double a = o.semi_major_axis;
  const double n = std::sqrt(o.gravitational_parameter / (a * a * a));
  const double p = a * (1.0 - o.eccentricity * o.eccentricity);
  return -1.5 * n * o.j2 * (o.body_radius / p) * (o.body_radius / p) * std::cos(inclination);
}

double apsidal_precession_rate(const OrbitShape& o, double inclination) {
  const double a = o.semi_major_axis;
  const double n = std::sqrt(o.gravitational_parameter / (a * a * a));
  const double p = a * (1.0 - o.eccentricity * o.eccentricity);
  const double c = std::cos(inclination);
  return 0.75 * n * o.j2 * (o.body_radius / p) * (o.body_radius / p) * (5.0 * c * c - 1.0);
}

double sun_synchronous_node_rate() {
  return 2.0 * constants::pi / constants::tropical_year;
}

double sun_synchronous_inclination(const OrbitShape& o) {
  // The rate at cos i = -1 is the largest a retrograde orbit reaches; beyond it, none.
  const double at_polar_limit = nodal_precession_rate(o, constants::pi);
  const double c = -sun_synchronous_node_rate() / at_polar_limit;  // cos i, since rate is linear in cos i
  if (!(c >= -1.0 && c <= 1.0)) {
    // |cos i| grows as a^3.5: the highest sun-synchronous semi-major axis, from a reference
    // orbit (the one given can be so high that cos i is not finite).
    OrbitShape ref = o;
    ref.semi_major_axis = 2.0 * o.body_radius;
    const double c_ref = -sun_synchronous_node_rate() / nodal_precession_rate(ref, constants::pi);
    const double a_max = ref.semi_major_axis * std::pow(1.0 / std::abs(c_ref), 1.0 / 3.5);
    throw input_error(fmt::format(
        "inclination: \"sun_synchronous\" needs an orbit below {:.1f} km (e = {:g}; J2 turns the node too slowly "
        "above it), got {:.6g} km",
        std::floor((a_max - o.body_radius) / 100.0) / 10.0, o.eccentricity, (o.semi_major_axis - o.body_radius) / 1e3));
  }
  return std::acos(c);
}

}  // namespace sailcone::astro
