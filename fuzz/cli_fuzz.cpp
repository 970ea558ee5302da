// libFuzzer target: the command-line parser and flag validation (cli::run in validate-only
// mode: flags, configs and files are parsed and checked, nothing is computed or written).
// Arguments are the input split at newlines. Exit statuses other than 0 and 2, or any
// escape of an exception, are findings.
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "sailcone/cli/app.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  std::string cur;
  for (std::size_t i = 0; i < size; ++i) {
    const char ch = static_cast<char>(data[i]);
    if (ch == '\n') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(ch);
    }
  }
  if (!cur.empty()) args.push_back(cur);
  if (args.size() > 64) return 0;
  std::ostringstream out, err;
  const int code = sailcone::cli::run(args, out, err, /*validate_only=*/true);
  if (code != 0 && code != 2) std::abort();
  if (code == 2 && err.str().empty() && out.str().empty()) std::abort();  // bad input must say why
  return 0;
}
