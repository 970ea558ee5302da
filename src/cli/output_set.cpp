#include "sailcone/cli/output_set.hpp"

#include <algorithm>

#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/manifest.hpp"

namespace sailcone::cli {

OutputSet::OutputSet(const std::string& dir, std::vector<const char*> files, const RunContext& ctx)
    : dir_(dir), files_(std::move(files)), ctx_(ctx), active_(!dir.empty()) {
  if (active_) output::refuse_existing_outputs(dir_, files_, ctx_.force);
}

void OutputSet::open() {
  if (!active_) return;
  std::error_code ec;
  created_dir_ = !std::filesystem::exists(dir_, ec);
  created_lock_ = !std::filesystem::exists(dir_ / output::DirectoryLock::file_name, ec);
  lock_.emplace(output::prepare_output_directory(dir_, "out"));
  output::refuse_existing_outputs(dir_, files_, ctx_.force);  // again, now that no one else writes
  output::begin_output_set(dir_, ctx_.force);
}

OutputSet::~OutputSet() {
  if (!lock_ || closed_) return;
  lock_.reset();
  std::error_code ec;
  if (created_lock_) std::filesystem::remove(dir_ / output::DirectoryLock::file_name, ec);
  if (created_dir_) std::filesystem::remove(dir_, ec);  // only when empty: a partial set stays to be seen
}

void OutputSet::close() const {
  if (active_) output::write_manifest(dir_, {files_.begin(), files_.end()}, ctx_.command);
  closed_ = true;
}

void OutputSet::close(const std::vector<std::string>& written) const {
  if (active_) output::write_manifest(dir_, written, ctx_.command);
  closed_ = true;
}

void write_json_and_csv(const std::filesystem::path& dir, std::string_view stem, const std::string& json_text,
                        const std::function<void(std::ostream&)>& csv) {
  output::write_file_atomically(dir / (std::string(stem) + ".json"), json_text);
  output::AtomicFile table(dir / (std::string(stem) + ".csv"));
  csv(table.stream());
  table.commit();
}

std::string plot_title(const std::string& description, const std::string& file) {
  if (description.empty()) return std::filesystem::path(file).filename().string();
  // The description's head: up to its first colon, or its first 40 bytes cut at a word and
  // marked "…" (a cut title must say it is cut).
  constexpr std::size_t most = 40;
  const std::size_t colon = description.find(':');
  if (colon != std::string::npos && colon <= most) return description.substr(0, colon);
  if (description.size() <= most) return description;
  std::size_t cut = description.rfind(' ', most);
  if (cut == std::string::npos || cut < most / 2) {
    cut = most;
    while (cut > 0 && (static_cast<unsigned char>(description[cut]) & 0xC0) == 0x80)
      --cut;  // not inside a UTF-8 character
  }
  return description.substr(0, cut) + "…";
}

}  // namespace sailcone::cli
