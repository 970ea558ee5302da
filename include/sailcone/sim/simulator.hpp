// sailcone — integration of the attitude dynamics (sim/attitude_dynamics) with Boost.Odeint,
// sampled on a fixed grid in time (no hand-written integrator). Figs. 5-11 are runs of this.
// Runge-Kutta-Fehlberg 7(8) with error control where the torques are smooth; each step that
// crosses a kink of |n.v|, |n.s| or |n.n_o| (docs/corrections.md §11) is taken again by
// Dormand-Prince 5(4), whose error estimate sees it (internal/hybrid_integration); every sample
// interval is cut at the shadow's ends and a density profile's samples, with the side of the
// shadow held on each piece (model/time_breaks). Where those breaks are not worked out (an
// ellipse through an altitude-tabulated atmosphere) dopri5 steps alone.
#pragma once

#include <vector>

#include "sailcone/sim/attitude_dynamics.hpp"

namespace sailcone::sim {

struct IntegrationOptions {
  double duration_orbits = 10.0;     ///< [orbits]
  double samples_per_orbit = 100.0;  ///< output grid density
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-12;  ///< on the quaternion and on w / omega_o (states are scaled)
  /// A run estimated (estimate_cost) to need more right-hand-side evaluations is refused
  /// before it starts: the body's spin sets the step (about 110 evaluations per radian it
  /// turns at the default tolerances), so a spin of 1e6 omega_o costs ~7e8 per orbit.
  double max_rhs_evaluations = 1e9;
};

/// What a run will cost, extrapolated from a short pilot integration (at most 0.01 orbit or
/// 20 000 evaluations, on its own copy of the dynamics).
struct CostEstimate {
  double rhs_evaluations;  ///< [-] for the whole duration
  double seconds;          ///< [s] wall time at the pilot's rate on this machine
  double body_turn_rate;   ///< [rad/s] |omega_C| at the start, what makes the steps short
};
[[nodiscard]] CostEstimate estimate_cost(const Plant& plant, const State& initial, const IntegrationOptions& options);
/// estimate_cost, throwing std::invalid_argument (naming simulation.max_rhs_evaluations, the
/// estimate and the spin) when it exceeds options.max_rhs_evaluations.
CostEstimate check_cost(const Plant& plant, const State& initial, const IntegrationOptions& options);

struct Sample {
  double t;         ///< [s]
  double t_orbits;  ///< [orbits]
  double beta;      ///< [rad]
  double phi;       ///< [rad]
  State state;
  Snapshot snapshot;
};

struct Trajectory {
  std::vector<Sample> samples;
  long rhs_calls;  ///< right-hand-side evaluations
};

/// Throws std::invalid_argument (naming simulation.max_rhs_evaluations and the estimate) when
/// estimate_cost exceeds options.max_rhs_evaluations, and std::runtime_error when the run
/// itself passes 4x that bound (the estimate was wrong), a non-finite state or a step the
/// integrator cannot make.
[[nodiscard]] Trajectory simulate(const Plant& plant, const State& initial, const IntegrationOptions& options);

}  // namespace sailcone::sim
