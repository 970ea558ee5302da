// sailcone.periodic, continue_response, min_damping, season, params and init: the jobs of the
// periodic engine (the orbit-periodic responses with their Floquet multipliers, their
// continuation in any config key with its bifurcations, the damping boundary under
// misalignment, a mission's season) and the two helpers of the command line. Each returns the
// document the command prints with --json, as a dict, from the same façade call.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/api/bifurcation_curve.hpp"
#include "sailcone/api/continuation.hpp"
#include "sailcone/api/equilibrium_diagram.hpp"
#include "sailcone/api/min_damping.hpp"
#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/api/quasi_periodic_response.hpp"
#include "sailcone/api/season_analysis.hpp"
#include "sailcone/api/torus_continuation.hpp"
#include "sailcone/astro/calendar.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/config/templates.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/output/bifurcation_curve_output.hpp"
#include "sailcone/output/continuation_output.hpp"
#include "sailcone/output/equilibrium_diagram_output.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/min_damping_output.hpp"
#include "sailcone/output/periodic_output.hpp"
#include "sailcone/output/quasi_periodic_output.hpp"
#include "sailcone/output/season_output.hpp"
#include "sailcone/output/text_report.hpp"
#include "sailcone/output/torus_continuation_output.hpp"
#include "sailcone/periodic/forced_system.hpp"

