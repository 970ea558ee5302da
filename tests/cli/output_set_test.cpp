// An --out set (cli/output_set) that a run opens and never closes leaves nothing it made
// (issue 32 item 7): min-damping with no response at the top gain (an analysis result, exit 1)
// into a new directory leaves no directory and no lock file; into an existing directory,
// no lock file that was not there, and the files already there untouched.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sailcone/cli/output_set.hpp"
#include "support/cli_call.hpp"

namespace sailcone {
namespace {

namespace fs = std::filesystem;

TEST(OutputSet, ARunThatEndsBeforeItsManifestLeavesNothingItMade) {
  const fs::path base = fs::temp_directory_path() / ("sailcone_output_set_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string cfg = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json";
  const fs::path fresh = base / "new";
  const auto r = test::call_cli({"min-damping", cfg, "--gain-to", "1e308", "--out", fresh.string()});
  EXPECT_EQ(r.code, 1) << r.err;  // no response to continue: an analysis result, not bad input
  EXPECT_NE(r.err.find("no periodic response to continue"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(fresh));
  const fs::path old = base / "old";
  fs::create_directories(old);
  std::ofstream(old / "notes.txt") << "mine";
  const auto again = test::call_cli({"min-damping", cfg, "--gain-to", "1e308", "--out", old.string()});
  EXPECT_EQ(again.code, 1) << again.err;
  EXPECT_TRUE(fs::exists(old / "notes.txt"));
  EXPECT_FALSE(fs::exists(old / ".sailcone.lock"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(old)) ++entries;
  EXPECT_EQ(entries, 1);
  fs::remove_all(base);
}

TEST(OutputSet, APlotTitleCutFromTheDescriptionSaysItIsCut) {
  // Issue 31 item 2: titles were cut at 40 bytes with no ellipsis ("...rotated -").
  EXPECT_EQ(cli::plot_title("Fig. 7: the rest", "f.json"), "Fig. 7");
  EXPECT_EQ(cli::plot_title("short one", "f.json"), "short one");
  EXPECT_EQ(cli::plot_title("", "dir/f.json"), "f.json");
  const std::string cut = cli::plot_title("Fig. 7 with the control torque rotated -6 deg about n and more", "f.json");
  EXPECT_EQ(cut, "Fig. 7 with the control torque rotated…");
  // No word to cut at: 40 bytes, never inside a UTF-8 character.
  const std::string greek = cli::plot_title(std::string(39, 'x') + "ββββ", "f.json");
  EXPECT_EQ(greek, std::string(39, 'x') + "…");
}

}  // namespace
}  // namespace sailcone
