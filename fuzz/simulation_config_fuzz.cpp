// libFuzzer target: the simulation config (config/simulation_config) and what a valid one
// runs into. Any input must end in a SimulationSpec or a std::invalid_argument; a valid one
// is simulated for a short time (and, with a monte_carlo section, two Monte Carlo runs), and
// its documents are made as `simulate` writes them. Allowed ends: a refusal
// (std::invalid_argument, exit 2) or an analysis failure with a message (std::runtime_error,
// exit 1: a non-finite state, a step the integrator cannot make, a non-finite number about to
// be written). Findings: any other exception, a crash, a sanitizer report, a Monte Carlo draw
// outside its key's range, or a document with a NaN (document_text refuses those, so a
// finding here means a path that skips it).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sailcone/api/simulation_run.hpp"
#include "sailcone/config/json_reader.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/simulation_output.hpp"

namespace {

void check_draws(const sailcone::sim::MonteCarloResult& r) {
  constexpr double pi = sailcone::constants::pi;
  for (const auto& run : r.runs) {
    const auto& m = run.imperfections;
    // The key ranges of simulation.imperfections (README: Simulation config).
    if (!(m.spin_setpoint_error >= -1.0 && m.spin_setpoint_error <= 10.0)) std::abort();
    if (!(std::abs(m.misalign_rotation) <= pi + 1e-12)) std::abort();
    if (!(std::abs(m.misalign_tilt) <= 0.5 * pi + 1e-12)) std::abort();
    if (!(m.sun_offset >= 0.0 && m.sun_offset <= pi + 1e-12)) std::abort();
    if (!(run.initial_beta >= 0.0 && run.initial_beta <= pi + 1e-12)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sailcone;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  config::SimulationSpec spec;
  try {
    spec = config::parse_simulation(config::parse_json_text(text, "file", "fuzz"), "fuzz");
  } catch (const std::invalid_argument&) {
    return 0;
  }
  // Keep an execution short: a few hundredths of an orbit, a tight cost bound.
  spec.integration.duration_orbits = std::min(spec.integration.duration_orbits, 0.05);
  spec.integration.samples_per_orbit = std::min(spec.integration.samples_per_orbit, 400.0);
  spec.integration.max_rhs_evaluations = std::min(spec.integration.max_rhs_evaluations, 2e5);
  spec.metrics.last_orbits = std::min(spec.metrics.last_orbits, 0.02);
  try {
    const SimulationResult r = simulate(spec);
    config::SimulationSpec used = spec;
    used.metrics = r.metrics_options;
    (void)output::document_text(output::metrics_document(used, r.metrics), "metrics.json");
    std::ostringstream js;
    output::write_trajectory_json(js, used, r.trajectory);
    (void)nlohmann::json::parse(js.str());  // throws (a finding) if it is not JSON
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {
  }
  if (spec.monte_carlo && spec.reference_given) {
    try {
      MonteCarloOptions o;
      o.runs = 2;
      o.threads = 1;
      const MonteCarloRun mc = monte_carlo(spec, o);
      check_draws(mc.result);
      (void)output::document_text(output::monte_carlo_document(spec, mc), "monte_carlo.json");
    } catch (const std::invalid_argument&) {
    } catch (const std::runtime_error&) {
    }
  }
  return 0;
}
