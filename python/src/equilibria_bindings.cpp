// sailcone.equilibria and sailcone.equilibria_grid: every equilibrium at one spin (objects)
// or at every spin of a grid (numpy columns), through analyze_spin / equilibrium_table.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/api/equilibrium_table.hpp"
#include "sailcone/api/spin_analysis.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/text_report.hpp"

namespace sailcone::python {

namespace {

/// One equilibrium with Python types (what the JSON documents call each field).
struct PyEquilibrium {
  std::string type;       ///< "III.A.2", "II.B", ... (the JSON `type`)
  std::string variant;    ///< "nadir", "phi=+pi/2", ... or ""
  std::string id;         ///< unsigned id, as the JSON `id`
  std::string signed_id;  ///< with the sign of cos beta for type III: "III.A.2+"
  int cos_beta_sign;
  double beta, phi, omega_n, spin_ratio;
  py::array_t<double> n_L;
  py::object margins;  ///< dict {condition: N m} or None (numerical)
  std::string verdict;
  bool stable;
  std::string method;
  py::object numerical;  ///< dict (numerical engine or verify check) or None
};

py::dict numerical_dict(const numeric::NumericalEquilibrium& e) {
  py::dict d;
  d["residual"] = e.residual;
  d["hessian_min_eigenvalue"] = e.hessian.min_eigenvalue;
  d["hessian_verdict"] = std::string(equilibria::verdict_label(e.hessian.verdict));
  d["eigen_max_real_part"] = e.eigen.max_real_part;
  d["eigen_verdict"] = std::string(equilibria::verdict_label(e.eigen.verdict));
  return d;
}

PyEquilibrium convert(const Equilibrium& e, double orbit_rate) {
  PyEquilibrium p;
  p.type = e.type ? std::string(equilibria::type_label(*e.type)) : "unclassified";
  p.variant = e.type ? std::string(equilibria::type_variant(*e.type)) : "";
  p.id = e.type_id();
  p.signed_id = e.type ? equilibria::signed_type_id(*e.type, e.cos_beta_sign) : "unclassified";
  p.cos_beta_sign = e.cos_beta_sign;
  p.beta = e.beta;
  p.phi = e.phi;
  p.omega_n = e.omega_n;
  p.spin_ratio = e.omega_n / orbit_rate;
  p.n_L = vector3(e.n_L);
  if (e.margins) {
    py::dict d;
    for (const auto& c : e.margins->conditions) d[py::str(std::string(c.id))] = c.value;
    p.margins = d;
  } else {
    p.margins = py::none();
  }
  p.verdict = std::string(equilibria::verdict_label(e.verdict));
  p.stable = e.stable();
  p.method = std::string(method_label(e.method));
  if (e.numerical) {
    p.numerical = numerical_dict(*e.numerical);
  } else if (e.check) {
    py::dict d = e.check->numerical ? numerical_dict(*e.check->numerical) : py::dict();
    d["found"] = e.check->found;
    d["location_error"] = e.check->location_error;
    d["agree"] = e.check->agree;
    d["marginal"] = e.check->marginal;
    p.numerical = d;
  } else {
    p.numerical = py::none();
  }
  return p;
}

}  // namespace

void bind_equilibria(py::module_& m) {
  py::class_<PyEquilibrium>(m, "Equilibrium", "One equilibrium of the sail normal (Eqs. 28-31) with its stability.")
      .def_readonly("type", &PyEquilibrium::type,
                    "The paper's type: I.A, I.B, II.A.1, II.A.2, II.B, III.A.1, III.A.2, III.B.")
      .def_readonly("variant", &PyEquilibrium::variant,
                    "nadir/antinadir (II.B), phi=+pi/2 / phi=-pi/2 (III.B), else ''.")
      .def_readonly("id", &PyEquilibrium::id, "Unsigned id, e.g. 'III.A.2', 'II.B.nadir', 'III.B(+pi/2)' (JSON `id`).")
      .def_readonly("signed_id", &PyEquilibrium::signed_id, "With the sign of cos beta for type III, e.g. 'III.A.2+'.")
      .def_readonly("cos_beta_sign", &PyEquilibrium::cos_beta_sign,
                    "+1, -1, or 0 (type II): the paper's +/- designation.")
      .def_readonly("beta", &PyEquilibrium::beta, "Cone angle [rad] (Eq. 14).")
      .def_readonly("phi", &PyEquilibrium::phi, "Clock angle [rad] (Eq. 14).")
      .def_readonly("n_L", &PyEquilibrium::n_L, "Sail normal in LVLH components (r, v, o), numpy array of 3.")
      .def_readonly("omega_n", &PyEquilibrium::omega_n, "Inertial spin [rad/s].")
      .def_readonly("spin_ratio", &PyEquilibrium::spin_ratio, "omega_no/omega_o [-].")
      .def_readonly(
          "margins", &PyEquilibrium::margins,
          "Closed-form stability margins {condition: value [N m]} (Eqs. 57-64; > 0 satisfied), None when numerical.")
      .def_readonly("verdict", &PyEquilibrium::verdict,
                    "'stable', 'unstable' or 'marginal' for the damped system (Eq. 66).")
      .def_readonly("stable", &PyEquilibrium::stable)
      .def_readonly("method", &PyEquilibrium::method, "'closed_form' or 'numerical'.")
      .def_readonly("numerical", &PyEquilibrium::numerical,
                    "The numerical engine's root (Hessian of V_2, eigenvalues of the damped linearization), "
                    "with verify=True the check of the closed form; else None.")
      .def("__repr__", [](const PyEquilibrium& e) {
        return "<Equilibrium " + e.signed_id + " beta=" + std::to_string(e.beta) + " phi=" + std::to_string(e.phi) +
               " " + e.verdict + ">";
      });

  m.def(
      "_equilibria_parts",
      [](const Case& c, double spin_ratio, bool verify, double damping_gain) {
        const SpinAnalysis a = analyze_spin(c, spin_ratio, SpinOptions{verify, damping_gain});
        return job_parts(to_python(output::equilibria_document(c, a)), output::equilibria_text(c, a), "");
      },
      py::arg("case"), py::arg("spin_ratio"), py::arg("verify") = false,
      py::arg("damping_gain") = numeric::default_damping_gain);

  m.def(
      "equilibria",
      [](const Case& c, double spin_ratio, bool verify, double damping_gain) {
        const SpinAnalysis a = analyze_spin(c, spin_ratio, SpinOptions{verify, damping_gain});
        std::vector<PyEquilibrium> out;
        for (const Equilibrium& e : a.equilibria) out.push_back(convert(e, c.coefficients.orbit_rate));
        return out;
      },
      py::arg("case"), py::arg("spin_ratio"), py::arg("verify") = false,
      py::arg("damping_gain") = numeric::default_damping_gain,
      R"(Every equilibrium of the sail normal at one spin, with its stability.

Parameters
----------
case : Case
spin_ratio : float
    omega_no/omega_o [-], the inertial spin over the orbit rate.
verify : bool
    Also run the numerical engine (roots on the sphere, Hessian of V_2, eigenvalues) and
    compare; each equilibrium's `numerical` then holds the check.
damping_gain : float
    k_d of Eq. (66) [N m s/rad] for the eigenvalue verdicts (default 3e-3, Figs. 5-7).

Returns
-------
list of Equilibrium
    type, id, signed_id, cos_beta_sign, beta [rad], phi [rad], n_L (numpy, 3), omega_n
    [rad/s], margins {condition: N m}, verdict, stable, method. Closed forms (Eqs. 28-31,
    margins 57-64) when the sun is on the orbit normal, else the numerical engine.)");

  m.def(
      "_equilibria_grid",
      [](const Case& c, const py::array_t<double, py::array::c_style | py::array::forcecast>& spins,
         double damping_gain) {
        if (spins.ndim() != 1) throw sailcone::input_error("spin_ratios: must be a one-dimensional array");
        EquilibriumTable t;
        {
          const py::gil_scoped_release release;
          t = equilibrium_table(c, std::span<const double>(spins.data(), static_cast<std::size_t>(spins.size())),
                                SpinOptions{false, damping_gain});
        }
        const auto n = static_cast<py::ssize_t>(t.rows());
        py::dict d;
        d["method"] = std::string(method_label(t.method.method));
        d["spin_index"] = owned_array(std::move(t.spin_index), {n});
        d["spin_ratio"] = owned_array(std::move(t.spin_ratio), {n});
        d["type_code"] = owned_array(std::move(t.type), {n});
        d["cos_beta_sign"] = owned_array(std::move(t.cos_beta_sign), {n});
        d["beta"] = owned_array(std::move(t.beta), {n});
        d["phi"] = owned_array(std::move(t.phi), {n});
        d["n_L"] = owned_array(std::move(t.n_L), {n, 3});
        d["margins"] = owned_array(std::move(t.margins), {n, 2});
        py::array_t<std::uint8_t> st = owned_array(std::move(t.stable), {n});
        d["stable"] = st.attr("view")("bool");
        return d;
      },
      py::arg("case"), py::arg("spin_ratios"), py::arg("damping_gain") = numeric::default_damping_gain);

  // type_code -> id: the enum's value indexes the tuple.
  py::list ids;
  for (std::size_t i = 0; i < equilibria::all_equilibrium_types.size(); ++i) {
    const auto t = equilibria::all_equilibrium_types[i];
    if (static_cast<std::size_t>(t) != i) throw std::logic_error("EQUILIBRIUM_IDS: types out of enum order");
    ids.append(std::string(equilibria::type_id(t)));
  }
  m.attr("EQUILIBRIUM_IDS") = py::tuple(ids);
}

}  // namespace sailcone::python
