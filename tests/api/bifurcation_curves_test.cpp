// The drawable curves of a closed-form sweep: every branch present over its existence
// interval (31a-f), cos b on the branch law (28)-(30), and the verdict of each piece the one
// the numerical engine's damped eigenvalues give at the piece's samples (an independent
// check of the colouring of Fig. 4).
#include "sailcone/api/bifurcation_curves.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sailcone/api/cases.hpp"
#include "support/paper_reference.hpp"

namespace sailcone {
namespace {

namespace ref = test::paper;
using equilibria::EquilibriumType;

BifurcationResult sweep(const Case& c, std::size_t points, double lo = -3.0, double hi = 3.0) {
  BifurcationOptions o;
  o.points = points;
  o.spin_ratio_min = lo;
  o.spin_ratio_max = hi;
  return bifurcation(c, o);
}

const BranchCurve& find(const BifurcationCurves& cv, EquilibriumType t, int sign) {
  for (const BranchCurve& b : cv.branches) {
    if (b.type == t && b.cos_beta_sign == sign) return b;
  }
  throw std::runtime_error("branch not found");
}

TEST(BifurcationCurves, EveryBranchWithItsEndAndThresholds) {
  const Case c = paper_example();
  const BifurcationResult r = sweep(c, 601);
  const BifurcationCurves cv = bifurcation_curves(r);
  ASSERT_EQ(cv.branches.size(), 10u);  // I.A, I.B and the 8 type III branches
  EXPECT_EQ(cv.branches[0].type, EquilibriumType::i_a);
  EXPECT_EQ(cv.branches[1].type, EquilibriumType::i_b);
  // Eq. (31a): III.A.1+ is born at 0.72; (57a): I.A turns stable there too.
  const BranchCurve& a1p = find(cv, EquilibriumType::iii_a_1, +1);
  EXPECT_TRUE(a1p.end_inside);
  EXPECT_NEAR(a1p.end_spin_ratio, ref::end_31a, 1e-9);
  EXPECT_NEAR(a1p.cos_beta_at(ref::end_31a), 1.0, 1e-9);
  ASSERT_TRUE(cv.branches[0].threshold_spin_ratio.has_value());
  EXPECT_NEAR(*cv.branches[0].threshold_spin_ratio, ref::i_a_stable_above, 1e-9);
  ASSERT_TRUE(cv.branches[1].threshold_spin_ratio.has_value());
  EXPECT_NEAR(*cv.branches[1].threshold_spin_ratio, ref::i_b_stable_below, 1e-9);  // (58a)
  // III.A.2- exists between (31d) -0.2862, where it meets I.B, and zero spin, where it
  // reaches II.A.2: the curve starts exactly at the end and stops at 0.
  const BranchCurve& a2m = find(cv, EquilibriumType::iii_a_2, -1);
  EXPECT_NEAR(a2m.pieces.front().spin_ratio.front(), ref::end_31d, 1e-9);
  EXPECT_NEAR(a2m.pieces.front().cos_beta.front(), -1.0, 1e-9);
  EXPECT_EQ(a2m.pieces.back().spin_ratio.back(), 0.0);
  for (const BranchCurve& b : cv.branches) {
    for (const CurvePiece& p : b.pieces) {
      ASSERT_EQ(p.spin_ratio.size(), p.cos_beta.size());
      ASSERT_GE(p.spin_ratio.size(), 2u);
      for (std::size_t i = 0; i < p.spin_ratio.size(); ++i) {
        EXPECT_LE(std::abs(p.cos_beta[i]), 1.0 + 1e-9);
        EXPECT_NEAR(p.cos_beta[i], b.cos_beta_at(p.spin_ratio[i]), 1e-15);
        if (i > 0) {
          EXPECT_LT(p.spin_ratio[i - 1], p.spin_ratio[i]);
        }
      }
    }
  }
  // Fig. 4 at zero spin: II.A.1 (velocity) stable, II.A.2 (antivelocity) unstable.
  EXPECT_TRUE(cv.zero_spin_inside);
  EXPECT_TRUE(cv.ii_a_1_stable);
  EXPECT_FALSE(cv.ii_a_2_stable);
}

TEST(BifurcationCurves, PieceVerdictsAgreeWithTheDampedEigenvalues) {
  // The numerical engine finds the roots on the sphere and judges them by the eigenvalues of
  // the damped linearization, without the closed-form margins: the colour of every piece
  // must be its verdict at an interior sample.
  const Case c = paper_example();
  const BifurcationResult r = sweep(c, 61);
  const BifurcationCurves cv = bifurcation_curves(r);
  std::size_t checked = 0;
  for (const BranchCurve& b : cv.branches) {
    for (const CurvePiece& p : b.pieces) {
      if (p.spin_ratio.size() < 3) continue;
      const std::size_t i = p.spin_ratio.size() / 2;
      const SpinAnalysis s = analyze_spin(c, p.spin_ratio[i], SpinOptions{true});
      const double z = std::clamp(p.cos_beta[i], -1.0, 1.0);
      bool seen = false;
      for (const Equilibrium& e : s.equilibria) {
        if (!e.check || !e.check->found || e.check->marginal) continue;
        if (e.type != b.type || std::abs(e.n_L.z() - z) > 1e-6) continue;
        EXPECT_EQ(e.check->numerical->eigen.verdict == equilibria::Verdict::stable, p.stable)
            << equilibria::type_label(b.type) << " at " << p.spin_ratio[i];
        seen = true;
      }
      if (seen) ++checked;
    }
  }
  EXPECT_GE(checked, 10u);
}

TEST(BifurcationCurves, DecimatesLongGridsButKeepsTheExactEnds) {
  const Case c = paper_example();
  const BifurcationResult r = sweep(c, 1'000'001);
  const BifurcationCurves cv = bifurcation_curves(r, 101);
  const BranchCurve& a1p = find(cv, EquilibriumType::iii_a_1, +1);
  std::size_t samples = 0;
  for (const CurvePiece& p : a1p.pieces) samples += p.spin_ratio.size();
  EXPECT_LE(samples, 110u);
  EXPECT_DOUBLE_EQ(a1p.pieces.front().spin_ratio.front(), a1p.spin_ratio_lo);
  std::size_t ia = 0;
  for (const CurvePiece& p : cv.branches[0].pieces) ia += p.spin_ratio.size();
  EXPECT_LE(ia, 110u);
  EXPECT_EQ(cv.branches[0].pieces.front().spin_ratio.front(), -3.0);
  EXPECT_EQ(cv.branches[0].pieces.back().spin_ratio.back(), 3.0);
}

TEST(BifurcationCurves, RefusesANumericalOnlySweepAndTooFewSamples) {
  const Case c = paper_example();
  const BifurcationResult r = sweep(c, 11);
  EXPECT_THROW((void)bifurcation_curves(r, 1), std::invalid_argument);
  BifurcationResult numerical = r;
  numerical.closed_form.reset();
  try {
    (void)bifurcation_curves(numerical);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("closed_form:", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace sailcone
