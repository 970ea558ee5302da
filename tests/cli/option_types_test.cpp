// --help names every option's value by its kind (RATIO, RAD, DEG, FILE, DIR, N, K_D, ...) —
// no bare TEXT anywhere — and a command's own entry overrides the shared one (--y).
#include "sailcone/cli/option_types.hpp"

#include <cctype>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/cli_call.hpp"

namespace sailcone::cli {
namespace {

TEST(OptionTypes, NoOptionShowsABareText) {
  for (const char* c : {"params", "equilibria", "bifurcation", "verify", "min-gain", "simulate", "trade", "periodic",
                        "continue", "min-damping", "init"}) {
    const auto r = test::call_cli({c, "--help"});
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_EQ(r.out.find(" TEXT"), std::string::npos) << c << ":\n" << r.out;
  }
  EXPECT_NE(test::call_cli({"equilibria", "--help"}).out.find("--spin RATIO"), std::string::npos);
  EXPECT_NE(test::call_cli({"min-gain", "--help"}).out.find("--beta-deg DEG"), std::string::npos);
  EXPECT_NE(test::call_cli({"bifurcation", "--help"}).out.find("--y cos_beta|beta"), std::string::npos);
  EXPECT_NE(test::call_cli({"continue", "--help"}).out.find("--y error|beta"), std::string::npos);
  EXPECT_NE(test::call_cli({"continue", "--help"}).out.find("--start ID|INDEX"), std::string::npos);
}

TEST(OptionTypes, TheTableResolvesPerCommand) {
  EXPECT_EQ(option_value_name("continue", "--y"), "error|beta|cos_beta");
  EXPECT_EQ(option_value_name("continue", "--follow"), "hopf|fold|neimark_sacker|period_doubling|branch_point");
  EXPECT_EQ(option_value_name("bifurcation", "--y"), "cos_beta|beta");
  EXPECT_EQ(option_value_name("min-gain", "--damping-gain"), "K_D");
  EXPECT_EQ(option_value_name("min-gain", "--no-such-option"), "");
}

}  // namespace
}  // namespace sailcone::cli

namespace sailcone::cli {
namespace {

/// GitHub's anchor of a Markdown heading: lower case, punctuation dropped, spaces as hyphens.
std::string anchor_of(const std::string& heading) {
  std::string a;
  for (const char c : heading) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '_')
      a.push_back(static_cast<char>(std::tolower(u)));
    else if (c == ' ')
      a.push_back('-');
  }
  return a;
}

TEST(OptionTypes, HelpPointsAtSectionsThatExist) {
  // `simulate --help` and the others name a page and a section: both must exist.
  std::size_t links = 0;
  for (const char* c : {"params", "equilibria", "bifurcation", "verify", "min-gain", "simulate", "trade", "periodic",
                        "continue", "min-damping", "report"}) {
    const std::string help = test::call_cli({c, "--help"}).out;
    for (std::size_t at = help.find("docs/"); at != std::string::npos; at = help.find("docs/", at + 1)) {
      const std::size_t end = help.find_first_of(") \n", at);
      const std::string link = help.substr(at, end - at);
      const std::size_t hash = link.find('#');
      const std::string file = link.substr(0, hash);
      std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/" + file);
      ASSERT_TRUE(in) << c << ": " << file << " does not exist";
      ++links;
      if (hash == std::string::npos) continue;
      bool found = false;
      for (std::string line; std::getline(in, line);) {
        if (line.rfind("#", 0) == 0)
          found = found || anchor_of(line.substr(line.find(' ') + 1)) == link.substr(hash + 1);
      }
      EXPECT_TRUE(found) << c << ": no section #" << link.substr(hash + 1) << " in " << file;
    }
  }
  EXPECT_GE(links, 10u);
  EXPECT_NE(test::call_cli({"simulate", "--help"}).out.find("docs/reference/config.md#simulation-config"),
            std::string::npos);
}

}  // namespace
}  // namespace sailcone::cli
