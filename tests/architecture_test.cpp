// The house as docs/explanation/architecture.md draws it, checked on the sources: the rooms
// (the folders of include/sailcone and src) form no cycle; no installed header includes the
// plumbing (internal/) or the command line (cli/); the façade (api/) and the analysis rooms
// include neither nlohmann/json.hpp nor a writer (output/, plot/, jobs/) in their headers, nor a
// writer in their sources; and the library's messages name fields, never command-line flags.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace sailcone {
namespace {

namespace fs = std::filesystem;

const fs::path root = SAILCONE_SOURCE_DIR;

struct File {
  fs::path path;     ///< relative to the source tree
  std::string room;  ///< first folder under include/sailcone or src ("core" for files at the top)
  bool header;
  std::string text;
};

std::string room_of(const fs::path& rel_to_base) {
  const auto first = *rel_to_base.begin();
  if (rel_to_base.has_parent_path() && rel_to_base.parent_path() != "") return first.string();
  return rel_to_base == "sailcone.hpp" ? "umbrella" : "core";
}

std::vector<File> library_files() {
  std::vector<File> out;
  for (const auto& [base, header] : {std::pair{root / "include/sailcone", true}, std::pair{root / "src", false}}) {
    for (const auto& e : fs::recursive_directory_iterator(base)) {
      if (!e.is_regular_file()) continue;
      const auto ext = e.path().extension();
      if (ext != ".hpp" && ext != ".cpp") continue;
      std::ifstream in(e.path());
      std::stringstream ss;
      ss << in.rdbuf();
      out.push_back({fs::relative(e.path(), root), room_of(fs::relative(e.path(), base)), header, ss.str()});
    }
  }
  return out;
}

// Plain string scanning, not <regex>: GCC 12's std::regex draws -Wmaybe-uninitialized at -O1.
std::vector<std::string> includes(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const auto at = line.find_first_not_of(" \t");
    if (at == std::string::npos || line.compare(at, 8, "#include") != 0) continue;
    const auto open = line.find_first_of("\"<", at + 8);
    if (open == std::string::npos) continue;
    const auto close = line.find_first_of("\">", open + 1);
    if (close != std::string::npos) v.push_back(line.substr(open + 1, close - open - 1));
  }
  return v;
}

/// Whether `line` holds a string literal with a "--word" flag in it (a space or the quote, two
/// dashes, a lowercase letter).
bool names_a_flag(const std::string& line) {
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"' && (i == 0 || line[i - 1] != '\\')) {
      in_string = !in_string;
      if (!in_string) continue;
    }
    if (in_string && i + 3 < line.size() && (line[i] == ' ' || line[i] == '"') && line[i + 1] == '-' &&
        line[i + 2] == '-' && line[i + 3] >= 'a' && line[i + 3] <= 'z') {
      return true;
    }
  }
  return false;
}

std::string room_of_include(const std::string& inc) {
  const std::string prefix = "sailcone/";
  if (inc.rfind(prefix, 0) != 0) return "";
  return room_of(fs::path(inc.substr(prefix.size())));
}

TEST(Architecture, TheRoomsFormNoCycle) {
  std::map<std::string, std::set<std::string>> edges;
  std::map<std::pair<std::string, std::string>, std::string> example;
  for (const File& f : library_files()) {
    for (const std::string& inc : includes(f.text)) {
      const std::string to = room_of_include(inc);
      if (to.empty() || to == f.room) continue;
      edges[f.room].insert(to);
      example.emplace(std::pair{f.room, to}, f.path.string() + " includes " + inc);
    }
  }
  // Depth-first search for a back edge; the message names the cycle and one include per arrow.
  std::map<std::string, int> state;  // 0 new, 1 on the path, 2 done
  std::vector<std::string> path;
  std::string cycle;
  std::function<bool(const std::string&)> visit = [&](const std::string& v) {
    state[v] = 1;
    path.push_back(v);
    for (const std::string& w : edges[v]) {
      if (state[w] == 1) {
        auto it = std::find(path.begin(), path.end(), w);
        for (; it != path.end(); ++it) {
          const std::string& next = (it + 1 != path.end()) ? *(it + 1) : w;
          cycle += example[{*it, next}] + "\n";
        }
        return true;
      }
      if (state[w] == 0 && visit(w)) return true;
    }
    path.pop_back();
    state[v] = 2;
    return false;
  };
  for (const auto& [v, _] : edges) {
    if (state[v] == 0 && visit(v)) break;
  }
  EXPECT_TRUE(cycle.empty()) << "a cycle of rooms:\n" << cycle;
}

TEST(Architecture, InstalledHeadersIncludeNeitherThePlumbingNorTheCommandLine) {
  for (const File& f : library_files()) {
    if (!f.header || f.room == "internal" || f.room == "cli") continue;
    for (const std::string& inc : includes(f.text)) {
      EXPECT_NE(room_of_include(inc), "internal") << f.path << " includes " << inc;
      EXPECT_NE(room_of_include(inc), "cli") << f.path << " includes " << inc;
    }
  }
}

TEST(Architecture, TheFacadeAndTheAnalysesNeitherReadJsonNorWrite) {
  const std::set<std::string> analysis{"api",     "periodic", "season", "sim",   "control", "equilibria",
                                       "numeric", "linear",   "trade",  "model", "astro",   "atmosphere"};
  const std::set<std::string> writers{"output", "plot", "jobs", "cli"};
  for (const File& f : library_files()) {
    if (analysis.count(f.room) == 0) continue;
    for (const std::string& inc : includes(f.text)) {
      EXPECT_EQ(writers.count(room_of_include(inc)), 0u) << f.path << " includes " << inc;
      if (f.header) {
        EXPECT_NE(inc, "nlohmann/json.hpp") << f.path;
      }
    }
  }
}

TEST(Architecture, TheLibrarysMessagesNameFieldsNotFlags) {
  // A string literal holding "--word" outside cli/ (the only layer that knows the flags). Whole
  // command lines ("sailcone equilibria --config F.json ...", the report's and the init
  // templates' hints) are printed on purpose and are not messages about a field.
  for (const File& f : library_files()) {
    if (f.room == "cli") continue;
    std::istringstream lines(f.text);
    std::string line;
    int n = 0;
    while (std::getline(lines, line)) {
      ++n;
      const auto first = line.find_first_not_of(' ');
      if (first != std::string::npos && line.compare(first, 2, "//") == 0) continue;  // comments may say how
      if (line.find("sailcone ") != std::string::npos) continue;                      // a whole command line
      EXPECT_FALSE(names_a_flag(line)) << f.path << ":" << n << ": " << line;
    }
  }
}

}  // namespace
}  // namespace sailcone
