// sailcone façade — the attitude simulation (Eq. 1 with the torques of Eqs. 17, 19, 21 and
// the controls of Eqs. 65, 66, 70) and its metrics; Monte Carlo over seeded draws.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/sim/metrics.hpp"
#include "sailcone/sim/monte_carlo.hpp"
#include "sailcone/sim/simulator.hpp"

namespace sailcone {

struct SimulationResult {
  sim::Trajectory trajectory;
  sim::RunMetrics metrics;
  sim::MetricsOptions metrics_options;  ///< as used: the reference is the end state when none was given
};

/// One run of a simulation config (config::SimulationSpec).
[[nodiscard]] SimulationResult simulate(const config::SimulationSpec& spec);

/// The cost of simulate(spec), from a pilot of at most 0.01 orbit; throws
/// std::invalid_argument, as simulate would, when it exceeds
/// simulation.max_rhs_evaluations. Lets a caller refuse before it writes anything.
sim::CostEstimate check_simulation_cost(const config::SimulationSpec& spec);

/// Overrides of the config's Monte Carlo settings.
struct MonteCarloOptions {
  std::optional<std::size_t> runs;  ///< 1 to 1e6
  std::optional<std::uint64_t> seed;
  unsigned threads = 0;                                    ///< 0: every core
  std::function<void(std::size_t, std::size_t)> progress;  ///< (done, total), optional
  /// Asked on the calling thread between its runs; true stops the study, which then throws
  /// sim::monte_carlo_cancelled (no partial result). Optional.
  std::function<bool()> cancel;
  /// Throws std::invalid_argument naming the field; `spec` must have a Monte Carlo
  /// section and a metrics reference.
  void validate(const config::SimulationSpec& spec) const;
};

struct MonteCarloRun {
  sim::MonteCarloSpec spec;  ///< as run (with the overrides)
  sim::MonteCarloResult result;
  sim::MonteCarloStatistics statistics;  ///< every metric's distribution over the runs
};

[[nodiscard]] MonteCarloRun monte_carlo(const config::SimulationSpec& spec, const MonteCarloOptions& options = {});

}  // namespace sailcone
