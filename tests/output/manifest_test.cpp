// The manifest of an output set: every file with its size and SHA-256, the command and the
// version; removed before a run writes, so only a finished run leaves one.
#include "sailcone/output/manifest.hpp"

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/internal/sha256.hpp"
#include "sailcone/output/io_error.hpp"
#include "support/temp_dir.hpp"

namespace sailcone::output {
namespace {

TEST(Manifest, ListsEveryFileWithItsChecksum) {
  const auto dir = test::fresh_dir("manifest");
  std::ofstream(dir / "a.json") << "{\"x\": 1}\n";
  std::ofstream(dir / "b.svg") << "<svg></svg>\n";
  write_manifest(dir, {"a.json", "b.svg"}, {"sailcone", "bifurcation", "--out", dir.string()});
  const auto j = nlohmann::json::parse(test::slurp(dir / manifest_name));
  EXPECT_EQ(j["schema"], "sailcone.manifest");
  EXPECT_EQ(j["command"][1], "bifurcation");
  ASSERT_EQ(j["files"].size(), 2u);
  EXPECT_EQ(j["files"][0]["file"], "a.json");
  EXPECT_EQ(j["files"][0]["bytes"], 9);
  EXPECT_EQ(j["files"][0]["sha256"], sha256_hex("{\"x\": 1}\n"));
  EXPECT_EQ(j["files"][1]["sha256"], sha256_file_hex(dir / "b.svg"));
  begin_output_set(dir);
  EXPECT_FALSE(std::filesystem::exists(dir / manifest_name));
  EXPECT_THROW(write_manifest(dir, {"missing.png"}, {}), io_error);
  EXPECT_FALSE(std::filesystem::exists(dir / manifest_name));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::output
