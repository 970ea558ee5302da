// sailcone — the environmental moment coefficients against altitude for one design, and the
// altitudes where they cross (Sec. I: aerodynamic, solar and gravity-gradient torques are
// comparable near 700 km for the paper's design). tau_am (Eq. 17) falls with the density,
// tau_sm (Eq. 19) does not depend on altitude, 3 tau_gm (Eq. 24, the form in Eq. 30) falls
// as omega_o^2. The density follows the design's atmosphere model; with an explicit density
// it is held fixed and the profile says so. Crossovers by bisection on the log ratio
// (numerical).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sailcone/model/design.hpp"

namespace sailcone::trade {

struct TorqueSample {
  double altitude;      ///< [m]
  double tau_am;        ///< [N m]
  double tau_sm;        ///< [N m]
  double three_tau_gm;  ///< [N m] 3 |tau_gm|
};

struct Crossover {
  std::string pair;  ///< "aero=solar", "aero=gravity_gradient", "solar=gravity_gradient"
  double altitude;   ///< [m]
};

struct TorqueProfile {
  std::vector<TorqueSample> samples;
  std::vector<Crossover> crossovers;  ///< every crossing inside [lo, hi], by altitude
  bool density_from_model;            ///< false: the explicit density is held at every altitude
};

/// [m] the default altitudes of a profile: the design's atmosphere table from 150 km, else
/// 150-1000 km.
[[nodiscard]] std::pair<double, double> default_profile_range(const model::Design& design);

/// Profile over [lo, hi] [m] on `n` >= 2 samples (the crossovers are refined between them).
[[nodiscard]] TorqueProfile torque_profile(const model::Design& design, double lo, double hi, std::size_t n);

}  // namespace sailcone::trade
