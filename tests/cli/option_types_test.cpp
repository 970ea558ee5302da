// --help names every option's value by its kind (RATIO, RAD, DEG, FILE, DIR, N, K_D, ...) —
// no bare TEXT anywhere — and a command's own entry overrides the shared one (--y).
#include "sailcone/cli/option_types.hpp"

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
}

TEST(OptionTypes, TheTableResolvesPerCommand) {
  EXPECT_EQ(option_value_name("continue", "--y"), "error|beta");
  EXPECT_EQ(option_value_name("bifurcation", "--y"), "cos_beta|beta");
  EXPECT_EQ(option_value_name("min-gain", "--damping-gain"), "K_D");
  EXPECT_EQ(option_value_name("min-gain", "--no-such-option"), "");
}

}  // namespace
}  // namespace sailcone::cli
