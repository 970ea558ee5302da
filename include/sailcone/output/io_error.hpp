// sailcone — output's name for the library's I/O error (sailcone/exceptions.hpp): a failed
// write after the inputs were accepted (disk full, a failed rename, gnuplot not producing its
// file). The CLI maps it to its own exit status (cli/exit_status.hpp).
#pragma once

#include "sailcone/exceptions.hpp"

namespace sailcone::output {

using sailcone::io_error;

}  // namespace sailcone::output
