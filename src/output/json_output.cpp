#include "sailcone/output/json_output.hpp"

#include <optional>
#include <string>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/atmosphere/orbit_density.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/utf8.hpp"
#include "sailcone/model/derived.hpp"
#include "sailcone/version.hpp"

namespace sailcone::output {

namespace {
void check_finite_at(const ojson& j, std::string& path, std::string_view what) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (!std::isfinite(v)) {
      throw analysis_error(
          fmt::format("{}: {} is {}, not a finite number (the inputs lead outside the model's "
                      "range)",
                      what, path.empty() ? std::string("the document") : path, v));
    }
  } else if (j.is_string()) {
    // Text from outside (a file name, an argument) must have passed utf8_text; one that did
    // not would make the JSON library throw half-way through writing.
    if (!is_utf8(j.get_ref<const std::string&>())) {
      throw analysis_error(
          fmt::format("{}: {} is not UTF-8 text", what, path.empty() ? std::string("the document") : path));
    }
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::size_t n = path.size();
      path += path.empty() ? it.key() : "." + it.key();
      check_finite_at(it.value(), path, what);
      path.resize(n);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::size_t n = path.size();
      path += fmt::format("[{}]", i);
      check_finite_at(j[i], path, what);
      path.resize(n);
    }
  }
}
}  // namespace

void check_finite(const ojson& doc, std::string_view what) {
  std::string path;
  check_finite_at(doc, path, what);
}

std::string document_text(const ojson& doc, std::string_view what) {
  check_finite(doc, what);
  return doc.dump(2) + "\n";
}

ojson complex_list_json(const std::vector<std::complex<double>>& values) {
  ojson a = ojson::array();
  for (const auto& x : values) a.push_back(ojson::array({x.real(), x.imag()}));
  return a;
}

ojson document_header(std::string_view schema) {
  ojson j;
  j["schema"] = schema;
  j["schema_version"] = schema_version;
  j["generator"] = {{"name", "sailcone"}, {"version", std::string(version())}};
  return j;
}

namespace {

ojson method_json(const MethodChoice& app, bool verify, double damping_gain) {
  ojson j;
  if (app.closed_form()) {
    j["equilibria"] = "closed form, Eqs. (28)-(31); sun along the orbit normal (s = o)";
    j["stability"] =
        "closed form, Eqs. (57)-(64) re-derived as curvatures of V_2 (Eq. 34 with docs/corrections.md §7-8); "
        "the verdict is for the damped system (Eq. 66), where the conditions are necessary and "
        "sufficient; on a kink the worse one-sided branch decides";
    j["closed_form_applicable"] = true;
  } else {
    j["equilibria"] = "numerical: roots of the torque balance on the unit sphere";
    j["stability"] = "numerical: damped linearization eigenvalues (Eq. 66), with the Hessian of V_2 as a check";
    j["closed_form_applicable"] = false;
    j["closed_form_not_applicable_because"] = app.reason;
  }
  if (verify || !app.closed_form()) {
    j["numerical"] = {{"roots",
                       "Newton on the sphere from a Fibonacci lattice, plus searches along kink "
                       "and symmetry circles"},
                      {"hessian", "Riemannian Hessian of V_2 in the tangent plane, every one-sided branch"},
                      {"eigenvalues",
                       "linearized rigid-body dynamics with damping (66), reduced state "
                       "(n, omega_BL), every one-sided branch"},
                      {"damping_gain", damping_gain}};
  }
  j["marginal_tolerance"] = {{"relative_to", "omega_o^2 I_n"}, {"value", constants::marginal_relative_tolerance}};
  return j;
}

ojson margins_json(const equilibria::StabilityMargins& m) {
  ojson j = ojson::object();
  for (const auto& c : m.conditions) j[std::string(c.id)] = c.value;
  return j;
}

}  // namespace

