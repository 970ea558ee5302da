// sailcone — the outputs of `sailcone simulate`: the time series (t in orbits, beta, phi, n_L,
// omega_n, each torque in L) as CSV and as a sailcone.trajectory JSON document, and the
// sailcone.simulation_metrics document. Units in the CSV header and the JSON `units`.
#pragma once

#include <ostream>

#include "sailcone/api/simulation_run.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/output/json_output.hpp"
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
/// The summary line and, as in the JSON, the percentiles (5th, 50th, 95th, max) of the final
/// pointing error, the steady ripple, the peak control torque and each settle orbit.
[[nodiscard]] std::string monte_carlo_text(const MonteCarloRun& run);
/// One row per run: its draws (initial_beta_rad, initial_phi_rad, sun_offset_rad,
/// misalign_rotation_rad, misalign_tilt_rad, spin_setpoint_error) and its metrics
/// (final_error_rad, reached_target, steady_mean_error_rad, steady_ripple_rad,
/// peak_control_torque_N_m, mean_control_torque_N_m, settle_orbit_<tol>deg, empty if never).
void write_monte_carlo_csv(std::ostream& out, const MonteCarloRun& run);

}  // namespace sailcone::output
