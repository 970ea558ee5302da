// sailcone periodic: every orbit-periodic response of a simulate config, with its Floquet
// verdict (sailcone::periodic_responses).
#include <algorithm>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/api/quasi_periodic_response.hpp"
#include "sailcone/api/simulation_run.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/output_set.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/cli/periodic_set.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/periodic_output.hpp"
#include "sailcone/output/quasi_periodic_output.hpp"
#include "sailcone/plot/quasi_periodic_plot.hpp"

namespace sailcone::cli {

namespace {

struct PeriodicArgs {
  std::string file;
  std::string out_dir;
  std::string threads;
  bool json = false;
};

const std::vector<const char*> periodic_outputs{"periodic.json",     "periodic.csv",       "periodic_path.png",
                                                "periodic_path.svg", "periodic_error.png", "periodic_error.svg"};

}  // namespace

Command add_periodic_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<PeriodicArgs>();
  auto* sub = app.add_subcommand(
      "periodic",
      "Orbit-periodic attitude responses of a simulate config (sun off the normal, misaligned controls) "
      "and their Floquet stability");
  sub->add_option("FILE", a->file, "Simulation config (docs/reference/config.md#simulation-config)")->required();
  sub->add_flag("--json", a->json, "Print a sailcone.periodic JSON document");
  sub->add_option("--out", a->out_dir, "Write periodic.json, periodic.csv and plots to DIR");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  sub->add_option("--threads", a->threads,
                  "Worker threads for the starts (default: all cores; the result is the same)");
  Command c;
  c.app = sub;
  c.flags = {{"file", "FILE"}, {"json", "--json"}, {"out", "--out"}, {"force", "--force"}, {"threads", "--threads"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    const config::SimulationSpec spec = config::load_simulation_file(a->file);
    PeriodicAnalysisOptions options;
    if (!a->threads.empty()) options.threads = static_cast<unsigned>(parse_count("--threads", a->threads, 1, 1024));
    options.validate();
    OutputSet set(a->out_dir, periodic_outputs, ctx);
    if (ctx.validate_only) return exit_success;
    if (!quasi_periodic_reason(spec.plant).empty()) {
      // A tilt or an asymmetric body: no orbit-periodic response exists; the long simulation.
      const QuasiPeriodicOptions qo;
      qo.validate();
      (void)check_simulation_cost(spec);
      set.open();
      const QuasiPeriodicResponse q = quasi_periodic_response(spec, qo);
      const std::string text = output::document_text(output::quasi_periodic_document(spec, q, qo), "periodic.json");
      if (set.active()) {
        write_json_and_csv(set.dir(), "periodic", text,
                           [&](std::ostream& csv) { output::write_quasi_periodic_csv(csv, q); });
        if (q.last_window.empty()) {
          set.close({"periodic.json", "periodic.csv"});
        } else {
          plot::write_quasi_periodic_plots(q, plot_title(spec.c.description, a->file), set.dir());
          set.close();
        }
      }
      if (a->json) {
        out << text;
      } else {
        out << output::quasi_periodic_text(q);
        if (!a->out_dir.empty()) {
          out << fmt::format("wrote {}/periodic.json, periodic.csv{}\n", a->out_dir,
                             q.last_window.empty() ? " (no samples: no figures)"
                                                   : ", periodic_path.png/.svg, periodic_error.png/.svg");
        }
      }
      return q.verdict == QuasiPeriodicVerdict::stable ? exit_success : exit_analysis_failure;
    }
    (void)check_simulation_cost(spec);
    set.open();
    options.progress = progress_bar(err);  // on a terminal only
    const PeriodicAnalysis r = periodic_responses(spec, options);
    const output::ojson doc = output::periodic_document(spec, r, options);
    const std::string text = output::document_text(doc, "periodic.json");
    write_periodic_set(set, r, text, plot_title(spec.c.description, a->file));
    if (a->json) {
      out << text;
    } else {
      out << output::periodic_text(r);
      if (!a->out_dir.empty()) {
        out << fmt::format(
            "wrote {}/periodic.json, periodic.csv{}\n", a->out_dir,
            r.responses.empty() ? " (no response: no figures)" : ", periodic_path.png/.svg, periodic_error.png/.svg");
      }
    }
    return r.responses.empty() ? exit_analysis_failure : exit_success;
  };
  return c;
}

}  // namespace sailcone::cli