ojson case_json(const Case& c) {
  ojson j;
  j["origin"] = c.origin;
  j["description"] = c.description;
  j["coefficient_source"] = model::source_label(c.source);
  j["sun_direction"] = model::sun_direction_label(c.sun);
  if (c.source == model::CoefficientSource::coefficients && c.design) {
    j["note"] = "the coefficients object was given and wins over the physical keys";
  }
  if (c.design) {
    const auto& s = c.design->sailcraft;
    ojson craft = {{"sail_area", s.sail_area},
                   {"sail_mass", s.sail_mass},
                   {"bus_mass", s.bus_mass},
                   {"cm_offset", s.cm_offset},
                   {"cm_offset_from_bus_position", c.cm_offset_from_bus_position},
                   {"drag_coefficient", s.drag_coefficient},
                   {"specular_fraction", s.specular_fraction}};
    if (s.inertia_normal) craft["inertia_normal"] = *s.inertia_normal;
    if (s.inertia_transverse) craft["inertia_transverse"] = *s.inertia_transverse;
    j["sailcraft"] = craft;
    j["orbit"] = {{"altitude", c.design->orbit.altitude},
                  {"gravitational_parameter", c.design->orbit.gravitational_parameter},
                  {"body_radius", c.design->orbit.body_radius}};
    // The mission-geometry keys only when given: the paper's circle keeps its documents.
    const astro::Orbit& ob = c.design->orbit;
    if (ob.eccentricity != 0.0 || ob.argument_of_perigee != 0.0) {
      j["orbit"]["eccentricity"] = ob.eccentricity;
      j["orbit"]["argument_of_perigee_deg"] = ob.argument_of_perigee * constants::deg_per_rad;
      j["orbit"]["altitude_meaning"] = "semi-major axis minus the body radius";
    }
    if (ob.placement) {
      const astro::OrbitPlacement& pl = *ob.placement;
      j["orbit"]["inclination_deg"] = pl.inclination * constants::deg_per_rad;
      j["orbit"]["inclination_source"] = pl.sun_synchronous ? "sun_synchronous (computed, J2)" : "given";
      if (pl.raan) j["orbit"]["raan_deg"] = *pl.raan * constants::deg_per_rad;
      if (pl.ltan_hours) j["orbit"]["ltan_hours"] = *pl.ltan_hours;
      j["orbit"]["epoch"] = pl.epoch;
    }
    const model::Environment& env = c.design->environment;
    j["environment"] = {{"density", env.density}, {"solar_pressure", env.solar_pressure}};
    if (env.atmosphere) {
      j["environment"]["atmosphere"] = atmosphere::atmosphere_label(env.atmosphere->model);
      j["environment"]["density_source"] =
          env.density_explicit ? "explicit (overrides the atmosphere model)" : "atmosphere model at the orbit altitude";
      if (env.atmosphere->model == atmosphere::AtmosphereModel::harris_priester_orbit_average) {
        j["environment"]["harris_priester_exponent"] = env.atmosphere->bulge_exponent;
      }
      if (env.atmosphere->extrapolate_above) j["environment"]["extrapolate_above_table"] = true;
      if (env.atmosphere->model == atmosphere::AtmosphereModel::nrlmsise00 && env.atmosphere->nrlmsise &&
          !env.density_explicit) {
        const auto& r = *env.atmosphere->nrlmsise;
        atmosphere::DensityOrbitGeometry g = r.geometry;
        g.semi_major_axis = g.body_radius + ob.altitude;
        g.eccentricity = 0.0;
        const atmosphere::OrbitDensityProfile p = atmosphere::nrlmsise00_orbit_profile(g, r.activity);
        j["environment"]["density_source"] = "NRLMSISE-00, the time average over the circular orbit at the altitude";
        j["environment"]["solar_activity"] = {
            {"given", env.atmosphere->solar_activity ? env.atmosphere->solar_activity->describe() : "level mean"},
            {"f107", r.activity.f107},
            {"f107a", r.activity.f107a},
            {"ap", r.activity.ap}};
        j["environment"]["density_along_orbit"] = {
            {"min", p.min},
            {"max", p.max},
            {"date", astro::iso8601_utc(g.jd)},
            {"geometry", g.paper_geometry
                             ? "the paper's: a polar dawn-dusk orbit (normal on the sun) at the March equinox"
                             : "the placed orbit at its epoch"},
            {"samples", p.log_density.size()}};
      }
    }
    if (env.shadow || ob.placement) j["environment"]["shadow"] = env.shadow ? "cylindrical" : "none";
    if (const auto note = model::closed_form_scope_note(c)) j["closed_form_scope"] = *note;
  }
  j["units"] = {{"sail_area", "m^2"},
                {"sail_mass", "kg"},
                {"bus_mass", "kg"},
                {"cm_offset", "m"},
                {"inertia_normal", "kg m^2"},
                {"inertia_transverse", "kg m^2"},
                {"altitude", "m"},
                {"gravitational_parameter", "m^3/s^2"},
                {"body_radius", "m"},
                {"density", "kg/m^3"},
                {"solar_pressure", "N/m^2"}};
  return j;
}

