// `sailcone linearize` and `sailcone root-locus` as a user runs them: the documented files,
// the schema's fields, the root locus' crossing equal to min-gain's k_min for the same case,
// and bad input refused (exit 2, one line naming the flag, nothing written).
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "support/cli_call.hpp"

namespace sailcone {
namespace {

namespace fs = std::filesystem;

class LinearCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("sailcone_linear_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  const std::string fig7 = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json";
};

TEST_F(LinearCli, LinearizeWritesItsSetAndTheSchemaHasTheModel) {
  const auto out = dir / "lin";
  const auto r = test::call_cli({"linearize", fig7, "--target", "III.A.2+", "--json", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["schema"], "sailcone.linear");
  ASSERT_EQ(doc["equilibria"].size(), 1u);
  const auto& e = doc["equilibria"][0];
  EXPECT_EQ(e["id"], "III.A.2+");
  for (const char* key : {"A", "B", "C", "D", "A_open", "K", "states", "inputs", "outputs", "chart", "trivial"}) {
    EXPECT_TRUE(e["model"].contains(key)) << key;
  }
  EXPECT_EQ(e["model"]["A"].size(), 4u);
  EXPECT_EQ(e["model"]["states"][0]["unit"], "rad");
  EXPECT_EQ(e["model"]["chart"]["name"], "cone_clock");
  EXPECT_EQ(e["modes"].size(), 4u);
  EXPECT_TRUE(e["margins"].is_object());
  for (const char* f : {"linear.json", "modes.csv", "linear.mat", "bode.png", "bode.svg", "manifest.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream csv(out / "modes.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("source,branch,stable,eigenvalue_re,eigenvalue_im,natural_frequency", 0), 0u) << header;
}

TEST_F(LinearCli, TheRootLocusCrossingIsMinGainsKmin) {
  // min-gain's closed form (Sec. V.C) for the same sail at the same spin: Fig. 7's case
  // without its simulation section.
  std::ifstream in(fig7);
  nlohmann::json c = nlohmann::json::parse(in);
  c.erase("simulation");
  const auto case_file = dir / "case.json";
  std::ofstream(case_file) << c.dump();
  const auto mg = test::call_cli(
      {"min-gain", "--config", case_file.string(), "--target", "III.A.2+", "--spin", "-1.036", "--json"});
  ASSERT_EQ(mg.code, 0) << mg.err;
  const double k_min = nlohmann::json::parse(mg.out)["k_min"]["value"].get<double>();
  const auto r = test::call_cli(
      {"root-locus", fig7, "--gain", "potential_gain", "--from", "1e-7", "--to", "1e-3", "--points", "60", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["schema"], "sailcone.root_locus");
  EXPECT_EQ(doc["target"], "III.A.2+");
  ASSERT_EQ(doc["crossings"].size(), 1u);
  EXPECT_EQ(doc["crossings"][0]["kind"], "real");
  // Fig. 7's target (0.524, pi) is III.A.2+ at -1.036 to rounding, so the locus' crossing is k_min.
  EXPECT_NEAR(doc["crossings"][0]["gain"].get<double>(), k_min, 1e-6 * k_min);
}

TEST_F(LinearCli, BadInputIsRefusedNamingTheFlagAndNothingIsWritten) {
  const auto never = (dir / "never").string();
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases{
      {{"root-locus", fig7, "--gain", "damping", "--from", "1e-4", "--to", "1e-2", "--out", never}, "--gain:"},
      {{"root-locus", fig7, "--gain", "damping_gain", "--from", "0", "--to", "1e-2", "--out", never}, "--from:"},
      {{"root-locus", fig7, "--gain", "damping_gain", "--from", "1e-2", "--to", "1e-3", "--out", never}, "--to:"},
      {{"root-locus", fig7, "--gain", "damping_gain", "--from", "nan", "--to", "1e-3", "--out", never}, "--from"},
      {{"root-locus", fig7, "--gain", "damping_gain", "--from", "1e-4", "--to", "1e-2", "--points", "2", "--out",
        never},
       "--points"},
      {{"root-locus", fig7, "--gain", "damping_gain", "--from", "1e-4", "--to", "1e-2", "--target", "II.A.1", "--out",
        never},
       "--target: no equilibrium 'II.A.1'"},
      {{"linearize", fig7, "--target", "IV.A", "--out", never}, "--target:"},
      {{"linearize", fig7, "--spin", "inf", "--out", never}, "--spin"},
      {{"linearize", std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json", "--out", never},
       "misalign_tilt_deg"},
  };
  for (const Case& c : cases) {
    const auto r = test::call_cli(c.args);
    EXPECT_EQ(r.code, 2) << c.says << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(never)) << c.says;
  }
}

}  // namespace
}  // namespace sailcone
