#include "sailcone/cli/output_set.hpp"

#include <algorithm>

#include "sailcone/output/atomic_file.hpp"
#include "sailcone/output/manifest.hpp"

namespace sailcone::cli {

OutputSet::OutputSet(const std::string& dir, std::vector<const char*> files, const RunContext& ctx)
    : dir_(dir), files_(std::move(files)), ctx_(ctx), active_(!dir.empty()) {
  if (active_) output::refuse_existing_outputs(dir_, files_, ctx_.force);
}

void OutputSet::open() {
  if (!active_) return;
  lock_.emplace(output::prepare_output_directory(dir_, "out"));
  output::refuse_existing_outputs(dir_, files_, ctx_.force);  // again, now that no one else writes
  output::begin_output_set(dir_);
}

void OutputSet::close() const {
  if (active_) output::write_manifest(dir_, {files_.begin(), files_.end()}, ctx_.command);
}

void OutputSet::close(const std::vector<std::string>& written) const {
  if (active_) output::write_manifest(dir_, written, ctx_.command);
}

std::string plot_title(const std::string& description, const std::string& file) {
  if (description.empty()) return std::filesystem::path(file).filename().string();
  return description.substr(0, std::min(description.find(':'), std::size_t{40}));
}

}  // namespace sailcone::cli
