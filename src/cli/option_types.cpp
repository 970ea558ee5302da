#include "sailcone/cli/option_types.hpp"

#include <array>
#include <utility>

#include <CLI/CLI.hpp>

namespace sailcone::cli {

namespace {

struct Entry {
  std::string_view command;  ///< "" for every command
  std::string_view option;
  std::string_view value;
};

// The unit is in each option's description (SI, or deg where the name says so); RATIO is
// omega_no/omega_o; K_D, K_N, K_P the gains of Eqs. (66), (70), (68).
constexpr std::array<Entry, 46> table{{
    {"", "FILE", "FILE"},
    {"", "--config", "FILE"},
    {"", "--out", "DIR"},
    {"", "--spin", "RATIO"},
    {"", "--spin-min", "RATIO"},
    {"", "--spin-max", "RATIO"},
    {"", "--points", "N"},
    {"", "--max-points", "N"},
    {"", "--threads", "N"},
    {"", "--runs", "N"},
    {"", "--seed", "SEED"},
    {"", "--damping-gain", "K_D"},
    {"", "--beta", "RAD"},
    {"", "--phi", "RAD"},
    {"", "--beta-deg", "DEG"},
    {"", "--phi-deg", "DEG"},
    {"", "--target", "ID"},
    {"", "--gain", "K_N"},
    {"", "--gain-kp", "K_P"},
    {"", "--unique-min", "K_N"},
    {"", "--unique-max", "K_N"},
    {"", "--uncertainty", "FILE"},
    {"", "--pointing-tol", "DEG"},
    {"", "--random", "N"},
    {"", "--random-spins", "N"},
    {"", "--parameter", "KEY.PATH"},
    {"", "--from", "VALUE"},
    {"", "--to", "VALUE"},
    {"", "--max-step", "FRACTION"},
    {"", "--gain-from", "K_D"},
    {"", "--gain-to", "K_D"},
    {"", "--rotation-from", "DEG"},
    {"", "--rotation-to", "DEG"},
    {"", "--path-view", "zoom|full"},
    {"bifurcation", "--y", "cos_beta|beta"},
    {"continue", "--y", "error|beta|cos_beta"},
    {"continue", "--start", "ID|INDEX"},
    {"continue", "--parameter2", "KEY.PATH"},
    {"continue", "--from2", "VALUE"},
    {"continue", "--to2", "VALUE"},
    {"continue", "--follow", "hopf|fold|neimark_sacker|period_doubling|branch_point"},
    {"", "KIND", "KIND"},
    {"init", "--out", "FILE"},
    {"season", "--from", "DATE"},
    {"season", "--to", "DATE"},
    {"", "--step-days", "DAYS"},
}};

}  // namespace

std::string_view option_value_name(std::string_view command, std::string_view option) {
  std::string_view found;
  for (const Entry& e : table) {
    if (e.option != option) continue;
    if (e.command == command) return e.value;  // a command's own entry wins
    if (e.command.empty()) found = e.value;
  }
  return found;
}

void name_option_values(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    for (CLI::Option* o : sub->get_options()) {
      if (o->get_type_size() == 0) continue;  // a flag takes no value
      if (!o->nonpositional()) {              // FILE, KIND: the name is the value's name; help showed "FILE FILE"
        o->type_name("");
        continue;
      }
      const std::string name = o->get_name(false, false).empty() ? o->get_name(true, false) : o->get_name(false, false);
      const std::string_view value = option_value_name(sub->get_name(), name);
      if (!value.empty()) o->type_name(std::string(value));
    }
  }
}

}  // namespace sailcone::cli
