// sailcone — the documents of a two-parameter continuation (`continue --parameter2 K2 --follow
// hopf|fold|neimark_sacker|period_doubling`, api/bifurcation_curve): JSON (schema sailcone.bifurcation_curve), a CSV of
// the curve's points, and the terminal summary.
#pragma once

#include <ostream>
#include <string>

#include "sailcone/api/bifurcation_curve.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

[[nodiscard]] ojson bifurcation_curve_document(const config::SimulationSpec& spec, const BifurcationCurveResult& r);
/// One row per point: p1, p2 (in their units), frequency [rad/s], l1 (or the fold coefficient),
/// n_L (r, v, o); of a Neimark-Sacker curve p1, p2, theta [rad], |mu|, d, n_L at node 0; of a
/// period-doubling curve p1, p2, mu, c, n_L at node 0.
void write_bifurcation_curve_csv(std::ostream& out, const BifurcationCurveResult& r);
[[nodiscard]] std::string bifurcation_curve_text(const BifurcationCurveResult& r);

}  // namespace sailcone::output
