// The Illinois variant of regula falsi (numeric/regula_falsi) against roots known in closed form.
#include "sailcone/numeric/regula_falsi.hpp"

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

namespace sailcone::numeric {
namespace {

TEST(RegulaFalsi, FindsAClosedFormRootFastWhereThePlainMethodCreeps) {
  // x^10 - 0.5 on [0, 1]: plain regula falsi keeps the end x = 1 for ever and creeps up from 0;
  // the Illinois halving converges superlinearly.
  int calls = 0;
  const auto f = [&](double x) -> std::optional<double> {
    ++calls;
    return std::pow(x, 10) - 0.5;
  };
  const auto x = regula_falsi(f, 0.0, 1.0, -0.5, 0.5, {40, 1e-12});
  ASSERT_TRUE(x.has_value());
  EXPECT_NEAR(*x, std::pow(0.5, 0.1), 1e-12);
  EXPECT_LT(calls, 25);
}

TEST(RegulaFalsi, AcceptsADecreasingBracketAndStopsAtAnExactZero) {
  const auto x = regula_falsi([](double x) -> std::optional<double> { return 2.0 - 2.0 * x; }, 0.0, 3.0, 2.0, -4.0);
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ(*x, 1.0);  // the secant of a line lands on its zero
}

TEST(RegulaFalsi, FailsWhereTheFunctionCannotBeEvaluated) {
  const auto nothing = [](double) -> std::optional<double> { return std::nullopt; };
  EXPECT_FALSE(regula_falsi(nothing, 0.0, 1.0, -1.0, 1.0).has_value());
  const auto not_finite = [](double) -> std::optional<double> { return std::nan(""); };
  EXPECT_FALSE(regula_falsi(not_finite, 0.0, 1.0, -1.0, 1.0).has_value());
}

}  // namespace
}  // namespace sailcone::numeric
