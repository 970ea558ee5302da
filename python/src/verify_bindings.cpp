// sailcone.verify: the closed forms against the numerical engine (grid or random sets), as the
// sailcone.verification document.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/api/verification_run.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/text_report.hpp"

namespace sailcone::python {

void bind_verify(py::module_& m) {
  m.def(
      "_verify",
      [](const Case& c, const std::string& mode, std::optional<double> spin_min, std::optional<double> spin_max,
         std::size_t points, std::size_t random_sets, std::uint64_t seed, std::size_t random_spins,
         double damping_gain) {
        VerifyOptions o;
        if (mode == "grid")
          o.mode = VerifyMode::grid;
        else if (mode == "random")
          o.mode = VerifyMode::random;
        else
          throw sailcone::input_error(fmt::format("mode: must be one of grid, random, got '{}'", mode));
        o.spin_ratio_min = spin_min;
        o.spin_ratio_max = spin_max;
        o.points = points;
        o.random_sets = random_sets;
        o.seed = seed;
        o.random_spins = random_spins;
        o.damping_gain = damping_gain;
        o.validate(c);
        VerificationResult r;
        {
          const py::gil_scoped_release release;
          r = verify(c, o);
        }
        return job_parts(to_python(output::verification_document(c, r)), output::verification_summary_text(r), "");
      },
      py::arg("case"), py::arg("mode") = "grid", py::arg("spin_min") = py::none(), py::arg("spin_max") = py::none(),
      py::arg("points") = 2001, py::arg("random_sets") = 0, py::arg("seed") = 1, py::arg("random_spins") = 4,
      py::arg("damping_gain") = numeric::default_damping_gain);
}

}  // namespace sailcone::python
