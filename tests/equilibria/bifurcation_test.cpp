// Spin grid and branch list of the bifurcation diagram (Fig. 4, Eqs. 31a-f).
#include "sailcone/equilibria/bifurcation.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "sailcone/config/case_config.hpp"
#include "support/paper_reference.hpp"

namespace sailcone::equilibria {
namespace {

TEST(Bifurcation, GridContainsZeroExactly) {
  // Type II exist only at zero spin, so the grid must hold 0 exactly.
  const auto g = spin_ratio_grid(-3.0, 3.0, 2001);
  ASSERT_EQ(g.size(), 2001u);
  EXPECT_EQ(g.front(), -3.0);
  EXPECT_EQ(g.back(), 3.0);
  EXPECT_NE(std::find(g.begin(), g.end(), 0.0), g.end());
  const auto h = spin_ratio_grid(-1.0, 2.0, 9);  // step 0.375: 0 not on the grid, inserted
  EXPECT_EQ(h.size(), 10u);
  EXPECT_NE(std::find(h.begin(), h.end(), 0.0), h.end());
  EXPECT_TRUE(std::is_sorted(h.begin(), h.end()));
  const auto p = spin_ratio_grid(0.5, 1.5, 3);  // 0 outside: nothing added
  EXPECT_EQ(p, (std::vector<double>{0.5, 1.0, 1.5}));
}

TEST(Bifurcation, BranchesOfThePaperExample) {
  const auto k = config::default_case().coefficients;
  const auto branches = type_iii_branches(k);
  ASSERT_EQ(branches.size(), 8u);
  const Branch& a1p = branches[0];
  EXPECT_EQ(a1p.type, EquilibriumType::iii_a_1);
  EXPECT_EQ(a1p.cos_beta_sign, +1);
  EXPECT_EQ(a1p.spin_lo, 0.0);
  EXPECT_NEAR(a1p.spin_hi / k.orbit_rate, test::paper::end_31a, 1e-9);
  EXPECT_EQ(a1p.type_ii_partner, EquilibriumType::ii_a_1);
  EXPECT_EQ(a1p.margins.verdict, Verdict::stable);
  const auto r = type_iii_existence_range(k);
  EXPECT_NEAR(r.min_spin / k.orbit_rate, test::paper::end_31b, 1e-9);
}

}  // namespace
}  // namespace sailcone::equilibria
