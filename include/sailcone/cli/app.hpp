// sailcone — the command-line layer: parses flags (CLI11), validates them, calls the
// library and translates its results to text, JSON and plots. No analysis lives here.
// Exit statuses: 0 success, 1 analysis failure, 2 bad input or usage, 3 I/O failure.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace sailcone::cli {

/// Runs the tool with `args` (without the program name), writing to out and err. With
/// `validate_only` every input is parsed and validated (configs and files read) and the
/// command stops before any analysis or output: the same exit status and message for bad
/// input, nothing computed or written (used by the CLI fuzz target).
[[nodiscard]] int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                      bool validate_only = false);

/// Parses a finite number given to `flag`; throws std::invalid_argument naming the flag
/// and the text received.
[[nodiscard]] double parse_finite(std::string_view flag, const std::string& text);
/// The same with the unit named in the message.
[[nodiscard]] double parse_finite_value(std::string_view flag, const std::string& text,
                                        std::string_view unit);

}  // namespace sailcone::cli
