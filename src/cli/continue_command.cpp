// sailcone continue: pseudo-arclength continuation of a periodic response in a config key
// (sailcone::continue_response), with its bifurcations; or, with --all-branches, every branch of
// equilibria reachable from the start (sailcone::continue_all_branches).
#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/api/bifurcation_curve.hpp"
#include "sailcone/api/continuation.hpp"
#include "sailcone/api/equilibrium_diagram.hpp"
#include "sailcone/api/quasi_periodic_response.hpp"
#include "sailcone/api/torus_continuation.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/output_set.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/config/json_reader.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/bifurcation_curve_output.hpp"
#include "sailcone/output/continuation_output.hpp"
#include "sailcone/output/equilibrium_diagram_output.hpp"
#include "sailcone/output/torus_continuation_output.hpp"
#include "sailcone/plot/bifurcation_curve_plot.hpp"
#include "sailcone/plot/equilibrium_diagram_plot.hpp"
#include "sailcone/plot/periodic_plot.hpp"
#include "sailcone/plot/torus_continuation_plot.hpp"

namespace sailcone::cli {

namespace {

struct ContinueArgs {
  std::string file;
  std::string parameter;
  std::string from;
  std::string to;
  std::string max_points = "200";
  std::string max_step = "0.1";
  std::string points = "41";
  std::string out_dir;
  std::string y = "error";
  std::string start;
  bool json = false;
  bool all_branches = false;
  bool switch_at_period_doubling = false;
  std::string parameter2;
  std::string from2;
  std::string to2;
  std::string follow;
};

const std::vector<const char*> continuation_outputs{"continuation.json", "continuation.csv", "continuation.png",
                                                    "continuation.svg"};
const std::vector<const char*> curve_outputs{"bifurcation_curve.json", "bifurcation_curve.csv", "bifurcation_curve.png",
                                             "bifurcation_curve.svg"};
const std::vector<const char*> all_branches_outputs{"all_branches.json", "all_branches.csv", "all_branches.png",
                                                    "all_branches.svg"};

/// What every form of the command does with its result: STEM.json (the document), STEM.csv and
/// the figure into the output set, then the document (--json) or the summary on stdout, with
/// what was written.
struct Written {
  std::string stem;     ///< continuation, all_branches, bifurcation_curve
  std::string json;     ///< the document's text
  std::string summary;  ///< the terminal summary
  std::function<void(std::ostream&)> csv;
  std::function<void(const std::filesystem::path&)> plot;
};

void finish(OutputSet& set, const Written& w, const ContinueArgs& a, std::ostream& out) {
  if (set.active()) {
    const std::filesystem::path& dir = set.dir();
    output::write_file_atomically(dir / (w.stem + ".json"), w.json);
    {
      output::AtomicFile csv(dir / (w.stem + ".csv"));
      w.csv(csv.stream());
      csv.commit();
    }
    w.plot(dir);
    set.close();
  }
  if (a.json) {
    out << w.json;
    return;
  }
  out << w.summary;
  if (!a.out_dir.empty()) {
    out << fmt::format("wrote {}/{}.json, {}.csv, {}.png/.svg\n", a.out_dir, w.stem, w.stem, w.stem);
  }
}

}  // namespace

Command add_continue_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<ContinueArgs>();
  auto* sub = app.add_subcommand("continue",
                                 "Follow a periodic response of a simulate config as a config key changes; folds, "
                                 "period doubling, Neimark-Sacker and Hopf points");
  sub->add_option("FILE", a->file, "Simulation config (docs/reference/config.md#simulation-config)")->required();
  sub->add_option("--parameter", a->parameter, "Config key path, e.g. simulation.imperfections.sun_offset_deg")
      ->required();
  sub->add_option("--from", a->from, "Start value (the key's unit)")->required();
  sub->add_option("--to", a->to, "End value")->required();
  sub->add_option("--max-points", a->max_points, "Branch points, 2 to 10000")->capture_default_str();
  sub->add_option("--points", a->points,
                  "On a quasi-periodic config (a torque tilt): the tori, equally spaced from --from to --to, 2 to "
                  "2001")
      ->capture_default_str();
  sub->add_option("--max-step", a->max_step, "Longest step, a fraction of |to - from| in [0.0001, 1]")
      ->capture_default_str();
  sub->add_option("--start", a->start,
                  "The response to continue: an equilibrium id (III.A.2+) or an index in `sailcone periodic`'s "
                  "list at --from (default: the one the simulation settles on)");
  sub->add_option("--y", a->y,
                  "Diagram ordinate: error (mean pointing error) or beta; with --all-branches cos_beta (the "
                  "default there) or beta")
      ->capture_default_str();
  sub->add_option("--parameter2", a->parameter2,
                  "A second config key: follow the bifurcation --follow names, found on the branch in --parameter, "
                  "in both keys (writes bifurcation_curve.json/.csv/.png/.svg)");
  sub->add_option("--follow", a->follow,
                  "With --parameter2: the bifurcation to follow (hopf, branch_point or nonsmooth_fold with the sun on "
                  "the normal, neimark_sacker or period_doubling with it off, fold in either case)");
  sub->add_option("--from2", a->from2, "With --parameter2: its range (default: its config value v +- max(|v|, 1))");
  sub->add_option("--to2", a->to2, "With --parameter2: the other end of its range");
  sub->add_flag("--all-branches", a->all_branches,
                "Trace every branch of equilibria reachable from the start (every equilibrium at --from, or "
                "--start's), switching at every branch point and border collision (the sun on the normal, no "
                "misalignment); writes all_branches.json/.csv/.png/.svg");
  sub->add_flag("--switch-at-period-doubling", a->switch_at_period_doubling,
                "At every period doubling found, switch onto the branch of responses of twice the period born "
                "there and follow it over the range, with its own Floquet multipliers (doubled_branches)");
  sub->add_flag("--json", a->json, "Print a sailcone.continuation JSON document");
  sub->add_option("--out", a->out_dir, "Write continuation.json, continuation.csv and the diagram to DIR");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  Command c;
  c.app = sub;
  c.flags = {{"file", "FILE"},
             {"parameter", "--parameter"},
             {"from", "--from"},
             {"to", "--to"},
             {"max_points", "--max-points"},
             {"max_step", "--max-step"},
             {"points", "--points"},
             {"start", "--start"},
             {"y", "--y"},
             {"json", "--json"},
             {"all_branches", "--all-branches"},
             {"switch_at_period_doubling", "--switch-at-period-doubling"},
             {"parameter2", "--parameter2"},
             {"from2", "--from2"},
             {"to2", "--to2"},
             {"follow", "--follow"},
             {"out", "--out"},
             {"force", "--force"}};
  c.run = [a, sub](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    ContinuationOptions o;
    o.parameter = a->parameter;
    o.start = a->start;
    o.from = parse_finite_value("--from", a->from, "in the unit of the --parameter key");
    o.to = parse_finite_value("--to", a->to, "in the unit of the --parameter key");
    o.max_points = static_cast<std::size_t>(parse_count("--max-points", a->max_points, 2, 10000));
    o.max_step = parse_finite_value("--max-step", a->max_step, "a fraction of |to - from|");
    o.switch_at_period_doubling = a->switch_at_period_doubling;
    if (a->switch_at_period_doubling && (a->all_branches || !a->parameter2.empty())) {
      throw input_error(
          "--switch-at-period-doubling: on one branch of periodic responses only, not with "
          "--all-branches or --parameter2");
    }
    if (!a->parameter2.empty() || !a->follow.empty() || !a->from2.empty() || !a->to2.empty()) {
      if (a->parameter2.empty()) throw input_error("--parameter2: --follow, --from2 and --to2 need it");
      if (a->all_branches) throw input_error("--all-branches: not with --parameter2");
      BifurcationCurveOptions bo;
      bo.parameter = a->parameter;
      bo.parameter2 = a->parameter2;
      bo.follow = a->follow.empty() ? std::string("hopf") : a->follow;
      bo.start = a->start;
      bo.from = parse_finite_value("--from", a->from, "in the unit of the --parameter key");
      bo.to = parse_finite_value("--to", a->to, "in the unit of the --parameter key");
      if (!a->from2.empty()) bo.from2 = parse_finite_value("--from2", a->from2, "in the unit of the --parameter2 key");
      if (!a->to2.empty()) bo.to2 = parse_finite_value("--to2", a->to2, "in the unit of the --parameter2 key");
      if (sub->get_option("--max-points")->count() > 0) {
        bo.max_points = static_cast<std::size_t>(parse_count("--max-points", a->max_points, 2, 10000));
      }
      if (sub->get_option("--max-step")->count() > 0) {
        bo.max_step = parse_finite_value("--max-step", a->max_step, "a fraction of each range");
      }
      bo.validate();
      const config::SimulationDocument config(config::read_json_file(a->file, "file"), a->file);
      const config::SimulationSpec spec = config.family(bo.parameter)(bo.from);
      (void)config.family(bo.parameter)(bo.to);
      (void)config.family(bo.parameter2);  // an unknown key is refused before any work
      OutputSet set(a->out_dir, curve_outputs, ctx);
      if (ctx.validate_only) return exit_success;
      set.open();
      const BifurcationCurveResult cr = continue_bifurcation_curve(config, bo);
      finish(
          set,
          {"bifurcation_curve",
           output::document_text(output::bifurcation_curve_document(spec, cr), "bifurcation_curve.json"),
           output::bifurcation_curve_text(cr), [&](std::ostream& os) { output::write_bifurcation_curve_csv(os, cr); },
           [&](const std::filesystem::path& dir) {
             plot::write_bifurcation_curve_plot(cr, plot_title(spec.c.description, a->file), dir);
           }},
          *a, out);
      return cr.curve.points.size() >= 2 || cr.neimark_sacker_curve.points.size() >= 2 ||
                     cr.cycle_fold_curve.points.size() >= 2 || cr.period_doubling_curve.points.size() >= 2
                 ? exit_success
                 : exit_analysis_failure;
    }
    const bool y_given = sub->get_option("--y")->count() > 0;
    if (a->all_branches) {
      if (!y_given) a->y = "cos_beta";
      if (a->y != "cos_beta" && a->y != "beta") {
        throw input_error(fmt::format("--y: with --all-branches must be cos_beta or beta, got '{}'", a->y));
      }
      // A diagram's branches are long (a closed loop through four branches of Fig. 4 takes
      // about 330 points at the diagram's step): the default is per branch and larger.
      if (sub->get_option("--max-points")->count() == 0) o.max_points = 5000;
    } else if (a->y != "error" && a->y != "beta") {
      throw input_error(fmt::format("--y: must be error or beta, got '{}'", a->y));
    }
    o.validate();
    const config::SimulationDocument config(config::read_json_file(a->file, "file"), a->file);
    // Both ends through the config's own validation: an unknown key, a non-number or a value
    // outside the key's range is refused here, before any work.
    const config::SimulationFamily family = config.family(o.parameter);
    const config::SimulationSpec spec = family(o.from);
    (void)family(o.to);
    if (!a->all_branches && !quasi_periodic_reason(spec.plant).empty()) {
      // A torque tilt or an asymmetric body: no periodic response; the invariant torus is followed.
      if (!a->start.empty()) {
        throw input_error(fmt::format(
            "--start: a quasi-periodic config ({}) has no periodic responses to choose from; its torus is the one the "
            "simulation settles on, got '{}'",
            quasi_periodic_reason(spec.plant).substr(0, quasi_periodic_reason(spec.plant).find(':')), a->start));
      }
      if (a->switch_at_period_doubling) {
        throw input_error(
            "--switch-at-period-doubling: for periodic responses, not for a quasi-periodic config's torus");
      }
      if (a->y != "error")
        throw input_error(fmt::format("--y: a torus continuation draws the error only, got '{}'", a->y));
      TorusContinuationOptions to;
      to.parameter = o.parameter;
      to.from = o.from;
      to.to = o.to;
      to.points = static_cast<std::size_t>(parse_count("--points", a->points, 2, 2001));
      to.validate();
      OutputSet set(a->out_dir, continuation_outputs, ctx);
      if (ctx.validate_only) return exit_success;
      set.open();
      to.progress = progress_bar(err);  // on a terminal only
      const TorusContinuationResult tr = continue_torus(config, to);
      finish(set,
             {"continuation",
              output::document_text(output::torus_continuation_document(spec, to, tr), "continuation.json"),
              output::torus_continuation_text(to, tr),
              [&](std::ostream& os) { output::write_torus_continuation_csv(os, tr); },
              [&](const std::filesystem::path& dir) {
                plot::write_torus_continuation_plot(tr, to.parameter, plot_title(spec.c.description, a->file), dir);
              }},
             *a, out);
      return tr.points.size() >= 2 ? exit_success : exit_analysis_failure;
    }
    (void)periodic::ForcedSystem(spec.plant);
    if (a->all_branches) {
      (void)equilibrium_problem(spec);  // refuses the forced and the misaligned case, naming the key
      (void)equilibrium_problem(family(o.to));
    }
    OutputSet set(a->out_dir, a->all_branches ? all_branches_outputs : continuation_outputs, ctx);
    if (ctx.validate_only) return exit_success;
    set.open();
    o.progress = progress_bar(err);  // on a terminal only
    if (a->all_branches) {
      const EquilibriumDiagramResult d = continue_all_branches(config, o);
      finish(
          set,
          {"all_branches", output::document_text(output::equilibrium_diagram_document(spec, d), "all_branches.json"),
           output::equilibrium_diagram_text(d), [&](std::ostream& os) { output::write_equilibrium_diagram_csv(os, d); },
           [&](const std::filesystem::path& dir) {
             plot::write_equilibrium_diagram_plot(d, a->y == "beta", plot_title(spec.c.description, a->file), dir);
           }},
          *a, out);
      const bool any = std::any_of(d.diagram.branches.begin(), d.diagram.branches.end(),
                                   [](const numeric::EquilibriumBranch& b) { return b.points.size() >= 2; });
      return any ? exit_success : exit_analysis_failure;
    }
    const ContinuationResult r = continue_response(config, o);
    finish(set,
           {"continuation", output::document_text(output::continuation_document(spec, o, r), "continuation.json"),
            output::continuation_text(o, r), [&](std::ostream& os) { output::write_continuation_csv(os, o, r); },
            [&](const std::filesystem::path& dir) {
              plot::write_continuation_plot(r, o.parameter, a->y == "beta", plot_title(spec.c.description, a->file),
                                            dir);
            }},
           *a, out);
    return r.points.size() >= 2 ? exit_success : exit_analysis_failure;
  };
  return c;
}

}  // namespace sailcone::cli
