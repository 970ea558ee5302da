// Three-way agreement of the closed forms, the Hessian and the eigenvalues, and the
// numerical engine where the closed forms stop (issue: verification).
#include "sailcone/numeric/verification.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "support/sanitizer_scale.hpp"

#include "sailcone/config/case_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/equilibria/closed_form.hpp"

namespace sailcone::numeric {
namespace {

using equilibria::EquilibriumType;
using equilibria::Verdict;

double span_of(const model::Coefficients& k) {
  const auto r = equilibria::type_iii_existence_range(k);
  return 1.2 * std::max({std::abs(r.max_spin), std::abs(r.min_spin), 1e-3 * k.orbit_rate});
}

TEST(Verification, ThreeWayAgreementOn1200RandomParameterSets) {
  // Weak and strong aero, strong solar (10 equilibria), high orbit (tau_am = 0), I_T near I_n.
  std::mt19937_64 rng(61);
  std::uniform_real_distribution<double> uw(-1.0, 1.0);
  VerificationTotals t;
  std::size_t max_count = 0;
  for (int i = 0; i < test::statistical_cases(1200); ++i) {
    const auto k = random_coefficients(rng);
    for (int j = 0; j < 3; ++j) {
      const double w = j == 0 ? 0.0 : uw(rng) * span_of(k);
      const auto c = compare_at_spin(k, w, default_damping_gain);
      EXPECT_TRUE(c.agrees()) << "case " << i << " spin ratio " << w / k.orbit_rate;
      max_count = std::max(max_count, c.matched.size());
      t.add(c);
    }
  }
  EXPECT_TRUE(t.all_agree());
  EXPECT_EQ(max_count, 10u);  // the strong-solar sets reach the maximum of Sec. III.B
  EXPECT_GT(t.verdicts_agree, 10000u / test::statistical_scale);
  EXPECT_LT(t.max_location_error, 1e-8);  // [rad]; set by the residual tolerance over the local stiffness
}

TEST(Verification, PaperExampleOverTheFig4Range) {
  SAILCONE_RELEASE_ONLY("the three-way check in Verification.ThreeWayAgreementOn1200RandomParameterSets (scaled)");
  const auto k = config::default_case().coefficients;
  VerificationTotals t;
  for (double ratio : equilibria::spin_ratio_grid(-3.0, 3.0, 2001))
    t.add(compare_at_spin(k, ratio * k.orbit_rate, 3e-3));
  EXPECT_TRUE(t.all_agree());
  EXPECT_EQ(t.matched, t.closed_equilibria);
  EXPECT_LE(t.marginal, 2u);  // the grid hits 0.72 exactly (31a, 57a = 0)
}

TEST(Verification, ProlateInertiaClosedFormStillAgrees) {
  // I_n <= I_T: tau_gm < 0. The margins were re-derived without I_n > I_T; the engine
  // checks them, and type II.B / III.B can now be stable.
  std::mt19937_64 rng(62);
  std::uniform_real_distribution<double> u(0.0, 1.0), uw(-1.0, 1.0);
  std::size_t stable_b = 0;
  for (int i = 0; i < 300; ++i) {
    auto k = random_coefficients(rng);
    k.inertia_transverse = k.inertia_normal * (1.0 + 2.0 * u(rng));  // prolate, I_n <= 2 I_T holds
    EXPECT_TRUE(closed_form_applicability(k, model::SunDirection::orbit_normal).applicable);
    for (int j = 0; j < 3; ++j) {
      const double w = j == 0 ? 0.0 : uw(rng) * span_of(k);
      const auto c = compare_at_spin(k, w, default_damping_gain);
      EXPECT_TRUE(c.agrees()) << "case " << i;
      for (const auto& m : c.matched) {
        stable_b += (m.closed.type == EquilibriumType::iii_b_plus || m.closed.type == EquilibriumType::ii_b_nadir) &&
                    m.closed.margins.verdict == Verdict::stable;
      }
    }
  }
  EXPECT_GT(stable_b, 0u);
}

TEST(Verification, SunAgainstTheOrbitNormalIsNumericalOnly) {
  std::mt19937_64 rng(63);
  std::uniform_real_distribution<double> uw(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const auto k = random_coefficients(rng);
    const auto app = closed_form_applicability(k, model::SunDirection::anti_orbit_normal);
    EXPECT_FALSE(app.applicable);
    EXPECT_FALSE(app.reason.empty());
    const double w = uw(rng) * span_of(k);
    const auto list = numerical_equilibria(k, model::SunDirection::anti_orbit_normal, w, default_damping_gain);
    EXPECT_GE(list.size(), 2u);  // the two type I
    for (const auto& e : list) {
      if (e.hessian.verdict == Verdict::marginal || e.eigen.verdict == Verdict::marginal) continue;
      EXPECT_EQ(e.hessian.verdict, e.eigen.verdict);
    }
  }
  // Flipping the sun is flipping the sign of tau_sm in the torque; check one case against
  // the closed form evaluated with the solar torque of the other sign, which is I.A's
  // margin 57a with +tau_sm -> -tau_sm: -tau_am - tau_sm - omega_o^2 I_T + omega_n omega_o I_n.
  const auto k = config::default_case().coefficients;
  const double w = 3.0 * k.orbit_rate;
  const auto list = numerical_equilibria(k, model::SunDirection::anti_orbit_normal, w, default_damping_gain);
  const auto it = std::find_if(list.begin(), list.end(), [](const auto& e) { return e.type == EquilibriumType::i_a; });
  ASSERT_NE(it, list.end());
  const double st = k.orbit_rate * k.orbit_rate * k.inertia_transverse;
  const double m57a = -k.tau_am - k.tau_sm - st + w * k.orbit_rate * k.inertia_normal;
  const double m57b = -k.tau_sm + 3 * k.tau_gm() - st + w * k.orbit_rate * k.inertia_normal;
  EXPECT_NEAR(it->hessian.min_eigenvalue, std::min(m57a, m57b), 1e-12 * k.torque_scale());
}

TEST(Verification, ZeroOffsetThompsonAndLikinsPringleLimits) {
  // Sec. III.B: tau_am = tau_sm = 0. III.A satisfy Eq. (32), omega_no = omega_o cos b I_T/I_n;
  // III.B satisfy Eq. (30) without tau_sm: omega_no = cos b (omega_o^2 I_T - 3 tau_gm)/(I_n omega_o).
  const model::Coefficients k{0.0, 0.0, 10.0, 6.0, 1e-3};
  for (double ratio : {-0.5, -0.2, 0.1, 0.45}) {
    const double w = ratio * k.orbit_rate;
    const auto list = numerical_equilibria(k, model::SunDirection::orbit_normal, w, default_damping_gain);
    std::size_t iii = 0;
    for (const auto& e : list) {
      ASSERT_TRUE(e.type.has_value());
      const double c = e.n_L.z();
      if (*e.type == EquilibriumType::iii_a_1 || *e.type == EquilibriumType::iii_a_2) {
        EXPECT_NEAR(w, k.orbit_rate * c * 0.6, 1e-12 * k.orbit_rate);
        ++iii;
      }
      if (*e.type == EquilibriumType::iii_b_plus || *e.type == EquilibriumType::iii_b_minus) {
        const double st = k.orbit_rate * k.orbit_rate * k.inertia_transverse;
        EXPECT_NEAR(w, c * (st - 3 * k.tau_gm()) / (k.inertia_normal * k.orbit_rate), 1e-12 * k.orbit_rate);
        ++iii;
      }
    }
    EXPECT_GT(iii, 0u);
    EXPECT_TRUE(compare_at_spin(k, w, default_damping_gain).agrees());
  }
}

TEST(Verification, ClassifyNormal) {
  EXPECT_EQ(classify_normal({0, 0, 1}), EquilibriumType::i_a);
  EXPECT_EQ(classify_normal({0, -1, 0}), EquilibriumType::ii_a_2);
  EXPECT_EQ(classify_normal({-1, 0, 0}), EquilibriumType::ii_b_nadir);
  EXPECT_EQ(classify_normal(Eigen::Vector3d(0, -0.6, 0.8)), EquilibriumType::iii_a_2);
  EXPECT_EQ(classify_normal(Eigen::Vector3d(0.6, 0, -0.8)), EquilibriumType::iii_b_minus);
  EXPECT_FALSE(classify_normal(Eigen::Vector3d(0.6, 0.48, 0.64)).has_value());
}

}  // namespace
}  // namespace sailcone::numeric

