// sailcone — the documents of `sailcone continue` (api/continuation): JSON (schema
// sailcone.continuation), a CSV of the branch points, and the terminal summary.
#pragma once

#include <ostream>
#include <string>

#include "sailcone/api/continuation.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

[[nodiscard]] ojson continuation_document(const config::SimulationSpec& spec, const ContinuationOptions& options,
                                          const ContinuationResult& r);
/// One row per branch point: parameter, pointing error mean/max/p-p [deg], mean beta [rad],
/// max |mu|, verdict.
void write_continuation_csv(std::ostream& out, const ContinuationOptions& options, const ContinuationResult& r);
[[nodiscard]] std::string continuation_text(const ContinuationOptions& options, const ContinuationResult& r);

}  // namespace sailcone::output
