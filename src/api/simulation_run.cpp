#include "sailcone/api/simulation_run.hpp"
#include "sailcone/exceptions.hpp"

#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace sailcone {

SimulationResult simulate(const config::SimulationSpec& spec) {
  SimulationResult r;
  r.trajectory = sim::simulate(spec.plant, spec.initial, spec.integration);
  r.metrics_options = spec.metrics;
  // Without a reference (no target, none given) the metrics measure the settling on the end state.
  if (!spec.reference_given) r.metrics_options.reference_L = r.trajectory.samples.back().snapshot.n_L;
  r.metrics = sim::run_metrics(spec.plant, r.trajectory, r.metrics_options);
  return r;
}

sim::CostEstimate check_simulation_cost(const config::SimulationSpec& spec) {
  return sim::check_cost(spec.plant, spec.initial, spec.integration);
}

void MonteCarloOptions::validate(const config::SimulationSpec& spec) const {
  if (!spec.monte_carlo) throw input_error("monte_carlo: the config has no simulation.monte_carlo object");
  if (!spec.reference_given) {
    throw input_error("simulation.metrics.reference: a Monte Carlo run needs a reference (or a control target)");
  }
  if (runs && (*runs < 1 || *runs > 1'000'000)) {
    throw input_error(fmt::format("runs: must be an integer in [1, 1000000], got '{}'", *runs));
  }
  if (threads > 1024) throw input_error(fmt::format("threads: must be an integer in [1, 1024], got '{}'", threads));
}

MonteCarloRun monte_carlo(const config::SimulationSpec& spec, const MonteCarloOptions& options) {
  options.validate(spec);
  MonteCarloRun r{*spec.monte_carlo, {}, {}};
  if (options.runs) r.spec.runs = *options.runs;
  if (options.seed) r.spec.seed = *options.seed;
  r.result = sim::run_monte_carlo(spec.plant, spec.initial_beta, spec.initial_phi, spec.initial_omega_BL_L,
                                  spec.initial_spin_ratio * spec.c.coefficients.orbit_rate, spec.integration,
                                  spec.metrics, r.spec, options.threads, options.progress, options.cancel);
  r.statistics = sim::monte_carlo_statistics(r.result, spec.metrics.tolerances);
  return r;
}

}  // namespace sailcone
