// sailcone — the command-line exit statuses, here and nowhere in the library:
//   0 success, 1 analysis failure, 2 bad input or usage (std::invalid_argument),
//   3 I/O failure while writing results (output::io_error).
#pragma once

namespace sailcone::cli {

inline constexpr int exit_success = 0;
inline constexpr int exit_analysis_failure = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_io_failure = 3;

}  // namespace sailcone::cli
