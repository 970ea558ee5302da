// Numerical stability: the damped linearization against an independent hand derivation,
// the kink rule of docs/corrections.md §11, and the branches examined on kinks.
#include "sailcone/numeric/stability.hpp"

#include <algorithm>
#include <complex>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "sailcone/config/case_config.hpp"
#include "sailcone/equilibria/stability.hpp"
#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/torques.hpp"

namespace sailcone::numeric {
namespace {

using equilibria::Verdict;

/// Linearization at I.A (n = o) derived by hand for this test: with n ~ (a, b, 1) in
/// (r, v, o) and omega_BL ~ (p, q, 0), da/dt = q, db/dt = -p and
///   I_T dp/dt = K_v b + g q - k_d p,   I_T dq/dt = -K_r a - g p - k_d q
/// where g = 2 I_T omega_o - I_n omega_n (gyroscopic), K_v = -sigma tau_am + tau_sm
/// - omega_o^2 I_T + omega_n omega_o I_n (57a on branch sigma = sign(n.v)) and
/// K_r = tau_sm + 3 tau_gm - omega_o^2 I_T + omega_n omega_o I_n (57b).
Eigen::Matrix4d hand_linearization_i_a(const model::Coefficients& k, double omega_n, int sigma, double k_d) {
  const double w_o = k.orbit_rate, i_t = k.inertia_transverse, i_n = k.inertia_normal;
  const double kv = -sigma * k.tau_am + k.tau_sm - w_o * w_o * i_t + omega_n * w_o * i_n;
  const double kr = k.tau_sm + 3 * k.tau_gm() - w_o * w_o * i_t + omega_n * w_o * i_n;
  const double g = 2 * i_t * w_o - i_n * omega_n;
  Eigen::Matrix4d a;  // state (a, b, p, q)
  a << 0, 0, 0, 1, 0, 0, -1, 0, 0, kv / i_t, -k_d / i_t, g / i_t, -kr / i_t, 0, -g / i_t, -k_d / i_t;
  return a;
}

std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::Matrix4d& a) {
  const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(a, false).eigenvalues();
  std::vector<std::complex<double>> v(ev.data(), ev.data() + 4);
  std::sort(v.begin(), v.end(),
            [](auto x, auto y) { return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag(); });
  return v;
}

TEST(NumericStability, EigenvaluesAtIAMatchTheHandDerivation) {
  const auto k = config::default_case().coefficients;
  const double k_d = 3e-3;  // Figs. 5-7
  const model::Potential env = model::environment_potential(k, model::o_hat_L);
  for (double ratio : {1.5, 0.3, -1.036}) {
    const double w = ratio * k.orbit_rate;
    for (int sigma : {+1, -1}) {
      model::Branch b;
      b.sign[model::aero_term] = sigma;
      const auto engine = sorted_eigenvalues(damped_linearization(k, w, env, b, model::o_hat_L, k_d));
      const auto hand = sorted_eigenvalues(hand_linearization_i_a(k, w, sigma, k_d));
      for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(std::abs(engine[i] - hand[i]), 0.0, 1e-9 * k.orbit_rate) << ratio << " " << sigma;
      }
    }
  }
}

TEST(NumericStability, KinkBranchesAreAllEvaluated) {
  const auto k = config::default_case().coefficients;
  const auto u = model::effective_potential_terms(k, model::o_hat_L, 0.0);
  EXPECT_EQ(kink_branches(u, model::o_hat_L).size(), 2u);                       // I.A: n.v = 0
  EXPECT_EQ(kink_branches(u, Eigen::Vector3d(1, 0, 0)).size(), 4u);             // II.B: n.v = n.s = 0
  EXPECT_EQ(kink_branches(u, model::normal_from_angles(1.0, 0.0)).size(), 1u);  // III.A: no kink
}

TEST(NumericStability, OneSidedRuleCatchesTheCentralDifferenceError) {
  // docs/corrections.md §11: for the paper example, averaging the two sides of n.v = 0 would call I.A
  // stable for about -0.24 < omega_no/omega_o < 0.72. The engine evaluates each side and
  // must say unstable there (by both methods), and stable above 0.72.
  const auto k = config::default_case().coefficients;
  const model::Potential env = model::environment_potential(k, model::o_hat_L);
  for (double ratio : {-0.2, 0.0, 0.3, 0.7}) {
    const double w = ratio * k.orbit_rate;
    const auto u = model::effective_potential_terms(k, model::o_hat_L, w);
    EXPECT_EQ(hessian_stability(u, model::o_hat_L, k.torque_scale()).verdict, Verdict::unstable) << ratio;
    EXPECT_EQ(eigen_stability(k, w, env, model::o_hat_L, 3e-3).verdict, Verdict::unstable) << ratio;
    // A single smooth branch with the wrong side would pass: sigma = -1 alone is stable.
    model::Branch lucky;
    lucky.sign[model::aero_term] = -1;
    const Eigen::Vector4cd ev =
        Eigen::EigenSolver<Eigen::Matrix4d>(damped_linearization(k, w, env, lucky, model::o_hat_L, 3e-3), false)
            .eigenvalues();
    EXPECT_LT(ev.real().maxCoeff(), 0.0) << ratio;
  }
  const double w = 0.75 * k.orbit_rate;
  EXPECT_EQ(hessian_stability(model::effective_potential_terms(k, model::o_hat_L, w), model::o_hat_L, k.torque_scale())
                .verdict,
            Verdict::stable);
  EXPECT_EQ(eigen_stability(k, w, env, model::o_hat_L, 3e-3).verdict, Verdict::stable);
}

TEST(NumericStability, HessianMinEigenvalueEqualsTheBindingMarginAtIA) {
  const auto k = config::default_case().coefficients;
  for (double ratio : {1.5, -1.036}) {
    const double w = ratio * k.orbit_rate;
    const auto h =
        hessian_stability(model::effective_potential_terms(k, model::o_hat_L, w), model::o_hat_L, k.torque_scale());
    const auto m = equilibria::closed_form_margins(k, equilibria::EquilibriumType::i_a, +1, w);
    EXPECT_NEAR(h.min_eigenvalue, std::min(m.conditions[0].value, m.conditions[1].value), 1e-12 * k.torque_scale());
  }
}

}  // namespace
}  // namespace sailcone::numeric
