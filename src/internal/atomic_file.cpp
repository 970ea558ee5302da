#include "sailcone/internal/atomic_file.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/exceptions.hpp"

namespace sailcone::output {

namespace fs = std::filesystem;

namespace {

/// The temporaries alive now, for the signal handler: fixed slots of plain bytes, so that the
/// handler only reads memory and calls unlink(2), both async-signal-safe.
struct Slot {
  std::atomic<int> state{0};  ///< 0 free, 1 being filled, 2 holds a path
  char path[4096];
};
constexpr std::size_t slot_count = 256;
Slot slots[slot_count];

int register_temporary(const std::string& path) {
  if (path.size() >= sizeof(Slot::path)) return -1;
  for (std::size_t i = 0; i < slot_count; ++i) {
    int expected = 0;
    if (slots[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
      slots[i].state.store(2);
      return static_cast<int>(i);
    }
  }
  return -1;  // more than slot_count at once: that one is not removed on a signal
}

void unregister_temporary(int slot) {
  if (slot >= 0) slots[slot].state.store(0);
}

/// Child processes that write temporaries (gnuplot), for the signal handler: a child sent no
/// signal of its own (SIGTERM to the parent alone) would go on and write its temporary again
/// after the handler removed it, so the handler ends and reaps each child first.
constexpr std::size_t child_slot_count = 64;
std::atomic<pid_t> children[child_slot_count];
/// Children being started and not yet registered: the handler waits for them (a thread that
/// starts one blocks the signals meanwhile, so the handler never waits on that thread).
std::atomic<int> spawning{0};

/// What an interrupted run says it kept (set_interrupt_note), NUL-terminated; the handler may
/// only write(2) it.
char interrupt_note[768] = "";

/// write(2) all of a NUL-terminated text to stderr (async-signal-safe).
void write_stderr(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  while (n > 0) {
    const ssize_t w = ::write(2, text, n);
    if (w <= 0) return;
    text += w;
    n -= static_cast<std::size_t>(w);
  }
}

extern "C" void remove_temporaries_and_die(int sig) {
  for (int i = 0; spawning.load() > 0 && i < 2000; ++i) {
    timespec pause{0, 500'000};  // 0.5 ms, at most 1 s in all
    ::nanosleep(&pause, nullptr);
  }
  for (std::atomic<pid_t>& c : children) {
    const pid_t pid = c.load();
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
  for (Slot& s : slots) {
    if (s.state.load() == 2) ::unlink(s.path);
  }
  if (interrupt_note[0] != '\0') {
    write_stderr(sig == SIGINT    ? "\nsailcone: interrupted (SIGINT, Ctrl-C): "
                 : sig == SIGTERM ? "\nsailcone: interrupted (SIGTERM): "
                                  : "\nsailcone: interrupted (SIGHUP): ");
    write_stderr(interrupt_note);
    write_stderr("\n");
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

/// The process' umask, read without setting it: umask(2) can only be read by setting it, and
/// files created by other threads in that window (the trade maps are written on several) would
/// get the temporary mask. Linux reports it in /proc/self/status; elsewhere it is read once,
/// by the first writer.
mode_t read_umask() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
  }
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mask;
}

/// fsync(2) on the directory, so that a rename in it survives a power cut (POSIX makes the
/// new name durable only once the directory is synced).
void sync_directory(const fs::path& dir, const fs::path& target) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    throw io_error(
        fmt::format("cannot open the directory of '{}' to sync it: {}", target.string(), std::strerror(errno)));
  }
  const int synced = ::fsync(fd);
  const int sync_errno = errno;
  ::close(fd);
  // Some file systems do not sync directories (EINVAL): the rename is then as durable as it gets.
  if (synced != 0 && sync_errno != EINVAL) {
    throw io_error(fmt::format("cannot sync the directory of '{}': {}", target.string(), std::strerror(sync_errno)));
  }
}

}  // namespace

mode_t process_umask() {
  static const mode_t mask = read_umask();
  return mask;
}

ChildSpawnWindow::ChildSpawnWindow() {
  sigset_t block;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, sig);
  ::pthread_sigmask(SIG_BLOCK, &block, &previous_);
  ++spawning;
}

ChildSpawnWindow::~ChildSpawnWindow() {
  --spawning;
  ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

int register_child_process(pid_t pid) {
  for (std::size_t i = 0; i < child_slot_count; ++i) {
    pid_t expected = 0;
    if (children[i].compare_exchange_strong(expected, pid)) return static_cast<int>(i);
  }
  return -1;  // more than child_slot_count at once: that one is not ended on a signal
}

void unregister_child_process(int slot) {
  if (slot >= 0) children[slot].store(0);
}

void set_interrupt_note(std::string_view note) {
  // The first byte last: a signal during the copy sees an empty note, never a half-written one.
  const std::size_t n = std::min(note.size(), sizeof(interrupt_note) - 1);
  interrupt_note[0] = '\0';
  if (n == 0) return;
  std::copy_n(note.data() + 1, n - 1, interrupt_note + 1);
  interrupt_note[n] = '\0';
  interrupt_note[0] = note[0];
}

void remove_temporaries_on_signals() {
  static_assert(std::atomic<int>::is_always_lock_free);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_temporaries_and_die);
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  // Hidden name beside the target, so the rename stays within one file system.
  std::string name = target_.filename().string();
  name.insert(name.begin(), '.');
  name.append(".tmp-XXXXXX");
  const std::string pattern = (dir / name).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) {
    throw io_error(fmt::format("cannot create a temporary file for '{}': {}", target_.string(), std::strerror(errno)));
  }
  // mkstemp creates 0600; give the result the mode a plain create would have.
  ::fchmod(fd, 0666 & ~process_umask());
  ::close(fd);
  temp_ = fs::path(buf.data());
  slot_ = register_temporary(temp_.string());
}

