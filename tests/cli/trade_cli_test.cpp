// sailcone trade end to end: outputs, refusal to overwrite, resume after a SIGKILL of the
// real executable, a changed config refused for resume, and MPI with 2 ranks giving the
// bytes of one process.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include "sailcone/internal/sha256.hpp"
#include "support/temp_dir.hpp"

#include "support/cli_call.hpp"
#include "support/sanitizer_scale.hpp"
#include "trade/trade_fixture.hpp"

namespace sailcone::cli {
namespace {

namespace fs = std::filesystem;
using test::slurp;
fs::path fresh_trade_dir(const std::string& name) {
  return test::fresh_dir("trade_" + name);
}
using test::call_cli;

fs::path write_config(const fs::path& dir, const nlohmann::json& j) {
  const fs::path p = dir / "trade.json";
  std::ofstream(p) << j.dump(2);
  return p;
}

/// The manifest's SHA-256 of the two large files is theirs: taken while they were written on a
/// fresh run, read back from them on a resumed one.
void expect_manifest_digests_match(const fs::path& out) {
  const auto m = nlohmann::json::parse(slurp(out / "manifest.json"));
  std::size_t checked = 0;
  for (const auto& f : m["files"]) {
    const std::string name = f["file"];
    if (name != "points.jsonl" && name != "points.csv") continue;
    EXPECT_EQ(f["sha256"], output::sha256_file_hex(out / name)) << name;
    EXPECT_EQ(f["bytes"], fs::file_size(out / name)) << name;
    ++checked;
  }
  EXPECT_EQ(checked, 2u);
}

std::size_t lines_in(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  std::string l;
  while (std::getline(in, l)) ++n;
  return n;
}

TEST(TradeCli, WritesRecordsSummaryAndMaps) {
  const fs::path d = fresh_trade_dir("basic");
  nlohmann::json j = test::small_trade_json(6, 5);
  j["trade"]["optimization"] = {{"gain_bound", 1e-4}};
  const fs::path cfg = write_config(d, j);
  const auto r = call_cli({"trade", cfg.string(), "--out", (d / "out").string(), "--threads", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("trade study: 30 design points, 0 errors"), std::string::npos) << r.out;
  EXPECT_EQ(lines_in(d / "out" / "points.jsonl"), 31u);  // header + 30 records
  for (const char* f : {"summary.json", "stability_map.png", "stability_map.svg", "k_min_map.png", "km_per_day_map.svg",
                        "target_km_per_day_map.png", "torque_ratios.png", "torque_ratios.svg"}) {
    EXPECT_GT(fs::file_size(d / "out" / f), 100u) << f;
  }
  EXPECT_FALSE(fs::exists(d / "out" / "points.jsonl.partial"));
  expect_manifest_digests_match(d / "out");
  const auto s = nlohmann::json::parse(slurp(d / "out" / "summary.json"));
  EXPECT_EQ(s["schema"], "sailcone.trade.summary");
  EXPECT_EQ(s["points"], 30);
  EXPECT_EQ(s["maps"]["x"], "altitude");
  EXPECT_TRUE(s["optimization"]["best"].is_object());
  EXPECT_EQ(s["methods"]["k_min"], "closed form (margins with the control potential, Sec. V.C)");
  // Every record is JSON with its index in order.
  std::ifstream in(d / "out" / "points.jsonl");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(nlohmann::json::parse(line)["schema"], "sailcone.trade.points");
  for (std::size_t i = 0; std::getline(in, line); ++i) EXPECT_EQ(nlohmann::json::parse(line)["index"], i);
  // A second run refuses to overwrite; resuming the finished study recomputes nothing.
  const auto again = call_cli({"trade", cfg.string(), "--out", (d / "out").string()});
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("exists; pass --force to replace it, or --resume to continue the study"), std::string::npos);
  const std::string before = slurp(d / "out" / "points.jsonl");
  const auto resumed = call_cli({"trade", cfg.string(), "--out", (d / "out").string(), "--resume"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("resuming: 30 of 30 points already recorded"), std::string::npos);
  EXPECT_EQ(slurp(d / "out" / "points.jsonl"), before);
  expect_manifest_digests_match(d / "out");
  // A study killed right after its header: the resume starts from point 0 on a file it did
  // not write whole.
  std::ofstream(d / "out" / "points.jsonl.partial") << before.substr(0, before.find('\n') + 1);
  fs::remove(d / "out" / "points.jsonl");
  const auto from_header = call_cli({"trade", cfg.string(), "--out", (d / "out").string(), "--resume"});
  ASSERT_EQ(from_header.code, 0) << from_header.err;
  EXPECT_EQ(slurp(d / "out" / "points.jsonl"), before);
  expect_manifest_digests_match(d / "out");
  fs::remove_all(d);
}

TEST(TradeCli, AConfigNameThatIsNotUtf8IsEscapedInTheSummary) {
  // Issue 13 item 13: failed with exit 1 from the JSON library after points.jsonl was written.
  const fs::path d = fresh_trade_dir("utf8");
  const fs::path cfg = d / "t\xff.json";
  std::ofstream(cfg) << test::small_trade_json(3, 2).dump(2);
  const auto r = call_cli({"trade", cfg.string(), "--out", (d / "o\xff").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(d / "o\xff" / "summary.json"));
  EXPECT_EQ(summary["case"], (d / "t\\xff.json").string());
  EXPECT_TRUE(fs::exists(d / "o\xff" / "manifest.json"));
}

TEST(TradeCli, ResumeRecomputesDamagedOrMisplacedRecords) {
  // The reliability scenarios: a partial journal of the first 20 records followed by record 4
  // again; with an edited digit; with garbage appended. Each resume must end with the bytes of
  // a clean run, every point once, and say what it dropped.
  const fs::path d = fresh_trade_dir("damaged");
  const fs::path cfg = write_config(d, test::small_trade_json(6, 5));
  ASSERT_EQ(call_cli({"trade", cfg.string(), "--out", (d / "clean").string()}).code, 0);
  const std::string clean = slurp(d / "clean" / "points.jsonl");
  std::vector<std::string> lines;
  {
    std::istringstream in(clean);
    for (std::string l; std::getline(in, l);) lines.push_back(l + "\n");
  }
  ASSERT_EQ(lines.size(), 31u);
  auto first = [&](std::size_t n) {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += lines[i];
    return s;
  };
  std::string edited = lines[8];
  edited.replace(edited.find("\"index\":7"), 9, "\"index\":9");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"sequence", first(21) + lines[5]},  // header + records 0-19, then record 4 again
      {"edited", first(8) + edited},
      {"garbage", first(21) + "garbage\n"}};
  for (const auto& [name, body] : cases) {
    const fs::path out = d / name;
    fs::create_directories(out);
    std::ofstream(out / "points.jsonl.partial", std::ios::binary) << body;
    const auto r = call_cli({"trade", cfg.string(), "--out", out.string(), "--resume"});
    ASSERT_EQ(r.code, 0) << name << ": " << r.err;
    EXPECT_NE(r.out.find("resume: dropped 1 record line that could not be verified"), std::string::npos)
        << name << r.out;
    EXPECT_EQ(slurp(out / "points.jsonl"), clean) << name;
    EXPECT_EQ(slurp(out / "summary.json"), slurp(d / "clean" / "summary.json")) << name;
  }
  fs::remove_all(d);
}

/// A slow study (the design optimization at each of 4000 points, about 0.9 s on one thread in
/// Release) started in the background into `out`; returns its pid once its journal holds more
/// than `lines` lines (or -pid when it never got there).
pid_t start_slow_trade(const fs::path& d, const fs::path& out, std::size_t lines, fs::path& cfg) {
  nlohmann::json j = test::small_trade_json(80, 50);
  j["trade"]["optimization"] = {{"gain_bound", 1e-4}};
  cfg = write_config(d, j);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(SAILCONE_CLI_PATH, "sailcone", "trade", cfg.c_str(), "--out", out.c_str(), "--threads", "1",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const fs::path partial = out / "points.jsonl.partial";
  for (int i = 0; i < 2000; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::error_code ec;
    if (fs::exists(partial, ec) && lines_in(partial) > lines) return pid;
  }
  return -pid;
}

TEST(TradeCli, ASecondRunOnTheSameDirectoryIsRefused) {
  SAILCONE_RELEASE_ONLY("the directory lock in DirectoryLock.*, the trade command in the shorter TradeCli tests");
  // Issue scenario: `trade C --out E & trade C --out E`. The first holds E's lock for as
  // long as it writes; the second (and a --force one) is refused with exit 2 and writes
  // nothing; the first ends with the bytes of a clean run.
  const fs::path d = fresh_trade_dir("concurrent");
  const fs::path e = d / "E";
  fs::path cfg;
  const pid_t started = start_slow_trade(d, e, 10, cfg);
  const pid_t pid = started > 0 ? started : -started;
  const bool writing = started > 0;
  const auto second = call_cli({"trade", cfg.string(), "--out", e.string(), "--force"});
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(writing) << "the first run never started writing";
  EXPECT_EQ(second.code, 2) << second.out << second.err;
  EXPECT_NE(second.err.find("is being written by another sailcone run"), std::string::npos) << second.err;
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_EQ(call_cli({"trade", cfg.string(), "--out", (d / "clean").string()}).code, 0);
  EXPECT_EQ(slurp(e / "points.jsonl"), slurp(d / "clean" / "points.jsonl"));
  fs::remove_all(d);
}

TEST(TradeCli, CtrlCSaysWhatWasKeptAndSuggestsResume) {
  // Issue 31 item 11: an interrupted trade printed nothing; now the handler says what it kept
  // and how to go on, and the process still ends with SIGINT (128 + 2 in a shell).
  const fs::path d = fresh_trade_dir("sigint");
  const fs::path out = d / "out";
  nlohmann::json j = test::small_trade_json(80, 50);
  j["trade"]["optimization"] = {{"gain_bound", 1e-4}};
  const fs::path cfg = write_config(d, j);
  const fs::path errfile = d / "stderr.txt";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(errfile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::execl(SAILCONE_CLI_PATH, "sailcone", "trade", cfg.c_str(), "--out", out.c_str(), "--threads", "1",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const fs::path partial = out / "points.jsonl.partial";
  bool midway = false;
  for (int i = 0; i < 2000 && !midway; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::error_code ec;
    midway = fs::exists(partial, ec) && lines_in(partial) > 10;
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(midway) << "the run never got part-way";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before the interrupt";
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  const std::string err = slurp(errfile);
  EXPECT_NE(err.find("sailcone: interrupted (SIGINT, Ctrl-C): "), std::string::npos) << err;
  EXPECT_NE(err.find("rerun the same command with --resume to go on"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(partial));
  EXPECT_FALSE(fs::exists(out / "manifest.json"));
}

TEST(TradeCli, ResumeAfterKillLosesNothing) {
  SAILCONE_RELEASE_ONLY("the journal's resume in TradeJournal.*");
  const fs::path d = fresh_trade_dir("kill");
  const fs::path killed = d / "killed";
  const fs::path partial = killed / "points.jsonl.partial";
  fs::path cfg;
  const pid_t started = start_slow_trade(d, killed, 100, cfg);
  const pid_t pid = started > 0 ? started : -started;
  const bool midway = started > 0;
  nlohmann::json j = nlohmann::json::parse(slurp(cfg));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(midway) << "the run never got part-way";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before the kill";
  const std::size_t recorded = lines_in(partial) - 1;
  ASSERT_LT(recorded, 4000u);
  EXPECT_FALSE(fs::exists(killed / "points.jsonl"));  // only a whole study gets the final name
  // A changed config is refused for resume, and the partial file is left as it was.
  nlohmann::json changed = j;
  changed["trade"]["optimization"]["gain_bound"] = 2e-4;
  const fs::path cfg2 = d / "changed.json";
  std::ofstream(cfg2) << changed.dump();
  const std::string partial_before = slurp(partial);
  const auto refused = call_cli({"trade", cfg2.string(), "--out", killed.string(), "--resume"});
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("was written for another config or version"), std::string::npos) << refused.err;
  EXPECT_EQ(slurp(partial), partial_before);
  // Resume, then compare with a clean run: same bytes, every point once.
  const auto resumed = call_cli({"trade", cfg.string(), "--out", killed.string(), "--resume", "--threads", "2"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("resuming: "), std::string::npos);
  const auto clean = call_cli({"trade", cfg.string(), "--out", (d / "clean").string(), "--threads", "2"});
  ASSERT_EQ(clean.code, 0) << clean.err;
  EXPECT_EQ(slurp(killed / "points.jsonl"), slurp(d / "clean" / "points.jsonl"));
  EXPECT_EQ(slurp(killed / "summary.json"), slurp(d / "clean" / "summary.json"));
  expect_manifest_digests_match(killed);
  expect_manifest_digests_match(d / "clean");
  fs::remove_all(d);
}

TEST(TradeCli, TwoMpiRanksGiveTheOneProcessOutput) {
#ifndef SAILCONE_MPIEXEC
  GTEST_SKIP() << "built without SAILCONE_MPI";
#else
  const fs::path d = fresh_trade_dir("mpi");
  nlohmann::json j = test::small_trade_json(12, 10);
  j["trade"]["optimization"] = {{"gain_bound", 1e-4}};
  const fs::path cfg = write_config(d, j);
  const auto one = call_cli({"trade", cfg.string(), "--out", (d / "one").string(), "--threads", "1"});
  ASSERT_EQ(one.code, 0) << one.err;
  // Root may run MPI programs here only with OpenMPI's explicit consent variables.
  const std::string cmd =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 '" +
      std::string(SAILCONE_MPIEXEC) + "' -n 2 '" + SAILCONE_CLI_PATH + "' trade '" + cfg.string() + "' --out '" +
      (d / "two").string() + "' --threads 1 > '" + (d / "mpi.out").string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_EQ(rc, 0) << slurp(d / "mpi.out");
  EXPECT_NE(slurp(d / "mpi.out").find("(2 processes, 1 threads each)"), std::string::npos) << slurp(d / "mpi.out");
  EXPECT_EQ(slurp(d / "two" / "points.jsonl"), slurp(d / "one" / "points.jsonl"));
  EXPECT_EQ(slurp(d / "two" / "summary.json"), slurp(d / "one" / "summary.json"));
  fs::remove_all(d);
#endif
}

TEST(TradeCli, AMapCellMatchesADirectMinGainRun) {
  // The k_min map's cell (800 km, r_c = 0.155 m) against `sailcone min-gain` on that design
  // as a plain case (its density given explicitly), which also checks it numerically.
  const fs::path d = fresh_trade_dir("cell");
  const fs::path cfg = write_config(d, test::small_trade_json(6, 5));
  ASSERT_EQ(call_cli({"trade", cfg.string(), "--out", (d / "out").string()}).code, 0);
  std::ifstream in(d / "out" / "points.jsonl");
  std::string line;
  for (int i = 0; i <= 1 + 3 * 5 + 3; ++i) std::getline(in, line);
  const auto rec = nlohmann::json::parse(line);
  ASSERT_EQ(rec["inputs"]["altitude"], 800e3);
  nlohmann::json c = test::small_trade_json();
  c.erase("trade");
  c["orbit"]["altitude"] = 800e3;
  c["sailcraft"]["cm_offset"] = rec["inputs"]["cm_offset"];
  c["environment"] = {{"density", rec["inputs"]["density"]}};
  const fs::path case_file = d / "cell.json";
  std::ofstream(case_file) << c.dump();
  const auto mg = call_cli({"min-gain", "--config", case_file.string(), "--target", "III.A.2", "--beta",
                            fmt::format("{}", rec["inputs"]["target_beta"].get<double>()), "--json"});
  ASSERT_EQ(mg.code, 0) << mg.err;
  const auto doc = nlohmann::json::parse(mg.out);
  const double k_cell = rec["target"]["k_min"].get<double>();
  ASSERT_GT(k_cell, 0.0);
  EXPECT_NEAR(doc["k_min"]["value"].get<double>(), k_cell, 1e-9 * k_cell) << doc["k_min"].dump();
  EXPECT_NEAR(doc["k_min"]["numerical"]["hessian"].get<double>(), k_cell, 1e-6 * k_cell);
  fs::remove_all(d);
}

TEST(TradeCli, BadFlagsAndFiles) {
  const fs::path d = fresh_trade_dir("flags");
  const fs::path cfg = write_config(d, test::small_trade_json(2, 2));
  const auto t = call_cli({"trade", cfg.string(), "--threads", "0", "--out", (d / "o").string()});
  EXPECT_EQ(t.code, 2);
  EXPECT_NE(t.err.find("--threads"), std::string::npos) << t.err;
  const auto both = call_cli({"trade", cfg.string(), "--resume", "--force", "--out", (d / "o").string()});
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("--resume: cannot be combined with --force"), std::string::npos);
  const auto missing = call_cli({"trade", (d / "none.json").string()});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("no such file"), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "o"));
  fs::remove_all(d);
}

TEST(TradeCli, ASeasonTradeGivesTheSameBytesOnOneTwoThreadsAndTwoRanks) {
  SAILCONE_RELEASE_ONLY("the threads and ranks in TradeRunner.*, the season per point in SeasonCli.*");
  // Issue 16: the mission-geometry axes (sun-synchronous altitudes x LTAN) with a season per
  // point, through the same runner: 1 thread, 2 threads and 2 MPI ranks write the same records,
  // table and summary; the summary ranks the designs by their worst date.
  const fs::path d = fresh_trade_dir("season");
  nlohmann::json j =
      nlohmann::json::parse(slurp(fs::path(SAILCONE_SOURCE_DIR) / "analysis/trade-season-sun-synchronous.json"));
  j["trade"]["sweep"]["altitude"]["count"] = 2;
  j["trade"]["sweep"]["ltan_hours"]["count"] = 2;  // 15 h and 18 h
  j["trade"]["season"]["step_days"] = 30;
  const fs::path cfg = write_config(d, j);
  const auto one = call_cli({"trade", cfg.string(), "--out", (d / "one").string(), "--threads", "1"});
  ASSERT_EQ(one.code, 0) << one.err;
  const auto two = call_cli({"trade", cfg.string(), "--out", (d / "two").string(), "--threads", "2"});
  ASSERT_EQ(two.code, 0) << two.err;
  for (const char* f : {"points.jsonl", "points.csv", "summary.json"})
    EXPECT_EQ(slurp(d / "two" / f), slurp(d / "one" / f)) << f;
  const auto summary = nlohmann::json::parse(slurp(d / "one" / "summary.json"));
  ASSERT_TRUE(summary.contains("worst_season"));
  EXPECT_EQ(summary["worst_season"]["points_analysed"], 4);
  // Every record carries its worst date and the response there.
  std::ifstream in(d / "one" / "points.jsonl");
  std::string line;
  std::getline(in, line);
  int records = 0;
  while (std::getline(in, line)) {
    const auto r = nlohmann::json::parse(line);
    ASSERT_TRUE(r.contains("season")) << line;
    EXPECT_TRUE(r["season"]["worst_date"].is_string());
    EXPECT_GT(r["season"]["sun_angle_to_orbit_normal_deg"].get<double>(), 20.0);  // never the paper's s = o
    // Issue 32 item 16: the node swept by its local time is named by its right ascension too.
    EXPECT_TRUE(r["inputs"]["raan"].is_number()) << r["inputs"].dump();
    ++records;
  }
  EXPECT_EQ(records, 4);
  EXPECT_NE(slurp(d / "one" / "points.csv").find(",season_worst_date,"), std::string::npos);
#ifdef SAILCONE_MPIEXEC
  const std::string cmd =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 '" +
      std::string(SAILCONE_MPIEXEC) + "' -n 2 '" + SAILCONE_CLI_PATH + "' trade '" + cfg.string() + "' --out '" +
      (d / "ranks").string() + "' --threads 1 > '" + (d / "mpi.out").string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(d / "mpi.out");
  for (const char* f : {"points.jsonl", "points.csv", "summary.json"})
    EXPECT_EQ(slurp(d / "ranks" / f), slurp(d / "one" / f)) << f;
#endif
  fs::remove_all(d);
}

}  // namespace
}  // namespace sailcone::cli
