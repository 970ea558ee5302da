// sailcone — the documents of `sailcone linearize` and `sailcone root-locus`
// (api/linear_analysis): the JSON documents (schemas sailcone.linear and
// sailcone.root_locus), the modal table as CSV (modes.csv: the equilibria's eigenvalues and
// the periodic responses' Floquet exponents in one form), the locus as CSV and the terminal
// summaries. Matrices are arrays of rows; complex numbers [re, im]; units as each document's
// `units` object names them (SI, seconds, radians; margins as ratios and degrees).
#pragma once

#include <ostream>
#include <string>

#include "sailcone/api/linear_analysis.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

[[nodiscard]] ojson matrix_json(const Eigen::MatrixXd& m);
[[nodiscard]] ojson linear_document(const config::SimulationSpec& spec, const LinearAnalysis& a);
/// One row per mode: source (equilibrium id or response index), branch, eigenvalue, frequency,
/// damping ratio, times, name, and the multiplier for a response.
void write_modes_csv(std::ostream& out, const LinearAnalysis& a);
[[nodiscard]] std::string linear_text(const LinearAnalysis& a);

[[nodiscard]] ojson root_locus_document(const config::SimulationSpec& spec, const RootLocusAnalysis& a);
/// One row per (gain, eigenvalue).
void write_root_locus_csv(std::ostream& out, const RootLocusAnalysis& a);
[[nodiscard]] std::string root_locus_text(const RootLocusAnalysis& a);

}  // namespace sailcone::output
