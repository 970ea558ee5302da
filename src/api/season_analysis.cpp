#include "sailcone/api/season_analysis.hpp"

#include <nlohmann/json.hpp>

#include "sailcone/exceptions.hpp"

#include "sailcone/config/uncertainty_config.hpp"

#include <algorithm>

#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/api/quasi_periodic_response.hpp"
#include "sailcone/constants.hpp"

namespace sailcone {

SeasonAnalysis season_sweep(const config::SimulationSpec& spec, const SeasonOptions& options) {
  // The first date's response: a full periodic analysis there.
  const season::StartFinder start = [&options](const config::SimulationSpec& first) {
    season::SeasonStart s;
    s.quasi_periodic_reason = quasi_periodic_reason(first.plant);
    if (!s.quasi_periodic_reason.empty()) {
      // The first date's torus, as `periodic` finds it: from the config's long simulation.
      s.quasi_periodic = true;
      s.period = 2.0 * constants::pi / first.plant.coefficients.orbit_rate;
      QuasiPeriodicOptions qo;
      qo.torus_options = options.torus;
      const QuasiPeriodicResponse q = quasi_periodic_response(first, qo);
      s.reference_L = q.reference_L;
      s.reference_source = q.reference_source;
      s.torus = q.torus;
      s.start = q.torus && q.torus->termination == periodic::TorusTermination::converged
                    ? "the invariant torus the config's simulation settles on at the first date"
                    : "none: no invariant torus at the first date (" +
                          (q.torus ? q.torus->message : std::string("not computed")) + ")";
      return s;
    }
    PeriodicAnalysisOptions po;
    po.solver = options.solver;
    const PeriodicAnalysis a0 = periodic_responses(first, po);
    s.period = a0.period;
    if (a0.responses.empty() || !settled_response(a0)) {
      s.start = "none: no periodic response at the first date";
      s.reference_L = first.metrics.reference_L;
      s.reference_source = "simulation.metrics.reference (or the control target)";
      return s;
    }
    const auto [index, by] = *settled_response(a0);
    const PeriodicResponse* pick = &a0.responses[index];
    s.start = by == SettledBy::simulation ? "the response the config's simulation settles on at the first date"
              : by == SettledBy::first_stable
                  ? "the first stable response at the first date (the simulation settles on none)"
                  : "the first response at the first date (none is stable)";
    s.nodes = pick->orbit.nodes;
    s.reference_L = pick->reference_L;
    s.reference_source = pick->reference_source;
    return s;
  };
  return season::season_sweep(spec, options, start);
}

void set_season_uncertainty(const config::SimulationSpec& spec, const nlohmann::json& box, double pointing_tolerance,
                            SeasonOptions& options) {
  if (spec.plant.controls.potential_gain <= 0.0) {
    throw input_error(
        "uncertainty: the robust gain is the control target's; the config has no "
        "simulation.controls potential control (potential_gain > 0 and a target)");
  }
  (void)config::parse_uncertainty_box(box, spec.c, spec.plant.controls.spin_setpoint, config::NominalCheck::skipped);
  options.uncertainty = config::uncertainty_box_at(box);
  options.pointing_tolerance = pointing_tolerance;
}

}  // namespace sailcone
