// Root finding on the sphere: the lattice, the paper example, extra torques, and the seed
// calibration for potentials without the paper's symmetry.
#include "sailcone/numeric/sphere_roots.hpp"

#include <random>

#include <gtest/gtest.h>

#include "support/sanitizer_scale.hpp"

#include "sailcone/config/case_config.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/torques.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone::numeric {
namespace {

bool contains(const std::vector<SphereRoot>& roots, const Eigen::Vector3d& n, double chord = 1e-6) {
  return std::any_of(roots.begin(), roots.end(), [&](const SphereRoot& r) { return (r.n_L - n).norm() < chord; });
}

TEST(SphereRoots, FibonacciLatticeIsUnitAndSpread) {
  const auto pts = fibonacci_sphere(500);
  ASSERT_EQ(pts.size(), 500u);
  double zsum = 0.0;
  for (const auto& p : pts) {
    EXPECT_NEAR(p.norm(), 1.0, 1e-15);
    zsum += p.z();
  }
  EXPECT_NEAR(zsum / 500.0, 0.0, 1e-12);
  const auto [e1, e2] = tangent_basis(Eigen::Vector3d(0.3, -0.4, 0.866).normalized());
  EXPECT_NEAR(e1.norm(), 1.0, 1e-15);
  EXPECT_NEAR(e1.dot(e2), 0.0, 1e-15);
}

TEST(SphereRoots, PaperExampleAtMinus1036FindsTheSixClosedFormEquilibria) {
  // Sec. V.B: at -1.036 there are I.A, I.B, III.A.1-, III.A.2+ and the two III.B+.
  const auto k = config::default_case().coefficients;
  const double w = -1.036 * k.orbit_rate;
  const auto u = model::effective_potential_terms(k, model::o_hat_L, w);
  const auto roots = find_equilibria(u, {}, k.torque_scale());
  const auto closed = equilibria::closed_form_equilibria(k, w);
  ASSERT_EQ(roots.size(), closed.size());
  for (const auto& e : closed) EXPECT_TRUE(contains(roots, e.n_L)) << equilibria::type_id(e.type);
  for (const auto& r : roots) EXPECT_LE(r.residual, 1e-12 * k.torque_scale());
}

TEST(SphereRoots, ExtraTorqueFunctionEqualsTheSameTermAsAPotential) {
  // The engine takes any torque that depends on n; a potential torque given as a function
  // must give the roots of the potential with that term added.
  const auto k = config::default_case().coefficients;
  const double w = -1.036 * k.orbit_rate;
  const Eigen::Vector3d n_o =
      model::normal_from_angles(0.524, equilibria::type_clock_angle(equilibria::EquilibriumType::iii_a_2));
  const model::PotentialTerm control{model::TermKind::signed_quadratic, n_o, 2e-4};
  auto u = model::effective_potential_terms(k, model::o_hat_L, w);
  const auto with_function = find_equilibria(
      u, [&](const Eigen::Vector3d& n) { return model::term_torque(control, n); }, k.torque_scale());
  u.add(control.kind, control.axis_L, control.gain);
  const auto with_term = find_equilibria(u, {}, k.torque_scale());
  ASSERT_EQ(with_function.size(), with_term.size());
  for (const auto& r : with_term) EXPECT_TRUE(contains(with_function, r.n_L, 1e-6));
  EXPECT_TRUE(contains(with_term, n_o));  // tau_c2 vanishes at the target (Sec. V.C)
}

TEST(SphereRoots, DefaultSeedsFindEveryRootOfGenericPotentials) {
  // Calibration check (the full run is in sphere_roots.hpp): random sun direction and a
  // control-like signed term about a random axis break the paper's symmetry, so the seeds
  // must do the work. Reference: a 6000-point lattice.
  std::mt19937_64 rng(51);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> uw(-1.0, 1.0);
  std::size_t total = 0, missed = 0;
  for (int i = 0; i < test::statistical_cases(80); ++i) {
    const auto k = random_coefficients(rng);
    const Eigen::Vector3d s = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d a = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    auto u = model::effective_potential_terms(k, s, uw(rng) * 2.0 * k.orbit_rate);
    u.add(model::TermKind::signed_quadratic, a, k.torque_scale() * std::abs(g(rng)));
    RootOptions dense;
    dense.seeds = 6000;
    const auto ref = find_equilibria(u, {}, k.torque_scale(), dense);
    const auto got = find_equilibria(u, {}, k.torque_scale());
    total += ref.size();
    for (const auto& r : ref) missed += contains(got, r.n_L) ? 0 : 1;
    for (const auto& r : got) EXPECT_TRUE(contains(ref, r.n_L));  // nothing spurious
  }
  EXPECT_GT(total, 200u / test::statistical_scale);
  EXPECT_EQ(missed, 0u);
}

TEST(SphereRoots, DegenerateRootAtABifurcationSpinIsOneRoot) {
  // At omega_no/omega_o = 0.72 (Eq. 31a) III.A.1+ is born out of I.A: the root is
  // degenerate and |G| is flat around it; it must come out as one root, not a cloud.
  const auto k = config::default_case().coefficients;
  const double w = equilibria::branch_end_spin(k, equilibria::EquilibriumType::iii_a_1, +1);
  const auto u = model::effective_potential_terms(k, model::o_hat_L, w);
  const auto roots = find_equilibria(u, {}, k.torque_scale());
  std::size_t near_pole = 0;
  for (const auto& r : roots) near_pole += (r.n_L - model::o_hat_L).norm() < 1e-2 ? 1 : 0;
  EXPECT_EQ(near_pole, 1u);
}

}  // namespace
}  // namespace sailcone::numeric
