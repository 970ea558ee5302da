// sailcone.report: the design-review page of a config file (jobs::write_design_report, what
// `sailcone report FILE --out DIR` writes), with the GIL released, Ctrl-C and progress= checked
// between its sections.
#include <filesystem>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/jobs/design_report.hpp"

namespace sailcone::python {

void bind_report(py::module_& m) {
  m.def(
      "_report",
      [](const std::string& file, const std::string& out, std::size_t points, std::optional<unsigned> threads,
         const py::object& progress) {
        jobs::DesignReportOptions o;
        o.bifurcation_points = points;
        if (threads && (*threads == 0 || *threads > 1024))
          throw sailcone::input_error(fmt::format("threads: must be an integer in [1, 1024], got '{}'", *threads));
        o.threads = threads.value_or(0);
        o.validate();
        jobs::check_design_report_config(file);  // every section refused before anything is written
        o.progress = progress_hook(progress);
        const std::filesystem::path dir(out);
        std::filesystem::create_directories(dir);
        jobs::DesignReportResult r;
        {
          const py::gil_scoped_release release;
          r = jobs::write_design_report(file, dir, o);
        }
        py::dict d;
        d["path"] = (dir / "report.html").string();
        d["files"] = r.files;
        d["figures"] = r.figures;
        d["simulation"] = r.simulation;
        d["trade"] = r.trade;
        return d;
      },
      py::arg("file"), py::arg("out"), py::arg("points") = 801, py::arg("threads") = py::none(),
      py::arg("progress") = py::none());
}

}  // namespace sailcone::python
