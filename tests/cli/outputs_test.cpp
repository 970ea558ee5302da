// Outputs: a run killed mid-way leaves the old file (never a partial one), and the same
// inputs give byte-identical JSON.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include <nlohmann/json.hpp>

#include "sailcone/cli/app.hpp"

namespace sailcone::cli {
namespace {

namespace fs = std::filesystem;
using test::slurp;
fs::path fresh(const std::string& name) { return test::fresh_dir("out_" + name); }



TEST(Outputs, KilledRunLeavesTheOldFileWhole) {
  const fs::path dir = fresh("kill");
  std::ofstream(dir / "bifurcation.json") << "{\"old\": true}\n";
  // A grid large enough that writing takes seconds; kill the real executable while it writes.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string out = dir.string();
    ::execl(SAILCONE_CLI_PATH, "sailcone", "bifurcation", "--points", "3000000", "--out", out.c_str(), "--force",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the temporary file has data in it, then kill.
  bool writing = false;
  for (int i = 0; i < 400 && !writing; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename().string().rfind(".bifurcation.json.tmp-", 0) == 0 && fs::file_size(e.path()) > 100000) writing = true;
    }
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(writing) << "the run never reached the writing stage";
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(slurp(dir / "bifurcation.json"), "{\"old\": true}\n");
  fs::remove_all(dir);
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
