// Trade journal (io/trade_journal): fresh start, refusal to overwrite, resume after a torn
// line, refusal of a changed config, completion by rename.
#include "sailcone/output/trade_journal.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

namespace sailcone::output {
namespace {

namespace fs = std::filesystem;
using test::slurp;
fs::path fresh(const std::string& name) { return test::fresh_dir("journal_" + name); }



TEST(TradeJournal, ResumeDropsATornLineAndContinues) {
  const fs::path d = fresh("torn");
  {
    TradeJournal j(d, "abc", 4, false, false);
    EXPECT_EQ(j.done(), 0u);
    j.append("{\"index\":0}\n{\"index\":1}\n");
  }  // killed here: no finish
  // A torn third record, as a kill during a write leaves it.
  std::ofstream(d / "points.jsonl.partial", std::ios::app) << "{\"ind";
  EXPECT_FALSE(fs::exists(d / "points.jsonl"));
  {
    TradeJournal j(d, "abc", 4, true, false);
    EXPECT_EQ(j.done(), 2u);
    j.append("{\"index\":2}\n{\"index\":3}\n");
    j.finish();
  }
  EXPECT_FALSE(fs::exists(d / "points.jsonl.partial"));
  EXPECT_EQ(slurp(d / "points.jsonl"), TradeJournal::header_line("abc", 4) +
                                           "\n{\"index\":0}\n{\"index\":1}\n{\"index\":2}\n{\"index\":3}\n");
  // Resuming a finished study has nothing left to do.
  TradeJournal again(d, "abc", 4, true, false);
  EXPECT_EQ(again.done(), 4u);
  fs::remove_all(d);
}

TEST(TradeJournal, ChangedConfigIsRefusedForResume) {
  const fs::path d = fresh("changed");
  {
    TradeJournal j(d, "abc", 4, false, false);
    j.append("{\"index\":0}\n");
  }
  try {
    TradeJournal j(d, "def", 4, true, false);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "resume: '" + (d / "points.jsonl.partial").string() +
                                         "' was written for another config or version (config hash abc, this config "
                                         "def); rerun without `resume` and with `force` to start over");
  }
  fs::remove_all(d);
}

TEST(TradeJournal, FreshStartRefusesExistingFilesUnlessForced) {
  const fs::path d = fresh("exists");
  { TradeJournal j(d, "abc", 1, false, false); }
  EXPECT_THROW(TradeJournal(d, "abc", 1, false, false), std::invalid_argument);
  TradeJournal forced(d, "abc", 1, false, true);
  EXPECT_EQ(forced.done(), 0u);
  EXPECT_EQ(slurp(d / "points.jsonl.partial"), TradeJournal::header_line("abc", 1) + "\n");
  fs::remove_all(d);
}

}  // namespace
}  // namespace sailcone::output
