#include "sailcone/output/equilibrium_diagram_output.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/model/cone_clock.hpp"

namespace sailcone::output {

namespace {

ojson vector_json(const Eigen::Vector3d& v) {
  return ojson::array({v.x(), v.y(), v.z()});
}

std::string event_label(const numeric::BranchEvent& e) {
  return e.kink.empty() ? e.type : fmt::format("{} ({} = 0)", e.type, e.kink);
}

}  // namespace

ojson equilibrium_diagram_document(const config::SimulationSpec& spec, const EquilibriumDiagramResult& r) {
  ojson j = document_header("sailcone.equilibrium_branches");
  j["case"] = case_json(spec.c);
  j["parameter"] = r.parameter;
  j["from"] = r.from;
  j["to"] = r.to;
  j["starts"] = r.starts;
  j["stop_reason"] = r.diagram.stop_reason;
  j["method"] = {
      {"continuation",
       "pseudo-arclength on the critical points of U (V_2 of Eq. 34 plus the control potential) on the sphere, one "
       "smooth piece per sign of each kinked term; arclength in radians of n and fractions of |to - from|"},
      {"events",
       "fold: dp/ds changes sign; branch_point: the bordered determinant changes sign (on a branch lying on a kink: "
       "both one-sided Jacobians singular, null vector along the kink); hopf: the bialternate product of the damped "
       "eigenvalues changes sign at a complex pair; border_collision: one one-sided Jacobian singular on a branch "
       "lying on a kink, null vector across it (a branch leaves the kink into that side); border_crossing / "
       "nonsmooth_fold: a branch passes a kink and goes on / turns back; located by Illinois bisection in arclength"},
      {"stability", "damped eigenvalues (Eq. 66, k_d of the config or 3e-3 N m s/rad) over every one-sided branch"}};
  ojson branches = ojson::array();
  for (std::size_t b = 0; b < r.diagram.branches.size(); ++b) {
    const numeric::EquilibriumBranch& br = r.diagram.branches[b];
    ojson pts = ojson::array();
    for (std::size_t i = 0; i < br.points.size(); ++i) {
      const numeric::EquilibriumBranchPoint& p = br.points[i];
      const auto [beta, phi] = model::cone_and_clock(p.n_L);
      ojson pj = {{"parameter", p.parameter},
                  {"n_L", vector_json(p.n_L)},
                  {"beta", beta},
                  {"phi", phi},
                  {"id", r.ids[b][i]},
                  {"stable", p.verdict == equilibria::Verdict::stable},
                  {"verdict", equilibria::verdict_label(p.verdict)},
                  {"max_real_part", p.max_real_part},
                  {"min_hessian_N_m", p.min_hessian}};
      if (p.event) pj["event"] = *p.event;
      pts.push_back(std::move(pj));
    }
    ojson bj = {{"index", b}, {"label", r.labels[b]}, {"sliding_on", br.sliding}};
    bj["from_event"] = br.from_event ? ojson(*br.from_event) : ojson(nullptr);
    bj["stop_reason"] = br.stop_reason;
    bj["points"] = std::move(pts);
    branches.push_back(std::move(bj));
  }
  j["branches"] = std::move(branches);
  ojson events = ojson::array();
  for (std::size_t i = 0; i < r.diagram.events.size(); ++i) {
    const numeric::BranchEvent& e = r.diagram.events[i];
    const auto [beta, phi] = model::cone_and_clock(e.n_L);
    ojson ej = {{"index", i},
                {"type", e.type},
                {"kink", e.kink},
                {"parameter", e.parameter},
                {"n_L", vector_json(e.n_L)},
                {"beta", beta},
                {"phi", phi},
                {"id", equilibrium_id_of(e.n_L)},
                {"branch", e.branch},
                {"branches", e.branches}};
    if (!e.eigenvalues.empty()) {
      ojson ev = ojson::array();
      for (const auto& x : e.eigenvalues) ev.push_back(ojson::array({x.real(), x.imag()}));
      ej["eigenvalues"] = std::move(ev);
    }
    events.push_back(std::move(ej));
  }
  j["events"] = std::move(events);
  j["units"] = {{"parameter", "the key's own unit"},
                {"beta", "rad"},
                {"phi", "rad"},
                {"max_real_part", "Re(lambda) / omega_o"},
                {"min_hessian_N_m", "N m"},
                {"eigenvalues", "lambda / omega_o"}};
  return j;
}

void write_equilibrium_diagram_csv(std::ostream& out, const EquilibriumDiagramResult& r) {
  out << fmt::format(
      "branch,{},n_L_r,n_L_v,n_L_o,beta_rad,phi_rad,cos_beta,id,verdict,max_real_part,min_hessian_N_m,event\n",
      r.parameter);
  for (std::size_t b = 0; b < r.diagram.branches.size(); ++b) {
    const auto& br = r.diagram.branches[b];
    for (std::size_t i = 0; i < br.points.size(); ++i) {
      const numeric::EquilibriumBranchPoint& p = br.points[i];
      const auto [beta, phi] = model::cone_and_clock(p.n_L);
      out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", b, p.parameter, p.n_L.x(), p.n_L.y(), p.n_L.z(),
                         beta, phi, p.n_L.z(), r.ids[b][i], equilibria::verdict_label(p.verdict), p.max_real_part,
                         p.min_hessian, p.event ? r.diagram.events[*p.event].type : std::string());
    }
  }
}

std::string equilibrium_diagram_text(const EquilibriumDiagramResult& r) {
  std::string s = fmt::format("every branch of equilibria in {} from {} to {}, from {}: {} branches, {} events; {}\n",
                              r.parameter, r.from, r.to, fmt::join(r.starts, ", "), r.diagram.branches.size(),
                              r.diagram.events.size(), r.diagram.stop_reason);
  for (std::size_t b = 0; b < r.diagram.branches.size(); ++b) {
    const auto& br = r.diagram.branches[b];
    std::size_t stable = 0;
    for (const auto& p : br.points) stable += p.verdict == equilibria::Verdict::stable ? 1 : 0;
    s += fmt::format("  branch {}: {}{}, {} points ({} stable), {}\n", b, r.labels[b],
                     br.sliding.empty() ? "" : fmt::format(" (on the kink {} = 0)", fmt::join(br.sliding, ", ")),
                     br.points.size(), stable, br.stop_reason);
  }
  for (std::size_t i = 0; i < r.diagram.events.size(); ++i) {
    const numeric::BranchEvent& e = r.diagram.events[i];
    s += fmt::format("  event {}: {} at {} = {:.10g}, {} (branches {})\n", i, event_label(e), r.parameter, e.parameter,
                     equilibrium_id_of(e.n_L), fmt::join(e.branches, ", "));
  }
  return s;
}

}  // namespace sailcone::output
