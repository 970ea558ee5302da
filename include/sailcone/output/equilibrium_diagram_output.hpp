// sailcone — the documents of `sailcone continue --all-branches` (api/equilibrium_diagram):
// JSON (schema sailcone.equilibrium_branches), a CSV of every branch point, and the terminal
// summary (each branch, each event with its kind and where it was located).
#pragma once

#include <ostream>
#include <string>

#include "sailcone/api/equilibrium_diagram.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

[[nodiscard]] ojson equilibrium_diagram_document(const config::SimulationSpec& spec, const EquilibriumDiagramResult& r);
/// One row per branch point: branch, parameter, n_L (r, v, o), beta, phi, cos beta, id, verdict,
/// max Re(lambda)/omega_o, smallest Hessian eigenvalue [N m], the event there.
void write_equilibrium_diagram_csv(std::ostream& out, const EquilibriumDiagramResult& r);
[[nodiscard]] std::string equilibrium_diagram_text(const EquilibriumDiagramResult& r);

}  // namespace sailcone::output
