// Outputs: a run killed mid-way leaves the old file (never a partial one), and the same
// inputs give byte-identical JSON.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "support/sanitizer_scale.hpp"
#include "support/temp_dir.hpp"

#include "sailcone/cli/app.hpp"

namespace sailcone::cli {
namespace {

namespace fs = std::filesystem;
using test::slurp;
fs::path fresh(const std::string& name) {
  return test::fresh_dir("out_" + name);
}

/// Starts `sailcone bifurcation` on a grid that takes seconds to write into `dir`, sends
/// `sig` once its temporary JSON holds data, and returns the wait status.
int stop_while_writing(const fs::path& dir, int sig, bool& writing) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string out = dir.string();
    ::execl(SAILCONE_CLI_PATH, "sailcone", "bifurcation", "--points", "3000000", "--out", out.c_str(), "--force",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  writing = false;
  for (int i = 0; i < 400 && !writing; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    for (const auto& e : fs::directory_iterator(dir)) {
      std::error_code ec;
      if (e.path().filename().string().rfind(".bifurcation.json.tmp-", 0) == 0 &&
          fs::file_size(e.path(), ec) > 100000) {
        writing = true;
      }
    }
  }
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

std::vector<std::string> hidden_temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().filename().string());
  }
  return out;
}

TEST(Outputs, OnlyAFinishedRunLeavesAManifest) {
  // A finished run lists its four files (JSON, CSV, PNG, SVG) with their checksums; a --force run stopped while it
  // writes removes that manifest first, so the mixed set it leaves cannot pass for whole.
  const fs::path dir = fresh("manifest");
  std::ostringstream out, err;
  ASSERT_EQ(cli::run({"bifurcation", "--points", "101", "--out", dir.string()}, out, err), 0) << err.str();
  const auto m = nlohmann::json::parse(slurp(dir / "manifest.json"));
  ASSERT_EQ(m["files"].size(), 4u);
  EXPECT_EQ(m["command"][0], "sailcone");
  for (const auto& f : m["files"]) {
    EXPECT_EQ(f["bytes"].get<std::uintmax_t>(), fs::file_size(dir / f["file"].get<std::string>())) << f;
  }
  bool writing = false;
  (void)stop_while_writing(dir, SIGKILL, writing);
  ASSERT_TRUE(writing);
  EXPECT_FALSE(fs::exists(dir / "manifest.json"));
  fs::remove_all(dir);
}

TEST(Outputs, KilledRunLeavesTheOldFileWhole) {
  const fs::path dir = fresh("kill");
  std::ofstream(dir / "bifurcation.json") << "{\"old\": true}\n";
  bool writing = false;
  const int status = stop_while_writing(dir, SIGKILL, writing);
  ASSERT_TRUE(writing) << "the run never reached the writing stage";
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(slurp(dir / "bifurcation.json"), "{\"old\": true}\n");
  fs::remove_all(dir);
}

TEST(Outputs, InterruptedRunRemovesItsTemporaries) {
  // SIGINT and SIGTERM (unlike SIGKILL) are caught: the hidden temporaries go, the old file
  // stays whole, and the run still ends by that signal.
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path dir = fresh("interrupt");
    std::ofstream(dir / "bifurcation.json") << "{\"old\": true}\n";
    bool writing = false;
    const int status = stop_while_writing(dir, sig, writing);
    ASSERT_TRUE(writing) << "the run never reached the writing stage";
    ASSERT_TRUE(WIFSIGNALED(status)) << sig;
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_EQ(hidden_temporaries(dir), std::vector<std::string>{}) << sig;
    EXPECT_EQ(slurp(dir / "bifurcation.json"), "{\"old\": true}\n");
    fs::remove_all(dir);
  }
}

/// The processes `pid`'s threads started and that are still alive.
std::vector<pid_t> children_of(pid_t pid) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& task : fs::directory_iterator(fs::path("/proc") / std::to_string(pid) / "task", ec)) {
    std::ifstream in(task.path() / "children");
    for (pid_t c = 0; in >> c;) out.push_back(c);
  }
  return out;
}

