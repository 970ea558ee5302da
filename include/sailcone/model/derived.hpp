// sailcone — every derived quantity of a case, with units (the `params` command).
// Orbit (omega_o, period, speed), mass properties (Sec. II.B) and the moment coefficients
// of Eqs. (17), (19), (24), with their ratios to omega_o^2 I_n (Sec. I's torque comparison).
#pragma once

#include <optional>

#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/design.hpp"

namespace sailcone::model {

struct DerivedQuantities {
  std::optional<OrbitState> orbit;     ///< only from the physical form
  std::optional<MassProperties> mass;  ///< only from the physical form
  double orbit_rate;                   ///< [rad/s]
  double orbit_period;                 ///< [s]
  double inertia_normal;               ///< [kg m^2]
  double inertia_transverse;           ///< [kg m^2]
  double tau_am;                       ///< [N m]
  double tau_sm;                       ///< [N m]
  double tau_gm;                       ///< [N m]
  double torque_scale;                 ///< [N m] omega_o^2 I_n
  double tau_am_ratio;                 ///< [-] tau_am / (omega_o^2 I_n)
  double tau_sm_ratio;                 ///< [-] tau_sm / (omega_o^2 I_n)
  double tau_gm_ratio;                 ///< [-] tau_gm / (omega_o^2 I_n)
  double inertia_ratio;                ///< [-] I_T / I_n
};

[[nodiscard]] DerivedQuantities derive_quantities(const std::optional<Design>& design, const Coefficients& k);

}  // namespace sailcone::model
