// The façade's verify: random parameter sets and the grid agree; where the closed forms do not
// apply, the Hessian and the eigenvalues are compared with each other.
#include "sailcone/api/verification_run.hpp"

#include <gtest/gtest.h>

#include "sailcone/api/cases.hpp"

namespace sailcone {
namespace {

TEST(VerificationRun, RandomSetsAgreeAndAreReproducible) {
  VerifyOptions o;
  o.mode = VerifyMode::random;
  o.random_sets = 6;
  o.seed = 11;
  const VerificationResult a = verify(paper_example(), o);
  EXPECT_TRUE(a.all_agree());
  EXPECT_EQ(a.totals.spins, 24u);
  EXPECT_GT(a.totals.matched, 24u);
  const VerificationResult b = verify(paper_example(), o);
  EXPECT_EQ(a.totals.matched, b.totals.matched);
  EXPECT_EQ(a.totals.max_location_error, b.totals.max_location_error);
}

TEST(VerificationRun, AntiSunGridComparesTheNumericalVerdicts) {
  Case c = paper_example();
  c.sun = model::SunDirection::anti_orbit_normal;
  VerifyOptions o;
  o.points = 5;
  const VerificationResult r = verify(c, o);
  EXPECT_EQ(r.method.method, Method::numerical);
  EXPECT_EQ(r.totals.spins, 5u);  // -3, -1.5, 0, 1.5, 3
  EXPECT_EQ(r.totals.closed_equilibria, 0u);
  EXPECT_GT(r.totals.numeric_equilibria, 0u);
  EXPECT_EQ(r.totals.verdicts_compared + r.totals.marginal, r.totals.numeric_equilibria);
}

TEST(VerificationRun, OptionsNameTheField) {
  VerifyOptions o;
  o.mode = VerifyMode::random;
  std::string why;
  EXPECT_FALSE(o.is_valid(paper_example(), &why));
  EXPECT_EQ(why, "random_sets: must be an integer in [1, 1000000], got '0'");
  VerifyOptions g;
  g.points = 200'000;
  EXPECT_FALSE(g.is_valid(paper_example(), &why));
}

}  // namespace
}  // namespace sailcone
