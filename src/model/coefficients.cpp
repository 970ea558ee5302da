#include "sailcone/model/coefficients.hpp"

#include <cmath>

#include "sailcone/constants.hpp"

namespace sailcone::model {

MassProperties plate_and_bus_mass_properties(const Sailcraft& craft) {
  const double m_s = craft.sail_mass;
  const double m_b = craft.bus_mass;
  const double r_c = craft.cm_offset;
  const double side_sq = craft.sail_area;  // [m^2] side^2 of the square
  const double d = bus_position_for_cm_offset(r_c, m_s, m_b);
  MassProperties mp{};
  mp.total_mass = m_s + m_b;
  mp.bus_position = d;
  // The bus lies on the normal axis, so it adds nothing about n.
  mp.inertia_normal = m_s * side_sq / 6.0;
  // Plate centroid sits r_c from the c.m., the bus d - r_c on the other side.
  mp.inertia_transverse = m_s * side_sq / 12.0 + m_s * r_c * r_c + m_b * (d - r_c) * (d - r_c);
  return mp;
}

OrbitState circular_orbit(const astro::Orbit& orbit) {
  OrbitState s{};
  s.radius = orbit.body_radius + orbit.altitude;
  s.orbit_rate = std::sqrt(orbit.gravitational_parameter / (s.radius * s.radius * s.radius));
  s.period = 2.0 * constants::pi / s.orbit_rate;
  s.speed = std::sqrt(orbit.gravitational_parameter / s.radius);
  return s;
}

Coefficients coefficients_from_design(const Design& design) {
  const Sailcraft& c = design.sailcraft;
  const MassProperties mp = plate_and_bus_mass_properties(c);
  const OrbitState orb = circular_orbit(design.orbit);
  Coefficients k{};
  k.tau_am = 0.5 * c.cm_offset * design.environment.density * c.drag_coefficient * orb.speed * orb.speed * c.sail_area;
  k.tau_sm = c.cm_offset * (1.0 - c.specular_fraction) * design.environment.solar_pressure * c.sail_area;
  k.inertia_normal = c.inertia_normal.value_or(mp.inertia_normal);
  k.inertia_transverse = c.inertia_transverse.value_or(mp.inertia_transverse);
  k.orbit_rate = orb.orbit_rate;
  return k;
}

}  // namespace sailcone::model
