// Closed-form margins with the control potential (Sec. V.C, docs/corrections.md §9-10) against the
// numerical engine's Hessian and eigenvalue verdicts with the control torque (Eq. 70).
#include "sailcone/control/controlled_margins.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sailcone/config/case_config.hpp"
#include "sailcone/control/min_gain.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/equilibria/stability.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/torques.hpp"
#include "sailcone/numeric/stability.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone::control {
namespace {

using equilibria::EquilibriumType;
using equilibria::Verdict;

const auto sun = model::SunDirection::orbit_normal;

equilibria::Verdict hessian_verdict(const model::Coefficients& k, const equilibria::Equilibrium& e, double g) {
  auto u = model::effective_potential_terms(k, model::o_hat_L, e.omega_n);
  const auto c = control_term(e.n_L, g);
  u.add(c.kind, c.axis_L, c.gain);
  return numeric::hessian_stability(u, e.n_L, k.torque_scale()).verdict;
}

equilibria::Verdict eigen_verdict(const model::Coefficients& k, const equilibria::Equilibrium& e, double g) {
  auto src = model::environment_potential(k, model::o_hat_L);
  const auto c = control_term(e.n_L, g);
  src.add(c.kind, c.axis_L, c.gain);
  return numeric::eigen_stability(k, e.omega_n, src, e.n_L, 3e-3).verdict;
}

Target paper_orbit_raising() {
  TargetSpec spec;
  spec.type = EquilibriumType::iii_a_2;
  spec.beta = 0.524;  // Sec. V.B / Fig. 7
  return resolve_target(config::default_case().coefficients, sun, spec);
}

TEST(ControlledMargins, GainConventionIsTheTorqueGain) {
  // docs/corrections.md §9: the torque of Psi_c = k_p (1 - sgn(x) x^2) is 2 k_p (n x n_o)|n.n_o|.
  const Eigen::Vector3d n_o = model::normal_from_angles(0.524, 3.14159);
  const Eigen::Vector3d n = model::normal_from_angles(0.7, 2.9);
  const double k_p = 2e-5;  // Fig. 9's "potential gain"
  model::Potential psi;
  psi.add(model::TermKind::signed_quadratic, n_o, 2.0 * k_p);  // 1/2 k (1 - ...) with k = 2 k_p
  EXPECT_NEAR(psi.value(n) - 0.5 * 2.0 * k_p * (1.0 - n.dot(n_o) * std::abs(n.dot(n_o))), 0.0, 1e-20);
  const Eigen::Vector3d expected = kn_from_kp(k_p) * n.cross(n_o) * std::abs(n.dot(n_o));  // Eq. (70)
  EXPECT_NEAR((control_torque_L(n, n_o, kn_from_kp(k_p)) - expected).norm(), 0.0, 1e-20);
  EXPECT_NEAR((psi.torque(n) - expected).norm(), 0.0, 1e-20);
  EXPECT_EQ(kp_from_kn(1e-4), 5e-5);
}

TEST(ControlledMargins, PaperOrbitRaisingKminMatchesHessianAndEigenSignChange) {
  // Sec. V.C / Fig. 7: III.A.2+ at beta = 0.524 (unstable without control). The closed-form
  // k_min equals the gain at which the Hessian and the eigenvalues change sign (rel 1e-6);
  // 20 % below fails, 20 % above holds; the paper's Fig. 7 gain k_n = 1e-4 stabilizes it.
  const auto k = config::default_case().coefficients;
  const Target t = paper_orbit_raising();
  ASSERT_TRUE(t.closed.has_value());
  const auto cf = closed_form_min_gain(k, *t.closed);
  EXPECT_EQ(cf.binding, "63a");
  // Independent value: -63a sin^2(0.524), 63a = -tau_am - tau_sm + omega_o^2 I_T.
  const double m63a = -k.tau_am - k.tau_sm + k.orbit_rate * k.orbit_rate * k.inertia_transverse;
  EXPECT_NEAR(cf.k_min, -m63a * std::pow(std::sin(0.524), 2), 1e-15);
  const double kh = numerical_min_gain_hessian(k, sun, t.n_L, t.omega_n);
  const double ke = numerical_min_gain_eigen(k, sun, t.n_L, t.omega_n, 3e-3);
  EXPECT_NEAR(kh, cf.k_min, 1e-6 * cf.k_min);
  EXPECT_NEAR(ke, cf.k_min, 1e-6 * cf.k_min);
  for (const auto& [factor, want] : {std::pair{0.8, Verdict::unstable}, std::pair{1.2, Verdict::stable}}) {
    const double g = factor * cf.k_min;
    EXPECT_EQ(controlled_margins(k, *t.closed, g).verdict, want) << factor;
    EXPECT_EQ(hessian_verdict(k, *t.closed, g), want) << factor;
    EXPECT_EQ(eigen_verdict(k, *t.closed, g), want) << factor;
  }
  EXPECT_EQ(controlled_margins(k, *t.closed, 1e-4).verdict, Verdict::stable);  // Fig. 7
  EXPECT_EQ(eigen_verdict(k, *t.closed, 1e-4), Verdict::stable);
}

TEST(ControlledMargins, FirstTypeIIIConditionShiftsByGainOverSinSquared) {
  // docs/corrections.md §10: "add k to every condition" would make 63a = m + k; the truth is m + k/sin^2 b.
  const auto k = config::default_case().coefficients;
  const Target t = paper_orbit_raising();
  const auto base = equilibria::closed_form_margins(k, t.closed->type, t.closed->cos_beta_sign, t.omega_n);
  const double g = 1e-5;
  const auto m = controlled_margins(k, *t.closed, g);
  EXPECT_NEAR(m.conditions[0].value, base.conditions[0].value + g / std::pow(std::sin(0.524), 2), 1e-18);
  EXPECT_NEAR(m.conditions[1].value, base.conditions[1].value + g, 1e-18);
  // At g = 1e-5 the naive rule says unstable (m63a + g < 0) while the engine says stable.
  EXPECT_LT(base.conditions[0].value + g, 0.0);
  EXPECT_EQ(hessian_verdict(k, *t.closed, g), Verdict::stable);
  EXPECT_EQ(m.verdict, Verdict::stable);
}

TEST(ControlledMargins, AgreeWithNumericalVerdictsOn600RandomCases) {
  std::mt19937_64 rng(71);
  std::uniform_real_distribution<double> u(0.0, 1.0), uw(-1.0, 1.0);
  std::size_t compared = 0;
  for (int i = 0; i < 600; ++i) {
    const auto k = numeric::random_coefficients(rng);
    const auto r = equilibria::type_iii_existence_range(k);
    const double w = uw(rng) * 1.2 * std::max({std::abs(r.max_spin), std::abs(r.min_spin), 1e-3 * k.orbit_rate});
    const auto set = equilibria::closed_form_equilibria(k, w);
    const auto& e = set[static_cast<std::size_t>(u(rng) * static_cast<double>(set.size())) % set.size()];
    if (equilibria::is_type_iii(e.type) && std::sin(e.beta) < 0.05) continue;
    const double kmin = closed_form_min_gain(k, e).k_min;
    // Gains around k_min (or around the torque scale when already stable).
    const double g = (kmin > 0 ? kmin : k.torque_scale()) * std::pow(10.0, -1.0 + 2.0 * u(rng));
    const auto cm = controlled_margins(k, e, g);
    if (cm.verdict == Verdict::marginal) continue;
    EXPECT_EQ(hessian_verdict(k, e, g), cm.verdict) << "case " << i << " " << equilibria::type_id(e.type);
    EXPECT_EQ(eigen_verdict(k, e, g), cm.verdict) << "case " << i << " " << equilibria::type_id(e.type);
    ++compared;
  }
  EXPECT_GT(compared, 500u);
}

}  // namespace
}  // namespace sailcone::control