TEST(Outputs, SigtermWhilePlottingEndsGnuplotAndLeavesNoTemporary) {
  // Issue 32 item 6: SIGTERM to sailcone alone (not to its process group) while gnuplot drew
  // left gnuplot running; it went on to write its SVG temporary after the handler had removed
  // the temporaries. The handler now ends and reaps gnuplot first.
  const fs::path dir = fresh("sigterm_plot");
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string out = dir.string();
    // Enough points that gnuplot is still drawing when it is found (polled every 2 ms; its
    // start alone is tens of ms); a quarter under the sanitizers, where the sweep before the
    // plots is 5-10 times slower. More points only lengthen that sweep: 400 000 took 7.5 s.
    const std::string points = std::to_string(100000 / test::statistical_scale);
    ::execl(SAILCONE_CLI_PATH, "sailcone", "bifurcation", "--points", points.c_str(), "--out", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::vector<pid_t> plotters;
  for (int i = 0; i < 60000 && plotters.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    for (const pid_t c : children_of(pid)) {
      std::ifstream comm(fs::path("/proc") / std::to_string(c) / "comm");
      std::string name;
      if (std::getline(comm, name) && name == "gnuplot") plotters.push_back(c);
    }
  }
  ASSERT_FALSE(plotters.empty()) << "the run never reached its plots";
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  for (const pid_t c : plotters) {
    const bool alive = ::kill(c, 0) == 0;
    EXPECT_FALSE(alive) << "gnuplot (pid " << c << ") outlived sailcone";
    if (alive) ::kill(c, SIGKILL);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(hidden_temporaries(dir), std::vector<std::string>{});
  fs::remove_all(dir);
}

/// The files a manifest lists.
std::vector<std::string> manifest_files(const fs::path& dir) {
  std::vector<std::string> names;
  const nlohmann::json m = nlohmann::json::parse(slurp(dir / "manifest.json"));  // alive through the loop
  for (const auto& f : m["files"]) {
    names.push_back(f["file"].get<std::string>());
  }
  return names;
}

TEST(Outputs, AnotherCommandsSetIsRefusedInEitherOrderAndReplacedWhole) {
  // Issue 31 item 12: bifurcation then another command into the same --out both exited 0, and
  // the second replaced manifest.json, so the first set's files lost their manifest.
  const std::vector<std::vector<std::string>> commands{{"bifurcation", "--points", "11"},
                                                       {"equilibria", "--spin", "-1.036"}};
  for (int first = 0; first < 2; ++first) {
    const fs::path dir = fresh(fmt::format("one_set_{}", first));
    auto with_out = [&](std::vector<std::string> a, bool force) {
      a.push_back("--out");
      a.push_back(dir.string());
      if (force) a.push_back("--force");
      return a;
    };
    std::ostringstream o1, e1;
    ASSERT_EQ(run(with_out(commands[first], false), o1, e1), 0) << e1.str();
    const std::vector<std::string> first_set = manifest_files(dir);
    const std::string manifest_before = slurp(dir / "manifest.json");
    std::ostringstream o2, e2;
    EXPECT_EQ(run(with_out(commands[1 - first], false), o2, e2), 2);
    EXPECT_NE(e2.str().find(fmt::format("holds the output set of `sailcone {}", commands[first][0])), std::string::npos)
        << e2.str();
    EXPECT_NE(e2.str().find("pass --force to replace that set"), std::string::npos) << e2.str();
    EXPECT_EQ(slurp(dir / "manifest.json"), manifest_before) << "the refused command touched the first set";
    for (const std::string& f : first_set) EXPECT_TRUE(fs::exists(dir / f)) << f;
    // With --force the second set replaces the first whole: no file of the first is left beside it.
    std::ostringstream o3, e3;
    ASSERT_EQ(run(with_out(commands[1 - first], true), o3, e3), 0) << e3.str();
    const std::vector<std::string> second_set = manifest_files(dir);
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name == "manifest.json" || name.front() == '.') continue;
      EXPECT_NE(std::find(second_set.begin(), second_set.end(), name), second_set.end())
          << name << " is in the directory but not in its manifest:\n"
          << slurp(dir / "manifest.json");
    }
    fs::remove_all(dir);
  }
}

