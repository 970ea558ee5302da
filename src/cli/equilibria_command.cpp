// sailcone equilibria: every equilibrium at one spin (sailcone::analyze_spin).
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/api/spin_analysis.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/output_set.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/text_report.hpp"
#include "sailcone/plot/sphere_plot.hpp"

namespace sailcone::cli {

namespace {
struct EquilibriaArgs {
  std::string config;
  std::string spin;
  bool json = false;
  bool verify = false;
  std::string damping_gain;
  std::string out_dir;
};

const std::vector<const char*> equilibria_outputs{"equilibria.json", "sphere.png", "sphere.svg"};
}  // namespace

Command add_equilibria_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<EquilibriaArgs>();
  auto* sub = app.add_subcommand("equilibria", "Every equilibrium at one spin, with margins");
  sub->add_option(
      "--config", a->config,
      "JSON config of the case (docs/reference/config.md#case-config); default: the embedded paper example");
  sub->add_option("--spin", a->spin, "Inertial spin omega_no/omega_o")->required();
  sub->add_flag("--json", a->json, "Print a sailcone.equilibria JSON document");
  sub->add_flag("--verify", a->verify, "Add the numerical engine's verdicts");
  sub->add_option("--damping-gain", a->damping_gain,
                  "k_d of Eq. (66) for the eigenvalues [N m s/rad] (default 3e-3, Figs. 5-7)");
  sub->add_option("--out", a->out_dir,
                  "Write equilibria.json and the equilibrium sphere (sphere.png/.svg: Fig. 3 with this spin's "
                  "equilibria marked) here");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  Command c;
  c.app = sub;
  c.flags = {{"config", "--config"}, {"spin_ratio", "--spin"}, {"damping_gain", "--damping-gain"},
             {"verify", "--verify"}, {"out", "--out"},         {"force", "--force"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    const Case k = load_config(a->config);
    warn_outside_closed_form_scope(k, err);
    const double spin = parse_finite("--spin", a->spin);
    SpinOptions options;
    options.verify = a->verify;
    options.damping_gain = parse_damping_gain(a->damping_gain);
    options.validate();
    OutputSet set(a->out_dir, equilibria_outputs, ctx);
    if (ctx.validate_only) return exit_success;
    set.open();
    const SpinAnalysis s = analyze_spin(k, spin, options);
    if (set.active()) {
      output::write_file_atomically(set.dir() / "equilibria.json",
                                    output::document_text(output::equilibria_document(k, s), "equilibria.json"));
      plot::write_sphere_plot(k, s, set.dir() / "sphere.png", set.dir() / "sphere.svg");
      set.close();
    }
    if (a->json)
      out << output::document_text(output::equilibria_document(k, s), "equilibria");
    else
      out << output::equilibria_text(k, s);
    if (set.active()) out << fmt::format("wrote {}/equilibria.json, sphere.png/.svg\n", a->out_dir);
    return exit_success;
  };
  return c;
}

}  // namespace sailcone::cli
