// sailcone — output files that appear whole or not at all.
// Data is written to a temporary file in the target's folder and renamed over the
// target on commit, so a run killed midway leaves the old file or none, never a part.
#pragma once

#include "sailcone/internal/directory_lock.hpp"

#include <sys/types.h>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <vector>

namespace sailcone::output {

class AtomicFile {
 public:
  /// Reserves a unique temporary file beside `target`; throws io_error if it cannot.
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  /// Removes the temporary file unless committed.
  ~AtomicFile();

  /// A stream on the temporary file (opened on first use).
  std::ostream& stream();
  /// For writers that open the file themselves (e.g. gnuplot's `set output`).
  [[nodiscard]] const std::filesystem::path& temp_path() const { return temp_; }
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }
  /// Flushes, checks that the data reached the file (fsync), renames it over the target and
  /// syncs the directory, so that the new name survives a power cut.
  void commit();
  /// Flushes the stream and asks the kernel to start writing the file to disk now, without
  /// waiting (start_writeback): a large file written in steps is then mostly on disk when
  /// commit() syncs it.
  void start_writeback();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
  int slot_ = -1;  ///< in the table of temporaries removed on a signal
};

/// Asks the kernel to start writing the open file `fd` to disk without waiting for it (Linux
/// sync_file_range): the fsync that makes it durable then waits only for what was written since.
/// The 206 MB record file of a 10^5-point study took 0.15 s to sync at its end, during which
/// nothing else ran. A hint only: a failure shows in that fsync, which reports it.
void start_writeback(int fd);
/// [B] how much a large file's writer appends between two start_writeback calls.
inline constexpr std::uintmax_t writeback_step = std::uintmax_t{8} << 20;

/// Throws output::io_error, before anything is written, when the file system of `dir` has
/// less than `bytes` free for this user: the message says how much `what` needs and how
/// much there is.
void require_free_space(const std::filesystem::path& dir, std::uintmax_t bytes, std::string_view what);

/// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove every temporary file still
/// alive (a run stopped mid-write leaves no hidden temporary), then end the process with that
/// signal. For programs (the sailcone executable); SIGKILL cannot be caught.
void remove_temporaries_on_signals();

/// A child process that writes temporaries (gnuplot) is ended (SIGKILL) and reaped by those
/// handlers before the temporaries are removed; unregister it once it has been waited for.
/// Returns the slot for unregister_child_process (-1: the table is full, the child is not ended).
[[nodiscard]] int register_child_process(pid_t pid);
void unregister_child_process(int slot);

/// Start a child and register it inside one of these: SIGINT, SIGTERM and SIGHUP are blocked on
/// this thread, and a handler running on another waits for the window to close, so no child is
/// started and missed by the cleanup. Start the child with an empty signal mask.
class ChildSpawnWindow {
 public:
  ChildSpawnWindow();
  ~ChildSpawnWindow();
  ChildSpawnWindow(const ChildSpawnWindow&) = delete;
  ChildSpawnWindow& operator=(const ChildSpawnWindow&) = delete;

 private:
  sigset_t previous_;
};

/// What the signal handler prints after its clean-up, on a line of its own ("sailcone:
/// interrupted (SIGINT, Ctrl-C): NOTE"): what the interrupted command kept. Empty: nothing.
void set_interrupt_note(std::string_view note);

/// The process' file-creation mask, read once without changing it (the mode temporaries get).
[[nodiscard]] mode_t process_umask();

/// Writes `content` to `target` atomically.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

/// Refuses (std::invalid_argument, "out: 'DIR/NAME' exists; ...") to replace an existing
/// output unless `force`; `alternative` says what else the user can do.
void refuse_existing_outputs(const std::filesystem::path& dir, const std::vector<const char*>& names, bool force,
                             std::string_view alternative = "choose a new `out` directory");
/// Creates `dir` if needed, checks that files can be created in it and takes its lock (one
/// writer per directory, output/directory_lock); throws std::invalid_argument naming the
/// field `field` when it cannot (bad input, exit status 2). Hold the lock while writing.
[[nodiscard]] DirectoryLock prepare_output_directory(const std::filesystem::path& dir, std::string_view field);

}  // namespace sailcone::output
