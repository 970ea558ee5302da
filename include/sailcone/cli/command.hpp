// sailcone — one subcommand of the command line: its CLI11 flags, bound to an args struct,
// and the function that turns those flags into a façade call (sailcone/sailcone.hpp) and its
// result into files and text. Each subcommand lives in its own src/cli/X_command.cpp; the
// flag names and the exit statuses (cli/exit_status.hpp) live only here, in the CLI: the
// library names fields, and `translate_fields` turns them into the flags of the command.
#pragma once

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace sailcone::cli {

/// How a command runs: validate only (the fuzz target), and whether outputs may be replaced.
struct RunContext {
  bool validate_only = false;
  bool force = false;
  std::vector<std::string> command;  ///< the command as run ("sailcone", then its arguments), for manifests
};

/// Library field name -> the flag that sets it ("beta" -> "--beta").
using FieldFlags = std::map<std::string, std::string, std::less<>>;

struct Command {
  CLI::App* app = nullptr;  ///< the CLI11 subcommand (parsed flags are bound to the args)
  FieldFlags flags;         ///< for the messages of this command
  std::function<int(const RunContext&, std::ostream& out, std::ostream& err)> run;
};

Command add_params_command(CLI::App& app);
Command add_equilibria_command(CLI::App& app, RunContext& ctx);
Command add_bifurcation_command(CLI::App& app, RunContext& ctx);
Command add_verify_command(CLI::App& app);
Command add_min_gain_command(CLI::App& app, RunContext& ctx);
Command add_init_command(CLI::App& app, RunContext& ctx);
Command add_report_command(CLI::App& app, RunContext& ctx);
Command add_simulate_command(CLI::App& app, RunContext& ctx);
Command add_trade_command(CLI::App& app, RunContext& ctx);
Command add_periodic_command(CLI::App& app, RunContext& ctx);
Command add_season_command(CLI::App& app, RunContext& ctx);
Command add_continue_command(CLI::App& app, RunContext& ctx);
Command add_min_damping_command(CLI::App& app, RunContext& ctx);
Command add_linearize_command(CLI::App& app, RunContext& ctx);
Command add_root_locus_command(CLI::App& app, RunContext& ctx);

/// A library message with its fields as flags: a leading "field:" and every "`field`".
[[nodiscard]] std::string translate_fields(std::string_view message, const FieldFlags& flags);

}  // namespace sailcone::cli
