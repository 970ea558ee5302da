// The templates of `sailcone init`: each kind's text is a config its command accepts and runs
// as it is (every kind run here through the command line, outputs checked), and init writes
// it, refusing to overwrite without --force.
#include "sailcone/config/templates.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_call.hpp"
#include "support/sanitizer_scale.hpp"
#include "support/temp_dir.hpp"

namespace sailcone::config {
namespace {

namespace fs = std::filesystem;

class Templates : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir = test::fresh_dir("templates");
};

TEST_F(Templates, EveryKindRunsAsItIs) {
  SAILCONE_RELEASE_ONLY("each kind's parse and a short run are in Templates.* and the command tests");
  for (const std::string_view kind : template_kinds) {
    const fs::path file = dir / (std::string(kind) + ".json");
    const auto w = test::call_cli({"init", std::string(kind), "--out", file.string()});
    ASSERT_EQ(w.code, 0) << kind << ": " << w.err;
    EXPECT_NE(w.out.find("run it with: sailcone"), std::string::npos);
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_FALSE(j.at("description").get<std::string>().empty()) << kind;
    // The command the template names, with FILE and DIR filled in.
    std::string cmd(template_command(kind));
    std::istringstream words(cmd);
    std::vector<std::string> args;
    for (std::string word; words >> word;) {
      if (word == "sailcone") continue;
      args.push_back(word == "FILE"  ? file.string()
                     : word == "DIR" ? (dir / ("out_" + std::string(kind))).string()
                                     : word);
    }
    const auto r = test::call_cli(args);
    EXPECT_EQ(r.code, 0) << kind << ": " << r.err;
    EXPECT_TRUE(fs::exists(dir / ("out_" + std::string(kind)) / "manifest.json")) << kind;
  }
}

TEST_F(Templates, InitPrintsRefusesAndNamesTheKinds) {
  const auto printed = test::call_cli({"init", "case"});
  ASSERT_EQ(printed.code, 0);
  EXPECT_EQ(printed.out, std::string(template_config("case")));
  const fs::path file = dir / "t.json";
  ASSERT_EQ(test::call_cli({"init", "trade", "--out", file.string()}).code, 0);
  const auto again = test::call_cli({"init", "trade", "--out", file.string()});
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("exists (use --force"), std::string::npos) << again.err;
  EXPECT_EQ(test::call_cli({"init", "trade", "--out", file.string(), "--force"}).code, 0);
  const auto bad = test::call_cli({"init", "orbit"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(
      bad.err.find(
          "KIND: must be one of case, coefficients, simulation, monte-carlo, trade, periodic, season, got 'orbit'"),
      std::string::npos)
      << bad.err;
  EXPECT_THROW((void)template_config("x"), std::invalid_argument);
}

}  // namespace
}  // namespace sailcone::config
