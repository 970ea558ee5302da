// sailcone min-damping: the minimum damping gain that keeps the target stable under a
// control-torque misalignment, or with --rotation-from/--rotation-to the stability boundary
// in the (misalignment rotation, k_d) plane (sailcone::minimum_damping_gain).
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/api/min_damping.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/output_set.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/config/json_reader.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/min_damping_output.hpp"
#include "sailcone/plot/min_damping_plot.hpp"

namespace sailcone::cli {

namespace {

struct MinDampingArgs {
  std::string file;
  std::string gain_from;
  std::string gain_to;
  std::string rotation_from;
  std::string rotation_to;
  std::string points = "13";
  std::string max_points = "400";
  std::string out_dir;
  bool json = false;
};

const std::vector<const char*> min_damping_outputs{"min_damping.json", "min_damping.csv", "min_damping.png",
                                                   "min_damping.svg"};

}  // namespace

Command add_min_damping_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<MinDampingArgs>();
  auto* sub = app.add_subcommand(
      "min-damping",
      "Minimum damping gain k_d keeping the target stable under a control-torque misalignment; with "
      "--rotation-from/--rotation-to, the stability boundary in the (misalignment rotation, k_d) plane");
  sub->add_option("FILE", a->file, "Simulation config (docs/reference/config.md#simulation-config)")->required();
  sub->add_option("--gain-from", a->gain_from, "Lowest k_d searched [N m s/rad] (default: --gain-to / 1000)");
  sub->add_option("--gain-to", a->gain_to,
                  "Highest k_d searched [N m s/rad] (default: 10 x the config's damping_gain)");
  sub->add_option("--rotation-from", a->rotation_from, "First misalignment rotation about n [deg] of a boundary");
  sub->add_option("--rotation-to", a->rotation_to, "Last misalignment rotation about n [deg] of a boundary");
  sub->add_option("--points", a->points, "Rotations of a boundary, 2 to 1000")->capture_default_str();
  sub->add_option("--max-points", a->max_points, "Branch points per continuation in k_d, 2 to 10000")
      ->capture_default_str();
  sub->add_flag("--json", a->json, "Print a sailcone.min_damping JSON document");
  sub->add_option("--out", a->out_dir, "Write min_damping.json, min_damping.csv and the plot to DIR");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  Command c;
  c.app = sub;
  c.flags = {{"file", "FILE"},         {"gain_from", "--gain-from"},
             {"gain_to", "--gain-to"}, {"rotations", "--rotation-from/--rotation-to"},
             {"points", "--points"},   {"max_points", "--max-points"},
             {"json", "--json"},       {"out", "--out"},
             {"force", "--force"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    MinDampingOptions o;
    if (!a->gain_from.empty()) o.gain_from = parse_positive("--gain-from", a->gain_from, "N m s/rad", false);
    if (!a->gain_to.empty()) o.gain_to = parse_positive("--gain-to", a->gain_to, "N m s/rad", false);
    o.max_points = static_cast<std::size_t>(parse_count("--max-points", a->max_points, 2, 10000));
    if (a->rotation_from.empty() != a->rotation_to.empty()) {
      throw input_error("--rotation-from/--rotation-to: give both for a boundary, or neither");
    }
    if (!a->rotation_from.empty()) {
      const double r0 = parse_finite_value("--rotation-from", a->rotation_from, "deg");
      const double r1 = parse_finite_value("--rotation-to", a->rotation_to, "deg");
      o.rotations = rotation_sweep(r0, r1, static_cast<std::size_t>(parse_count("--points", a->points, 2, 1000)));
    }
    o.validate();
    const config::SimulationDocument config(config::read_json_file(a->file, "file"), a->file);
    const config::SimulationSpec spec = config.spec();
    (void)damping_gain_range(spec, o);  // an empty range is refused before anything is written
    OutputSet set(a->out_dir, min_damping_outputs, ctx);
    if (ctx.validate_only) return exit_success;
    set.open();
    const std::filesystem::path& dir = set.dir();
    o.progress = progress_bar(err);  // on a terminal only
    const MinDampingResult r = minimum_damping_gain(config, o);
    const std::string text = output::document_text(output::min_damping_document(spec, r), "min_damping.json");
    if (set.active()) {
      output::write_file_atomically(dir / "min_damping.json", text);
      {
        output::AtomicFile csv(dir / "min_damping.csv");
        output::write_min_damping_csv(csv.stream(), r);
        csv.commit();
      }
      const std::string title = plot_title(spec.c.description, a->file);
      plot::write_min_damping_plot(r, title, dir);
      set.close();
    }
    if (a->json) {
      out << text;
    } else {
      out << output::min_damping_text(r);
      if (!a->out_dir.empty())
        out << fmt::format("wrote {}/min_damping.json, min_damping.csv, min_damping.png/.svg\n", a->out_dir);
    }
    return exit_success;
  };
  return c;
}

}  // namespace sailcone::cli
