// sailcone — the documents of `sailcone continue` on a quasi-periodic config
// (api/torus_continuation: the invariant torus followed in a config key): the JSON document
// (schema sailcone.torus_continuation, written to continuation.json), the CSV (one row per
// torus) and the terminal summary. No equations of the paper here; the method is Fig. 10's
// torus (periodic/invariant_torus). Units: statistics in deg (keys say so), exponents per orbit.
#pragma once

#include <ostream>
#include <string>

#include "sailcone/api/torus_continuation.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

[[nodiscard]] ojson torus_continuation_document(const config::SimulationSpec& spec, const TorusContinuationOptions& o,
                                                const TorusContinuationResult& r);
/// parameter, pointing_error_mean_deg, _max_deg, _peak_to_peak_deg, rotation_number_turns_per_orbit,
/// largest_normal_exponent_per_orbit, largest_normal_multiplier_modulus, stable, nodes.
void write_torus_continuation_csv(std::ostream& out, const TorusContinuationResult& r);
[[nodiscard]] std::string torus_continuation_text(const TorusContinuationOptions& o, const TorusContinuationResult& r);

}  // namespace sailcone::output
