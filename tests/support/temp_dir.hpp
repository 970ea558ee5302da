// Scratch folders and whole-file reads for tests that run the tool on real files.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace sailcone::test {

/// Removes, when the test process ends, the folders it registered. CTest runs every test in
/// its own process, so a folder left behind per process is one per test and run: thousands
/// in the temp directory after a few CI runs. A forked child (which leaves by `_exit` or
/// `exec`) never runs this; the pid check keeps it so should a child ever `exit`.
class ScratchFolders {
 public:
  static ScratchFolders& instance() {
    static ScratchFolders folders;
    return folders;
  }
  void add(const std::filesystem::path& dir) { dirs_.push_back(dir); }
  ScratchFolders(const ScratchFolders&) = delete;
  ScratchFolders& operator=(const ScratchFolders&) = delete;
  ~ScratchFolders() {
    if (::getpid() != owner_) return;
    for (const auto& d : dirs_) {
      std::error_code ec;  // a folder a test removed itself is not an error
      std::filesystem::remove_all(d, ec);
    }
  }

 private:
  ScratchFolders() = default;
  pid_t owner_ = ::getpid();
  std::vector<std::filesystem::path> dirs_;
};

/// An empty folder under the system temp directory, unique to this process and `name`,
/// removed when the process ends.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("sailcone_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  ScratchFolders::instance().add(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace sailcone::test
