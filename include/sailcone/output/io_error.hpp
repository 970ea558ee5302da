// sailcone — the error of a failed write: results were computed from accepted inputs but
// could not be stored (disk full, a failed rename, gnuplot not producing its file). The CLI
// maps it to its own exit status (cli/exit_status.hpp); bad input is std::invalid_argument.
#pragma once

#include <stdexcept>
#include <string>

namespace sailcone::output {

/// A failure to write results after the inputs were accepted.
class io_error : public std::runtime_error {
 public:
  explicit io_error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace sailcone::output
