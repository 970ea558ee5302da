// sailcone season: a placed orbit's year (or any span of dates): the sun's angle to the orbit
// normal, the eclipse fraction, the periodic response continued from date to date and its
// raising rate (sailcone::season_sweep).
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sailcone/api/season_analysis.hpp"
#include "sailcone/api/simulation_run.hpp"
#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/solar_ephemeris.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/output_set.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/config/json_reader.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/season_output.hpp"
#include "sailcone/plot/season_plot.hpp"

namespace sailcone::cli {

namespace {

struct SeasonArgs {
  std::string file;
  std::string out_dir;
  std::string from;
  std::string to;
  double step_days = 1.0;
  bool json = false;
  std::string uncertainty;
  std::string pointing_tol;
};

const std::vector<const char*> season_outputs{"season.json", "season.csv", "season.png", "season.svg"};

}  // namespace

Command add_season_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<SeasonArgs>();
  auto* sub = app.add_subcommand(
      "season",
      "Over a mission's dates: the sun angle to the orbit normal, eclipses, the periodic attitude response "
      "continued date to date (pointing error, Floquet verdict) and its raising rate");
  sub->add_option("FILE", a->file, "Simulation config with a placed orbit (docs/reference/config.md#mission-orbit)")
      ->required();
  sub->add_option("--from", a->from, "First date, ISO 8601 UTC (YYYY-MM-DD[Thh:mm[:ss]][Z]); default orbit.epoch");
  sub->add_option("--to", a->to, "Last date, ISO 8601 UTC; default --from + 365 days");
  sub->add_option("--step-days", a->step_days, "Date step [days], in [1/24, 366]; default 1");
  sub->add_flag("--json", a->json, "Print a sailcone.season JSON document");
  sub->add_option("--out", a->out_dir, "Write season.json, season.csv and season.png/.svg to DIR");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  sub->add_option(
      "--uncertainty", a->uncertainty,
      "JSON uncertainty box (docs/reference/config.md#uncertainty-box): the control target's robust gain at each date");
  sub->add_option("--pointing-tol", a->pointing_tol, "Pointing tolerance of that robust gain [deg]");
  Command c;
  c.app = sub;
  c.flags = {{"file", "FILE"},
             {"json", "--json"},
             {"out", "--out"},
             {"force", "--force"},
             {"from", "--from"},
             {"to", "--to"},
             {"step_days", "--step-days"},
             {"uncertainty", "--uncertainty"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    const config::SimulationSpec spec = config::load_simulation_file(a->file);
    SeasonOptions options;
    options.step_days = a->step_days;
    if (!a->from.empty()) options.from_jd = astro::parse_iso8601_utc(a->from, "from");
    if (!a->to.empty()) options.to_jd = astro::parse_iso8601_utc(a->to, "to");
    // Everything the sweep refuses (an unplaced orbit, dates outside the ephemeris), refused
    // before any output exists.
    if (a->uncertainty.empty() != a->pointing_tol.empty()) {
      throw input_error("--uncertainty: give both --uncertainty FILE and --pointing-tol DEG");
    }
    if (!a->uncertainty.empty()) {
      const double deg = parse_positive("--pointing-tol", a->pointing_tol, "deg", false);
      if (deg >= 180.0) throw input_error(fmt::format("--pointing-tol: must be in (0, 180) deg, got {}", deg));
      // A bad box is refused before anything is written; whether it contains the case's own
      // values is checked at each date, around that date's activity and density (a date whose
      // value lies outside gets its robust_error).
      set_season_uncertainty(spec, config::read_json_file(a->uncertainty, "uncertainty"), deg * constants::pi / 180.0,
                             options);
    }
    options = resolved_season_dates(spec, options);
    OutputSet set(a->out_dir, season_outputs, ctx);
    if (ctx.validate_only) return exit_success;
    (void)check_simulation_cost(spec);
    set.open();
    const std::filesystem::path& dir = set.dir();
    options.progress = progress_bar(err);  // on a terminal only
    const SeasonAnalysis r = season_sweep(spec, options);
    const output::ojson doc = output::season_document(spec, r, options);
    const std::string text = output::document_text(doc, "season.json");
    if (set.active()) {
      write_json_and_csv(dir, "season", text, [&](std::ostream& csv) { output::write_season_csv(csv, r); });
      plot::write_season_plot(r, plot_title(spec.c.description, a->file), dir);
      set.close();
    }
    if (a->json) {
      out << text;
    } else {
      out << output::season_text(r);
      if (!a->out_dir.empty()) out << fmt::format("wrote {}/season.json, season.csv, season.png/.svg\n", a->out_dir);
    }
    const bool any = std::any_of(r.records.begin(), r.records.end(), [](const SeasonRecord& x) { return x.found; });
    return any ? exit_success : exit_analysis_failure;
  };
  return c;
}

}  // namespace sailcone::cli
