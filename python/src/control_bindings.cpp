// sailcone.min_gain and sailcone.robust_gain: the least potential gain k_n (Eq. 70) that
// stabilizes a target, the global picture at a chosen gain, and the robust gain over a box,
// as the sailcone.min_gain document (with k_min along the branches when asked).
#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/api/min_gain_analysis.hpp"
#include "sailcone/config/equilibrium_id.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/output/control_json.hpp"

namespace sailcone::python {

namespace {

MinGainOptions options_of(const std::optional<std::string>& target, std::optional<double> beta,
                          std::optional<double> phi, std::optional<double> spin_ratio, std::optional<double> gain,
                          std::optional<std::pair<double, double>> unique_range, double damping_gain,
                          const std::optional<std::vector<double>>& branch_spin_ratios) {
  MinGainOptions o;
  if (target) {
    const config::EquilibriumId id = config::parse_equilibrium_id(*target, "target");
    o.target.type = id.type;
    o.target.cos_beta_sign = id.cos_beta_sign;
  }
  o.target.beta = beta;
  o.target.phi = phi;
  o.target.spin_ratio = spin_ratio;
  o.gain = gain;
  o.unique_range = unique_range;
  o.damping_gain = damping_gain;
  o.branch_spin_ratios = branch_spin_ratios;
  o.validate();
  return o;
}

/// The parts of a MinGainResult: the document (with the branches when asked for), the text
/// `sailcone min-gain` prints; min-gain writes no CSV.
py::dict document_of(const Case& c, const MinGainAnalysis& a) {
  py::dict d = to_python(output::min_gain_document(c, a));
  if (!a.branches.empty()) d["branches"] = to_python(output::branch_gain_document(c, a.branches))["branches"];
  return job_parts(d, output::min_gain_text(c, a), "");
}

}  // namespace

void bind_control(py::module_& m) {
  m.def(
      "_min_gain",
      [](const Case& c, std::optional<std::string> target, std::optional<double> beta, std::optional<double> phi,
         std::optional<double> spin_ratio, std::optional<double> gain,
         std::optional<std::pair<double, double>> unique_range, double damping_gain,
         std::optional<std::vector<double>> branch_spin_ratios) {
        const MinGainOptions o =
            options_of(target, beta, phi, spin_ratio, gain, unique_range, damping_gain, branch_spin_ratios);
        MinGainAnalysis a;
        {
          const py::gil_scoped_release release;
          a = min_gain(c, o);
        }
        return document_of(c, a);
      },
      py::arg("case"), py::arg("target") = py::none(), py::arg("beta") = py::none(), py::arg("phi") = py::none(),
      py::arg("spin_ratio") = py::none(), py::arg("gain") = py::none(), py::arg("unique_range") = py::none(),
      py::arg("damping_gain") = numeric::default_damping_gain, py::arg("branch_spin_ratios") = py::none());

  m.def(
      "_robust_gain",
      [](const Case& c, const py::object& uncertainty, double pointing_tol_deg, std::optional<std::string> target,
         std::optional<double> beta, std::optional<double> phi, std::optional<double> spin_ratio, double damping_gain) {
        const MinGainOptions o =
            options_of(target, beta, phi, spin_ratio, std::nullopt, std::nullopt, damping_gain, std::nullopt);
        if (!(pointing_tol_deg > 0.0 && pointing_tol_deg < 180.0)) {
          throw sailcone::input_error(
              fmt::format("pointing_tol_deg: must be in (0, 180) deg, got {}", pointing_tol_deg));
        }
        const control::Target t = control::resolve_target(c.coefficients, c.sun, o.target);
        const ConfigSource src = config_source(uncertainty);
        const RobustGainOptions ro{config::parse_uncertainty_box(src.json, c, t.omega_n),
                                   pointing_tol_deg * constants::pi / 180.0};
        ro.validate();
        MinGainAnalysis a;
        {
          const py::gil_scoped_release release;
          a = min_gain(c, o);
          robust_gain(c, a, ro);
        }
        return document_of(c, a);
      },
      py::arg("case"), py::arg("uncertainty"), py::arg("pointing_tol_deg"), py::arg("target") = py::none(),
      py::arg("beta") = py::none(), py::arg("phi") = py::none(), py::arg("spin_ratio") = py::none(),
      py::arg("damping_gain") = numeric::default_damping_gain);
}

}  // namespace sailcone::python