TEST(Outputs, FileNamesThatAreNotUtf8AreEscapedInEveryDocument) {
  // Issue 13 item 13: a config named "t\xff.json" made params --json and bifurcation fail
  // with the JSON library's message after files were written. The name is bytes on disk and
  // \xff (four characters) in the documents; the files themselves keep the raw name.
  const fs::path dir = fresh("utf8");
  const fs::path cfg = dir / "t\xff.json";
  fs::copy_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/paper-example.json", cfg);
  std::ostringstream out, err;
  ASSERT_EQ(run({"params", "--config", cfg.string(), "--json"}, out, err), 0) << err.str();
  const auto params = nlohmann::json::parse(out.str());
  EXPECT_EQ(params["case"]["origin"], (dir / "t\\xff.json").string());
  const fs::path res = dir / "b\xff";
  std::ostringstream o2, e2;
  ASSERT_EQ(run({"bifurcation", "--config", cfg.string(), "--points", "11", "--out", res.string()}, o2, e2), 0)
      << e2.str();
  EXPECT_EQ(nlohmann::json::parse(slurp(res / "bifurcation.json"))["case"]["origin"], (dir / "t\\xff.json").string());
  const auto m = nlohmann::json::parse(slurp(res / "manifest.json"));
  EXPECT_EQ(m["command"][3], (dir / "t\\xff.json").string());  // sailcone bifurcation --config F
  EXPECT_EQ(m["files"].size(), 4u);
  fs::remove_all(dir);
}

TEST(Outputs, AStandardOutputThatCannotBeWrittenIsExitThreeWithItsCause) {
  // Issue 32 item 8: `--json` (or any text) to /dev/full once exited 0. The real executable,
  // each command that prints a document: exit 3 and the cause (ENOSPC) on standard error.
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string fig7 = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json";
  const fs::path err = fresh("devfull") / "stderr.txt";
  const std::vector<std::string> commands{"params --json", "init case", "linearize '" + fig7 + "' --json",
                                          "equilibria --spin -1.036 --json"};
  for (const std::string& args : commands) {
    const std::string cmd =
        std::string("'") + SAILCONE_CLI_PATH + "' " + args + " > /dev/full 2> '" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << args;
    EXPECT_EQ(WEXITSTATUS(status), 3) << args;
    EXPECT_NE(slurp(err).find("cannot write to standard output: No space left on device"), std::string::npos)
        << args << ": " << slurp(err);
  }
}

TEST(Outputs, AStreamThatCannotBeWrittenSaysWhy) {
  // A stream that fails the way a full disk does, through run() itself.
  struct Full : std::streambuf {
    int overflow(int) override {
      errno = ENOSPC;
      return traits_type::eof();
    }
  } full;
  std::ostream out(&full);
  std::ostringstream err;
  EXPECT_EQ(run({"params", "--json"}, out, err), 3);
  EXPECT_NE(err.str().find("No space left on device"), std::string::npos) << err.str();
}

