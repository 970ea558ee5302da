// The façade's bifurcation sweep: the default range, the grid, the branch ends (31a-f) and
// that a spin of the sweep is the same analysis as analyze_spin at that spin.
#include "sailcone/api/bifurcation_sweep.hpp"

#include <gtest/gtest.h>

#include "sailcone/api/cases.hpp"
#include "support/paper_reference.hpp"

namespace sailcone {
namespace {

namespace ref = test::paper;

TEST(BifurcationSweep, DefaultRangeCoversEveryBranchEnd) {
  // H = 1.25 * |31b| = 2.7535 rounded up to 0.5: the paper example's +-3.
  const Case c = paper_example();
  EXPECT_EQ(default_half_range(c.coefficients), 3.0);
  BifurcationOptions o;
  o.points = 200;  // even: 0 is not a grid point and is inserted
  const BifurcationResult r = bifurcation(c, o);
  EXPECT_EQ(r.spin_ratio_min, -3.0);
  EXPECT_EQ(r.spin_ratio_max, 3.0);
  EXPECT_EQ(r.spin_ratios.size(), 201u);
  EXPECT_NE(std::find(r.spin_ratios.begin(), r.spin_ratios.end(), 0.0), r.spin_ratios.end());
  ASSERT_TRUE(r.closed_form.has_value());
  ASSERT_EQ(r.closed_form->branches.size(), 8u);
  EXPECT_NEAR(r.closed_form->type_iii_range.max_spin / ref::orbit_rate, ref::end_31a, 1e-9);
  EXPECT_NEAR(r.closed_form->type_i_thresholds.i_b_stable_below / ref::orbit_rate, ref::i_b_stable_below, 1e-9);
  EXPECT_TRUE(r.stored.empty());  // closed form: spins evaluated on demand
  const SpinAnalysis s = r.spin(17);
  const SpinAnalysis direct = analyze_spin(c, r.spin_ratios[17]);
  ASSERT_EQ(s.equilibria.size(), direct.equilibria.size());
  for (std::size_t i = 0; i < s.equilibria.size(); ++i) EXPECT_EQ(s.equilibria[i].n_L, direct.equilibria[i].n_L);
}

TEST(BifurcationSweep, VerifiedSweepStoresAndTotalsEverySpin) {
  BifurcationOptions o;
  o.points = 41;
  o.verify = true;
  const BifurcationResult r = bifurcation(paper_example(), o);
  ASSERT_TRUE(r.verification.has_value());
  EXPECT_EQ(r.stored.size(), r.spin_ratios.size());
  EXPECT_EQ(r.verification->spins, r.spin_ratios.size());
  EXPECT_TRUE(r.verification->all_agree());
}

TEST(BifurcationSweep, OptionsNameTheField) {
  const Case c = paper_example();
  BifurcationOptions o;
  o.spin_ratio_min = 1.0;
  o.spin_ratio_max = -1.0;
  std::string why;
  EXPECT_FALSE(o.is_valid(c, &why));
  EXPECT_EQ(why.rfind("spin_ratio_min: must be < `spin_ratio_max`", 0), 0u) << why;
  BifurcationOptions wide;
  wide.spin_ratio_min = -1e308;
  wide.spin_ratio_max = 1e308;  // width overflows (reliability catalogue, item 9)
  EXPECT_FALSE(wide.is_valid(c, &why));
  EXPECT_EQ(why.rfind("spin_ratio_min: the range [-1e+308, 1e+308] is too wide", 0), 0u) << why;
  BifurcationOptions v;
  v.verify = true;
  v.points = max_numerical_grid_points + 1;
  EXPECT_FALSE(v.is_valid(c, &why));
  EXPECT_EQ(why.rfind("points: with `verify`", 0), 0u) << why;
  BifurcationOptions one;
  one.points = 1;
  EXPECT_THROW(one.validate(c), std::invalid_argument);
}

}  // namespace
}  // namespace sailcone
