// sailcone.Case: a case in either config form (physical, or coefficients of Eqs. 17, 19, 24).
#include <filesystem>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/api/cases.hpp"
#include "sailcone/config/case_config.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::python {

namespace {

/// A missing file is an OSError in Python (FileNotFoundError), not a ValueError.
void require_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    const py::object err =
        py::module_::import("builtins").attr("FileNotFoundError")(2, "No such file or directory", path);
    PyErr_SetObject(PyExc_FileNotFoundError, err.ptr());
    throw py::error_already_set();
  }
}

}  // namespace

void bind_case(py::module_& m) {
  py::class_<Case>(m, "Case", R"(A sailcraft in its orbit: the coefficients every analysis uses.

Make one with paper_example(), Case.from_file(path) or Case.from_dict(d); the dict and the
file take the same JSON schema (README "Config schema"), checked the same way: a bad value
raises ValueError naming the key path, the allowed range and the value received.)")
      .def_static(
          "from_file",
          [](const py::object& path) {
            const std::string p = py::str(py::module_::import("os").attr("fspath")(path));
            require_file(p);
            return load_case(p);
          },
          py::arg("path"), "The case of a JSON config file (physical or coefficients form).")
      .def_static(
          "from_dict", [](const py::dict& d) { return config::parse_case(from_python(d), "<dict>"); }, py::arg("d"),
          "The case of a config given as a dict (the file's JSON schema).")
      .def(
          "params", [](const Case& c) { return to_python(output::derived_json(c)); },
          R"(Every derived quantity, each as {"value": ..., "unit": ...} (SI units): the orbit rate and
period, I_n, I_T, tau_am (Eq. 17), tau_sm (Eq. 19), tau_gm (Eq. 24) and their ratios to
omega_o^2 I_n.)")
      .def_property_readonly(
          "origin", [](const Case& c) { return c.origin; }, "Where the case came from.")
      .def_property_readonly("description", [](const Case& c) { return c.description; })
      .def_property_readonly(
          "source", [](const Case& c) { return std::string(model::source_label(c.source)); },
          "Which form the coefficients came from: 'physical' or 'coefficients'.")
      .def_property_readonly(
          "coefficients",
          [](const Case& c) {
            const auto& k = c.coefficients;
            py::dict d;
            d["tau_am"] = k.tau_am;
            d["tau_sm"] = k.tau_sm;
            d["tau_gm"] = k.tau_gm();
            d["inertia_normal"] = k.inertia_normal;
            d["inertia_transverse"] = k.inertia_transverse;
            d["orbit_rate"] = k.orbit_rate;
            return d;
          },
          "tau_am, tau_sm, tau_gm [N m], inertia_normal, inertia_transverse [kg m^2], orbit_rate [rad/s].")
      .def_property_readonly("sun_direction",
                             [](const Case& c) { return std::string(model::sun_direction_label(c.sun)); })
      .def(
          "to_dict", [](const Case& c) { return to_python(output::case_json(c)); },
          "The case as the JSON documents show it (origin, source, coefficients).")
      .def("__repr__", [](const Case& c) {
        return "<sailcone.Case from " + c.origin + " (" + std::string(model::source_label(c.source)) + ")>";
      });
  m.def("paper_example", &paper_example,
        "The paper's example: 3 kg, 40 m^2 sail at 700 km (Sec. VI), as calibrated in docs/explanation/model.md.");
}

}  // namespace sailcone::python
