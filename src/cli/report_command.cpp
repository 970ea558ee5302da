// sailcone report FILE [--out DIR] [--force]: the design-review page (jobs::write_design_report).
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/output_set.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/jobs/design_report.hpp"

namespace sailcone::cli {

namespace {
struct ReportArgs {
  std::string file;
  std::string out_dir = "report";
  std::string points;
  std::string threads;
  bool resume = false;
};
}  // namespace

Command add_report_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<ReportArgs>();
  auto* sub = app.add_subcommand("report",
                                 "One self-contained HTML page for a design review: DIR/report.html with "
                                 "the case, the equilibria, k_min, the simulation and the trade maps");
  sub->add_option("FILE", a->file,
                  "Config: a case, optionally with a simulation and a trade section "
                  "(docs/reference/config.md)")
      ->required();
  sub->add_option("--out", a->out_dir, "Output directory (default report)");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  sub->add_flag("--resume", a->resume,
                "Continue a killed report in --out: its trade study goes on from the points "
                "already journalled (the config must be unchanged)");
  sub->add_option("--points", a->points,
                  "Spin grid points of the diagram and the k_min curves, 2 to 100000 (default 801)");
  sub->add_option("--threads", a->threads, "Trade study worker threads (default: all cores)");
  Command c;
  c.app = sub;
  c.flags = {{"file", "FILE"},       {"out", "--out"},         {"force", "--force"},
             {"points", "--points"}, {"threads", "--threads"}, {"resume", "--resume"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    jobs::DesignReportOptions o;
    if (!a->points.empty())
      o.bifurcation_points = static_cast<std::size_t>(parse_count("--points", a->points, 2, 100'000));
    if (!a->threads.empty()) o.threads = static_cast<unsigned>(parse_count("--threads", a->threads, 1, 1024));
    o.resume = a->resume;
    if (a->resume && ctx.force) throw input_error("--resume: cannot be combined with --force (which starts over)");
    o.validate();
    jobs::check_design_report_config(a->file);  // every section refused before anything is written
    // A resumed report replaces the figures and page its killed run may have written.
    RunContext set_ctx = ctx;
    set_ctx.force = ctx.force || a->resume;
    OutputSet set(a->out_dir, jobs::design_report_outputs(), set_ctx);
    if (ctx.validate_only) return exit_success;
    set.open();
    o.progress = progress_bar(err);  // on a terminal only
    const jobs::DesignReportResult r = jobs::write_design_report(a->file, set.dir(), o);
    set.close(r.files);
    out << fmt::format("wrote {}/report.html ({} figures inlined{}{}) and its {} figure files\n", a->out_dir, r.figures,
                       r.simulation ? ", with the simulation" : "", r.trade ? ", with the trade study" : "",
                       r.files.size() - 1);
    return exit_success;
  };
  return c;
}

}  // namespace sailcone::cli
