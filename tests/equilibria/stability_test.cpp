// Closed-form margins (57)-(64) against an independent second-order analysis: the
// curvature of the effective potential U (V_2 of Eq. 34 with docs/corrections.md §7-8, in
// model/torques) on the unit sphere, taken on every one-sided branch of its kinks
// (docs/corrections.md §11), plus the stable sets of the paper example on each interval of Fig. 4.
#include "sailcone/equilibria/stability.hpp"

#include <cmath>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "sailcone/config/case_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/model/torques.hpp"
#include "support/paper_reference.hpp"
#include "support/random_cases.hpp"

namespace sailcone::equilibria {
namespace {

using T = EquilibriumType;
using model::o_hat_L;
using model::r_hat_L;
using model::v_hat_L;

/// Second derivative of U along the great circle through n in direction d (unit, d.n = 0)
/// with the kink signs forced to `branch`; central differences are exact enough because
/// a forced branch is smooth.
double curvature(const model::Coefficients& k, const Eigen::Vector3d& n, const Eigen::Vector3d& d, double omega_n,
                 model::KinkBranch branch) {
  const double h = 1e-4;
  auto at = [&](double t) {
    const Eigen::Vector3d p = std::cos(t) * n + std::sin(t) * d;
    return model::effective_potential(k, p, omega_n, o_hat_L, branch);
  };
  return (at(h) - 2.0 * at(0.0) + at(-h)) / (h * h);
}

/// Branches to examine: where n.v or n.s is zero both signs, otherwise the actual one.
std::vector<model::KinkBranch> branches_at(const Eigen::Vector3d& n) {
  std::vector<int> sv = std::abs(n.y()) < 1e-12 ? std::vector<int>{+1, -1} : std::vector<int>{0};
  std::vector<int> ss = std::abs(n.z()) < 1e-12 ? std::vector<int>{+1, -1} : std::vector<int>{0};
  std::vector<model::KinkBranch> out;
  for (int a : sv)
    for (int b : ss) out.push_back({a, b});
  return out;
}

/// Tangent directions along which the two conditions of each type act (derivation in
/// stability.hpp): condition a, condition b.
std::pair<Eigen::Vector3d, Eigen::Vector3d> condition_directions(const Equilibrium& e) {
  const Eigen::Vector3d e_beta{-std::cos(e.beta) * std::sin(e.phi), std::cos(e.beta) * std::cos(e.phi),
                               -std::sin(e.beta)};
  switch (e.type) {
    case T::i_a:
    case T::i_b:
      return {v_hat_L, r_hat_L};
    case T::ii_a_1:
    case T::ii_a_2:
      return {o_hat_L, r_hat_L};
    case T::ii_b_nadir:
    case T::ii_b_antinadir:
      return {o_hat_L, v_hat_L};
    case T::iii_a_1:
    case T::iii_a_2:
      return {e_beta, r_hat_L};
    default:
      return {e_beta, v_hat_L};
  }
}

TEST(Stability, MarginsEqualOneSidedCurvaturesOfV2) {
  // Each margin is the worst one-sided curvature along its direction, divided by
  // sin^2 beta for the beta-direction of type III (docs/corrections.md §10); the two directions are
  // principal (no cross term), so positivity of both is positive definiteness.
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> uw(-1.0, 1.0);
  std::size_t checked = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto k = test::random_coefficients(rng);
    const auto range = type_iii_existence_range(k);
    const double span = 1.2 * std::max(std::abs(range.max_spin), std::abs(range.min_spin)) + 1e-9;
    for (double w : {uw(rng) * span, uw(rng) * span, 0.0}) {
      for (const auto& e : closed_form_equilibria(k, w)) {
        if (is_type_iii(e.type) && std::sin(e.beta) < 0.05) continue;  // conditioning only
        const auto [da, db] = condition_directions(e);
        double ca = INFINITY, cb = INFINITY, cross = 0.0;
        for (const auto& br : branches_at(e.n_L)) {
          ca = std::min(ca, curvature(k, e.n_L, da, w, br));
          cb = std::min(cb, curvature(k, e.n_L, db, w, br));
          const Eigen::Vector3d diag = (da + db).normalized();
          cross = std::max(cross, std::abs(curvature(k, e.n_L, diag, w, br) -
                                           0.5 * (curvature(k, e.n_L, da, w, br) + curvature(k, e.n_L, db, w, br))));
        }
        const double sb2 = is_type_iii(e.type) ? std::pow(std::sin(e.beta), 2) : 1.0;
        const double tol = 2e-6 * (k.torque_scale() + k.tau_am + k.tau_sm);
        EXPECT_NEAR(ca / sb2, e.margins.conditions[0].value, tol / sb2) << type_id(e.type);
        EXPECT_NEAR(cb, e.margins.conditions[1].value, tol) << type_id(e.type);
        EXPECT_LE(cross, tol) << "cross term at " << type_id(e.type);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 5000u);
}

TEST(Stability, CentralDifferenceAcrossTheKinkWouldMisjudgeIA) {
  // docs/corrections.md §11: a central difference across n.v = 0 averages the two sides and, for the
  // paper example, calls I.A stable for about -0.24 < omega_no/omega_o < 0.72. The closed
  // form (worse side) says unstable there.
  const auto k = config::default_case().coefficients;
  for (double ratio : {-0.2, 0.0, 0.3, 0.7}) {
    const double w = ratio * k.orbit_rate;
    const auto m = closed_form_margins(k, T::i_a, +1, w);
    EXPECT_EQ(m.verdict, Verdict::unstable) << ratio;
    const double naive = curvature(k, o_hat_L, v_hat_L, w, {0, 0});  // actual sign: averaged
    EXPECT_GT(naive, 0.0) << ratio;
    EXPECT_NEAR(naive, m.conditions[0].value + k.tau_am, 1e-6 * k.torque_scale());
  }
}

TEST(Stability, StableSetOnEachIntervalOfFig4) {
  // The stable equilibria of the paper example between consecutive bifurcation spins, from
  // tools/paper_example_reference.py ("stable sets"), Fig. 4 and Sec. V.B.
  const auto k = config::default_case().coefficients;
  const std::vector<std::pair<double, std::set<std::string>>> expected{
      {-2.702795, {"I.B-"}},
      {-1.965848, {"III.A.1-"}},
      {-1.462724, {"III.A.1-"}},
      {-0.741398, {"III.A.1-"}},
      {-0.143124, {"III.A.1-", "III.A.2-"}},
      {0.0, {"II.A.1"}},
      {0.123053, {"III.A.1+"}},
      {0.483053, {"III.A.1+"}},
      {1.220000, {"I.A+"}},
  };
  for (const auto& [ratio, want] : expected) {
    std::set<std::string> got;
    for (const auto& e : closed_form_equilibria(k, ratio * k.orbit_rate)) {
      if (e.margins.verdict != Verdict::stable) continue;
      std::string id(type_id(e.type));
      if (e.cos_beta_sign != 0) id += e.cos_beta_sign > 0 ? "+" : "-";
      got.insert(id);
    }
    EXPECT_EQ(got, want) << "spin ratio " << ratio;
  }
}

TEST(Stability, TypeIThresholdsPaperExample) {
  // I.A is stable above 0.72 (57a binds) and I.B below -2.2028 (58a binds).
  const auto k = config::default_case().coefficients;
  const auto th = type_i_thresholds(k);
  EXPECT_NEAR(th.i_a_stable_above / k.orbit_rate, test::paper::i_a_stable_above, 1e-9);
  EXPECT_NEAR(th.i_b_stable_below / k.orbit_rate, test::paper::i_b_stable_below, 1e-9);
  EXPECT_EQ(th.i_a_binding, "57a");
  EXPECT_EQ(th.i_b_binding, "58a");
}

TEST(Stability, TypeIIBAndIIIBNeverStableForOblateCraft) {
  // Sec. V.B: (61) and (64) cannot be satisfied for I_n > I_T.
  std::mt19937_64 rng(22);
  for (int i = 0; i < 500; ++i) {
    const auto k = test::random_coefficients(rng);
    for (T t : {T::ii_b_nadir, T::iii_b_plus, T::iii_b_minus}) {
      for (int s : {+1, -1}) EXPECT_NE(closed_form_margins(k, t, s, 0.0).verdict, Verdict::stable);
    }
  }
}

TEST(Stability, MarginalMarginIsFlaggedNotGivenAVerdict) {
  // A spin exactly on the I.A threshold puts 57a within rounding of zero.
  const auto k = config::default_case().coefficients;
  const auto th = type_i_thresholds(k);
  const auto m = closed_form_margins(k, T::i_a, +1, th.i_a_stable_above);
  EXPECT_EQ(m.verdict, Verdict::marginal);
  const auto below = closed_form_margins(k, T::i_a, +1, th.i_a_stable_above * (1 - 1e-6));
  EXPECT_EQ(below.verdict, Verdict::unstable);
  const auto above = closed_form_margins(k, T::i_a, +1, th.i_a_stable_above * (1 + 1e-6));
  EXPECT_EQ(above.verdict, Verdict::stable);
}

}  // namespace
}  // namespace sailcone::equilibria
