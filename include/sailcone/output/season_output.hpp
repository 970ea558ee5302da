// sailcone — the documents of `sailcone season` (api/season_analysis): the JSON document (schema
// sailcone.season, one record per date), a CSV with the same per-date fields, and the terminal
// summary. Angles in deg (keys say so), rates in km/day; a date without a response has nulls
// (JSON) or empty cells (CSV) for the response's fields.
#pragma once

#include <ostream>
#include <string>

#include "sailcone/output/json_output.hpp"
#include "sailcone/season/season_sweep.hpp"

namespace sailcone::output {

[[nodiscard]] ojson season_document(const config::SimulationSpec& spec, const season::SeasonAnalysis& a,
                                    const season::SeasonOptions& options);
void write_season_csv(std::ostream& out, const season::SeasonAnalysis& a);
[[nodiscard]] std::string season_text(const season::SeasonAnalysis& a);

}  // namespace sailcone::output