AtomicFile::~AtomicFile() {
  if (out_.is_open()) out_.close();
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
  unregister_temporary(slot_);
}

std::ostream& AtomicFile::stream() {
  if (!out_.is_open()) {
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw io_error(fmt::format("cannot open '{}' for writing", temp_.string()));
  }
  return out_;
}

void AtomicFile::commit() {
  if (out_.is_open()) {
    errno = 0;
    out_.flush();
    const bool ok = static_cast<bool>(out_);
    const int cause = errno;
    out_.close();
    // The cause (ENOSPC: a full disk, EIO, ...) is what the user can act on.
    if (!ok) {
      throw io_error(fmt::format("error writing '{}': {}", target_.string(),
                                 cause != 0 ? std::strerror(cause) : "the write failed"));
    }
  }
  // Make the data durable before the name points at it; a failed sync (a full or failing
  // disk) keeps the old file.
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw io_error(fmt::format("cannot reopen '{}' to sync it: {}", temp_.string(), std::strerror(errno)));
  const int synced = ::fsync(fd);
  const int sync_errno = errno;
  if (::close(fd) != 0 || synced != 0) {
    throw io_error(
        fmt::format("cannot sync '{}': {}", target_.string(), std::strerror(synced != 0 ? sync_errno : errno)));
  }
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw io_error(fmt::format("cannot rename to '{}': {}", target_.string(), ec.message()));
  committed_ = true;
  unregister_temporary(slot_);
  slot_ = -1;
  sync_directory(target_.has_parent_path() ? target_.parent_path() : fs::path("."), target_);
}

void start_writeback(int fd) {
#ifdef SYNC_FILE_RANGE_WRITE
  (void)::sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
#else
  (void)fd;
#endif
}

void AtomicFile::start_writeback() {
  if (!out_.is_open()) return;
  out_.flush();
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;  // a hint: commit() reports what is wrong with the file
  output::start_writeback(fd);
  ::close(fd);
}

void require_free_space(const fs::path& dir, std::uintmax_t bytes, std::string_view what) {
  std::error_code ec;
  const fs::space_info sp = fs::space(dir, ec);
  if (ec) return;  // no figure to compare with: the writes themselves are still checked
  if (sp.available < bytes) {
    throw io_error(
        fmt::format("{} needs about {:.1f} MB in '{}', which has {:.1f} MB free; free some space or choose "
                    "another directory",
                    what, static_cast<double>(bytes) / 1e6, dir.string(), static_cast<double>(sp.available) / 1e6));
  }
}

void write_file_atomically(const fs::path& target, std::string_view content) {
  AtomicFile f(target);
  f.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  f.commit();
}

namespace {
/// The command a manifest says wrote its set ("sailcone bifurcation --out out"), or "" when the
/// file does not say (damaged, or not a manifest).
std::string manifest_command(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("command") || !j["command"].is_array()) return "";
  std::string text;
  for (const auto& a : j["command"]) {
    if (!a.is_string()) return "";
    text += fmt::format("{}{}", text.empty() ? "" : " ", a.get<std::string>());
  }
  return text;
}
}  // namespace

void refuse_existing_outputs(const fs::path& dir, const std::vector<const char*>& names, bool force,
                             std::string_view alternative) {
  if (force) return;
  for (const char* n : names) {
    std::error_code ec;
    if (fs::exists(dir / n, ec)) {
      throw input_error(
          fmt::format("out: '{}' exists; pass `force` to replace it, or {}", (dir / n).string(), alternative));
    }
  }
  // One directory, one set: another command's set (its manifest) is not mixed with this one's,
  // which would leave the first set's files without their manifest.
  std::error_code mec;
  if (fs::exists(dir / "manifest.json", mec)) {
    const std::string by = manifest_command(dir / "manifest.json");
    throw input_error(
        fmt::format("out: '{}' holds the output set of {} (its manifest.json); pass `force` to replace "
                    "that set, or {}",
                    dir.string(), by.empty() ? std::string("another run") : "`" + by + "`", alternative));
  }
}

DirectoryLock prepare_output_directory(const fs::path& dir, std::string_view flag) {
  // Paths go into gnuplot scripts and JSON documents: a control character (a newline, say)
  // would break the plot after the JSON is written, so it is refused before anything is.
  for (const char ch : dir.string()) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f) {
      throw input_error(
          fmt::format("{}: the directory name contains a control character (0x{:02x}); "
                      "choose a name without one",
                      flag, static_cast<unsigned>(u)));
    }
  }
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw input_error(fmt::format("{}: '{}' exists and is not a directory", flag, dir.string()));
  }
  fs::create_directories(dir, ec);
  if (ec) {
    throw input_error(fmt::format("{}: cannot create directory '{}': {}", flag, dir.string(), ec.message()));
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw input_error(fmt::format("{}: directory '{}' is not writable: {}", flag, dir.string(), std::strerror(errno)));
  }
  return DirectoryLock(dir, flag);
}

}  // namespace sailcone::output
