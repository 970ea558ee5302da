#include "sailcone/output/manifest.hpp"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/internal/parallel_for.hpp"
#include "sailcone/internal/sha256.hpp"
#include "sailcone/internal/utf8.hpp"
#include "sailcone/output/io_error.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

namespace fs = std::filesystem;

namespace {

constexpr const char* previous_name = ".manifest.previous.json";

/// A name a manifest lists: a relative path inside the directory (a report's trade/...).
bool inside(const fs::path& rel) {
  return !rel.empty() && !rel.is_absolute() &&
         std::none_of(rel.begin(), rel.end(), [](const fs::path& part) { return part == ".." || part == "."; });
}

}  // namespace

void begin_output_set(const fs::path& dir, bool replacing) {
  std::error_code ec;
  // The hidden temporaries of an earlier run that was killed (".NAME.tmp-XXXXXX", output/
  // atomic_file): under the directory's lock no other writer has any, so they are stale.
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it.depth() > 1) {
      it.disable_recursion_pending();
      continue;
    }
    const std::string name = it->path().filename().string();
    const auto at = name.rfind(".tmp-");
    if (name.size() > 1 && name[0] == '.' && at != std::string::npos && at > 0 && name.size() == at + 11 &&
        it->is_regular_file(ec)) {
      std::error_code rm;
      fs::remove(it->path(), rm);
    }
  }
  ec.clear();
  // A set kept aside by a run that did not finish is never applied to another.
  fs::remove(dir / previous_name, ec);
  if (replacing && fs::exists(dir / manifest_name, ec)) {
    fs::rename(dir / manifest_name, dir / previous_name, ec);
    if (ec)
      throw io_error(fmt::format("cannot set the old '{}' aside: {}", (dir / manifest_name).string(), ec.message()));
    return;
  }
  fs::remove(dir / manifest_name, ec);
  if (ec) throw io_error(fmt::format("cannot remove the old '{}': {}", (dir / manifest_name).string(), ec.message()));
}

void write_manifest(const fs::path& dir, const std::vector<std::string>& files, const std::vector<std::string>& command,
                    const std::map<std::string, std::string>& hashed) {
  std::error_code ec;
  if (fs::exists(dir / previous_name, ec)) {
    std::ifstream in(dir / previous_name);
    const nlohmann::json old = nlohmann::json::parse(in, nullptr, false);
    in.close();
    if (old.is_object() && old.contains("files") && old["files"].is_array()) {
      for (const auto& f : old["files"]) {
        if (!f.is_object() || !f.contains("file") || !f["file"].is_string()) continue;
        const std::string name = f["file"].get<std::string>();
        const fs::path rel(name);
        if (!inside(rel) || std::find(files.begin(), files.end(), name) != files.end()) continue;
        fs::remove(dir / rel, ec);
        if (ec)
          throw io_error(fmt::format("cannot remove the previous run's '{}': {}", (dir / rel).string(), ec.message()));
        // A folder of the previous set goes when it is left empty.
        for (fs::path d = rel.parent_path(); !d.empty(); d = d.parent_path()) {
          if (!fs::remove(dir / d, ec)) break;
        }
      }
    }
    fs::remove(dir / previous_name, ec);
  }
  ojson j = document_header("sailcone.manifest");
  ojson args = ojson::array();
  for (const std::string& a : command) args.push_back(utf8_text(a));  // arguments are bytes
  j["command"] = std::move(args);
  std::vector<std::uintmax_t> sizes(files.size());
  std::vector<std::string> digests(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    const fs::path p = dir / files[i];
    std::error_code ec;
    sizes[i] = fs::file_size(p, ec);
    if (ec) throw io_error(fmt::format("cannot list '{}' in the manifest: {}", p.string(), ec.message()));
    if (const auto h = hashed.find(files[i]); h != hashed.end()) digests[i] = h->second;
  }
  internal::parallel_for(files.size(), 0, [&](std::size_t i) {
    if (digests[i].empty()) digests[i] = sha256_file_hex(dir / files[i]);
  });
  ojson list = ojson::array();
  for (std::size_t i = 0; i < files.size(); ++i) {
    list.push_back({{"file", files[i]}, {"bytes", sizes[i]}, {"sha256", digests[i]}});
  }
  j["files"] = std::move(list);
  write_file_atomically(dir / manifest_name, document_text(j, manifest_name));
}

}  // namespace sailcone::output
