// sailcone simulate: one attitude simulation (sailcone::simulate) or, with --monte-carlo,
// the config's Monte Carlo study (sailcone::monte_carlo).
#include <filesystem>
#include <limits>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/api/simulation_run.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/manifest.hpp"
#include "sailcone/output/simulation_output.hpp"
#include "sailcone/plot/monte_carlo_plot.hpp"
#include "sailcone/plot/simulation_plot.hpp"

namespace sailcone::cli {

namespace {

struct SimulateArgs {
  std::string file;
  std::string out_dir = "out";
  bool monte_carlo = false;
  std::string runs;
  std::string seed;
  std::string threads;
  std::string path_view = "zoom";
  bool log_scale = false;
  bool linear_error = false;
};

int run_monte_carlo(const SimulateArgs& a, const RunContext& ctx, std::ostream& out, std::ostream& err) {
  const config::SimulationSpec spec = config::load_simulation_file(a.file);
  MonteCarloOptions options;
  if (!spec.monte_carlo) throw input_error("--monte-carlo: the config has no simulation.monte_carlo object");
  if (!a.runs.empty()) options.runs = static_cast<std::size_t>(parse_count("--runs", a.runs, 1, 1'000'000));
  if (!a.seed.empty()) {
    options.seed = static_cast<std::uint64_t>(parse_count("--seed", a.seed, 0, std::numeric_limits<long long>::max()));
  }
  options.threads = a.threads.empty() ? 0u : static_cast<unsigned>(parse_count("--threads", a.threads, 1, 1024));
  options.validate(spec);
  const std::filesystem::path dir(a.out_dir);
  const std::vector<const char*> outputs{"monte_carlo.json", "monte_carlo.csv", "monte_carlo.png", "monte_carlo.svg"};
  output::refuse_existing_outputs(dir, outputs, ctx.force);
  if (ctx.validate_only) return exit_success;
  const output::DirectoryLock lock = output::prepare_output_directory(dir, "out");
  output::refuse_existing_outputs(dir, outputs, ctx.force);  // again, now that no one else writes
  output::begin_output_set(dir, ctx.force);
  options.progress = progress_bar(err);
  const MonteCarloRun r = monte_carlo(spec, options);
  output::write_file_atomically(dir / "monte_carlo.json",
                                output::document_text(output::monte_carlo_document(spec, r), "monte_carlo.json"));
  {
    output::AtomicFile csv(dir / "monte_carlo.csv");
    output::write_monte_carlo_csv(csv.stream(), r);
    csv.commit();
  }
  plot::write_monte_carlo_plot(r, spec.c.description, dir / "monte_carlo.png", dir / "monte_carlo.svg");
  output::write_manifest(dir, {outputs.begin(), outputs.end()}, ctx.command);
  out << output::monte_carlo_text(r);
  out << fmt::format("wrote {}/monte_carlo.json, monte_carlo.csv, monte_carlo.png/.svg\n", a.out_dir);
  return exit_success;
}

int run_simulate(const SimulateArgs& a, const RunContext& ctx, std::ostream& out) {
  config::SimulationSpec spec = config::load_simulation_file(a.file);
  const std::filesystem::path dir(a.out_dir);
  const std::vector<const char*> outputs{"trajectory.csv",     "trajectory.json", "metrics.json",
                                         "path.png",           "path.svg",        "pointing_error.png",
                                         "pointing_error.svg", "torques.png",     "torques.svg"};
  if (a.path_view != "zoom" && a.path_view != "full") {
    throw input_error(fmt::format("--path-view: must be zoom or full, got '{}'", a.path_view));
  }
  output::refuse_existing_outputs(dir, outputs, ctx.force);
  if (ctx.validate_only) return exit_success;
  (void)check_simulation_cost(spec);  // a run of hours is refused before anything is written
  const output::DirectoryLock lock = output::prepare_output_directory(dir, "out");
  output::refuse_existing_outputs(dir, outputs, ctx.force);  // again, now that no one else writes
  output::begin_output_set(dir, ctx.force);
  const SimulationResult r = simulate(spec);
  spec.metrics = r.metrics_options;  // the documents state the reference actually used
  {
    output::AtomicFile csv(dir / "trajectory.csv");
    output::write_trajectory_csv(csv.stream(), r.trajectory);
    csv.commit();
  }
  {
    output::AtomicFile js(dir / "trajectory.json");
    output::write_trajectory_json(js.stream(), spec, r.trajectory);
    js.commit();
  }
  output::write_file_atomically(dir / "metrics.json",
                                output::document_text(output::metrics_document(spec, r.metrics), "metrics.json"));
  plot::SimulationPlotOptions plot_options = plot::simulation_plot_options(r.metrics_options);
  plot_options.path_view = a.path_view == "full" ? plot::PathView::full : plot::PathView::zoom;
  plot_options.log_scale = a.log_scale;
  plot_options.linear_error = a.linear_error;
  plot::write_simulation_plots(r.trajectory, spec.c.description.empty() ? a.file : spec.c.description, plot_options,
                               dir);
  output::write_manifest(dir, {outputs.begin(), outputs.end()}, ctx.command);
  out << output::metrics_text(r.metrics);
  out << fmt::format(
      "wrote {}/trajectory.csv, trajectory.json, metrics.json, path.png/.svg, pointing_error.png/.svg, "
      "torques.png/.svg\n",
      a.out_dir);
  return exit_success;
}

}  // namespace

Command add_simulate_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<SimulateArgs>();
  auto* sub =
      app.add_subcommand("simulate", "Simulate the attitude (Eq. 1) with its controls; time series, metrics and plots");
  sub->add_option("FILE", a->file, "Simulation config (docs/reference/config.md#simulation-config)")->required();
  sub->add_option("--out", a->out_dir, "Output directory (default out)");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  sub->add_flag("--monte-carlo", a->monte_carlo,
                "Run the config's simulation.monte_carlo instead: DIR/monte_carlo.json and monte_carlo.csv");
  sub->add_option("--path-view", a->path_view,
                  "path.png: 'zoom' (the motion in degrees, the full sphere in an inset) or 'full' (the whole sphere)")
      ->type_name("zoom|full")
      ->capture_default_str();
  sub->add_flag("--log-scale", a->log_scale,
                "torques.png on a logarithmic axis (pointing_error.png always is, unless --linear-error)");
  sub->add_flag("--linear-error", a->linear_error, "pointing_error.png on a linear axis (default: logarithmic)");
  sub->add_option("--runs", a->runs, "Monte Carlo: number of runs (overrides the config)");
  sub->add_option("--seed", a->seed, "Monte Carlo: seed (overrides the config)");
  sub->add_option("--threads", a->threads, "Monte Carlo: worker threads (default: all cores)");
  Command c;
  c.app = sub;
  c.flags = {{"file", "FILE"},
             {"out", "--out"},
             {"force", "--force"},
             {"monte_carlo", "--monte-carlo"},
             {"runs", "--runs"},
             {"seed", "--seed"},
             {"threads", "--threads"},
             {"path_view", "--path-view"},
             {"log_scale", "--log-scale"},
             {"linear_error", "--linear-error"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    if (!a->monte_carlo) {
      // These only steer a Monte Carlo study: ignoring them would let a typo pass unseen.
      for (const auto& [flag, value] :
           {std::pair{"--runs", &a->runs}, std::pair{"--seed", &a->seed}, std::pair{"--threads", &a->threads}}) {
        if (!value->empty()) {
          throw input_error(fmt::format("{}: applies only with --monte-carlo, got '{}'", flag, *value));
        }
      }
    }
    if (a->monte_carlo) {
      // These only steer one run's figures: a Monte Carlo study draws none of them.
      if (a->path_view != "zoom") {
        throw input_error(fmt::format("--path-view: applies only without --monte-carlo, got '{}'", a->path_view));
      }
      if (a->log_scale) throw input_error("--log-scale: applies only without --monte-carlo");
      if (a->linear_error) throw input_error("--linear-error: applies only without --monte-carlo");
    }
    return a->monte_carlo ? run_monte_carlo(*a, ctx, out, err) : run_simulate(*a, ctx, out);
  };
  return c;
}

}  // namespace sailcone::cli
