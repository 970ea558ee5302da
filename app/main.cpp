// sailcone command-line entry point: everything is in the library (sailcone/cli/app.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "sailcone/cli/app.hpp"
#include "sailcone/internal/atomic_file.hpp"

int main(int argc, char** argv) {
  sailcone::output::remove_temporaries_on_signals();
  const std::vector<std::string> args(argv + 1, argv + argc);
  return sailcone::cli::run(args, std::cout, std::cerr);
}
