#include "sailcone/model/design.hpp"

namespace sailcone::model {

double bus_position_for_cm_offset(double cm_offset, double sail_mass, double bus_mass) {
  return (sail_mass + bus_mass) * cm_offset / bus_mass;
}

}  // namespace sailcone::model
