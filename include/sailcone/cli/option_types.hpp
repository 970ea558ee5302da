// sailcone — what `--help` shows for each option's value: its kind and unit ("RATIO" for
// omega_no/omega_o, "RAD", "DEG", "N·m·s/rad", "FILE", "DIR", "N", ...) instead of CLI11's bare
// TEXT (every value is read as text, then parsed and checked by cli/parse). One table for
// every command, so that an option means the same everywhere.
#pragma once

#include <string_view>

namespace CLI {
class App;
}

namespace sailcone::cli {

/// The value name shown for an option (e.g. "--spin"), or "" when the table has none.
[[nodiscard]] std::string_view option_value_name(std::string_view command, std::string_view option);

/// Sets the value name of every option of every subcommand of `app` from the table; an option
/// that takes a value and is missing from the table keeps "TEXT" (a test looks for it).
void name_option_values(CLI::App& app);

}  // namespace sailcone::cli
