// Runs the command line in-process and keeps its exit status and both streams.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "sailcone/cli/app.hpp"

namespace sailcone::test {

struct CliResult {
  int code;
  std::string out;
  std::string err;
};

inline CliResult call_cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = cli::run(args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace sailcone::test
