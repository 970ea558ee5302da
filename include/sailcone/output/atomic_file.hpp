// sailcone — output files that appear whole or not at all.
// Data is written to a temporary file in the target's folder and renamed over the
// target on commit, so a run killed midway leaves the old file or none, never a part.
#pragma once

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
  /// Flushes, checks that the data reached the file, and renames it over the target.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `content` to `target` atomically.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

/// Refuses (std::invalid_argument, "out: 'DIR/NAME' exists; ...") to replace an existing
/// output unless `force`; `alternative` says what else the user can do.
void refuse_existing_outputs(const std::filesystem::path& dir, const std::vector<const char*>& names, bool force,
                             std::string_view alternative = "choose a new `out` directory");
/// Creates `dir` if needed and checks that files can be created in it; throws
/// std::invalid_argument naming the field `field` when it cannot (bad input, exit status 2).
void prepare_output_directory(const std::filesystem::path& dir, std::string_view field);

}  // namespace sailcone::output
