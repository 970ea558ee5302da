#include "sailcone/io/json_output.hpp"

#include <string>

#include "sailcone/constants.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/model/derived.hpp"
#include "sailcone/version.hpp"

namespace sailcone::io {

namespace {

ojson header(std::string_view schema) {
  ojson j;
  j["schema"] = schema;
  j["schema_version"] = schema_version;
  j["generator"] = {{"name", "sailcone"}, {"version", std::string(version())}};
  return j;
}

ojson method_json() {
  return {
      {"equilibria", "closed form, Eqs. (28)-(31); sun along the orbit normal (s = o)"},
      {"stability",
       "closed form, Eqs. (57)-(64) re-derived as curvatures of V_2 (Eq. 34 with ERRATA 7-8); "
       "the verdict is for the damped system (Eq. 66), where the conditions are necessary and "
       "sufficient; on a kink the worse one-sided branch decides"},
      {"marginal_tolerance", {{"relative_to", "omega_o^2 I_n"},
                              {"value", constants::marginal_relative_tolerance}}},
  };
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
  j["coefficient_source"] = source_label(c.source);
  if (c.source == CoefficientSource::coefficients && c.design) {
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
    j["environment"] = {{"density", c.design->environment.density},
                        {"solar_pressure", c.design->environment.solar_pressure}};
  }
  j["units"] = {{"sail_area", "m^2"}, {"sail_mass", "kg"}, {"bus_mass", "kg"},
                {"cm_offset", "m"}, {"inertia_normal", "kg m^2"},
                {"inertia_transverse", "kg m^2"}, {"altitude", "m"},
                {"gravitational_parameter", "m^3/s^2"}, {"body_radius", "m"},
                {"density", "kg/m^3"}, {"solar_pressure", "N/m^2"}};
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
    j["bus_position"] = {{"value", d.mass->bus_position}, {"unit", "m"},
                         {"note", "bus distance from the sail plane along n"}};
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

ojson equilibrium_json(const equilibria::Equilibrium& e, double orbit_rate) {
  ojson j;
  j["type"] = equilibria::type_label(e.type);
  j["variant"] = equilibria::type_variant(e.type);
  j["id"] = equilibria::type_id(e.type);
  j["cos_beta_sign"] = e.cos_beta_sign;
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

ojson branches_json(const model::Coefficients& k) {
  ojson arr = ojson::array();
  const double w_o = k.orbit_rate;
  for (const equilibria::Branch& b : equilibria::type_iii_branches(k)) {
    ojson j;
    j["type"] = equilibria::type_label(b.type);
    j["variant"] = equilibria::type_variant(b.type);
    j["id"] = equilibria::type_id(b.type);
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

ojson type_i_thresholds_json(const model::Coefficients& k) {
  const auto th = equilibria::type_i_thresholds(k);
  const double w_o = k.orbit_rate;
  return {{"I.A", {{"stable_above_spin_ratio", th.i_a_stable_above / w_o},
                   {"stable_above_omega_n", th.i_a_stable_above},
                   {"binding_condition", th.i_a_binding}}},
          {"I.B", {{"stable_below_spin_ratio", th.i_b_stable_below / w_o},
                   {"stable_below_omega_n", th.i_b_stable_below},
                   {"binding_condition", th.i_b_binding}}}};
}

ojson params_document(const Case& c) {
  ojson j = header("sailcone.params");
  j["case"] = case_json(c);
  j["derived"] = derived_json(c);
  return j;
}

ojson equilibria_document(const Case& c, double spin_ratio) {
  ojson j = header("sailcone.equilibria");
  j["case"] = case_json(c);
  j["derived"] = derived_json(c);
  j["method"] = method_json();
  j["units"] = {{"spin_ratio", "omega_no/omega_o"}, {"omega_n", "rad/s"}, {"beta", "rad"},
                {"phi", "rad"}, {"n_L", "unit vector in LVLH (r, v, o)"}, {"margins", "N m"}};
  const double w = spin_ratio * c.coefficients.orbit_rate;
  j["spin_ratio"] = spin_ratio;
  j["omega_n"] = w;
  ojson list = ojson::array();
  for (const auto& e : equilibria::closed_form_equilibria(c.coefficients, w)) {
    list.push_back(equilibrium_json(e, c.coefficients.orbit_rate));
  }
  j["count"] = list.size();
  j["equilibria"] = std::move(list);
  return j;
}

void write_bifurcation_document(std::ostream& out, const Case& c, const std::vector<double>& grid,
                                double spin_ratio_min, double spin_ratio_max,
                                std::size_t points_requested) {
  const model::Coefficients& k = c.coefficients;
  ojson j = header("sailcone.bifurcation");
  j["case"] = case_json(c);
  j["derived"] = derived_json(c);
  j["method"] = method_json();
  j["units"] = {{"spin_ratio", "omega_no/omega_o"}, {"omega_n", "rad/s"}, {"beta", "rad"},
                {"phi", "rad"}, {"n_L", "unit vector in LVLH (r, v, o)"}, {"margins", "N m"},
                {"stiffness_K", "N m"}};
  const bool has_zero = std::find(grid.begin(), grid.end(), 0.0) != grid.end();
  j["grid"] = {{"spin_ratio_min", spin_ratio_min}, {"spin_ratio_max", spin_ratio_max},
               {"points_requested", points_requested}, {"points", grid.size()},
               {"contains_zero", has_zero}};
  const auto range = equilibria::type_iii_existence_range(k);
  j["only_type_I_above_spin_ratio"] = range.max_spin / k.orbit_rate;
  j["only_type_I_below_spin_ratio"] = range.min_spin / k.orbit_rate;
  j["branches"] = branches_json(k);
  j["type_I_thresholds"] = type_i_thresholds_json(k);
  std::string head = j.dump(2);
  head.resize(head.size() - 2);  // drop the closing "\n}" to append the streamed spins
  out << head << ",\n  \"spins\": [\n";
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double w = grid[i] * k.orbit_rate;
    ojson s;
    s["spin_ratio"] = grid[i];
    s["omega_n"] = w;
    ojson list = ojson::array();
    for (const auto& e : equilibria::closed_form_equilibria(k, w)) {
      list.push_back(equilibrium_json(e, k.orbit_rate));
    }
    s["count"] = list.size();
    s["equilibria"] = std::move(list);
    out << "    " << s.dump() << (i + 1 < grid.size() ? ",\n" : "\n");
  }
  out << "  ]\n}\n";
}

}  // namespace sailcone::io
