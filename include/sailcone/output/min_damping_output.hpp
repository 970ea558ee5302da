// sailcone — the documents of `sailcone min-damping` (api/min_damping): JSON (schema
// sailcone.min_damping), a CSV with one row per misalignment rotation, and the terminal
// summary.
#pragma once

#include <ostream>
#include <string>

#include "sailcone/api/min_damping.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

/// The status as its JSON token: located, stable_over_range, unstable_at_top, branch_ended.
[[nodiscard]] std::string_view min_damping_status_token(MinDampingStatus s);

[[nodiscard]] ojson min_damping_document(const config::SimulationSpec& spec, const MinDampingResult& r);
/// misalign_rotation_deg, damping_gain_min [N m s/rad] (empty when not located), status, loss,
/// max_multiplier_at_top.
void write_min_damping_csv(std::ostream& out, const MinDampingResult& r);
[[nodiscard]] std::string min_damping_text(const MinDampingResult& r);

}  // namespace sailcone::output
