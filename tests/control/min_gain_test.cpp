// Targets, k_min by each method, k_min along branches and the global picture (Sec. V.C,
// docs/corrections.md §13).
#include "sailcone/control/min_gain.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sailcone/config/case_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/model/torques.hpp"

namespace sailcone::control {
namespace {

using equilibria::EquilibriumType;
const auto normal_sun = model::SunDirection::orbit_normal;

model::Coefficients paper() {
  return config::default_case().coefficients;
}

std::string error_of(const TargetSpec& spec) {
  try {
    (void)resolve_target(paper(), normal_sun, spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MinGain, TargetsByTypeAndBetaBySpinAndByPointOfFig3) {
  const auto k = paper();
  TargetSpec by_beta;
  by_beta.type = EquilibriumType::iii_a_2;
  by_beta.beta = 0.524;
  const Target a = resolve_target(k, normal_sun, by_beta);
  EXPECT_NEAR(a.omega_n / k.orbit_rate, -1.036, 1e-9);  // Sec. V.B, Eq. (29)
  TargetSpec by_spin;
  by_spin.type = EquilibriumType::iii_a_2;
  by_spin.cos_beta_sign = +1;
  by_spin.spin_ratio = -1.036;
  EXPECT_NEAR(resolve_target(k, normal_sun, by_spin).closed->beta, 0.524, 1e-9);
  TargetSpec by_point;
  by_point.beta = 0.524;
  by_point.phi = constants::pi;
  EXPECT_EQ(resolve_target(k, normal_sun, by_point).closed->type, EquilibriumType::iii_a_2);
  TargetSpec type_i;
  type_i.type = EquilibriumType::i_a;
  type_i.spin_ratio = 0.5;
  EXPECT_EQ(resolve_target(k, normal_sun, type_i).n_L, model::o_hat_L);
}

TEST(MinGain, AGainAHairFromTheBranchEndIsNotADisagreement) {
  // Found by the CLI fuzz target: III.A.2 at beta = 5.24e-6 rad (a hair from I.A) needs
  // k_min = 4.2e-16 N m/rad, far below the marginal tolerance 1e-9 omega_o^2 I_n = 1.3e-14;
  // the methods' 1 % spread there was reported as "agree: NO" with exit 1.
  const auto k = paper();
  TargetSpec spec;
  spec.type = EquilibriumType::iii_a_2;
  spec.beta = 0.524e-5;
  const MinGainResult r = min_gain(k, normal_sun, resolve_target(k, normal_sun, spec), 3e-3);
  EXPECT_LT(r.k_min, 1e-9 * k.torque_scale());
  EXPECT_TRUE(r.agree);
  // At Fig. 7's target the relative 1e-6 still decides.
  spec.beta = 0.524;
  EXPECT_TRUE(min_gain(k, normal_sun, resolve_target(k, normal_sun, spec), 3e-3).agree);
}

// The library names the fields of TargetSpec; the CLI maps them to its flags (tests/cli).
TEST(MinGain, BadTargetsNameTheField) {
  TargetSpec off;
  off.beta = 1.0;
  off.phi = 0.3;
  EXPECT_EQ(error_of(off).rfind("phi: (beta, phi) = (1, 0.3) is not an equilibrium at any spin", 0), 0u);
  TargetSpec absent;
  absent.type = EquilibriumType::iii_a_1;
  absent.cos_beta_sign = +1;
  absent.spin_ratio = 2.0;  // III.A.1+ lives in (0, 0.72)
  EXPECT_EQ(error_of(absent).rfind("spin_ratio: no III.A.1+ equilibrium at omega_no/omega_o = 2;", 0), 0u);
  TargetSpec no_spin;
  no_spin.type = EquilibriumType::i_b;
  EXPECT_EQ(error_of(no_spin), "spin_ratio: type I is an equilibrium at every spin; give the spin");
  TargetSpec beta_range;
  beta_range.type = EquilibriumType::iii_a_1;
  beta_range.beta = 4.0;
  EXPECT_EQ(error_of(beta_range), "beta: must be in [0, pi] rad, got 4");
  TargetSpec ii;
  ii.type = EquilibriumType::ii_a_1;
  ii.spin_ratio = 0.1;
  EXPECT_EQ(error_of(ii), "spin_ratio: type II exists only at omega_no/omega_o = 0, got 0.1");
}

TEST(MinGain, AlreadyStableTargetNeedsNoGain) {
  TargetSpec s;
  s.type = EquilibriumType::iii_a_1;
  s.cos_beta_sign = -1;
  s.spin_ratio = -1.036;  // Fig. 6's stable equilibrium
  const auto r = min_gain(paper(), normal_sun, resolve_target(paper(), normal_sun, s), 3e-3);
  EXPECT_EQ(r.k_min, 0.0);
  EXPECT_EQ(r.k_min_hessian, 0.0);
  EXPECT_EQ(r.k_min_eigen, 0.0);
  EXPECT_TRUE(r.agree);
}

TEST(MinGain, GlobalPictureFindsOtherStableEquilibria) {
  // docs/corrections.md §13: with the Fig. 7 gain the orbit-raising target is stable but not alone.
  TargetSpec s;
  s.type = EquilibriumType::iii_a_2;
  s.beta = 0.524;
  const Target t = resolve_target(paper(), normal_sun, s);
  const auto g = global_picture(paper(), normal_sun, t, 1e-4, 3e-3);
  ASSERT_TRUE(g.target_index.has_value());
  EXPECT_TRUE(g.target_stable);
  EXPECT_GE(g.stable_count, 2u);
  EXPECT_FALSE(g.target_only_stable());
  // Every listed equilibrium is a root of the controlled balance.
  for (const auto& e : g.equilibria) EXPECT_LE(e.residual, 1e-12 * paper().torque_scale());
}

TEST(MinGain, UniqueStableGainForIAAtHalfOrbitRate) {
  // I.A at omega_no/omega_o = 0.5 is unstable (57a < 0) beside the stable III.A.1+; from
  // k_min on, the control makes it the only stable equilibrium.
  TargetSpec s;
  s.type = EquilibriumType::i_a;
  s.spin_ratio = 0.5;
  const Target t = resolve_target(paper(), normal_sun, s);
  const auto r = min_gain(paper(), normal_sun, t, 3e-3);
  const auto u = unique_stable_gain(paper(), normal_sun, t, 3e-3, 1e-7, 1e-2);
  ASSERT_TRUE(u.gain.has_value());
  EXPECT_GE(*u.gain, r.k_min * (1 - 1e-6));
  EXPECT_TRUE(global_picture(paper(), normal_sun, t, *u.gain * 1.01, 3e-3).target_only_stable());
  EXPECT_FALSE(global_picture(paper(), normal_sun, t, r.k_min * 0.5, 3e-3).target_only_stable());
}

TEST(MinGain, AlongBranchesClosedFormEqualsHessian) {
  const auto k = paper();
  const auto curves = min_gain_along_branches(k, equilibria::spin_ratio_grid(-3.0, 3.0, 601));
  ASSERT_EQ(curves.size(), 10u);
  std::size_t points = 0;
  for (const auto& c : curves) {
    for (std::size_t i = 0; i < c.k_min.size(); ++i) {
      EXPECT_NEAR(c.k_min[i], c.k_min_hessian[i], 1e-9 * k.torque_scale());
      ++points;
    }
  }
  EXPECT_GT(points, 1500u);
  // docs/corrections.md §12: the raising branches are III.A.2 with cos b > 0 and III.A.1 with cos b < 0.
  for (const auto& c : curves) {
    const bool raising = (c.type == EquilibriumType::iii_a_2 && c.cos_beta_sign > 0) ||
                         (c.type == EquilibriumType::iii_a_1 && c.cos_beta_sign < 0);
    if (!c.k_min.empty()) {
      EXPECT_EQ(c.raises_orbit, raising) << equilibria::type_id(c.type) << c.cos_beta_sign;
    }
  }
}

}  // namespace
}  // namespace sailcone::control
