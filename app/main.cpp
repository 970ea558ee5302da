// sailcone command-line entry point: everything is in the library (sailcone/cli/app.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "sailcone/cli/app.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return sailcone::cli::run(args, std::cout, std::cerr);
}
