#include "sailcone/model/derived.hpp"

#include "sailcone/constants.hpp"

namespace sailcone::model {

DerivedQuantities derive_quantities(const std::optional<Design>& design, const Coefficients& k) {
  DerivedQuantities d{};
  if (design) {
    d.orbit = circular_orbit(design->orbit);
    d.mass = plate_and_bus_mass_properties(design->sailcraft);
  }
  d.orbit_rate = k.orbit_rate;
  d.orbit_period = 2.0 * constants::pi / k.orbit_rate;
  d.inertia_normal = k.inertia_normal;
  d.inertia_transverse = k.inertia_transverse;
  d.tau_am = k.tau_am;
  d.tau_sm = k.tau_sm;
  d.tau_gm = k.tau_gm();
  d.torque_scale = k.torque_scale();
  d.tau_am_ratio = k.tau_am / d.torque_scale;
  d.tau_sm_ratio = k.tau_sm / d.torque_scale;
  d.tau_gm_ratio = d.tau_gm / d.torque_scale;
  d.inertia_ratio = k.inertia_transverse / k.inertia_normal;
  return d;
}

}  // namespace sailcone::model