namespace sailcone::python {

namespace {

/// What the one-parameter continuations take: the options (validated), the config as a
/// document, and the spec at `from` with both ends through the config's validation.
struct ContinuationCall {
  ContinuationOptions options;
  config::SimulationDocument doc;
  config::SimulationSpec spec;
  ContinuationCall(const py::object& config, const std::string& parameter, double from, double to,
                   const std::string& start, std::size_t max_points, double max_step, const py::object& progress)
      : options(make_options(parameter, from, to, start, max_points, max_step)),
        doc(document_of(config)),
        spec(doc.family(parameter)(from)) {
    (void)doc.family(parameter)(to);
    options.progress = progress_hook(progress);
  }
  static ContinuationOptions make_options(const std::string& parameter, double from, double to,
                                          const std::string& start, std::size_t max_points, double max_step) {
    ContinuationOptions o;
    o.parameter = parameter;
    o.from = from;
    o.to = to;
    o.start = start;
    o.max_points = max_points;
    o.max_step = max_step;
    o.validate();
    return o;
  }
  static config::SimulationDocument document_of(const py::object& config) {
    const ConfigSource src = config_source(config);
    return {src.json, src.origin};
  }
};

}  // namespace

void bind_periodic(py::module_& m) {
  m.def(
      "_periodic",
      [](const py::object& config, const py::object& progress, std::optional<unsigned> threads) {
        const config::SimulationSpec spec = simulation_spec(config);
        PeriodicAnalysisOptions o;
        if (threads && *threads == 0) throw sailcone::input_error("threads: must be an integer in [1, 1024], got '0'");
        o.threads = threads.value_or(0);
        o.validate();
        if (!quasi_periodic_reason(spec.plant).empty()) {
          // A tilt or an asymmetric body: the long simulation, as the command runs it.
          const QuasiPeriodicOptions qo;
          const QuasiPeriodicResponse q = released([&] { return quasi_periodic_response(spec, qo); });
          return job_parts(to_python(output::quasi_periodic_document(spec, q, qo)), output::quasi_periodic_text(q),
                           written([&](std::ostream& out) { output::write_quasi_periodic_csv(out, q); }));
        }
        o.progress = progress_hook(progress);
        const PeriodicAnalysis r = released([&] { return periodic_responses(spec, o); });
        return job_parts(to_python(output::periodic_document(spec, r, o)), output::periodic_text(r),
                         written([&](std::ostream& out) { output::write_periodic_csv(out, r); }));
      },
      py::arg("config"), py::arg("progress") = py::none(), py::arg("threads") = py::none());

  m.def(
      "_continue_response",
      [](const py::object& config, const std::string& parameter, double from, double to, const std::string& start,
         std::size_t max_points, double max_step, const py::object& progress, bool switch_at_period_doubling,
         std::size_t points) {
        const ContinuationCall call(config, parameter, from, to, start, max_points, max_step, progress);
        if (!quasi_periodic_reason(call.spec.plant).empty()) {
          // A tilt or an asymmetric body: the invariant torus followed, as the command does.
          if (!start.empty()) throw sailcone::input_error("start: a quasi-periodic config has no responses to choose");
          if (switch_at_period_doubling) {
            throw sailcone::input_error("switch_at_period_doubling: not for a quasi-periodic config's torus");
          }
          TorusContinuationOptions to_opt;
          to_opt.parameter = parameter;
          to_opt.from = from;
          to_opt.to = to;
          to_opt.points = points;
          to_opt.progress = call.options.progress;
          to_opt.validate();
          const TorusContinuationResult r = released([&] { return continue_torus(call.doc, to_opt); });
          return job_parts(to_python(output::torus_continuation_document(call.spec, to_opt, r)),
                           output::torus_continuation_text(to_opt, r),
                           written([&](std::ostream& out) { output::write_torus_continuation_csv(out, r); }));
        }
        (void)periodic::ForcedSystem(call.spec.plant);
        ContinuationOptions o = call.options;
        o.switch_at_period_doubling = switch_at_period_doubling;
        const ContinuationResult r = released([&] { return continue_response(call.doc, o); });
        return job_parts(to_python(output::continuation_document(call.spec, o, r)), output::continuation_text(o, r),
                         written([&](std::ostream& out) { output::write_continuation_csv(out, o, r); }));
      },
      py::arg("config"), py::arg("parameter"), py::arg("from_"), py::arg("to"), py::arg("start") = "",
      py::arg("max_points") = 200, py::arg("max_step") = 0.1, py::arg("progress") = py::none(),
      py::arg("switch_at_period_doubling") = false, py::arg("points") = 41);

  m.def(
      "_continue_all_branches",
      [](const py::object& config, const std::string& parameter, double from, double to, const std::string& start,
         std::size_t max_points, double max_step, const py::object& progress) {
        const ContinuationCall call(config, parameter, from, to, start, max_points, max_step, progress);
        (void)equilibrium_problem(call.spec);  // refuses the forced and the misaligned case, naming the key
        (void)equilibrium_problem(call.doc.family(parameter)(to));
        const EquilibriumDiagramResult r = released([&] { return continue_all_branches(call.doc, call.options); });
        return job_parts(to_python(output::equilibrium_diagram_document(call.spec, r)),
                         output::equilibrium_diagram_text(r),
                         written([&](std::ostream& out) { output::write_equilibrium_diagram_csv(out, r); }));
      },
      py::arg("config"), py::arg("parameter"), py::arg("from_"), py::arg("to"), py::arg("start") = "",
      py::arg("max_points") = 5000, py::arg("max_step") = 0.1, py::arg("progress") = py::none());

  m.def(
      "_continue_bifurcation_curve",
      [](const py::object& config, const std::string& parameter, double from, double to, const std::string& parameter2,
         const std::string& follow, const std::optional<double>& from2, const std::optional<double>& to2,
         const std::string& start, std::size_t max_points, double max_step, const py::object& progress) {
        BifurcationCurveOptions o;
        o.parameter = parameter;
        o.from = from;
        o.to = to;
        o.parameter2 = parameter2;
        o.follow = follow;
        o.from2 = from2;
        o.to2 = to2;
        o.start = start;
        o.max_points = max_points;
        o.max_step = max_step;
        o.validate();
        const ConfigSource src = config_source(config);
        const config::SimulationDocument doc(src.json, src.origin);
        const config::SimulationSpec spec = doc.family(o.parameter)(o.from);
        (void)doc.family(o.parameter)(o.to);
        (void)doc.family(o.parameter2);
        o.progress = progress_hook(progress);
        const BifurcationCurveResult r = released([&] { return continue_bifurcation_curve(doc, o); });
        return job_parts(to_python(output::bifurcation_curve_document(spec, r)), output::bifurcation_curve_text(r),
                         written([&](std::ostream& out) { output::write_bifurcation_curve_csv(out, r); }));
      },
      py::arg("config"), py::arg("parameter"), py::arg("from_"), py::arg("to"), py::arg("parameter2"),
      py::arg("follow") = "hopf", py::arg("from2") = py::none(), py::arg("to2") = py::none(), py::arg("start") = "",
      py::arg("max_points") = 100, py::arg("max_step") = 0.05, py::arg("progress") = py::none());

  m.def(
      "_min_damping",
      [](const py::object& config, double gain_from, double gain_to, const std::vector<double>& rotations,
         std::size_t max_points, const py::object& progress) {
        MinDampingOptions o;
        o.gain_from = gain_from;
        o.gain_to = gain_to;
        o.rotations = rotations;
        o.max_points = max_points;
        o.validate();
        const ConfigSource src = config_source(config);
        const config::SimulationDocument doc(src.json, src.origin);
        const config::SimulationSpec spec = doc.spec();
        (void)damping_gain_range(spec, o);  // a tilt is taken: its invariant torus is the target
        o.progress = progress_hook(progress);
        const MinDampingResult r = released([&] { return minimum_damping_gain(doc, o); });
        return job_parts(to_python(output::min_damping_document(spec, r)), output::min_damping_text(r),
                         written([&](std::ostream& out) { output::write_min_damping_csv(out, r); }));
      },
      py::arg("config"), py::arg("gain_from") = 0.0, py::arg("gain_to") = 0.0,
      py::arg("rotations") = std::vector<double>{}, py::arg("max_points") = 400, py::arg("progress") = py::none());

  m.def(
      "_rotation_sweep",
      [](double from_deg, double to_deg, std::size_t points) { return rotation_sweep(from_deg, to_deg, points); },
      py::arg("from_deg"), py::arg("to_deg"), py::arg("points"));

  m.def(
      "_season",
      [](const py::object& config, double step_days, const std::string& from, const std::string& to,
         const py::object& uncertainty, std::optional<double> pointing_tolerance, const py::object& progress) {
        const config::SimulationSpec spec = simulation_spec(config);
        SeasonOptions o;
        o.step_days = step_days;
        if (!from.empty()) o.from_jd = astro::parse_iso8601_utc(from, "from");
        if (!to.empty()) o.to_jd = astro::parse_iso8601_utc(to, "to");
        if (uncertainty.is_none() != !pointing_tolerance) {
          throw input_error("uncertainty: give both the box and pointing_tolerance (or pointing_tolerance_deg)");
        }
        if (!uncertainty.is_none()) {
          if (!(*pointing_tolerance > 0.0 && *pointing_tolerance < constants::pi)) {
            throw input_error(fmt::format("pointing_tolerance: must be in (0, pi) rad, got {}", *pointing_tolerance));
          }
          set_season_uncertainty(spec, config_source(uncertainty).json, *pointing_tolerance, o);
        }
        o = resolved_season_dates(spec, o);
        o.progress = progress_hook(progress);
        const SeasonAnalysis r = released([&] { return season_sweep(spec, o); });
        return job_parts(to_python(output::season_document(spec, r, o)), output::season_text(r),
                         written([&](std::ostream& out) { output::write_season_csv(out, r); }));
      },
      py::arg("config"), py::arg("step_days") = 1.0, py::arg("from_") = "", py::arg("to") = "",
      py::arg("uncertainty") = py::none(), py::arg("pointing_tolerance") = py::none(),
      py::arg("progress") = py::none());

  m.def(
      "_params",
      [](const Case& c) { return job_parts(to_python(output::params_document(c)), output::params_text(c), ""); },
      py::arg("case"));

  m.def(
      "_init",
      [](const std::string& kind) {
        return py::make_tuple(std::string(config::template_config(kind)), std::string(config::template_command(kind)));
      },
      py::arg("kind"));
  m.attr("TEMPLATE_KINDS") = std::vector<std::string>(config::template_kinds.begin(), config::template_kinds.end());
}

}  // namespace sailcone::python
