// sailcone — the command-line exit statuses, here and nowhere in the library:
//   0 success, 1 analysis failure (sailcone::analysis_error), 2 bad input or usage
//   (sailcone::input_error), 3 I/O failure while writing results (sailcone::io_error).
#pragma once

#include <exception>
#include <ostream>

#include "sailcone/cli/command.hpp"

namespace sailcone::cli {

inline constexpr int exit_success = 0;
inline constexpr int exit_analysis_failure = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_io_failure = 3;

/// The one place an error becomes an exit status (sailcone/exceptions.hpp): input_error 2
/// (its field names translated to the command's flags by `flags`), io_error and a
/// std::filesystem error 3, analysis_error 1; anything else is sailcone's own fault, reported
/// as an internal error with status 1 (never passed off as bad input). Writes the one-line
/// message to `err`.
int exit_status_for(const std::exception_ptr& error, const FieldFlags& flags, std::ostream& err);

}  // namespace sailcone::cli