namespace sailcone::numeric {

TEST(Verification, RootsAHairFromTheirBranchEndAreMarginalNotMissing) {
  // Issue 13 item 10: at omega_no/omega_o = 0.246106 the III.B branches with cos b < 0 have
  // just left I.B (Eq. 31, pitchfork), 1.5e-3 rad from the pole, well inside one sample
  // spacing of the circle search (2 pi / 256 = 0.0245 rad). The closed-form point is a root
  // of the independent torque balance, so it counts as marginal (unresolved), not missing.
  const auto k = config::default_case().coefficients;
  const RootOptions opt;
  EXPECT_NEAR(branch_end_resolution(opt), 2.0 * constants::pi / 256.0, 1e-15);
  for (double ratio : {0.246106, 0.2461061, 0.2461062}) {
    const SpinComparison c = compare_at_spin(k, ratio * k.orbit_rate, 3e-3);
    EXPECT_TRUE(c.closed_only.empty()) << ratio;
    EXPECT_TRUE(c.agrees()) << ratio;
    VerificationTotals t;
    t.add(c);
    EXPECT_TRUE(t.all_agree()) << ratio;
    EXPECT_EQ(t.matched + c.unresolved.size(), t.closed_equilibria) << ratio;
    for (const auto& e : c.unresolved) {
      EXPECT_TRUE(e.type == EquilibriumType::iii_b_plus || e.type == EquilibriumType::iii_b_minus);
      EXPECT_LT(constants::pi - e.beta, 2e-3);
    }
  }
}

TEST(Verification, OnlyTypeIIIPointsNextToTheirPoleAreBelowResolution) {
  const auto k = config::default_case().coefficients;
  const RootOptions opt;
  // III.A.1 at its Fig. 4 position, and a III.B point 0.1 rad from I.B: resolvable.
  const auto far = equilibria::type_iii_equilibrium_at(k, EquilibriumType::iii_b_plus, constants::pi - 0.1);
  EXPECT_FALSE(near_branch_end_unresolved(far, opt));
  const auto near = equilibria::type_iii_equilibrium_at(k, EquilibriumType::iii_b_plus, constants::pi - 1e-3);
  EXPECT_TRUE(near_branch_end_unresolved(near, opt));
  const auto near_a = equilibria::type_iii_equilibrium_at(k, EquilibriumType::iii_a_1, 1e-3);
  EXPECT_TRUE(near_branch_end_unresolved(near_a, opt));
  // Type I itself is never "unresolved near its end".
  const auto poles = equilibria::closed_form_equilibria(k, 0.5 * k.orbit_rate);
  for (const auto& e : poles) {
    if (!equilibria::is_type_iii(e.type)) {
      EXPECT_FALSE(near_branch_end_unresolved(e, opt));
    }
  }
  // A coarser circle search resolves less: the threshold follows the samples.
  RootOptions coarse;
  coarse.kink_samples = 16;
  EXPECT_TRUE(near_branch_end_unresolved(far, coarse));
}

namespace {

TEST(Verification, TotalsCountMissingRootsAsFailures) {
  SpinComparison c;
  VerificationTotals ok;
  ok.add(c);
  EXPECT_TRUE(ok.all_agree());
  c.closed_only.push_back(*equilibria::closed_form_equilibria(config::default_case().coefficients, 0.0).begin());
  EXPECT_FALSE(c.agrees());
  VerificationTotals bad;
  bad.add(c);
  EXPECT_FALSE(bad.all_agree());
  EXPECT_EQ(bad.closed_only, 1u);
}

}  // namespace
}  // namespace sailcone::numeric
