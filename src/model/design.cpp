#include "sailcone/model/design.hpp"

namespace sailcone::model {

double bus_position_for_cm_offset(double cm_offset, double sail_mass, double bus_mass) {
  return (sail_mass + bus_mass) * cm_offset / bus_mass;
}

double cm_offset_for_bus_position(double bus_position, double sail_mass, double bus_mass) {
  return bus_position * bus_mass / (sail_mass + bus_mass);
}

void resolve_density(Environment& env, double altitude, std::string_view key) {
  if (env.atmosphere && !env.density_explicit) env.density = atmosphere_density(*env.atmosphere, altitude, key);
}

}  // namespace sailcone::model
