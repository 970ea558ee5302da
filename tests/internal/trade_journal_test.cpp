// Trade journal (output/trade_journal): fresh start, refusal to overwrite, resume after a torn
// line, refusal of a changed config, completion by rename; resume verifies every record (its
// checksum and its place in the sequence) and recomputes from the first that fails; a journal
// of format version 1 (FNV seals) of the same config is read with its own seals and upgraded.
#include "sailcone/internal/trade_journal.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sailcone/internal/record_seal.hpp"
#include "sailcone/internal/sha256.hpp"
#include "support/temp_dir.hpp"

namespace sailcone::output {
namespace {

namespace fs = std::filesystem;
using test::slurp;
fs::path fresh(const std::string& name) {
  return test::fresh_dir("journal_" + name);
}

/// A sealed record line for point i.
std::string rec(std::size_t i) {
  return seal_record("{\"index\":" + std::to_string(i) + "}\n");
}
std::string recs(std::size_t from, std::size_t to) {
  std::string s;
  for (std::size_t i = from; i < to; ++i) s += rec(i);
  return s;
}

/// Writes header + `body` as a killed study's partial journal of `points` points.
fs::path partial_with(const std::string& name, const std::string& body, std::size_t points = 6) {
  const fs::path d = fresh(name);
  std::ofstream(d / "points.jsonl.partial", std::ios::binary) << TradeJournal::header_line("abc", points) << "\n"
                                                              << body;
  return d;
}

/// A journal of format version 1 (FNV seals, the FNV config hash "old") as a killed study left it.
fs::path version1_partial(const std::string& name, std::size_t records, std::size_t points) {
  const fs::path d = fresh(name);
  std::ofstream out(d / "points.jsonl.partial", std::ios::binary);
  out << TradeJournal::header_line("old", points, 1) << "\n";
  for (std::size_t i = 0; i < records; ++i) out << seal_record("{\"index\":" + std::to_string(i) + "}\n", 1);
  return d;
}

TEST(TradeJournal, AVersion1JournalOfTheSameConfigIsReadAndRewrittenAsVersion2) {
  const fs::path d = version1_partial("v1", 3, 5);
  {
    TradeJournal j(d, "abc", 5, true, false, "old");
    EXPECT_EQ(j.done(), 3u);
    EXPECT_EQ(j.dropped(), 0u);
    j.append(recs(3, 5));
    j.finish();
  }
  // The whole file is version 2 now: its header and every seal, the old records included.
  EXPECT_EQ(slurp(d / "points.jsonl"), TradeJournal::header_line("abc", 5) + "\n" + recs(0, 5));
  fs::remove_all(d);
}

TEST(TradeJournal, AVersion1JournalIsVerifiedWithItsOwnSeals) {
  // An edited version 1 record is dropped as an edited version 2 record is.
  const fs::path d = version1_partial("v1edit", 4, 6);
  std::string text = slurp(d / "points.jsonl.partial");
  text.replace(text.find("{\"index\":2"), 10, "{\"index\":7");
  std::ofstream(d / "points.jsonl.partial", std::ios::binary) << text;
  TradeJournal j(d, "abc", 6, true, false, "old");
  EXPECT_EQ(j.done(), 2u);
  EXPECT_EQ(j.drop_reason(), "record 2: checksum does not match its content");
  fs::remove_all(d);
}

TEST(TradeJournal, AVersion1JournalOfAnotherConfigIsRefused) {
  const fs::path d = version1_partial("v1other", 2, 6);
  EXPECT_THROW(TradeJournal(d, "abc", 6, true, false, "different"), std::invalid_argument);
  EXPECT_THROW(TradeJournal(d, "abc", 6, true, false), std::invalid_argument);  // no version 1 hash given
  fs::remove_all(d);
}

TEST(TradeJournal, TheTwoSealVersionsDiffer) {
  const std::string line = "{\"index\":0,\"x\":1.5}";
  EXPECT_NE(seal_record(line, 1), seal_record(line, 2));
  EXPECT_FALSE(seal_error(seal_record(line, 1), 1).has_value());
  EXPECT_TRUE(seal_error(seal_record(line, 1), 2).has_value());
  EXPECT_EQ(unsealed(seal_record(line)), line);
}

TEST(TradeJournal, ResumeDropsATornLineAndContinues) {
  const fs::path d = fresh("torn");
  {
    TradeJournal j(d, "abc", 4, false, false);
    EXPECT_EQ(j.done(), 0u);
    j.append(recs(0, 2));
  }  // killed here: no finish
  // A torn third record, as a kill during a write leaves it.
  std::ofstream(d / "points.jsonl.partial", std::ios::app) << "{\"ind";
  EXPECT_FALSE(fs::exists(d / "points.jsonl"));
  {
    TradeJournal j(d, "abc", 4, true, false);
    EXPECT_EQ(j.done(), 2u);
    EXPECT_EQ(j.dropped(), 1u);
    EXPECT_EQ(j.drop_reason(), "record 2: cut short (no newline)");
    j.append(recs(2, 4));
    j.finish();
  }
  EXPECT_FALSE(fs::exists(d / "points.jsonl.partial"));
  EXPECT_EQ(slurp(d / "points.jsonl"), TradeJournal::header_line("abc", 4) + "\n" + recs(0, 4));
  // Resuming a finished study has nothing left to do.
  TradeJournal again(d, "abc", 4, true, false);
  EXPECT_EQ(again.done(), 4u);
  fs::remove_all(d);
}

TEST(TradeJournal, AFreshJournalKnowsTheDigestOfWhatItWrote) {
  // The manifest takes points.jsonl's SHA-256 from the journal instead of reading the file
  // back. More than 8 MiB of records, so the writeback hint runs too.
  const fs::path d = fresh("digest");
  constexpr std::size_t n = 200000;
  {
    TradeJournal j(d, "abc", n, false, false);
    for (std::size_t i = 0; i < n; i += 1000) j.append(recs(i, i + 1000));
    EXPECT_FALSE(j.sha256().has_value());  // not before finish
    j.finish();
    ASSERT_TRUE(j.sha256().has_value());
    ASSERT_GT(fs::file_size(d / "points.jsonl"), std::uintmax_t{8} << 20);
    EXPECT_EQ(*j.sha256(), sha256_file_hex(d / "points.jsonl"));
  }
  // A journal that continues an earlier run's file did not see all of it: no digest.
  const fs::path r = partial_with("digest_resumed", recs(0, 2), 4);
  TradeJournal j(r, "abc", 4, true, false);
  j.append(recs(2, 4));
  j.finish();
  EXPECT_FALSE(j.sha256().has_value());
  fs::remove_all(d);
  fs::remove_all(r);
}

TEST(TradeJournal, ResumeRecomputesFromAnOutOfSequenceRecord) {
  // Issue scenario: the first 200 lines, then line 6 again (record 4 twice, 200 never made).
  const fs::path d = partial_with("sequence", recs(0, 3) + rec(1) + recs(3, 5));
  TradeJournal j(d, "abc", 6, true, false);
  EXPECT_EQ(j.done(), 3u);
  EXPECT_EQ(j.dropped(), 3u);
  EXPECT_EQ(j.drop_reason(), "record 3: index 1 where 3 was due");
  j.append(recs(3, 6));
  j.finish();
  EXPECT_EQ(slurp(d / "points.jsonl"), TradeJournal::header_line("abc", 6) + "\n" + recs(0, 6));
  fs::remove_all(d);
}

TEST(TradeJournal, ResumeRefusesAnEditedOrForeignRecord) {
  std::string edited = rec(2);
  edited.replace(edited.find(":2"), 2, ":7");  // an edited digit, checksum kept
  const fs::path a = partial_with("edited", recs(0, 2) + edited + recs(3, 4));
  TradeJournal ja(a, "abc", 6, true, false);
  EXPECT_EQ(ja.done(), 2u);
  EXPECT_EQ(ja.dropped(), 2u);
  EXPECT_EQ(ja.drop_reason(), "record 2: checksum does not match its content");
  fs::remove_all(a);
  const fs::path b = partial_with("garbage", recs(0, 3) + "garbage\n");
  TradeJournal jb(b, "abc", 6, true, false);
  EXPECT_EQ(jb.done(), 3u);
  EXPECT_EQ(jb.drop_reason(), "record 3: no checksum at its end");
  fs::remove_all(b);
  const fs::path c = partial_with("unsealed", "{\"index\":0}\n");
  TradeJournal jc(c, "abc", 6, true, false);
  EXPECT_EQ(jc.done(), 0u);
  EXPECT_EQ(jc.dropped(), 1u);
  fs::remove_all(c);
}

TEST(TradeJournal, ADamagedFinishedFileIsRefused) {
  const fs::path d = fresh("finished");
  std::string bad = rec(1);
  bad[bad.size() - 4] = bad[bad.size() - 4] == '0' ? '1' : '0';  // one hex digit of the checksum
  std::ofstream(d / "points.jsonl", std::ios::binary) << TradeJournal::header_line("abc", 3) << "\n"
                                                      << rec(0) << bad << rec(2);
  try {
    TradeJournal j(d, "abc", 3, true, false);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is damaged (record 1: checksum does not match its content)"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(d);
}

TEST(TradeJournal, SealedRecordsCheckTheirContent) {
  const std::string line = seal_record("{\"index\":5,\"x\":\"a\"}\n");
  EXPECT_EQ(line.substr(0, 24), "{\"index\":5,\"x\":\"a\",\"chec");
  EXPECT_EQ(line.back(), '\n');
  EXPECT_FALSE(seal_error(line.substr(0, line.size() - 1)).has_value());
  EXPECT_EQ(seal_error("{\"index\":5}"), "no checksum at its end");
}

TEST(TradeJournal, ChangedConfigIsRefusedForResume) {
  const fs::path d = fresh("changed");
  {
    TradeJournal j(d, "abc", 4, false, false);
    j.append(rec(0));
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
