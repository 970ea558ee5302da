// The vector torques (Eqs. 17, 19, 23) against the paper's component forms (18, 20, 24)
// and against the gradient of their potentials (Eqs. 41-43 with docs/corrections.md §7).
#include "sailcone/model/torques.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sailcone/constants.hpp"
#include "support/paper_reference.hpp"

namespace sailcone::model {
namespace {

const Eigen::Vector3d s_L = o_hat_L;  // sun along the orbit normal (Eq. 20)

Eigen::Vector3d rvo(double r, double v, double o) {
  return {r, v, o};
}

TEST(Torques, ComponentFormsEq18Eq20Eq24) {
  const Coefficients k = test::paper_coefficients();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ub(0.0, constants::pi), up(-constants::pi, constants::pi);
  for (int i = 0; i < 500; ++i) {
    const double b = ub(rng), p = up(rng);
    const double sb = std::sin(b), cb = std::cos(b), sp = std::sin(p), cp = std::cos(p);
    const Eigen::Vector3d n = normal_from_angles(b, p);
    // Eq. (14)
    EXPECT_NEAR((n - rvo(-sb * sp, sb * cp, cb)).norm(), 0.0, 1e-15);
    // Eq. (18)
    const Eigen::Vector3d ta = -k.tau_am * sb * std::abs(cp) * rvo(cb, 0.0, sb * sp);
    EXPECT_NEAR((aero_torque_L(k, n) - ta).norm(), 0.0, 1e-14 * k.tau_am);
    // Eq. (20)
    const Eigen::Vector3d ts = k.tau_sm * sb * std::abs(cb) * rvo(cp, sp, 0.0);
    EXPECT_NEAR((solar_torque_L(k, n, s_L) - ts).norm(), 0.0, 1e-14 * k.tau_sm);
    // Eq. (24)
    const Eigen::Vector3d tg = 3.0 * k.tau_gm() * sb * sp * rvo(0.0, cb, -sb * cp);
    EXPECT_NEAR((gravity_torque_L(k, n) - tg).norm(), 0.0, 1e-14 * k.tau_gm());
    // Right-hand side of Eq. (16).
    const double w_n = 0.3 * k.orbit_rate;
    const Eigen::Vector3d tp =
        -(w_n * k.inertia_normal - k.orbit_rate * k.inertia_transverse * cb) * k.orbit_rate * sb * rvo(cp, sp, 0.0);
    EXPECT_NEAR((precession_torque_L(k, n, w_n) - tp).norm(), 0.0, 1e-14 * k.torque_scale());
  }
}

TEST(Torques, TorqueIsPotentialGradientCrossNormal) {
  // Eqs. (41)-(43): tau = dPsi/dn x n. With the spin terms of U this is the equilibrium
  // residual: dU/dn x n = environment - precession torque. Only 3/2 in Psi_g (docs/corrections.md §7)
  // passes. Central differences of U in R^3, away from the kinks n.v = 0, n.s = 0.
  const Coefficients k = test::paper_coefficients();
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> ub(0.1, constants::pi - 0.1), up(-constants::pi, constants::pi);
  const double w_n = -0.7 * k.orbit_rate;
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d n = normal_from_angles(ub(rng), up(rng));
    if (std::abs(n.y()) < 1e-3 || std::abs(n.z()) < 1e-3) continue;
    Eigen::Vector3d grad;
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d dp = n, dm = n;
      dp[j] += h;
      dm[j] -= h;
      grad[j] = (effective_potential(k, dp, w_n, s_L) - effective_potential(k, dm, w_n, s_L)) / (2 * h);
    }
    const Eigen::Vector3d expected = equilibrium_residual_L(k, n, w_n, s_L);
    EXPECT_NEAR((grad.cross(n) - expected).norm(), 0.0, 1e-7 * k.torque_scale());
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

TEST(Torques, TorquesAreTransverse) {
  // Sec. IV: the environmental torques are orthogonal to n, so omega_n is conserved (Eq. 10).
  const Coefficients k = test::paper_coefficients();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ub(0.0, constants::pi), up(-constants::pi, constants::pi);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d n = normal_from_angles(ub(rng), up(rng));
    EXPECT_NEAR(environment_torque_L(k, n, s_L).dot(n), 0.0, 1e-18);
  }
}

TEST(Torques, KinkSidesAreTheSignsOfNvNsAndNnoOneBitEach) {
  // docs/corrections.md §11: |n.v| in Eq. (17), |n.s| in Eq. (19) and the control potential's
  // kink at n.n_o = 0 (Eq. 70); the bits say which side of each n is on.
  const Eigen::Vector3d s(0.0, 0.6, 0.8), target(1.0, 0.0, 0.0);
  EXPECT_EQ(kink_sides(Eigen::Vector3d(0.0, 0.0, 1.0), v_hat_L, s, nullptr), 2u);  // n.v = 0 is not > 0
  EXPECT_EQ(kink_sides(Eigen::Vector3d(0.0, 1.0, 0.0), v_hat_L, s, nullptr), 3u);
  EXPECT_EQ(kink_sides(Eigen::Vector3d(0.0, -1.0, 0.0), v_hat_L, s, nullptr), 0u);
  EXPECT_EQ(kink_sides(Eigen::Vector3d(0.6, 0.0, 0.8), v_hat_L, s, &target), 6u);
  EXPECT_EQ(kink_sides(Eigen::Vector3d(-0.6, 0.0, 0.8), v_hat_L, s, &target), 2u);
}

}  // namespace
}  // namespace sailcone::model
