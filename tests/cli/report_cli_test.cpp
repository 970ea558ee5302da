// sailcone report end to end (issue 32 item 6): a report killed during its trade study left
// trade/points.jsonl.partial and had no way to go on from it. `report --resume` goes on from the
// journalled points and gives the bytes of an uninterrupted report; --resume with --force is
// refused, and without either the existing report is refused.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/cli_call.hpp"
#include "support/temp_dir.hpp"
#include "trade/trade_fixture.hpp"

namespace sailcone::cli {
namespace {

namespace fs = std::filesystem;
using test::call_cli;
using test::slurp;

TEST(ReportCli, ResumeGoesOnFromTheTradeJournalOfAKilledReport) {
  const fs::path d = test::fresh_dir("report_resume");
  const fs::path cfg = d / "report.json";
  std::ofstream(cfg) << test::small_trade_json(4, 3).dump(2);
  const fs::path out = d / "out";
  const auto first = call_cli({"report", cfg.string(), "--out", out.string(), "--points", "41", "--threads", "2"});
  ASSERT_EQ(first.code, 0) << first.err;
  const std::string records = slurp(out / "trade" / "points.jsonl");
  const std::string page = slurp(out / "report.html");

  // What a kill during the trade leaves: the journal with its header and the first 5 records,
  // no final records, no page and no manifest.
  {
    std::ifstream in(out / "trade" / "points.jsonl");
    std::ofstream partial(out / "trade" / "points.jsonl.partial");
    std::string line;
    for (int i = 0; i < 6 && std::getline(in, line); ++i) partial << line << "\n";
  }
  for (const char* f : {"trade/points.jsonl", "report.html", "manifest.json"}) fs::remove(out / f);

  const auto refused = call_cli({"report", cfg.string(), "--out", out.string(), "--points", "41"});
  EXPECT_EQ(refused.code, 2) << refused.err;
  const auto both = call_cli({"report", cfg.string(), "--out", out.string(), "--resume", "--force"});
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("--resume: cannot be combined with --force"), std::string::npos) << both.err;

  const auto resumed =
      call_cli({"report", cfg.string(), "--out", out.string(), "--points", "41", "--threads", "2", "--resume"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(slurp(out / "trade" / "points.jsonl"), records);
  EXPECT_FALSE(fs::exists(out / "trade" / "points.jsonl.partial"));
  EXPECT_TRUE(fs::exists(out / "manifest.json"));
  EXPECT_EQ(slurp(out / "report.html"), page);
  fs::remove_all(d);
}

}  // namespace
}  // namespace sailcone::cli
