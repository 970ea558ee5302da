#include "sailcone/output/continuation_output.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"

namespace sailcone::output {

ojson continuation_document(const config::SimulationSpec& spec, const ContinuationOptions& o,
                            const ContinuationResult& r) {
  ojson j = document_header("sailcone.continuation");
  j["case"] = case_json(spec.c);
  j["parameter"] = o.parameter;
  j["from"] = o.from;
  j["to"] = o.to;
  j["start"] = r.start;
  j["stop_reason"] = r.stop_reason;
  j["autonomous"] = r.autonomous;
  j["reference_n_L"] = ojson::array({r.reference_L.x(), r.reference_L.y(), r.reference_L.z()});
  j["method"] = {{"continuation",
                  "pseudo-arclength in the parameter scaled by |to - from|, secant-free: tangent from the "
                  "bordered Jacobian; corrector Newton on the multiple-shooting equations"},
                 {"bifurcations",
                  "fold: dp/ds changes sign; period doubling: a real multiplier through -1; "
                  "Neimark-Sacker (Hopf when autonomous): a complex pair through |mu| = 1; located by "
                  "bisection in arclength to 1/1024 of the step, then by linear interpolation of the test function"},
                 {"marginal_tolerance", o.solver.marginal_tolerance}};
  ojson pts = ojson::array();
  for (const BranchPoint& p : r.points) {
    pts.push_back({{"parameter", p.parameter},
                   {"pointing_error_mean_deg", p.pointing_error_mean * constants::deg_per_rad},
                   {"pointing_error_max_deg", p.pointing_error_max * constants::deg_per_rad},
                   {"pointing_error_peak_to_peak_deg", p.pointing_error_peak_to_peak * constants::deg_per_rad},
                   {"beta_mean", p.beta_mean},
                   {"floquet_multipliers", complex_list_json(p.orbit.multipliers)},
                   {"max_multiplier_modulus", p.orbit.max_multiplier_modulus},
                   {"stable", p.orbit.verdict == equilibria::Verdict::stable},
                   {"verdict", equilibria::verdict_label(p.orbit.verdict)},
                   {"newton_residual", p.orbit.newton_residual}});
  }
  j["points"] = std::move(pts);
  ojson bif = ojson::array();
  for (const Bifurcation& b : r.bifurcations) {
    ojson bj = {{"type", b.type},
                {"parameter", b.parameter},
                {"point", b.point},
                {"floquet_multipliers", complex_list_json(b.multipliers)}};
    if (b.lyapunov_coefficient) {
      bj["lyapunov_coefficient"] = *b.lyapunov_coefficient;
      bj["criticality"] = b.criticality;
    }
    if (b.neimark_sacker_coefficient) {
      bj["neimark_sacker_coefficient"] = *b.neimark_sacker_coefficient;
      bj["criticality"] = b.criticality;
      bj["resonance"] = b.resonance.empty() ? ojson(nullptr) : ojson(b.resonance);
    }
    bif.push_back(std::move(bj));
  }
  j["bifurcations"] = std::move(bif);
  j["units"] = {{"parameter", "the key's own unit"}, {"beta_mean", "rad"}, {"pointing_error_*_deg", "deg"}};
  return j;
}

void write_continuation_csv(std::ostream& out, const ContinuationOptions& o, const ContinuationResult& r) {
  out << fmt::format(
      "{},pointing_error_mean_deg,pointing_error_max_deg,pointing_error_peak_to_peak_deg,beta_mean_rad,"
      "max_multiplier_modulus,verdict\n",
      o.parameter);
  for (const BranchPoint& p : r.points) {
    out << fmt::format("{},{},{},{},{},{},{}\n", p.parameter, p.pointing_error_mean * constants::deg_per_rad,
                       p.pointing_error_max * constants::deg_per_rad,
                       p.pointing_error_peak_to_peak * constants::deg_per_rad, p.beta_mean,
                       p.orbit.max_multiplier_modulus, equilibria::verdict_label(p.orbit.verdict));
  }
}

std::string continuation_text(const ContinuationOptions& o, const ContinuationResult& r) {
  std::string s = fmt::format("continuation of {} in {} from {} to {}: {} points, {}\n", r.start, o.parameter, o.from,
                              o.to, r.points.size(), r.stop_reason);
  if (!r.points.empty()) {
    const BranchPoint& a = r.points.front();
    const BranchPoint& b = r.points.back();
    s += fmt::format("  at {}: mean error {:.4f} deg, max |mu| {:.4g} ({})\n", a.parameter,
                     a.pointing_error_mean * constants::deg_per_rad, a.orbit.max_multiplier_modulus,
                     equilibria::verdict_label(a.orbit.verdict));
    s += fmt::format("  at {}: mean error {:.4f} deg, max |mu| {:.4g} ({})\n", b.parameter,
                     b.pointing_error_mean * constants::deg_per_rad, b.orbit.max_multiplier_modulus,
                     equilibria::verdict_label(b.orbit.verdict));
  }
  for (const Bifurcation& b : r.bifurcations) {
    s += fmt::format("  {} at {} = {:.8g}", b.type, o.parameter, b.parameter);
    if (b.lyapunov_coefficient) {
      s += fmt::format(" ({}: first Lyapunov coefficient {:.4g})", b.criticality, *b.lyapunov_coefficient);
    }
    if (b.neimark_sacker_coefficient) {
      s += fmt::format(" ({}: Neimark-Sacker coefficient d = {:.4g})", b.criticality, *b.neimark_sacker_coefficient);
    }
    s += "\n";
  }
  if (r.bifurcations.empty()) s += "  no bifurcation on the way\n";
  return s;
}

}  // namespace sailcone::output
