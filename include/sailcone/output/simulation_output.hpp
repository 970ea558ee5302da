// sailcone — the outputs of `sailcone simulate`: the time series (t in orbits, beta, phi, n_L,
// omega_n, each torque in L) as CSV and as a sailcone.trajectory JSON document, and the
// sailcone.simulation_metrics document. Units in the CSV header and the JSON `units`.
#pragma once

#include <ostream>

#include "sailcone/api/simulation_run.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/sim/metrics.hpp"
#include "sailcone/sim/monte_carlo.hpp"

namespace sailcone::output {

void write_trajectory_csv(std::ostream& out, const sim::Trajectory& tr);
void write_trajectory_json(std::ostream& out, const config::SimulationSpec& spec, const sim::Trajectory& tr);
[[nodiscard]] ojson metrics_document(const config::SimulationSpec& spec, const sim::RunMetrics& m);
[[nodiscard]] std::string metrics_text(const sim::RunMetrics& m);
/// `sailcone.monte_carlo`: the distribution of every metric and the share that reached the target.
[[nodiscard]] ojson monte_carlo_document(const config::SimulationSpec& spec, const MonteCarloRun& run);
[[nodiscard]] std::string monte_carlo_text(const sim::MonteCarloResult& r, const sim::MonteCarloSpec& mc);

}  // namespace sailcone::output
