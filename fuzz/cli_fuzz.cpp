// libFuzzer target: the command line, end to end. The input is the argument list, one
// argument per line; "@A/" at the start of an argument stands for the repository's
// analysis/ directory and "@OUT" for a fresh scratch directory.
// 1. cli::run in validate-only mode (flags, configs and files parsed and checked, nothing
//    computed or written): exit 0 or 2, and a 2 always says why.
// 2. When that passes and the command is cheap enough to run here (not `trade` and not
//    `--monte-carlo`, which have their own targets, and no number above 5000 in the
//    arguments), the real command, into the scratch directory: exit 0 to 3, and then
//    - no hidden temporary (".tmp-") is left in any directory it wrote,
//    - after exit 0 every JSON file it wrote, and any --json document it printed, parses
//      (so none holds a NaN or an infinity), and a manifest lists every file with the size
//      and SHA-256 it has on disk;
//    - after a failure no manifest claims a finished set.
// Anything else (another status, an escaped exception, a crash, a sanitizer report) is a
// finding.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sailcone/cli/app.hpp"
#include "sailcone/internal/sha256.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch_root() {
  static const fs::path root = [] {
    fs::path p = fs::temp_directory_path() / ("sailcone-cli-fuzz-" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    // Mutated arguments name relative paths ("@O)UT" as an --out directory): they must land
    // in the scratch directory, not where the fuzzer was started. Give libFuzzer absolute
    // corpus and artifact paths.
    fs::current_path(p);
    return p;
  }();
  return root;
}

bool cheap(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "trade") return false;
  // The numerical engine over the default 2001-point grid takes a minute under ASan: a
  // verification runs here only on a small grid it names.
  const bool verifies = args[0] == "verify" || std::find(args.begin(), args.end(), "--verify") != args.end();
  if (verifies) {
    const auto p = std::find(args.begin(), args.end(), "--points");
    if (p == args.end() || p + 1 == args.end() || std::strtod((p + 1)->c_str(), nullptr) > 201.0) return false;
  }
  for (const std::string& a : args) {
    if (a == "--monte-carlo" || a == "--random") return false;
    char* end = nullptr;
    const double v = std::strtod(a.c_str(), &end);
    if (end != a.c_str() && (!std::isfinite(v) || std::abs(v) > 5000.0)) return false;
  }
  return true;
}

void check_directory(const fs::path& dir, bool succeeded) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp-") != std::string::npos) std::abort();  // a temporary left behind
    if (succeeded && e.path().extension() == ".json") {
      std::ifstream in(e.path());
      (void)nlohmann::json::parse(in);  // throws (a finding) on NaN, truncation, bad UTF-8
    }
  }
  const fs::path manifest = dir / "manifest.json";
  if (!fs::exists(manifest)) return;
  if (!succeeded) std::abort();  // a failed run must not leave a finished set's manifest
  std::ifstream in(manifest);
  const auto m = nlohmann::json::parse(in);
  for (const auto& f : m.at("files")) {
    const fs::path p = dir / f.at("file").get<std::string>();
    if (fs::file_size(p) != f.at("bytes").get<std::uintmax_t>()) std::abort();
    if (sailcone::output::sha256_file_hex(p) != f.at("sha256").get<std::string>()) std::abort();
  }
}

}  // namespace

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
  (void)scratch_root();
  static unsigned long execution = 0;
  const fs::path out_dir = scratch_root() / std::to_string(execution++);
  bool uses_out = false;
  for (std::string& a : args) {
    if (a.rfind("@A/", 0) == 0) a = std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + a.substr(3);
    if (a == "@OUT") {
      a = out_dir.string();
      uses_out = true;
    }
  }
  std::ostringstream out, err;
  const int code = sailcone::cli::run(args, out, err, /*validate_only=*/true);
  if (code != 0 && code != 2) std::abort();
  if (code == 2 && err.str().empty() && out.str().empty()) std::abort();  // bad input must say why
  if (code != 0 || !cheap(args)) return 0;
  std::ostringstream out2, err2;
  const int real = sailcone::cli::run(args, out2, err2, /*validate_only=*/false);
  if (real < 0 || real > 3) std::abort();
  if (real != 0 && err2.str().empty() && out2.str().empty()) std::abort();  // a failure must say why
  const bool json_printed = std::find(args.begin(), args.end(), "--json") != args.end();
  const bool writes = std::find(args.begin(), args.end(), "--out") != args.end();
  // --help and --version print text whatever else is given (a harness finding, not the tool's),
  // and so does a cluster of short flags that begins with -h ("-hx" is -h -x to CLI11).
  const bool text_only = std::any_of(args.begin(), args.end(), [](const std::string& a) {
    return a == "--help" || a == "--version" || a.rfind("-h", 0) == 0;
  });
  if (real == 0 && json_printed && !writes && !text_only) (void)nlohmann::json::parse(out2.str());
  if (uses_out) {
    check_directory(out_dir, real == 0);
    std::error_code ec;
    fs::remove_all(out_dir, ec);
  }
  return 0;
}