TEST(Outputs, ForceWithFewerOutputsLeavesNoFileOfThePreviousSet) {
  // Issue 32 item 5: --force once kept the previous run's files that the new run does not
  // write (none in the new manifest: a mixed set). linearize writes bode.png/.svg only for a
  // stable primary equilibrium: Fig. 7's target has them, the unstable III.A.1- not.
  const fs::path dir = fresh("force_fewer");
  const std::string cfg = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json";
  std::ostringstream out, err;
  ASSERT_EQ(run({"linearize", cfg, "--out", dir.string()}, out, err), 0) << err.str();
  ASSERT_TRUE(fs::exists(dir / "bode.png"));
  std::ofstream(dir / "notes.txt") << "not a sailcone output";
  ASSERT_EQ(run({"linearize", cfg, "--target", "III.A.1-", "--out", dir.string(), "--force"}, out, err), 0)
      << err.str();
  EXPECT_FALSE(fs::exists(dir / "bode.png"));
  EXPECT_FALSE(fs::exists(dir / "bode.svg"));
  EXPECT_TRUE(fs::exists(dir / "linear.mat"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));  // not the previous set's: untouched
  EXPECT_FALSE(fs::exists(dir / ".manifest.previous.json"));
  // Issue 32 item 6: an earlier killed run's hidden temporaries go when a set begins.
  std::ofstream(dir / ".bode.svg.tmp-Ab12Cd") << "<svg";
  ASSERT_EQ(run({"linearize", cfg, "--target", "III.A.1-", "--out", dir.string(), "--force"}, out, err), 0)
      << err.str();
  EXPECT_FALSE(fs::exists(dir / ".bode.svg.tmp-Ab12Cd"));
  const auto manifest = nlohmann::json::parse(slurp(dir / "manifest.json"));
  EXPECT_EQ(manifest["files"].size(), 3u);
  fs::remove_all(dir);
}

TEST(Outputs, AFullDiskFailsTheRunWithoutAFinishedSetOrTemporaries) {
  // Issue 13 item 3: on a nearly full 1 MB tmpfs a truncated SVG was left under its final
  // name with exit 0. Needs root to mount a tmpfs; skipped where that is not allowed.
  const fs::path mnt = fresh("tmpfs");
  if (::geteuid() != 0 ||
      std::system(("mount -t tmpfs -o size=1m tmpfs '" + mnt.string() + "' 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here";
  }
  const std::string sim = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig5-type-IA-acquisition.json";
  for (const int fill_kb : {200, 500, 900}) {
    {
      std::ofstream f(mnt / "fill", std::ios::binary);
      const std::string block(1000, '\0');
      for (int i = 0; i < fill_kb; ++i) f << block;
    }
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"simulate", sim, "--out", (mnt / "s").string()},
          std::vector<std::string>{"bifurcation", "--points", "11", "--out", (mnt / "b").string()}}) {
      std::ostringstream out, err;
      const int code = run(args, out, err);
      EXPECT_EQ(code, 3) << args[0] << " " << fill_kb << ": " << err.str();
      const fs::path d = args.back();
      if (fs::exists(d)) {
        EXPECT_FALSE(fs::exists(d / "manifest.json")) << args[0] << " " << fill_kb;
        EXPECT_EQ(hidden_temporaries(d), std::vector<std::string>{}) << args[0] << " " << fill_kb;
      }
      fs::remove_all(d);
    }
    fs::remove(mnt / "fill");
  }
  EXPECT_EQ(std::system(("umount '" + mnt.string() + "'").c_str()), 0);
  fs::remove_all(mnt);
}

TEST(Outputs, SameInputsGiveByteIdenticalJson) {
  const fs::path a = fresh("det_a"), b = fresh("det_b");
  std::ostringstream o, e;
  ASSERT_EQ(run({"bifurcation", "--points", "301", "--verify", "--out", a.string(), "--force"}, o, e), 0) << e.str();
  ASSERT_EQ(run({"bifurcation", "--points", "301", "--verify", "--out", b.string(), "--force"}, o, e), 0) << e.str();
  const std::string ja = slurp(a / "bifurcation.json");
  EXPECT_EQ(ja, slurp(b / "bifurcation.json"));
  // Numbers are printed round-trip exact: parse and print again, same text per value.
  const auto doc = nlohmann::json::parse(ja);
  EXPECT_EQ(nlohmann::json::parse(doc.dump()), doc);
  std::ostringstream p1, p2;
  ASSERT_EQ(run({"min-gain", "--target", "III.A.2", "--beta", "0.524", "--json"}, p1, e), 0);
  ASSERT_EQ(run({"min-gain", "--target", "III.A.2", "--beta", "0.524", "--json"}, p2, e), 0);
  EXPECT_EQ(p1.str(), p2.str());
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
}  // namespace sailcone::cli
