#include "sailcone/output/continuation_output.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"

namespace sailcone::output {

namespace {

ojson points_json(const std::vector<BranchPoint>& points) {
  ojson pts = ojson::array();
  for (const BranchPoint& p : points) {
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
  return pts;
}

ojson bifurcations_json(const std::vector<Bifurcation>& bifurcations) {
  ojson bif = ojson::array();
  for (const Bifurcation& b : bifurcations) {
    ojson bj = {{"type", b.type},
                {"parameter", b.parameter},
                {"point", b.point},
                {"floquet_multipliers", complex_list_json(b.multipliers)}};
    if (!b.kink.empty()) bj["kink"] = b.kink;
    if (b.lyapunov_coefficient) {
      bj["lyapunov_coefficient"] = *b.lyapunov_coefficient;
      bj["criticality"] = b.criticality;
    }
    if (b.neimark_sacker_coefficient) {
      bj["neimark_sacker_coefficient"] = *b.neimark_sacker_coefficient;
      bj["criticality"] = b.criticality;
      bj["resonance"] = b.resonance.empty() ? ojson(nullptr) : ojson(b.resonance);
    }
    if (b.period_doubling_coefficient) {
      bj["period_doubling_coefficient"] = *b.period_doubling_coefficient;
      bj["criticality"] = b.criticality;
    }
    bif.push_back(std::move(bj));
  }
  return bif;
}

std::string bifurcation_lines(const std::string& parameter, const std::vector<Bifurcation>& bifurcations,
                              const std::string& indent) {
  std::string s;
  for (const Bifurcation& b : bifurcations) {
    s += fmt::format("{}{} at {} = {:.8g}", indent, b.type, parameter, b.parameter);
    if (!b.kink.empty()) {
      s += fmt::format(" (the branch turns where its response reaches the kink {} = 0; no multiplier at +1)", b.kink);
    }
    if (b.lyapunov_coefficient) {
      s += fmt::format(" ({}: first Lyapunov coefficient {:.4g})", b.criticality, *b.lyapunov_coefficient);
    }
    if (b.neimark_sacker_coefficient) {
      s += fmt::format(" ({}: Neimark-Sacker coefficient d = {:.4g})", b.criticality, *b.neimark_sacker_coefficient);
    }
    if (b.period_doubling_coefficient) {
      s += fmt::format(" ({}: period-doubling coefficient c = {:.4g})", b.criticality, *b.period_doubling_coefficient);
    }
    s += "\n";
  }
  return s;
}

}  // namespace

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
                  "fold: dp/ds changes sign; nonsmooth_fold: dp/ds changes sign where the response reaches a kink "
                  "of the torques (a kink function's least or largest value over the period changes sign in the "
                  "bracket; `kink` names it); branch point: a real multiplier through +1 with dp/ds of one sign; "
                  "period doubling: a real multiplier through -1; "
                  "Neimark-Sacker (Hopf when autonomous): a complex pair through |mu| = 1; located by "
                  "bisection in arclength to 1/1024 of the step, then by linear interpolation of the test function"},
                 {"marginal_tolerance", o.solver.marginal_tolerance}};
  j["points"] = points_json(r.points);
  j["bifurcations"] = bifurcations_json(r.bifurcations);
  if (o.switch_at_period_doubling) {
    // The branches of period 2 T switched onto at the period doublings, each with its own
    // points, multipliers and bifurcations.
    ojson doubled = ojson::array();
    for (const DoubledBranchResult& d : r.doubled_branches) {
      ojson dj = {{"bifurcation", d.bifurcation}, {"subharmonic", 2}};
      if (d.branch) {
        dj["start_parameter"] = d.branch->start_parameter;
        dj["amplitude_guess"] = d.branch->amplitude_guess;
        dj["stop_reason"] = d.branch->branch.stop_reason;
        dj["points"] = points_json(d.branch->branch.points);
        dj["bifurcations"] = bifurcations_json(d.branch->branch.bifurcations);
      } else {
        dj["failure"] = d.failure;
      }
      doubled.push_back(std::move(dj));
    }
    j["doubled_branches"] = std::move(doubled);
  }
  j["units"] = {{"parameter", "the key's own unit"}, {"beta_mean", "rad"}, {"pointing_error_*_deg", "deg"}};
  return j;
}

void write_continuation_csv(std::ostream& out, const ContinuationOptions& o, const ContinuationResult& r) {
  out << fmt::format(
      "{},pointing_error_mean_deg,pointing_error_max_deg,pointing_error_peak_to_peak_deg,beta_mean_rad,"
      "max_multiplier_modulus,verdict{}\n",
      o.parameter, o.switch_at_period_doubling ? ",period_orbits" : "");
  // With the branches of period 2 T, a last column says each row's period (1: T, 2: 2 T).
  const bool doubled = o.switch_at_period_doubling;
  auto rows = [&](const std::vector<BranchPoint>& points, int period) {
    for (const BranchPoint& p : points) {
      out << fmt::format("{},{},{},{},{},{},{}", p.parameter, p.pointing_error_mean * constants::deg_per_rad,
                         p.pointing_error_max * constants::deg_per_rad,
                         p.pointing_error_peak_to_peak * constants::deg_per_rad, p.beta_mean,
                         p.orbit.max_multiplier_modulus, equilibria::verdict_label(p.orbit.verdict));
      out << (doubled ? fmt::format(",{}\n", period) : std::string("\n"));
    }
  };
  rows(r.points, 1);
  for (const DoubledBranchResult& d : r.doubled_branches) {
    if (d.branch) rows(d.branch->branch.points, 2);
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
  s += bifurcation_lines(o.parameter, r.bifurcations, "  ");
  if (r.bifurcations.empty()) s += "  no bifurcation on the way\n";
  for (const DoubledBranchResult& d : r.doubled_branches) {
    const Bifurcation& at = r.bifurcations[d.bifurcation];
    if (!d.branch) {
      s += fmt::format("  no branch of period 2 T from the period doubling at {:.8g}: {}\n", at.parameter, d.failure);
      continue;
    }
    const periodic::Branch& b = d.branch->branch;
    s += fmt::format("  branch of period 2 T from the period doubling at {:.8g}: {} points, {}\n", at.parameter,
                     b.points.size(), b.stop_reason);
    for (std::size_t i = 0; i < b.points.size(); i += std::max<std::size_t>(1, b.points.size() - 1)) {
      const BranchPoint* p = &b.points[i];
      s += fmt::format("    at {}: mean error {:.4f} deg, max |mu| {:.4g} ({})\n", p->parameter,
                       p->pointing_error_mean * constants::deg_per_rad, p->orbit.max_multiplier_modulus,
                       equilibria::verdict_label(p->orbit.verdict));
    }
    s += bifurcation_lines(o.parameter, b.bifurcations, "    ");
  }
  return s;
}

}  // namespace sailcone::output
