// The NLopt owner: a known maximum is found, result codes become text, bad set-up throws.
#include "sailcone/numeric/nlopt_optimizer.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace sailcone::numeric {
namespace {

TEST(NloptOptimizer, FindsTheMaximumOfAKnownFunction) {
  NloptOptimizer g(NLOPT_GN_DIRECT_L, 2);
  g.set_bounds({-2.0, -2.0}, {2.0, 2.0});
  g.set_max_evaluations(2000);
  auto f = [](const std::vector<double>& x) { return -std::pow(x[0] - 0.3, 2) - std::pow(x[1] + 0.7, 2) + 1.0; };
  const auto r = g.maximize(f, {0.0, 0.0});
  EXPECT_NEAR(r.value, 1.0, 1e-4);
  NloptOptimizer l(NLOPT_LN_BOBYQA, 2);
  l.set_bounds({-2.0, -2.0}, {2.0, 2.0});
  l.set_relative_x_tolerance(1e-10);
  const auto p = l.maximize(f, r.x);
  EXPECT_NEAR(p.x[0], 0.3, 1e-6);
  EXPECT_NEAR(p.x[1], -0.7, 1e-6);
  EXPECT_GT(p.evaluations, 0);
  EXPECT_FALSE(p.code_text.empty());
  EXPECT_EQ(l.algorithm_name().empty(), false);
}

TEST(NloptOptimizer, ErrorsBecomeText) {
  EXPECT_EQ(nlopt_result_text(NLOPT_INVALID_ARGS), "INVALID_ARGS");
  NloptOptimizer g(NLOPT_LN_BOBYQA, 2);
  EXPECT_THROW(g.set_bounds({0.0}, {1.0}), std::invalid_argument);
  // Lower above upper is refused by NLopt itself, and reported.
  try {
    g.set_bounds({1.0, 1.0}, {0.0, 0.0});
    (void)g.maximize([](const std::vector<double>&) { return 0.0; }, {0.5, 0.5});
    FAIL() << "expected an NLopt error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("INVALID_ARGS"), std::string::npos) << e.what();
  }
}

TEST(NloptOptimizer, ObjectiveExceptionsPassThrough) {
  NloptOptimizer g(NLOPT_LN_BOBYQA, 1);
  g.set_bounds({0.0}, {1.0});
  EXPECT_THROW((void)g.maximize([](const std::vector<double>&) -> double { throw std::logic_error("boom"); }, {0.5}),
               std::logic_error);
}

}  // namespace
}  // namespace sailcone::numeric

namespace {

TEST(NloptOptimizer, InequalityConstraintBinds) {
  // max -(x-2)^2 subject to x - 1 <= 0: the answer is x = 1 on the constraint (by hand).
  sailcone::numeric::NloptOptimizer opt(NLOPT_LN_COBYLA, 1);
  opt.set_bounds({-5.0}, {5.0});
  opt.set_relative_x_tolerance(1e-12);
  opt.set_max_evaluations(500);
  opt.add_inequality_constraint([](const std::vector<double>& x) { return x[0] - 1.0; }, 1e-12);
  const auto r = opt.maximize([](const std::vector<double>& x) { return -(x[0] - 2.0) * (x[0] - 2.0); }, {0.0});
  EXPECT_NEAR(r.x[0], 1.0, 1e-8);
  EXPECT_NEAR(r.value, -1.0, 1e-7);
}

}  // namespace
