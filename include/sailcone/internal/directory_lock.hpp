// sailcone — one writer per output directory: an exclusive flock(2) on DIR/.sailcone.lock for as
// long as a run writes there, so that two runs on one directory cannot interleave records or
// leave one run's JSON beside another's figures. The second run is refused at once (it does
// not wait); the lock goes with the process, however it ends, so a killed run leaves none.
#pragma once

#include <filesystem>
#include <string_view>

namespace sailcone::output {

class DirectoryLock {
 public:
  /// Throws std::invalid_argument naming `field` and the directory when another process holds
  /// the lock, output::io_error when the lock file cannot be made.
  DirectoryLock(const std::filesystem::path& dir, std::string_view field);
  DirectoryLock(DirectoryLock&& other) noexcept;
  DirectoryLock& operator=(DirectoryLock&&) = delete;
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  ~DirectoryLock();

  static constexpr const char* file_name = ".sailcone.lock";

 private:
  int fd_ = -1;
};

}  // namespace sailcone::output
