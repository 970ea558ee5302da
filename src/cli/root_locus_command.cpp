// sailcone root-locus: the eigenvalue paths of one equilibrium's linear model as one control
// gain runs over a logarithmic range, with every crossing of the imaginary axis located
// (sailcone::root_locus); root_locus.json, root_locus.csv and the figure.
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/api/linear_analysis.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/output_set.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/output/linear_output.hpp"
#include "sailcone/periodic/forced_system.hpp"
#include "sailcone/plot/linear_plot.hpp"

namespace sailcone::cli {

namespace {

struct RootLocusArgs {
  std::string file;
  std::string gain;
  std::string from;
  std::string to;
  std::string points = "200";
  std::string spin;
  std::string target;
  std::string out_dir;
  bool json = false;
};

const std::vector<const char*> root_locus_outputs{"root_locus.json", "root_locus.csv", "root_locus.png",
                                                  "root_locus.svg"};

}  // namespace

Command add_root_locus_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<RootLocusArgs>();
  auto* sub = app.add_subcommand(
      "root-locus",
      "Eigenvalue paths of an equilibrium's linear model as a control gain changes, with each crossing "
      "of the imaginary axis located");
  sub->add_option("FILE", a->file, "Simulation config (docs/reference/config.md#simulation-config)")->required();
  sub->add_option("--gain", a->gain, "damping_gain [N m s/rad], potential_gain [N m/rad] or spin_gain [N m s]")
      ->required();
  sub->add_option("--from", a->from, "Lowest gain, > 0 (log-spaced)")->required();
  sub->add_option("--to", a->to, "Highest gain")->required();
  sub->add_option("--points", a->points, "Gains, 3 to 100000")->capture_default_str();
  sub->add_option("--target", a->target, "The equilibrium (e.g. III.A.2+; default: the control potential's target)");
  sub->add_option("--spin", a->spin,
                  "omega_n/omega_o of the equilibrium (default: the spin set point, else "
                  "simulation.initial.spin_ratio)");
  sub->add_flag("--json", a->json, "Print a sailcone.root_locus JSON document");
  sub->add_option("--out", a->out_dir, "Write root_locus.json, root_locus.csv and root_locus.png/.svg to DIR");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  Command c;
  c.app = sub;
  c.flags = {{"file", "FILE"},       {"gain", "--gain"},     {"from", "--from"},       {"to", "--to"},
             {"points", "--points"}, {"target", "--target"}, {"spin_ratio", "--spin"}, {"json", "--json"},
             {"out", "--out"},       {"force", "--force"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream&) {
    RootLocusRequest q;
    q.locus.gain = linear::parse_gain(a->gain, "gain");
    q.locus.from = parse_finite_value("--from", a->from, linear::gain_unit(q.locus.gain));
    q.locus.to = parse_finite_value("--to", a->to, linear::gain_unit(q.locus.gain));
    q.locus.points = static_cast<std::size_t>(parse_count("--points", a->points, 3, 100000));
    if (!a->target.empty()) q.target = a->target;
    if (!a->spin.empty()) q.spin_ratio = parse_finite("--spin", a->spin);
    q.validate();
    const config::SimulationSpec spec = config::load_simulation_file(a->file);
    (void)periodic::ForcedSystem(spec.plant);  // refuses a tilt or an asymmetric body before any work
    OutputSet set(a->out_dir, root_locus_outputs, ctx);
    if (ctx.validate_only) return exit_success;
    // The analysis first: a refused target (exit 2) must leave no directory behind.
    const RootLocusAnalysis r = root_locus(spec, q);
    set.open();
    const std::filesystem::path& dir = set.dir();
    const std::string text = output::document_text(output::root_locus_document(spec, r), "root_locus.json");
    if (set.active()) {
      write_json_and_csv(dir, "root_locus", text, [&](std::ostream& csv) { output::write_root_locus_csv(csv, r); });
      plot::write_root_locus_plot(r, plot_title(spec.c.description, a->file), dir);
      set.close();
    }
    if (a->json) {
      out << text;
    } else {
      out << output::root_locus_text(r);
      if (!a->out_dir.empty())
        out << fmt::format("wrote {}/root_locus.json, root_locus.csv, root_locus.png/.svg\n", a->out_dir);
    }
    return r.locus.points.empty() ? exit_analysis_failure : exit_success;
  };
  return c;
}

}  // namespace sailcone::cli
