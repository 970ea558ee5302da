// The façade's min-gain job: k_min of the paper's orbit raiser, the default gain of the
// global picture, and the options check.
#include "sailcone/api/min_gain_analysis.hpp"

#include <gtest/gtest.h>

#include "support/paper_reference.hpp"

#include "sailcone/api/cases.hpp"

namespace sailcone {
namespace {

TEST(MinGainAnalysis, PaperOrbitRaiser) {
  // Sec. V.C with docs/corrections.md §10: III.A.2+ at beta = 0.524 needs k_n >= 3.816e-6 N m/rad (63a
  // binds); the Hessian and eigenvalue sign changes agree (1e-6 relative).
  const MinGainAnalysis a = min_gain(paper_example(), test::paper_orbit_raiser());
  EXPECT_NEAR(a.result.k_min, 3.81603e-6, 1e-10);
  EXPECT_EQ(a.result.binding, "63a");
  EXPECT_TRUE(a.result.agree);
  EXPECT_NEAR(a.result.target.omega_n / paper_example().coefficients.orbit_rate, -1.036, 1e-6);
  EXPECT_EQ(a.chosen_gain, 2.0 * a.result.k_min);  // default: twice k_min
  EXPECT_TRUE(a.picture.target_stable);
  EXPECT_FALSE(a.failed());
  EXPECT_TRUE(a.branches.empty());
}

TEST(MinGainAnalysis, ChosenGainAndBranches) {
  MinGainOptions o = test::paper_orbit_raiser();
  o.gain = 1e-4;  // Fig. 7
  o.branch_spin_ratios = std::vector<double>{-1.5, -1.036, -0.5};
  const MinGainAnalysis a = min_gain(paper_example(), o);
  EXPECT_EQ(a.chosen_gain, 1e-4);
  EXPECT_TRUE(a.picture.target_stable);
  EXPECT_FALSE(a.branches.empty());
  for (const auto& b : a.branches) EXPECT_EQ(b.spin_ratio.size(), b.k_min.size());
}

TEST(MinGainAnalysis, OptionsNameTheField) {
  MinGainOptions o = test::paper_orbit_raiser();
  o.unique_range = std::pair{1e-3, 1e-6};
  std::string why;
  EXPECT_FALSE(o.is_valid(&why));
  EXPECT_EQ(why, "unique_min: must be < `unique_max`, got 0.001 and 1e-06");
  o.unique_range.reset();
  o.gain = -1.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  RobustGainOptions r{};
  r.pointing_tolerance = 4.0;
  EXPECT_FALSE(r.is_valid(&why));
  EXPECT_EQ(why.rfind("pointing_tolerance: must be in (0, pi) rad", 0), 0u);
}

}  // namespace
}  // namespace sailcone