ojson derived_json(const Case& c) {
  const model::DerivedQuantities d = model::derive_quantities(c.design, c.coefficients);
  ojson j;
  j["orbit_rate"] = {{"value", d.orbit_rate}, {"unit", "rad/s"}, {"symbol", "omega_o"}};
  j["orbit_period"] = {{"value", d.orbit_period}, {"unit", "s"}};
  if (d.orbit) {
    j["orbit_radius"] = {{"value", d.orbit->radius}, {"unit", "m"}, {"symbol", "a"}};
    j["orbit_speed"] = {{"value", d.orbit->speed}, {"unit", "m/s"}, {"symbol", "v"}};
  }
  if (d.mass) {
    j["total_mass"] = {{"value", d.mass->total_mass}, {"unit", "kg"}};
    j["bus_position"] = {
        {"value", d.mass->bus_position}, {"unit", "m"}, {"note", "bus distance from the sail plane along n"}};
  }
  j["inertia_normal"] = {{"value", d.inertia_normal}, {"unit", "kg m^2"}, {"symbol", "I_n"}};
  j["inertia_transverse"] = {{"value", d.inertia_transverse}, {"unit", "kg m^2"}, {"symbol", "I_T"}};
  j["tau_am"] = {{"value", d.tau_am}, {"unit", "N m"}, {"equation", "17"}};
  j["tau_sm"] = {{"value", d.tau_sm}, {"unit", "N m"}, {"equation", "19"}};
  j["tau_gm"] = {{"value", d.tau_gm}, {"unit", "N m"}, {"equation", "24"}};
  j["torque_scale"] = {{"value", d.torque_scale}, {"unit", "N m"}, {"symbol", "omega_o^2 I_n"}};
  j["ratios"] = {{"tau_am/(omega_o^2 I_n)", d.tau_am_ratio},
                 {"tau_sm/(omega_o^2 I_n)", d.tau_sm_ratio},
                 {"tau_gm/(omega_o^2 I_n)", d.tau_gm_ratio},
                 {"3 tau_gm/(omega_o^2 I_n)", 3.0 * d.tau_gm_ratio},
                 {"I_T/I_n", d.inertia_ratio}};
  return j;
}

ojson equilibrium_json(const Equilibrium& e, double orbit_rate) {
  return equilibrium_json(
      equilibria::Equilibrium{*e.type, e.cos_beta_sign, e.beta, e.phi, e.n_L, e.omega_n, *e.margins}, orbit_rate);
}

namespace {
/// The three names of a paper type, as every document gives them.
void put_type(ojson& j, equilibria::EquilibriumType t) {
  j["type"] = equilibria::type_label(t);
  j["variant"] = equilibria::type_variant(t);
  j["id"] = equilibria::type_id(t);
}
}  // namespace

ojson equilibrium_json(const equilibria::Equilibrium& e, double orbit_rate) {
  ojson j;
  put_type(j, e.type);
  j["cos_beta_sign"] = e.cos_beta_sign;
  j["signed_id"] = equilibria::signed_type_id(e.type, e.cos_beta_sign);
  j["beta"] = e.beta;
  j["phi"] = e.phi;
  j["n_L"] = {e.n_L.x(), e.n_L.y(), e.n_L.z()};
  j["omega_n"] = e.omega_n;
  j["spin_ratio"] = e.omega_n / orbit_rate;
  j["margins"] = margins_json(e.margins);
  j["stable"] = e.margins.verdict == equilibria::Verdict::stable;
  j["verdict"] = equilibria::verdict_label(e.margins.verdict);
  j["method"] = "closed_form";
  return j;
}

