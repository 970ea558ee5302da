#include "sailcone/output/manifest.hpp"

#include <fmt/format.h>

#include "sailcone/output/atomic_file.hpp"
#include "sailcone/output/io_error.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/sha256.hpp"
#include "sailcone/utf8.hpp"

namespace sailcone::output {

namespace fs = std::filesystem;

void begin_output_set(const fs::path& dir) {
  std::error_code ec;
  fs::remove(dir / manifest_name, ec);
  if (ec) throw io_error(fmt::format("cannot remove the old '{}': {}", (dir / manifest_name).string(), ec.message()));
}

void write_manifest(const fs::path& dir, const std::vector<std::string>& files, const std::vector<std::string>& command) {
  ojson j = document_header("sailcone.manifest");
  ojson args = ojson::array();
  for (const std::string& a : command) args.push_back(utf8_text(a));  // arguments are bytes
  j["command"] = std::move(args);
  ojson list = ojson::array();
  for (const std::string& name : files) {
    const fs::path p = dir / name;
    std::error_code ec;
    const auto size = fs::file_size(p, ec);
    if (ec) throw io_error(fmt::format("cannot list '{}' in the manifest: {}", p.string(), ec.message()));
    list.push_back({{"file", name}, {"bytes", size}, {"sha256", sha256_file_hex(p)}});
  }
  j["files"] = std::move(list);
  write_file_atomically(dir / manifest_name, document_text(j, manifest_name));
}

}  // namespace sailcone::output
