// The façade's analyze_spin: the paper example at the spin of Sec. VI, the method choice,
// the verified comparison and the options check.
#include "sailcone/api/spin_analysis.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "sailcone/api/cases.hpp"
#include "support/paper_reference.hpp"

namespace sailcone {
namespace {

namespace ref = test::paper;

const Equilibrium* find_equilibrium(const SpinAnalysis& s, const std::string& id, int sign) {
  const auto it = std::find_if(s.equilibria.begin(), s.equilibria.end(),
                               [&](const Equilibrium& e) { return e.type_id() == id && e.cos_beta_sign == sign; });
  return it == s.equilibria.end() ? nullptr : &*it;
}

TEST(SpinAnalysis, PaperExampleAtTheSpinOfFigSeven) {
  // Sec. VI, fact (iii) (docs/corrections.md §14): at omega_no/omega_o = -1.036 six equilibria; III.A.1-
  // at beta = 2.06044 (reference script, 1e-9) is the only stable one; III.A.2+ at 0.524.
  const SpinAnalysis s = analyze_spin(paper_example(), -1.036);
  EXPECT_EQ(s.method.method, Method::closed_form);
  EXPECT_TRUE(s.method.reason.empty());
  ASSERT_EQ(s.equilibria.size(), 6u);
  const Equilibrium* a1 = find_equilibrium(s, "III.A.1", -1);
  ASSERT_NE(a1, nullptr);
  EXPECT_NEAR(a1->beta, ref::beta_iii_a_1_minus_at_1036, 1e-9);
  EXPECT_TRUE(a1->stable());
  EXPECT_EQ(std::count_if(s.equilibria.begin(), s.equilibria.end(), [](const Equilibrium& e) { return e.stable(); }),
            1);
  const Equilibrium* a2 = find_equilibrium(s, "III.A.2", +1);
  ASSERT_NE(a2, nullptr);
  EXPECT_NEAR(a2->beta, 0.524, 1e-9);  // Eq. (29) with the calibrated coefficients
  EXPECT_FALSE(a2->stable());
  ASSERT_TRUE(a2->margins.has_value());
  EXPECT_LT(a2->margins->conditions[0].value, 0.0);  // 63a
  EXPECT_NEAR(a2->n_L.norm(), 1.0, 1e-15);
  EXPECT_EQ(s.omega_n, -1.036 * ref::orbit_rate);
}

TEST(SpinAnalysis, VerifiedAgreesAndCarriesTheNumericalChecks) {
  SpinOptions o;
  o.verify = true;
  const SpinAnalysis s = analyze_spin(paper_example(), -1.036, o);
  ASSERT_TRUE(s.comparison.has_value());
  EXPECT_TRUE(s.agrees());
  EXPECT_TRUE(s.numerical_only.empty());
  ASSERT_EQ(s.equilibria.size(), 6u);
  for (const Equilibrium& e : s.equilibria) {
    ASSERT_TRUE(e.check.has_value());
    EXPECT_TRUE(e.check->found);
    EXPECT_LT(e.check->location_error, 1e-8);
    EXPECT_EQ(e.check->numerical->eigen.verdict, e.verdict);
  }
}

TEST(SpinAnalysis, SunAgainstTheOrbitNormalUsesTheNumericalEngine) {
  Case c = paper_example();
  c.sun = model::SunDirection::anti_orbit_normal;
  const SpinAnalysis s = analyze_spin(c, 0.3);
  EXPECT_EQ(s.method.method, Method::numerical);
  EXPECT_FALSE(s.method.reason.empty());
  ASSERT_FALSE(s.equilibria.empty());
  for (const Equilibrium& e : s.equilibria) {
    EXPECT_EQ(e.method, Method::numerical);
    EXPECT_FALSE(e.margins.has_value());
    ASSERT_TRUE(e.numerical.has_value());
    EXPECT_EQ(e.verdict, e.numerical->eigen.verdict);
    EXPECT_LT(e.numerical->residual, 1e-12);
  }
}

TEST(SpinAnalysis, OptionsAreCheckedWithTheFieldNamed) {
  SpinOptions o;
  o.damping_gain = -1.0;
  std::string why;
  EXPECT_FALSE(o.is_valid(&why));
  EXPECT_EQ(why, "damping_gain: must be > 0 [N m s/rad], got -1");
  EXPECT_THROW((void)analyze_spin(paper_example(), 0.0, o), std::invalid_argument);
  EXPECT_THROW((void)analyze_spin(paper_example(), std::nan(""), {}), std::invalid_argument);
  EXPECT_TRUE(SpinOptions{}.is_valid());
}

}  // namespace
}  // namespace sailcone
