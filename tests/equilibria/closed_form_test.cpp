// Closed-form equilibria (Sec. III.B, Eqs. 28-31) against the paper's stated facts, the
// full vector torque balance (Eq. 16 with Eqs. 17, 19, 23) and the existence bounds (31).
#include "sailcone/equilibria/closed_form.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sailcone/config/case_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/sun.hpp"
#include "sailcone/model/torques.hpp"
#include "support/paper_reference.hpp"
#include "support/random_cases.hpp"

namespace sailcone::equilibria {
namespace {

namespace ref = test::paper;
using T = EquilibriumType;

model::Coefficients paper() {
  return config::default_case().coefficients;
}

/// Ten-equilibrium case: strong solar torque, tau_sm > omega_o^2 I_T + tau_am and
/// tau_sm > 3 tau_gm - omega_o^2 I_T, so both signs of every type III family coexist at
/// small negative spin (Sec. III.B: "a maximum of 10 equilibria").
model::Coefficients ten_equilibria_case() {
  // omega_o = 1e-3, I_n = 10, I_T = 6: omega_o^2 I_n = 1e-5, I_T/I_n = 0.6, 3 tau_gm = 1.2e-5.
  return {1e-6, 3e-5, 10.0, 6.0, 1e-3};
}

TEST(ClosedForm, OnlyTwoEquilibriaAbove072PaperFact1) {
  // Sec. V.B: "only two equilibria for omega_no/omega_o > 0.72" (docs/corrections.md §14 fact i).
  const auto k = paper();
  for (double w : {0.7200001, 0.75, 1.0, 1.5, 3.0, 100.0}) {
    const auto set = closed_form_equilibria(k, w * k.orbit_rate);
    ASSERT_EQ(set.size(), 2u) << "spin ratio " << w;
    EXPECT_EQ(set[0].type, T::i_a);
    EXPECT_EQ(set[1].type, T::i_b);
  }
  // ... and more just below 0.72: the III.A.1+ branch is born there (Eq. 31a).
  EXPECT_GT(closed_form_equilibria(k, 0.7199999 * k.orbit_rate).size(), 2u);
  EXPECT_NEAR(type_iii_existence_range(k).max_spin / k.orbit_rate, 0.72, 1e-9);
}

TEST(ClosedForm, OrbitRaisingIIIA2AtBeta0524NeedsSpinMinus1036PaperFact2) {
  // Sec. V.B: III.A.2 with n in the sun-pointing hemisphere at beta = 0.524 needs
  // omega_no/omega_o = -1.036 (docs/corrections.md §5, 14 fact ii). Eq. (29) inverted by the code.
  const auto k = paper();
  const auto set = closed_form_equilibria(k, -1.036 * k.orbit_rate);
  const Equilibrium* e = set.find(T::iii_a_2, +1);
  ASSERT_NE(e, nullptr);
  EXPECT_NEAR(e->beta, 0.524, 1e-9);
  EXPECT_NEAR(e->phi, constants::pi, 0.0);
  EXPECT_EQ(e->margins.verdict, Verdict::unstable);  // "the desired orbit-raising equilibrium is unstable"
}

TEST(ClosedForm, AtMinus1036OnlyStableIsIIIA1Beta206PaperFact3) {
  // Sec. V.B, Fig. 6: the only stable equilibrium at -1.036 is III.A.1 at beta ~ 2.06,
  // phi = 0 (docs/corrections.md §14 fact iii). The paper states two digits: tolerance 0.005 rad; the
  // reference derivation gives 2.0604401.
  const auto k = paper();
  const auto set = closed_form_equilibria(k, -1.036 * k.orbit_rate);
  int stable = 0;
  for (const auto& e : set) {
    if (e.margins.verdict != Verdict::stable) continue;
    ++stable;
    EXPECT_EQ(e.type, T::iii_a_1);
    EXPECT_EQ(e.cos_beta_sign, -1);
    EXPECT_NEAR(e.beta, 2.06, 0.005);
    EXPECT_NEAR(e.beta, ref::beta_iii_a_1_minus_at_1036, 1e-9);
    EXPECT_EQ(e.phi, 0.0);
  }
  EXPECT_EQ(stable, 1);
}

TEST(ClosedForm, BranchEndsMatchEq31PaperExample) {
  const auto k = paper();
  const double w_o = k.orbit_rate;
  EXPECT_NEAR(branch_end_spin(k, T::iii_a_1, +1) / w_o, ref::end_31a, 1e-9);
  EXPECT_NEAR(branch_end_spin(k, T::iii_a_1, -1) / w_o, ref::end_31b, 1e-9);
  EXPECT_NEAR(branch_end_spin(k, T::iii_a_2, +1) / w_o, ref::end_31c, 1e-9);
  EXPECT_NEAR(branch_end_spin(k, T::iii_a_2, -1) / w_o, ref::end_31d, 1e-9);
  EXPECT_NEAR(branch_end_spin(k, T::iii_b_plus, +1) / w_o, ref::end_31e, 1e-9);
  EXPECT_NEAR(branch_end_spin(k, T::iii_b_minus, -1) / w_o, ref::end_31f, 1e-9);
  EXPECT_EQ(branch_end_equation(T::iii_a_2, -1), "31d");
}

TEST(ClosedForm, BranchEndsEqualPrintedEq31Formulas) {
  // Eqs. (31a)-(31f) as printed (docs/corrections.md §3 for 31e), written out independently here.
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i) {
    const auto k = test::random_coefficients(rng);
    const double st = k.orbit_rate * k.orbit_rate * k.inertia_transverse;
    const double d = k.orbit_rate * k.inertia_normal;
    const double am = k.tau_am, sm = k.tau_sm, gm3 = 3 * k.tau_gm();
    const double tol = 1e-12 * k.torque_scale() / d;
    EXPECT_NEAR(branch_end_spin(k, T::iii_a_1, +1), (st + am - sm) / d, tol);
    EXPECT_NEAR(branch_end_spin(k, T::iii_a_1, -1), (-st - am - sm) / d, tol);
    EXPECT_NEAR(branch_end_spin(k, T::iii_a_2, +1), (st - am - sm) / d, tol);
    EXPECT_NEAR(branch_end_spin(k, T::iii_a_2, -1), (-st + am - sm) / d, tol);
    EXPECT_NEAR(branch_end_spin(k, T::iii_b_plus, +1), (st - gm3 - sm) / d, tol);
    EXPECT_NEAR(branch_end_spin(k, T::iii_b_minus, -1), (-st + gm3 - sm) / d, tol);
  }
}

TEST(ClosedForm, TenEquilibriaReachedAndNeverMore) {
  // Sec. III.B: at most 10 equilibria at any spin; this case reaches 10.
  const auto k = ten_equilibria_case();
  const auto set = closed_form_equilibria(k, -0.5 * k.orbit_rate);
  EXPECT_EQ(set.size(), 10u);
  std::size_t most = 0;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> uw(-6.0, 6.0);
  for (int i = 0; i < 2000; ++i) {
    const auto kr = test::random_coefficients(rng);
    const auto s = closed_form_equilibria(kr, uw(rng) * kr.orbit_rate);
    most = std::max(most, s.size());
    EXPECT_LE(s.size(), 10u);
  }
  EXPECT_GE(most, 8u);  // the random set covers the strong-solar regime
}

TEST(ClosedForm, SixEquilibriaAtZeroSpinWithTypeII) {
  // Sec. III.B: six exist at omega_no = 0: two type I, two II.A, two II.B.
  for (const auto& k : {paper(), ten_equilibria_case()}) {
    const auto set = closed_form_equilibria(k, 0.0);
    ASSERT_EQ(set.size(), 6u);
    int type_ii = 0;
    for (const auto& e : set) type_ii += is_type_ii(e.type) ? 1 : 0;
    EXPECT_EQ(type_ii, 4);
    EXPECT_NE(set.find(T::ii_a_1, 0), nullptr);
    EXPECT_NE(set.find(T::ii_b_antinadir, 0), nullptr);
  }
  // Type II exist only at zero spin.
  for (const auto& e : closed_form_equilibria(paper(), 1e-12)) EXPECT_FALSE(is_type_ii(e.type));
}

TEST(ClosedForm, EveryEquilibriumSatisfiesTheVectorTorqueBalance) {
  // Eq. (16) with the torques of Eqs. (17), (19), (23) as vectors: residual <= 1e-12
  // relative to omega_o^2 I_n, on many seeded random parameter sets and spins.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> uw(-1.0, 1.0);
  std::size_t checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto k = test::random_coefficients(rng);
    const auto range = type_iii_existence_range(k);
    const double span = 1.2 * std::max(std::abs(range.max_spin), std::abs(range.min_spin)) + 1e-9;
    for (int j = 0; j < 5; ++j) {
      const double w = uw(rng) * span;
      for (const auto& e : closed_form_equilibria(k, w)) {
        const Eigen::Vector3d r = model::equilibrium_residual_L(k, e.n_L, w, model::o_hat_L);
        EXPECT_LE(r.norm(), 1e-12 * k.torque_scale()) << type_id(e.type);
        EXPECT_NEAR(e.n_L.norm(), 1.0, 1e-15);
        EXPECT_LE((model::normal_from_angles(e.beta, e.phi) - e.n_L).norm(), 1e-14);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 20000u);
}

TEST(ClosedForm, CountsAndMembershipFollowEq31OnAGrid) {
  // Each branch is present exactly on the open interval between 0 and its (31) end.
  std::mt19937_64 rng(14);
  for (int i = 0; i < 200; ++i) {
    const auto k = test::random_coefficients(rng);
    const auto branches = type_iii_branches(k);
    for (double ratio : spin_ratio_grid(-6.0, 6.0, 601)) {
      const double w = ratio * k.orbit_rate;
      const auto set = closed_form_equilibria(k, w);
      std::size_t expected = w == 0.0 ? 6 : 2;
      for (const auto& b : branches) {
        const bool inside = w != 0.0 && w > b.spin_lo && w < b.spin_hi;
        expected += inside ? 1 : 0;
        EXPECT_EQ(set.find(b.type, b.cos_beta_sign) != nullptr, inside)
            << type_id(b.type) << b.cos_beta_sign << " at " << ratio;
      }
      EXPECT_EQ(set.size(), expected);
    }
  }
}

TEST(ClosedForm, BranchesAreContinuousInSpin) {
  // cos beta is linear in the spin along a branch (Eqs. 28-30): consecutive grid points
  // differ by exactly dw omega_o I_n / K, and beta varies continuously.
  std::mt19937_64 rng(15);
  for (int i = 0; i < 50; ++i) {
    const auto k = test::random_coefficients(rng);
    const auto grid = spin_ratio_grid(-6.0, 6.0, 4001);
    for (const auto& b : type_iii_branches(k)) {
      const Equilibrium* prev = nullptr;
      EquilibriumSet prev_set;
      double prev_w = 0.0;
      for (double ratio : grid) {
        const double w = ratio * k.orbit_rate;
        const auto set = closed_form_equilibria(k, w);
        const Equilibrium* e = set.find(b.type, b.cos_beta_sign);
        if (e && prev) {
          const double dc = std::cos(e->beta) - std::cos(prev->beta);
          const double expected = (w - prev_w) * k.orbit_rate * k.inertia_normal / b.stiffness;
          EXPECT_NEAR(dc, expected, 1e-12);
          // acos is Hoelder-1/2 with constant pi/sqrt(2): beta has no jumps.
          EXPECT_LE(std::abs(e->beta - prev->beta), 2.2215 * std::sqrt(std::abs(dc)) + 1e-12);
        }
        prev_set = set;
        prev = e ? prev_set.find(b.type, b.cos_beta_sign) : nullptr;
        prev_w = w;
      }
    }
  }
}

TEST(ClosedForm, ThompsonLikinsPringleLimitEq32) {
  // Sec. III.B: with zero c.p.-c.m. offset (tau_am = tau_sm = 0) types III.A satisfy
  // Eq. (32), omega_no = omega_o cos beta I_T / I_n; III.B keeps the 3 tau_gm term (30).
  const model::Coefficients k{0.0, 0.0, 10.0, 6.0, 1e-3};
  const double w = 0.3 * k.orbit_rate;
  const auto set = closed_form_equilibria(k, w);
  for (T t : {T::iii_a_1, T::iii_a_2}) {
    const Equilibrium* e = set.find(t, +1);
    ASSERT_NE(e, nullptr);
    EXPECT_NEAR(w, k.orbit_rate * std::cos(e->beta) * 0.6, 1e-15);
  }
  // III.B: K = omega_o^2 (I_T - 3 (I_n - I_T)) < 0 here, so it lives at negative spin.
  EXPECT_EQ(set.find(T::iii_b_plus, +1), nullptr);
  const auto neg = closed_form_equilibria(k, -w);
  const Equilibrium* e = neg.find(T::iii_b_plus, +1);
  ASSERT_NE(e, nullptr);
  EXPECT_NEAR(-w, std::cos(e->beta) * k.orbit_rate * (6.0 - 3.0 * 4.0) / 10.0, 1e-15);
}

TEST(ClosedForm, SpinAtABranchEndGivesNoDuplicateOfTypeI) {
  // Exactly at a (31) end the branch has reached |cos b| = 1 and is the type I point.
  const auto k = paper();
  const double end = branch_end_spin(k, T::iii_a_1, +1);
  const auto set = closed_form_equilibria(k, end);
  EXPECT_EQ(set.find(T::iii_a_1, +1), nullptr);
  for (const auto& e : set) EXPECT_TRUE(std::isfinite(e.beta));
}

TEST(ClosedForm, ATypeIIIPointIsAnEquilibriumOfTheFullTorqueBalanceWhicheverWayItsAnglesAreGiven) {
  // type_iii_equilibrium_at(k, t, beta) at the spin of Eqs. (28)-(30): the residual of the torque
  // balance (Eq. 16, the potential's torque at that spin) vanishes, n lies on the clock angle's
  // plane, and the overload given cos beta and sin beta (the design optimization's shared scan)
  // returns the same bits. A type that is not type III is refused.
  const model::Coefficients k = paper();
  for (T t : {T::iii_a_1, T::iii_a_2, T::iii_b_plus, T::iii_b_minus}) {
    for (double beta : {0.3, 0.9, 1.4, 1.8, 2.5, 3.0}) {
      const Equilibrium e = type_iii_equilibrium_at(k, t, beta);
      const Equilibrium f = type_iii_equilibrium_at(k, t, beta, std::cos(beta), std::sin(beta));
      for (int i = 0; i < 3; ++i) EXPECT_EQ(e.n_L(i), f.n_L(i));
      EXPECT_EQ(e.omega_n, f.omega_n);
      EXPECT_EQ(e.margins.conditions[0].value, f.margins.conditions[0].value);
      EXPECT_EQ(e.margins.conditions[1].value, f.margins.conditions[1].value);
      EXPECT_EQ(e.cos_beta_sign, std::cos(beta) > 0 ? 1 : -1);
      EXPECT_NEAR(e.n_L.norm(), 1.0, 1e-15);
      EXPECT_NEAR(e.n_L.z(), std::cos(beta), 1e-15);
      const Eigen::Vector3d residual =
          model::effective_potential_terms(k, model::sun_vector_L(model::SunDirection::orbit_normal), e.omega_n)
              .torque(e.n_L);
      EXPECT_LT(residual.norm(), 1e-12 * k.torque_scale()) << type_id(t) << " " << beta;
    }
  }
  EXPECT_THROW((void)type_iii_equilibrium_at(k, T::i_a, 0.5), std::invalid_argument);
}

TEST(ClosedForm, TypeIIINormalIsTheEquilibriumsNormalToTheBit) {
  // The design optimization's scan ranks points by n_L alone; the point it keeps must be the
  // one type_iii_equilibrium_at gives, so the two normals must be the same bits. And each is
  // the unit normal at (beta, the type's clock angle) of Eq. (14).
  const auto k = paper();
  for (const EquilibriumType t : {EquilibriumType::iii_a_1, EquilibriumType::iii_a_2, EquilibriumType::iii_b_plus,
                                  EquilibriumType::iii_b_minus}) {
    for (int j = 1; j < 64; ++j) {
      const double beta = constants::pi * j / 64.0;
      if (j == 32) continue;  // cos beta = 0: type II
      const Eigen::Vector3d n = type_iii_normal_L(t, std::cos(beta), std::sin(beta));
      const Equilibrium e = type_iii_equilibrium_at(k, t, beta, std::cos(beta), std::sin(beta));
      EXPECT_EQ(n, e.n_L) << type_id(t) << " " << beta;
      EXPECT_NEAR((n - model::normal_from_angles(beta, type_clock_angle(t))).norm(), 0.0, 1e-15);
    }
  }
}

}  // namespace
}  // namespace sailcone::equilibria
