// sailcone bifurcation: the Fig. 4 diagram (sailcone::bifurcation) as JSON, PNG and SVG.
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/bifurcation_table.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/manifest.hpp"
#include "sailcone/output/text_report.hpp"
#include "sailcone/plot/bifurcation_plot.hpp"

namespace sailcone::cli {

namespace {

struct BifurcationArgs {
  std::string config;
  std::string spin_min;
  std::string spin_max;
  std::string points = "2001";
  std::string out_dir = "out";
  std::string y_axis = "cos_beta";
  bool verify = false;
  std::string damping_gain;
};

}  // namespace

BifurcationOptions grid_options(const std::string& spin_min, const std::string& spin_max, const std::string& points) {
  BifurcationOptions o;
  o.points = static_cast<std::size_t>(parse_count("--points", points, 2, static_cast<long long>(max_grid_points)));
  if (!spin_min.empty()) o.spin_ratio_min = parse_finite("--spin-min", spin_min);
  if (!spin_max.empty()) o.spin_ratio_max = parse_finite("--spin-max", spin_max);
  return o;
}

Command add_bifurcation_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<BifurcationArgs>();
  auto* sub =
      app.add_subcommand("bifurcation", "All equilibria over a spin grid: DIR/bifurcation.json, .png, .svg (Fig. 4)");
  sub->add_option(
      "--config", a->config,
      "JSON config of the case (docs/reference/config.md#case-config); default: the embedded paper example");
  sub->add_option("--spin-min", a->spin_min, "Lowest omega_no/omega_o (default: -H, with H covering every branch end)");
  sub->add_option("--spin-max", a->spin_max, "Highest omega_no/omega_o (default: +H)");
  sub->add_option("--points", a->points, "Grid points, 2 to 1e7 (0 is added when inside)")->capture_default_str();
  sub->add_option("--out", a->out_dir, "Output directory (default out)");
  sub->add_option("--y", a->y_axis, "Diagram y axis: cos_beta or beta")->capture_default_str();
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  sub->add_flag("--verify", a->verify,
                "Add the numerical engine's verdicts (roots, Hessian, eigenvalues) and mark disagreements");
  sub->add_option("--damping-gain", a->damping_gain,
                  "k_d of Eq. (66) for the eigenvalues [N m s/rad] (default 3e-3, Figs. 5-7)");
  Command c;
  c.app = sub;
  c.flags = {{"config", "--config"},
             {"spin_ratio_min", "--spin-min"},
             {"spin_ratio_max", "--spin-max"},
             {"points", "--points"},
             {"out", "--out"},
             {"force", "--force"},
             {"verify", "--verify"},
             {"damping_gain", "--damping-gain"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    // Every input is validated before anything is created or written.
    const Case k = load_config(a->config);
    warn_outside_closed_form_scope(k, err);
    BifurcationOptions options = grid_options(a->spin_min, a->spin_max, a->points);
    options.verify = a->verify;
    options.damping_gain = parse_damping_gain(a->damping_gain);
    options.validate(k);
    plot::YAxis axis = plot::YAxis::cos_beta;
    if (a->y_axis == "beta")
      axis = plot::YAxis::beta;
    else if (a->y_axis != "cos_beta")
      throw input_error(fmt::format("--y: must be one of cos_beta, beta, got '{}'", a->y_axis));
    const std::filesystem::path dir(a->out_dir);
    const std::vector<const char*> outputs{"bifurcation.json", "bifurcation.csv", "bifurcation.png", "bifurcation.svg"};
    output::refuse_existing_outputs(dir, outputs, ctx.force);
    if (ctx.validate_only) return exit_success;
    const output::DirectoryLock lock = output::prepare_output_directory(dir, "out");
    output::refuse_existing_outputs(dir, outputs, ctx.force);  // again, now that no one else writes
    output::begin_output_set(dir, ctx.force);
    const BifurcationResult r = bifurcation(k, options);
    output::require_free_space(dir, output::estimate_bifurcation_document_bytes(k, r) + 2'000'000,
                               "bifurcation.json with its two figures");
    {
      output::AtomicFile json(dir / "bifurcation.json");
      output::write_bifurcation_document(json.stream(), k, r);
      json.commit();
    }
    {
      output::AtomicFile csv(dir / "bifurcation.csv");
      output::write_bifurcation_csv(csv.stream(), r);
      csv.commit();
    }
    plot::BifurcationPlotOptions plot_options;
    plot_options.y_axis = axis;
    plot::write_bifurcation_plot(k, r, plot_options, dir / "bifurcation.png", dir / "bifurcation.svg");
    output::write_manifest(dir, {outputs.begin(), outputs.end()}, ctx.command);
    out << output::bifurcation_summary_text(k, r);
    if (r.closed_form && r.verification) out << output::verification_text(*r.verification);
    out << fmt::format("wrote {}, {}, {}, {}\n", (dir / "bifurcation.json").string(),
                       (dir / "bifurcation.csv").string(), (dir / "bifurcation.png").string(),
                       (dir / "bifurcation.svg").string());
    return exit_success;
  };
  return c;
}

}  // namespace sailcone::cli
