// sailcone — an --out directory written as one set, as every command writes it: existing
// outputs refused unless --force (before any work, and again under the directory's lock),
// stale temporaries swept when the set begins, and the manifest written last, so that a set
// with a manifest is whole. Inactive (every call a no-op) when --out was not given.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "sailcone/cli/command.hpp"
#include "sailcone/internal/directory_lock.hpp"

namespace sailcone::cli {

class OutputSet {
 public:
  /// Refuses existing outputs now (exit 2 before any work).
  OutputSet(const std::string& dir, std::vector<const char*> files, const RunContext& ctx);
  /// Creates and locks the directory, refuses again under the lock, begins the set.
  void open();
  /// A set opened and never closed (a refusal or failure after open) leaves no trace it made:
  /// the lock file it created, and the directory it created if that is empty.
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  /// The manifest of the files, with the command as run.
  void close() const;
  /// The manifest of `written` (when what was written depends on the input, as for a report).
  void close(const std::vector<std::string>& written) const;
  [[nodiscard]] bool active() const { return active_; }
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::vector<const char*> files_;
  const RunContext& ctx_;
  bool active_;
  bool created_dir_ = false;     ///< open() made the directory
  bool created_lock_ = false;    ///< open() made the lock file
  mutable bool closed_ = false;  ///< a manifest was written
  std::optional<output::DirectoryLock> lock_;
};

/// DIR/STEM.json (a document's text) and DIR/STEM.csv (what `csv` writes), each atomically: the
/// pair every analysis command with a table writes before its figures.
void write_json_and_csv(const std::filesystem::path& dir, std::string_view stem, const std::string& json_text,
                        const std::function<void(std::ostream&)>& csv);

/// A plot title from a config: its description's first clause ("Fig. 8"), at most 40
/// characters (the whole would be cut), else the file's name.
[[nodiscard]] std::string plot_title(const std::string& description, const std::string& file);

}  // namespace sailcone::cli
