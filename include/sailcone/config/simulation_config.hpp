// sailcone — the JSON config of `sailcone simulate` (docs/reference/config.md, "Simulation config"): the case
// (the same keys as every config) plus a `simulation` object: initial attitude and rates,
// controls (Eqs. 65, 66, 70), imperfections (spin setpoint error, control misalignment and sun
// offset in degrees under *_deg keys), optional inertia tensor, duration, tolerances and the
// metrics' reference. Every key is validated where it enters, with its key path.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/sim/metrics.hpp"
#include "sailcone/sim/monte_carlo.hpp"
#include "sailcone/sim/simulator.hpp"

namespace sailcone::config {

struct SimulationSpec {
  Case c;
  sim::Plant plant;
  sim::State initial;
  double initial_beta;        ///< [rad]
  double initial_phi;         ///< [rad]
  double initial_spin_ratio;  ///< [-]
  sim::IntegrationOptions integration;
  sim::MetricsOptions metrics;
  bool reference_given;                            ///< false: the metrics' reference is the final attitude
  Eigen::Vector3d initial_omega_BL_L;              ///< [rad/s]
  std::optional<sim::MonteCarloSpec> monte_carlo;  ///< `simulation.monte_carlo`, when given
};

[[nodiscard]] SimulationSpec parse_simulation(const nlohmann::json& j, const std::string& origin);
[[nodiscard]] SimulationSpec load_simulation_file(const std::string& path);

}  // namespace sailcone::config
