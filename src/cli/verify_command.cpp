// sailcone verify: closed form against the numerical engine (sailcone::verify); exit 1 on
// disagreement, each with a config that reproduces it.
#include <limits>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "sailcone/api/verification_run.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/text_report.hpp"

namespace sailcone::cli {

namespace {
struct VerifyArgs {
  std::string config;
  std::string spin_min;
  std::string spin_max;
  std::string points = "2001";
  std::string random;
  std::string seed = "1";
  std::string random_spins = "4";
  std::string damping_gain;
  bool json = false;
};
}  // namespace

Command add_verify_command(CLI::App& app) {
  auto a = std::make_shared<VerifyArgs>();
  auto* sub = app.add_subcommand(
      "verify", "Closed form against the numerical engine (roots, Hessian, eigenvalues); exit 1 on disagreement");
  sub->add_option(
      "--config", a->config,
      "JSON config of the case (docs/reference/config.md#case-config); default: the embedded paper example");
  sub->add_option("--spin-min", a->spin_min,
                  "Lowest omega_no/omega_o of the grid (default: -H, with H covering every branch end)");
  sub->add_option("--spin-max", a->spin_max, "Highest omega_no/omega_o of the grid (default: +H)");
  sub->add_option("--points", a->points, "Grid points, 2 to 100001")->capture_default_str();
  sub->add_option("--random", a->random, "Instead of the grid: N random parameter sets");
  CLI::Option* seed = sub->add_option("--seed", a->seed, "Seed of the random parameter sets")->capture_default_str();
  CLI::Option* spins = sub->add_option("--random-spins", a->random_spins, "Spins per random set (the first is 0)")
                           ->capture_default_str();
  sub->add_option("--damping-gain", a->damping_gain,
                  "k_d of Eq. (66) for the eigenvalues [N m s/rad] (default 3e-3, Figs. 5-7)");
  sub->add_flag("--json", a->json, "Print a sailcone.verification JSON document");
  Command c;
  c.app = sub;
  c.flags = {{"config", "--config"}, {"spin_ratio_min", "--spin-min"},  {"spin_ratio_max", "--spin-max"},
             {"points", "--points"}, {"random_sets", "--random"},       {"random_spins", "--random-spins"},
             {"seed", "--seed"},     {"damping_gain", "--damping-gain"}};
  c.run = [a, seed, spins](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    const Case k = load_config(a->config);
    warn_outside_closed_form_scope(k, err);
    VerifyOptions options;
    options.damping_gain = parse_damping_gain(a->damping_gain);
    // Validate every flag before any work. A flag of the other mode would be ignored: refused.
    if (a->random.empty()) {
      for (const CLI::Option* o : {seed, spins}) {
        if (o->count() > 0) {
          throw input_error(
              fmt::format("{}: applies only with --random, got '{}'", o->get_name(), o->as<std::string>()));
        }
      }
    } else {
      for (const auto& [flag, value] : {std::pair{"--spin-min", &a->spin_min}, std::pair{"--spin-max", &a->spin_max}}) {
        if (!value->empty())
          throw input_error(fmt::format("{}: applies only to the grid, not with --random, got '{}'", flag, *value));
      }
    }
    if (!a->random.empty()) {
      options.mode = VerifyMode::random;
      options.random_sets = static_cast<std::size_t>(parse_count("--random", a->random, 1, 1'000'000));
      options.seed =
          static_cast<std::uint64_t>(parse_count("--seed", a->seed, 0, std::numeric_limits<long long>::max()));
      options.random_spins = static_cast<std::size_t>(parse_count("--random-spins", a->random_spins, 1, 1000));
    } else {
      const BifurcationOptions g = grid_options(a->spin_min, a->spin_max, a->points);
      options.spin_ratio_min = g.spin_ratio_min;
      options.spin_ratio_max = g.spin_ratio_max;
      options.points = g.points;
    }
    options.validate(k);
    if (ctx.validate_only) return exit_success;
    const VerificationResult r = verify(k, options);
    if (a->json) {
      out << output::document_text(output::verification_document(k, r), "verification");
    } else {
      out << output::verification_summary_text(r);
    }
    return r.all_agree() ? exit_success : exit_analysis_failure;
  };
  return c;
}

}  // namespace sailcone::cli
