// sailcone — the command-line layer: parses flags (CLI11), validates them, calls the
// façade (sailcone/sailcone.hpp) and translates its results to text, JSON and plots; one
// file per subcommand (src/cli/X_command.cpp). No analysis lives here.
// Exit statuses (cli/exit_status.hpp): 0 success, 1 analysis failure, 2 bad input or usage,
// 3 I/O failure.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/parse.hpp"

namespace sailcone::cli {

/// Runs the tool with `args` (without the program name), writing to out and err. With
/// `validate_only` every input is parsed and validated (configs and files read) and the
/// command stops before any analysis or output: the same exit status and message for bad
/// input, nothing computed or written (used by the CLI fuzz target).
[[nodiscard]] int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                      bool validate_only = false);

}  // namespace sailcone::cli
