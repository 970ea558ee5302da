// The table of every equilibrium over a grid: its rows at each spin are analyze_spin()'s
// equilibria there, in order, with the same numbers (closed form and numerical engine).
#include "sailcone/api/equilibrium_table.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sailcone/api/cases.hpp"
#include "sailcone/equilibria/bifurcation.hpp"

namespace sailcone {
namespace {

void expect_rows_are_the_spin_analyses(const Case& c, const std::vector<double>& grid) {
  const EquilibriumTable t = equilibrium_table(c, grid);
  ASSERT_EQ(t.spins, grid.size());
  ASSERT_EQ(t.n_L.size(), 3 * t.rows());
  ASSERT_EQ(t.margins.size(), 2 * t.rows());
  std::size_t row = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const SpinAnalysis a = analyze_spin(c, grid[i]);
    for (const Equilibrium& e : a.equilibria) {
      ASSERT_LT(row, t.rows());
      EXPECT_EQ(t.spin_index[row], i);
      EXPECT_EQ(t.spin_ratio[row], grid[i]);
      EXPECT_EQ(t.type[row], e.type ? static_cast<int>(*e.type) : -1);
      EXPECT_EQ(t.cos_beta_sign[row], e.cos_beta_sign);
      EXPECT_EQ(t.beta[row], e.beta);
      EXPECT_EQ(t.phi[row], e.phi);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(t.n_L[3 * row + k], e.n_L[k]);
      if (e.margins) {
        EXPECT_EQ(t.margins[2 * row], e.margins->conditions[0].value);
        EXPECT_EQ(t.margins[2 * row + 1], e.margins->conditions[1].value);
      } else {
        EXPECT_TRUE(std::isnan(t.margins[2 * row]));
      }
      EXPECT_EQ(t.stable[row] != 0, e.stable());
      ++row;
    }
  }
  EXPECT_EQ(row, t.rows());
}

TEST(EquilibriumTable, ClosedFormRowsAreTheSpinAnalyses) {
  expect_rows_are_the_spin_analyses(paper_example(), equilibria::spin_ratio_grid(-3.0, 3.0, 301));
}

TEST(EquilibriumTable, NumericalRowsAreTheSpinAnalyses) {
  Case c = paper_example();
  c.sun = model::SunDirection::anti_orbit_normal;
  const EquilibriumTable t = equilibrium_table(c, std::vector<double>{-1.0, 0.5});
  EXPECT_FALSE(t.method.closed_form());
  expect_rows_are_the_spin_analyses(c, {-1.0, 0.5});
}

TEST(EquilibriumTable, RefusesNonFiniteSpinsByIndex) {
  const std::vector<double> bad{0.0, std::numeric_limits<double>::infinity()};
  try {
    (void)equilibrium_table(paper_example(), bad);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("spin_ratios[1]: must be a finite number", 0), 0u) << e.what();
  }
  EXPECT_THROW((void)equilibrium_table(paper_example(), std::vector<double>{1.0}, SpinOptions{false, -1.0}),
               std::invalid_argument);
  EXPECT_EQ(equilibrium_table(paper_example(), std::vector<double>{}).rows(), 0u);
}

}  // namespace
}  // namespace sailcone
