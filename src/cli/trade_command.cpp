// sailcone trade: a trade study (sailcone::jobs::trade_study), its summary and maps; under
// mpirun the points are split across the ranks.
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/jobs/trade_study.hpp"
#include "sailcone/output/manifest.hpp"
#include "sailcone/output/trade_output.hpp"
#include "sailcone/plot/trade_maps.hpp"
#include "sailcone/trade/mpi_transport.hpp"

namespace sailcone::cli {

namespace {
struct TradeArgs {
  std::string file;
  std::string out_dir = "out";
  std::string threads;
  bool resume = false;
};
}  // namespace

Command add_trade_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<TradeArgs>();
  auto* sub = app.add_subcommand("trade",
                                 "Trade study over a design space: DIR/points.jsonl (one record per design "
                                 "point), summary.json, maps (docs/reference/config.md#trade-config)");
  sub->add_option("FILE", a->file, "Trade config (docs/reference/config.md#trade-config)")->required();
  sub->add_option("--out", a->out_dir, "Output directory (default out)");
  sub->add_option("--threads", a->threads, "Worker threads (default: all cores)");
  sub->add_flag("--resume", a->resume, "Continue a killed study in --out (the config must be unchanged)");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out (start over)");
  Command c;
  c.app = sub;
  c.flags = {
      {"file", "FILE"}, {"out", "--out"}, {"threads", "--threads"}, {"resume", "--resume"}, {"force", "--force"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    const config::TradeConfig tc = config::load_trade_file(a->file);
    jobs::TradeStudyOptions options;
    options.threads = a->threads.empty() ? 0u : static_cast<unsigned>(parse_count("--threads", a->threads, 1, 1024));
    options.resume = a->resume;
    options.force = ctx.force;
    options.out_dir = a->out_dir;
    options.validate();
    const char* world = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (!trade::mpi_built() && world && std::string(world) != "1") {
      throw input_error(
          "mpirun: this sailcone was built without MPI (configure with -DSAILCONE_MPI=ON); every "
          "rank would run the whole study");
    }
    if (ctx.validate_only) return exit_success;
    options.progress = progress_bar(err);
    options.error_stream = &err;
    options.on_dropped = [&out](std::size_t dropped, const std::string& why) {
      out << fmt::format("resume: dropped {} record line{} that could not be verified ({}); recomputing them\n",
                         dropped, dropped == 1 ? "" : "s", why);
    };
    options.on_start = [&out](std::size_t resumed, std::size_t total) {
      if (resumed > 0) out << fmt::format("resuming: {} of {} points already recorded\n", resumed, total);
    };
    options.mpi_abort_status = exit_analysis_failure;
    // The maps are drawn while the study syncs its two large files to disk.
    std::vector<std::string> plots;
    options.on_summary = [&](const trade::TradeSummary& summary, const trade::TorqueProfile& profile) {
      plots = plot::write_trade_plots(tc, summary, profile, options.out_dir);
    };
    const jobs::TradeStudyResult r = jobs::trade_study(tc, options);
    if (r.setup_failed_on_root) return exit_bad_input;
    if (!r.root) return exit_success;
    std::vector<std::string> files{"points.jsonl", "points.csv", "summary.json"};
    for (const auto& n : plots) files.insert(files.end(), {n + ".png", n + ".svg"});
    const std::map<std::string, std::string> hashed{{"points.jsonl", r.records_sha256}, {"points.csv", r.table_sha256}};
    output::write_manifest(options.out_dir, files, ctx.command, hashed);
    out << output::trade_summary_text(tc, *r.summary, *r.profile);
    out << fmt::format("evaluated {} points in {:.3f} s ({} process{}, {} threads each)\n", r.evaluated, r.seconds,
                       r.ranks, r.ranks > 1 ? "es" : "",
                       options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency()));
    std::string names;
    for (const auto& n : plots) names += ", " + n + ".png/.svg";
    out << fmt::format("wrote {}/points.jsonl, points.csv, summary.json{}\n", a->out_dir, names);
    return exit_success;
  };
  return c;
}

}  // namespace sailcone::cli
