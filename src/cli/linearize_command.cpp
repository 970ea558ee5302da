// sailcone linearize: the linear model, modal table and loop margins of every equilibrium of a
// simulate config with its controls, or the Floquet tables of its periodic responses
// (sailcone::linearize); linear.json, modes.csv, linear.mat and the Bode figure.
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/api/linear_analysis.hpp"
#include "sailcone/api/simulation_run.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/output_set.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/linear_output.hpp"
#include "sailcone/output/mat_file.hpp"
#include "sailcone/periodic/forced_system.hpp"
#include "sailcone/plot/linear_plot.hpp"

namespace sailcone::cli {

namespace {

struct LinearizeArgs {
  std::string file;
  std::string spin;
  std::string target;
  std::string out_dir;
  bool json = false;
};

const std::vector<const char*> linearize_outputs{"linear.json", "modes.csv", "linear.mat", "bode.png", "bode.svg"};

}  // namespace

Command add_linearize_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<LinearizeArgs>();
  auto* sub =
      app.add_subcommand("linearize",
                         "State-space model (A, B, C, D), modal table and loop margins of every equilibrium with the "
                         "config's controls; Floquet tables of the periodic responses when the sun is off the normal");
  sub->add_option("FILE", a->file, "Simulation config (docs/reference/config.md#simulation-config)")->required();
  sub->add_option("--spin", a->spin,
                  "omega_n/omega_o of the equilibria (default: the spin set point, else "
                  "simulation.initial.spin_ratio)");
  sub->add_option("--target", a->target, "Only this equilibrium (e.g. III.A.2+)");
  sub->add_flag("--json", a->json, "Print a sailcone.linear JSON document");
  sub->add_option("--out", a->out_dir, "Write linear.json, modes.csv, linear.mat and bode.png/.svg to DIR");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  Command c;
  c.app = sub;
  c.flags = {{"file", "FILE"},   {"spin_ratio", "--spin"}, {"target", "--target"},
             {"json", "--json"}, {"out", "--out"},         {"force", "--force"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream&) {
    LinearizeOptions o;
    if (!a->spin.empty()) o.spin_ratio = parse_finite("--spin", a->spin);
    if (!a->target.empty()) o.target = a->target;
    o.validate();
    const config::SimulationSpec spec = config::load_simulation_file(a->file);
    (void)periodic::ForcedSystem(spec.plant);  // refuses a tilt or an asymmetric body before any work
    OutputSet set(a->out_dir, linearize_outputs, ctx);
    if (ctx.validate_only) return exit_success;
    if (!linear::autonomous(spec.plant)) (void)check_simulation_cost(spec);
    // The analysis first: a refused target (exit 2) must leave no directory behind.
    const LinearAnalysis r = linearize(spec, o);
    set.open();
    const std::filesystem::path& dir = set.dir();
    const std::string text = output::document_text(output::linear_document(spec, r), "linear.json");
    if (set.active()) {
      std::vector<std::string> written{"linear.json", "modes.csv", "linear.mat"};
      output::write_file_atomically(dir / "linear.json", text);
      {
        output::AtomicFile csv(dir / "modes.csv");
        output::write_modes_csv(csv.stream(), r);
        csv.commit();
      }
      output::write_linear_mat(dir / "linear.mat", r);
      if (r.primary && r.equilibria[*r.primary].margins) {
        plot::write_bode_plot(r.equilibria[*r.primary], plot_title(spec.c.description, a->file), dir);
        written.push_back("bode.png");
        written.push_back("bode.svg");
      }
      set.close(written);
    }
    if (a->json) {
      out << text;
    } else {
      out << output::linear_text(r);
      if (!a->out_dir.empty())
        out << fmt::format("wrote {}/linear.json, modes.csv, linear.mat{}\n", a->out_dir,
                           r.primary && r.equilibria[*r.primary].margins ? ", bode.png/.svg" : "");
    }
    return r.equilibria.empty() && r.responses.empty() ? exit_analysis_failure : exit_success;
  };
  return c;
}

}  // namespace sailcone::cli