ojson branches_json(const model::Coefficients& k, const std::vector<equilibria::Branch>& branches) {
  ojson arr = ojson::array();
  const double w_o = k.orbit_rate;
  for (const equilibria::Branch& b : branches) {
    ojson j;
    put_type(j, b.type);
    j["cos_beta_sign"] = b.cos_beta_sign;
    j["end_equation"] = b.end_equation;
    j["stiffness_K"] = b.stiffness;
    j["degenerate"] = b.degenerate;
    const bool exists = !b.degenerate && b.spin_lo < b.spin_hi;
    j["exists_for_some_spin"] = exists;
    j["spin_ratio_interval"] = {b.spin_lo / w_o, b.spin_hi / w_o};
    j["omega_n_interval"] = {b.spin_lo, b.spin_hi};
    // Walking the spin down: a branch with a positive end is born there at |cos b| = 1
    // out of type I and becomes type II at zero spin; one with a negative end is born at
    // zero out of type II and dies into type I at its end.
    const std::string type_i = b.cos_beta_sign > 0 ? "I.A" : "I.B";
    const std::string type_ii(equilibria::type_id(b.type_ii_partner));
    j["meets_type_I"] = {{"id", type_i}, {"spin_ratio", b.end_spin / w_o}, {"omega_n", b.end_spin}};
    j["meets_type_II"] = {{"id", type_ii}, {"spin_ratio", 0.0}, {"omega_n", 0.0}};
    if (exists) {
      const bool born_at_end = b.end_spin > 0.0;
      j["birth_spin_ratio"] = born_at_end ? b.end_spin / w_o : 0.0;
      j["death_spin_ratio"] = born_at_end ? 0.0 : b.end_spin / w_o;
    } else {
      j["birth_spin_ratio"] = nullptr;
      j["death_spin_ratio"] = nullptr;
    }
    j["margins"] = margins_json(b.margins);
    j["stable"] = b.margins.verdict == equilibria::Verdict::stable;
    j["verdict"] = equilibria::verdict_label(b.margins.verdict);
    arr.push_back(j);
  }
  return arr;
}

ojson type_i_thresholds_json(const model::Coefficients& k, const equilibria::TypeIThresholds& th) {
  const double w_o = k.orbit_rate;
  return {{"I.A",
           {{"stable_above_spin_ratio", th.i_a_stable_above / w_o},
            {"stable_above_omega_n", th.i_a_stable_above},
            {"binding_condition", th.i_a_binding}}},
          {"I.B",
           {{"stable_below_spin_ratio", th.i_b_stable_below / w_o},
            {"stable_below_omega_n", th.i_b_stable_below},
            {"binding_condition", th.i_b_binding}}}};
}

ojson numerical_json(const numeric::NumericalEquilibrium& e, double damping_gain) {
  ojson ev = ojson::array();
  for (const auto& l : e.eigen.eigenvalues) ev.push_back({l.real(), l.imag()});
  return {
      {"residual", e.residual},
      {"hessian",
       {{"verdict", equilibria::verdict_label(e.hessian.verdict)},
        {"min_eigenvalue", e.hessian.min_eigenvalue},
        {"branches", e.hessian.branches}}},
      {"eigenvalues",
       {{"verdict", equilibria::verdict_label(e.eigen.verdict)},
        {"max_real_part_over_omega_o", e.eigen.max_real_part},
        {"worst_branch_over_omega_o", ev},
        {"branches", e.eigen.branches},
        {"damping_gain", damping_gain}}},
  };
}

ojson numerical_equilibrium_json(const numeric::NumericalEquilibrium& e, double omega_n, double orbit_rate,
                                 double damping_gain) {
  ojson j;
  j["type"] = e.type ? ojson(equilibria::type_label(*e.type)) : ojson("none");
  j["variant"] = e.type ? equilibria::type_variant(*e.type) : "";
  j["id"] = e.type ? ojson(equilibria::type_id(*e.type)) : ojson("unclassified");
  j["cos_beta_sign"] = e.cos_beta_sign;
  j["signed_id"] = e.type ? ojson(equilibria::signed_type_id(*e.type, e.cos_beta_sign)) : ojson("unclassified");
  j["beta"] = e.beta;
  j["phi"] = e.phi;
  j["n_L"] = {e.n_L.x(), e.n_L.y(), e.n_L.z()};
  j["omega_n"] = omega_n;
  j["spin_ratio"] = omega_n / orbit_rate;
  // The eigenvalue verdict is the damped system's; the Hessian one is its energy check.
  j["stable"] = e.eigen.verdict == equilibria::Verdict::stable;
  j["verdict"] = equilibria::verdict_label(e.eigen.verdict);
  j["method"] = "numerical";
  j["numerical"] = numerical_json(e, damping_gain);
  return j;
}

