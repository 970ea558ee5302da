// sailcone — the documents of `sailcone periodic` (api/periodic_analysis): the JSON document
// (schema sailcone.periodic), a CSV of every response's samples over one period, and the
// terminal summary. Units: periods in s, angles of the statistics in deg (keys say so),
// samples' angles in rad.
#pragma once

#include <ostream>
#include <string>

#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

[[nodiscard]] ojson periodic_document(const config::SimulationSpec& spec, const PeriodicAnalysis& a,
                                      const PeriodicAnalysisOptions& options);
/// One row per sample: response index, t [s], beta, phi [rad], n_L, pointing error [deg].
void write_periodic_csv(std::ostream& out, const PeriodicAnalysis& a);
[[nodiscard]] std::string periodic_text(const PeriodicAnalysis& a);

}  // namespace sailcone::output
