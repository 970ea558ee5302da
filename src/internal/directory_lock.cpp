#include "sailcone/internal/directory_lock.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

#include "sailcone/exceptions.hpp"

namespace sailcone::output {

DirectoryLock::DirectoryLock(const std::filesystem::path& dir, std::string_view field) {
  const std::filesystem::path p = dir / file_name;
  fd_ = ::open(p.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw io_error(fmt::format("cannot create the lock file '{}': {}", p.string(), std::strerror(errno)));
  int rc;
  do {
    rc = ::flock(fd_, LOCK_EX | LOCK_NB);
  } while (rc != 0 && errno == EINTR);
  if (rc != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      throw input_error(fmt::format(
          "{}: '{}' is being written by another sailcone run (it holds '{}'); wait for it to end or choose another "
          "directory",
          field, dir.string(), p.string()));
    }
    throw io_error(fmt::format("cannot lock '{}': {}", p.string(), std::strerror(err)));
  }
}

DirectoryLock::DirectoryLock(DirectoryLock&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace sailcone::output