ojson spin_json(const Case& c, const SpinAnalysis& a) {
  const model::Coefficients& k = c.coefficients;
  const double w = a.omega_n;
  ojson s;
  s["spin_ratio"] = a.spin_ratio;
  s["omega_n"] = w;
  ojson list = ojson::array();
  for (const Equilibrium& e : a.equilibria) {
    if (e.method == Method::numerical) {
      list.push_back(numerical_equilibrium_json(*e.numerical, w, k.orbit_rate, a.damping_gain));
      continue;
    }
    ojson j = equilibrium_json(e, k.orbit_rate);
    if (e.check && e.check->found) {
      ojson n = numerical_json(*e.check->numerical, a.damping_gain);
      n["location_error"] = e.check->location_error;
      n["agree"] = e.check->agree;
      n["marginal"] = e.check->marginal;
      j["numerical"] = std::move(n);
    } else if (e.check) {
      j["numerical"] = {{"found", false}, {"agree", false}};
    }
    list.push_back(std::move(j));
  }
  if (a.verified) {
    ojson extra = ojson::array();
    for (const auto& e : a.numerical_only)
      extra.push_back(numerical_equilibrium_json(e, w, k.orbit_rate, a.damping_gain));
    s["numerical_only"] = std::move(extra);
    s["agree"] = a.agrees();
  }
  s["count"] = list.size();
  s["equilibria"] = std::move(list);
  return s;
}

ojson totals_json(const numeric::VerificationTotals& t) {
  return {{"spins", t.spins},
          {"closed_form_equilibria", t.closed_equilibria},
          {"numerical_equilibria", t.numeric_equilibria},
          {"matched", t.matched},
          {"closed_form_only", t.closed_only},
          {"numerical_only", t.numeric_only},
          {"max_location_error", t.max_location_error},
          {"verdicts_compared", t.verdicts_compared},
          {"verdicts_agree", t.verdicts_agree},
          {"marginal", t.marginal},
          {"disagreements", t.disagreements},
          {"all_agree", t.all_agree()}};
}

ojson verification_failure_json(const VerificationFailure& f) {
  const model::Coefficients& k = f.coefficients;
  const double omega_n = f.omega_n;
  const numeric::SpinComparison& cmp = f.comparison;
  ojson j;
  j["config"] = {{"coefficients",
                  {{"tau_am", k.tau_am},
                   {"tau_sm", k.tau_sm},
                   {"inertia_normal", k.inertia_normal},
                   {"inertia_transverse", k.inertia_transverse},
                   {"orbit_rate", k.orbit_rate}}}};
  j["spin_ratio"] = omega_n / k.orbit_rate;
  ojson closed_only = ojson::array();
  for (const auto& e : cmp.closed_only) {
    closed_only.push_back(
        fmt::format("{}{}", equilibria::type_id(e.type), e.cos_beta_sign > 0 ? "+" : (e.cos_beta_sign < 0 ? "-" : "")));
  }
  ojson numeric_only = ojson::array();
  for (const auto& e : cmp.numeric_only) numeric_only.push_back({e.n_L.x(), e.n_L.y(), e.n_L.z()});
  ojson verdicts = ojson::array();
  for (const auto& m : cmp.matched) {
    if (m.verdicts_agree || m.marginal) continue;
    verdicts.push_back({{"id", equilibria::type_id(m.closed.type)},
                        {"cos_beta_sign", m.closed.cos_beta_sign},
                        {"closed_form", equilibria::verdict_label(m.closed.margins.verdict)},
                        {"hessian", equilibria::verdict_label(m.numeric.hessian.verdict)},
                        {"eigenvalues", equilibria::verdict_label(m.numeric.eigen.verdict)},
                        {"numerical_type", m.numeric.type ? equilibria::type_id(*m.numeric.type) : "unclassified"}});
  }
  j["closed_form_only"] = closed_only;
  j["numerical_only"] = numeric_only;
  j["verdict_disagreements"] = verdicts;
  j["rerun"] = "save `config` to F.json, then: sailcone equilibria --config F.json --spin <spin_ratio> --verify";
  return j;
}

ojson verification_document(const Case& c, const VerificationResult& r) {
  const bool random = r.mode == VerifyMode::random;
  ojson j = document_header("sailcone.verification");
  if (!random) j["case"] = case_json(c);
  j["mode"] = random ? "random parameter sets" : "spin grid";
  j["method"] = method_json(r.method, true, r.damping_gain);
  j["totals"] = totals_json(r.totals);
  ojson failures = ojson::array();
  for (const auto& f : r.failures) failures.push_back(verification_failure_json(f));
  j["failures"] = failures;
  j["all_agree"] = r.all_agree();
  return j;
}

