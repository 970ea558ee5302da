// sailcone — integration of the attitude dynamics (sim/attitude_dynamics) with Boost.Odeint:
// an adaptive, error-controlled Dormand-Prince 5(4) stepper with dense output, sampled on a
// fixed grid in time (no hand-written integrator). Figs. 5-11 are runs of this.
#pragma once

#include <vector>

#include "sailcone/sim/attitude_dynamics.hpp"

namespace sailcone::sim {

struct IntegrationOptions {
  double duration_orbits = 10.0;     ///< [orbits]
  double samples_per_orbit = 100.0;  ///< output grid density
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-12; ///< on the quaternion and on w / omega_o (states are scaled)
};

struct Sample {
  double t;           ///< [s]
  double t_orbits;    ///< [orbits]
  double beta;        ///< [rad]
  double phi;         ///< [rad]
  State state;
  Snapshot snapshot;
};

struct Trajectory {
  std::vector<Sample> samples;
  long rhs_calls;     ///< right-hand-side evaluations
};

[[nodiscard]] Trajectory simulate(const Plant& plant, const State& initial, const IntegrationOptions& options);

}  // namespace sailcone::sim
