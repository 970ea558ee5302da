// sailcone — error kinds and the CLI exit statuses they map to.
//   0 success, 1 analysis failure, 2 bad input or usage (std::invalid_argument),
//   3 I/O failure while writing results (io_error).
#pragma once

#include <stdexcept>
#include <string>

namespace sailcone::io {

inline constexpr int exit_success = 0;
inline constexpr int exit_analysis_failure = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_io_failure = 3;

/// A failure to write results after the inputs were accepted.
class io_error : public std::runtime_error {
 public:
  explicit io_error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace sailcone::io