ojson params_document(const Case& c) {
  ojson j = document_header("sailcone.params");
  j["case"] = case_json(c);
  j["derived"] = derived_json(c);
  return j;
}

ojson equilibria_document(const Case& c, const SpinAnalysis& a) {
  ojson j = document_header("sailcone.equilibria");
  j["case"] = case_json(c);
  j["derived"] = derived_json(c);
  j["method"] = method_json(a.method, a.verified, a.damping_gain);
  j["units"] = {{"spin_ratio", "omega_no/omega_o"},
                {"omega_n", "rad/s"},
                {"beta", "rad"},
                {"phi", "rad"},
                {"n_L", "unit vector in LVLH (r, v, o)"},
                {"margins", "N m"},
                {"min_eigenvalue", "N m"},
                {"damping_gain", "N m s/rad"}};
  ojson s = spin_json(c, a);
  for (auto& [key, value] : s.items()) j[key] = value;
  return j;
}

void write_bifurcation_document(std::ostream& out, const Case& c, const BifurcationResult& r) {
  const model::Coefficients& k = c.coefficients;
  ojson j = document_header("sailcone.bifurcation");
  j["case"] = case_json(c);
  j["derived"] = derived_json(c);
  j["method"] = method_json(r.method, r.verified, r.damping_gain);
  j["units"] = {{"spin_ratio", "omega_no/omega_o"},
                {"omega_n", "rad/s"},
                {"beta", "rad"},
                {"phi", "rad"},
                {"n_L", "unit vector in LVLH (r, v, o)"},
                {"margins", "N m"},
                {"stiffness_K", "N m"},
                {"min_eigenvalue", "N m"},
                {"damping_gain", "N m s/rad"}};
  const std::vector<double>& grid = r.spin_ratios;
  const bool has_zero = std::find(grid.begin(), grid.end(), 0.0) != grid.end();
  j["grid"] = {{"spin_ratio_min", r.spin_ratio_min},
               {"spin_ratio_max", r.spin_ratio_max},
               {"points_requested", r.points_requested},
               {"points", grid.size()},
               {"contains_zero", has_zero}};
  if (r.closed_form) {
    const auto& range = r.closed_form->type_iii_range;
    j["only_type_I_above_spin_ratio"] = range.max_spin / k.orbit_rate;
    j["only_type_I_below_spin_ratio"] = range.min_spin / k.orbit_rate;
    j["branches"] = branches_json(k, r.closed_form->branches);
    j["type_I_thresholds"] = type_i_thresholds_json(k, r.closed_form->type_i_thresholds);
  } else {
    // Branch ends and thresholds are closed-form results: not given where those do not apply.
    j["branches"] = nullptr;
    j["type_I_thresholds"] = nullptr;
  }
  if (r.verification) j["verification"] = totals_json(*r.verification);
  check_finite(j, "bifurcation.json");
  std::string head = j.dump(2);
  head.resize(head.size() - 2);  // drop the closing "\n}" to append the streamed spins
  out << head << ",\n  \"spins\": [\n";
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const ojson s = spin_json(c, r.spin(i));
    check_finite(s, "bifurcation.json spins");
    out << "    " << s.dump() << (i + 1 < grid.size() ? ",\n" : "\n");
  }
  out << "  ]\n}\n";
}

std::uintmax_t estimate_bifurcation_document_bytes(const Case& c, const BifurcationResult& r) {
  // The spins dominate: the mean size of up to 64 spins spread over the grid, times the grid,
  // with a 10 % margin and 64 kB for the head.
  const std::size_t n = r.spin_ratios.size();
  if (n == 0) return 64 * 1024;
  const std::size_t samples = std::min<std::size_t>(n, 64);
  std::uintmax_t bytes = 0;
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t i = samples == 1 ? 0 : k * (n - 1) / (samples - 1);
    bytes += spin_json(c, r.spin(i)).dump().size() + 6;
  }
  const double per_spin = static_cast<double>(bytes) / static_cast<double>(samples);
  return static_cast<std::uintmax_t>(1.1 * per_spin * static_cast<double>(n)) + 64 * 1024;
}

}  // namespace sailcone::output
