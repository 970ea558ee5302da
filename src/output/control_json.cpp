#include "sailcone/output/control_json.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"

namespace sailcone::output {

namespace {

ojson control_header(std::string_view schema) {
  ojson j = document_header(schema);
  j["gain_convention"] = control::gain_convention;
  return j;
}

ojson vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

}  // namespace

ojson min_gain_document(const Case& c, const MinGainAnalysis& r) {
  const auto& k = c.coefficients;
  const auto& m = r.result;
  ojson j = control_header("sailcone.min_gain");
  j["case"] = case_json(c);
  j["derived"] = derived_json(c);
  j["units"] = {{"gain", "N m/rad (k_n)"},
                {"spin_ratio", "omega_no/omega_o"},
                {"omega_n", "rad/s"},
                {"beta", "rad"},
                {"phi", "rad"},
                {"margins", "N m"},
                {"pointing", "rad"},
                {"damping_gain", "N m s/rad"}};
  ojson t;
  t["description"] = m.target.description;
  t["n_L"] = vec(m.target.n_L);
  t["beta"] = std::acos(std::clamp(m.target.n_L.z(), -1.0, 1.0));
  t["omega_n"] = m.target.omega_n;
  t["spin_ratio"] = m.target.omega_n / k.orbit_rate;
  if (m.target.closed) {
    const auto& e = *m.target.closed;
    t["equilibrium"] = equilibrium_json(e, k.orbit_rate);
    t["required_spin_from"] = equilibria::is_type_iii(e.type) ? "Eqs. (28)-(30)" : "any spin (type I) / zero (type II)";
  }
  j["target"] = t;
  ojson km;
  km["value"] = m.k_min;
  km["method"] = m.method;
  if (m.k_min_closed) km["closed_form"] = {{"value", *m.k_min_closed}, {"binding_condition", m.binding}};
  km["numerical"] = {{"hessian", m.k_min_hessian}, {"eigenvalues", m.k_min_eigen}, {"damping_gain", r.damping_gain}};
  km["agree"] = m.agree;
  km["in_k_p"] = control::kp_from_kn(m.k_min);
  j["k_min"] = km;
  ojson gp;
  gp["gain"] = r.chosen_gain;
  if (r.chosen_gain_margins) {
    const equilibria::StabilityMargins& cm = *r.chosen_gain_margins;
    gp["closed_form_margins"] = ojson::object();
    for (const auto& cond : cm.conditions) gp["closed_form_margins"][std::string(cond.id)] = cond.value;
    gp["closed_form_verdict"] = equilibria::verdict_label(cm.verdict);
  }
  ojson list = ojson::array();
  ojson others = ojson::array();
  for (std::size_t i = 0; i < r.picture.equilibria.size(); ++i) {
    const auto& e = r.picture.equilibria[i];
    ojson x = numerical_equilibrium_json(e, m.target.omega_n, k.orbit_rate, r.damping_gain);
    x["is_target"] = r.picture.target_index && *r.picture.target_index == i;
    if (!x["is_target"].get<bool>() && e.eigen.verdict == equilibria::Verdict::stable) others.push_back(x);
    list.push_back(std::move(x));
  }
  gp["equilibria"] = std::move(list);
  gp["target_found"] = r.picture.target_index.has_value();
  gp["target_stable"] = r.picture.target_stable;
  gp["stable_count"] = r.picture.stable_count;
  gp["target_only_stable"] = r.picture.target_only_stable();
  gp["other_stable_equilibria"] = std::move(others);
  gp["note"] = "the control potential is local: other stable equilibria can exist (docs/corrections.md §13)";
  j["global_picture"] = std::move(gp);
  if (r.unique) {
    j["unique_stable_gain"] = {{"search_range", {r.unique->lo, r.unique->hi}},
                               {"gain", r.unique->gain ? ojson(*r.unique->gain) : ojson(nullptr)}};
  }
  if (r.robust && r.box) {
    const auto& rb = *r.robust;
    ojson box = ojson::object();
    ojson worst = ojson::object();
    const control::UncertaintyBox& ub = *r.box;
    const bool coefficient_form = ub.dimensions() == 6 && ub.names[0] == control::uncertain_parameter_names[0] &&
                                  ub.names[5] == control::uncertain_parameter_names[5];
    for (std::size_t i = 0; i < 6; ++i) worst[control::uncertain_parameter_names[i]] = rb.worst[i];
    ojson worst_physical = ojson::object();
    for (std::size_t i = 0; i < ub.dimensions(); ++i) {
      box[ub.names[i]] = {
          {"nominal", ub.nominal[i]}, {"min", ub.lower[i]}, {"max", ub.upper[i]}, {"unit", ub.units[i]}};
      if (i < rb.worst_point.size()) worst_physical[ub.names[i]] = rb.worst_point[i];
    }
    if (ub.derived && rb.worst_point.size() == ub.dimensions()) {
      for (const auto& [name, v] : ub.derived(rb.worst_point)) worst_physical["derived"][name] = v;
    }
    j["robust"] = {{"found", rb.found},
                   {"gain", rb.k_robust},
                   {"nominal_gain", rb.k_nominal},
                   {"pointing_tolerance", r.pointing_tolerance},
                   {"box", box},
                   {"commanded_spin_ratio", m.target.omega_n / k.orbit_rate},
                   {"worst_case",
                    {{"parameters", worst},
                     {"pointing_error", rb.worst_pointing_error},
                     {"hessian_min_eigenvalue", rb.worst_hessian_min},
                     {"violation", rb.worst_violation}}},
                   {"confirmation",
                    {{"samples", rb.samples_checked},
                     {"max_violation", rb.sampled_max_violation},
                     {"max_pointing_error", rb.sampled_max_pointing_error},
                     {"confirmed", rb.sampled_max_violation <= 0.0}}},
                   {"optimizer",
                    {{"global", rb.global_algorithm},
                     {"local", rb.local_algorithm},
                     {"global_result", rb.last_global_code},
                     {"local_result", rb.last_local_code},
                     {"evaluations", rb.evaluations}}}};
    // The physical form, and a box cut by the rigid-body region, say so (the coefficient form
    // inside the region reads as it always has).
    if (!coefficient_form) {
      j["robust"]["box_form"] = "physical";
      j["robust"]["worst_case"]["point"] = worst_physical;
    }
    if (!ub.region_note.empty()) {
      j["robust"]["physical_region"] = ub.region_note;
      j["robust"]["confirmation"]["outside_physical_region"] = rb.samples_outside_region;
    }
  }
  return j;
}

ojson branch_gain_document(const Case& c, const std::vector<control::BranchGainCurve>& curves) {
  ojson j = control_header("sailcone.min_gain_branches");
  j["case"] = case_json(c);
  j["units"] = {{"k_min", "N m/rad (k_n)"}, {"spin_ratio", "omega_no/omega_o"}, {"beta", "rad"}};
  j["method"] = "closed form k_min (controlled margins), with the Hessian's k_min as a numerical check";
  ojson arr = ojson::array();
  for (const auto& cv : curves) {
    double max_dev = 0.0;
    for (std::size_t i = 0; i < cv.k_min.size(); ++i) {
      max_dev = std::max(max_dev, std::abs(cv.k_min[i] - cv.k_min_hessian[i]));
    }
    arr.push_back({{"id", equilibria::type_id(cv.type)},
                   {"cos_beta_sign", cv.cos_beta_sign},
                   {"raises_orbit", cv.raises_orbit},
                   {"spin_ratio", cv.spin_ratio},
                   {"beta", cv.beta},
                   {"k_min", cv.k_min},
                   {"k_min_hessian", cv.k_min_hessian},
                   {"binding", cv.binding},
                   {"max_abs_difference_closed_vs_hessian", max_dev}});
  }
  j["branches"] = std::move(arr);
  return j;
}

std::string min_gain_text(const Case& c, const MinGainAnalysis& r) {
  const auto& m = r.result;
  std::string s = fmt::format("case: {}\n{}\n", c.origin, control::gain_convention);
  s += fmt::format("target: {}\n", m.target.description);
  s += fmt::format("k_min = {:.9g} N m/rad ({}{})\n", m.k_min, m.method,
                   m.binding.empty() ? "" : ", binding " + m.binding);
  if (m.k_min_closed) s += fmt::format("  closed form  {:.9g}\n", *m.k_min_closed);
  s += fmt::format("  Hessian      {:.9g}\n  eigenvalues  {:.9g} (k_d = {} N m s/rad)\n  agree: {}\n", m.k_min_hessian,
                   m.k_min_eigen, r.damping_gain, m.agree ? "yes" : "NO");
  s += fmt::format("global picture at k_n = {:.6g} N m/rad: {} equilibria, {} stable; target {}{}\n", r.chosen_gain,
                   r.picture.equilibria.size(), r.picture.stable_count,
                   r.picture.target_stable ? "stable" : "NOT stable",
                   r.picture.target_only_stable() ? " and the only stable one" : "");
  for (std::size_t i = 0; i < r.picture.equilibria.size(); ++i) {
    const auto& e = r.picture.equilibria[i];
    if (e.eigen.verdict != equilibria::Verdict::stable || (r.picture.target_index && *r.picture.target_index == i))
      continue;
    // The id by geometry (the uncontrolled type whose shape it has), as the JSON's equilibria say.
    s += fmt::format("  also stable: {} at beta = {:.6f} rad, phi = {:.6f} rad\n",
                     e.type ? equilibria::signed_type_id(*e.type, e.cos_beta_sign) : std::string("unclassified"),
                     e.beta, e.phi);
  }
  if (r.unique) {
    s += r.unique->gain
             ? fmt::format("target is the only stable equilibrium from k_n = {:.6g} N m/rad (searched [{}, {}])\n",
                           *r.unique->gain, r.unique->lo, r.unique->hi)
             : fmt::format("no gain in [{}, {}] N m/rad makes the target the only stable equilibrium\n", r.unique->lo,
                           r.unique->hi);
  }
  if (r.robust) {
    const auto& rb = *r.robust;
    s +=
        rb.found
            ? fmt::format(
                  "robust gain = {:.6g} N m/rad (nominal {:.6g}); worst pointing error {:.4f} deg at tolerance {:.4f} deg; "
                  "sampling {} points: max error {:.4f} deg, {}\n",
                  rb.k_robust, rb.k_nominal, rb.worst_pointing_error * 180.0 / constants::pi,
                  r.pointing_tolerance * 180.0 / constants::pi, rb.samples_checked,
                  rb.sampled_max_pointing_error * 180.0 / constants::pi,
                  rb.sampled_max_violation <= 0.0 ? "confirmed" : "NOT confirmed")
            : fmt::format("no robust gain found up to {:.6g} N m/rad\n", rb.k_robust);
    if (r.box && !r.box->region_note.empty()) {
      s += fmt::format("  physical region: {} ({} of {} samples outside)\n", r.box->region_note,
                       rb.samples_outside_region, rb.samples_checked);
    }
    // The worst case as a point of the box, in the box's own keys (coefficients or physical).
    const control::UncertaintyBox* ub = r.box ? &*r.box : nullptr;
    if (ub && rb.worst_point.size() == ub->dimensions() && ub->dimensions() > 0) {
      s += "  worst case:";
      for (std::size_t i = 0; i < ub->dimensions(); ++i) {
        s += fmt::format(" {} = {:.6g}{}{}", ub->names[i], rb.worst_point[i], ub->units[i].empty() ? "" : " ",
                         ub->units[i]);
        s += i + 1 < ub->dimensions() ? "," : "";
      }
      if (ub->derived) {
        for (const auto& [name, v] : ub->derived(rb.worst_point)) s += fmt::format("; {} {:.6g}", name, v);
      }
      s += "\n";
    }
  }
  return s;
}

}  // namespace sailcone::output
