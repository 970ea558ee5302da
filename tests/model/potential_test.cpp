// Potential terms: torque = dPsi/dn x n (Eqs. 41-43), analytic gradient and Hessian against
// finite differences on a fixed branch, and the sphere Hessian formula.
#include "sailcone/model/potential.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sailcone/model/torques.hpp"
#include "support/paper_reference.hpp"

namespace sailcone::model {
namespace {

Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

TEST(Potential, GradientAndHessianMatchFiniteDifferencesOnEachBranch) {
  std::mt19937_64 rng(31);
  Potential u;
  u.add(TermKind::signed_quadratic, random_unit(rng), 1.3);
  u.add(TermKind::quadratic, random_unit(rng), -0.7);
  u.add(TermKind::linear, random_unit(rng), 0.4);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d n = random_unit(rng);
    for (int s : {+1, -1}) {
      Branch b;
      b.sign[0] = s;
      const double h = 1e-5;
      for (int j = 0; j < 3; ++j) {
        Eigen::Vector3d dp = n, dm = n;
        dp[j] += h;
        dm[j] -= h;
        EXPECT_NEAR((u.value(dp, b) - u.value(dm, b)) / (2 * h), u.gradient(n, b)[j], 1e-8);
        const Eigen::Vector3d dg = (u.gradient(dp, b) - u.gradient(dm, b)) / (2 * h);
        EXPECT_NEAR((dg - u.hessian(n, b).col(j)).norm(), 0.0, 1e-8);
      }
      // tau = grad Psi x n
      EXPECT_NEAR((u.torque(n, b) - u.gradient(n, b).cross(n)).norm(), 0.0, 1e-14);
    }
  }
}

TEST(Potential, SphereHessianIsSecondDerivativeAlongGreatCircles) {
  std::mt19937_64 rng(32);
  const Potential u = effective_potential_terms(test::paper_coefficients(), o_hat_L, -0.3e-3);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d n = random_unit(rng);
    Eigen::Vector3d d = random_unit(rng);
    d = (d - n.dot(d) * n).normalized();
    Branch b;  // fix the branches at n so the path stays on one smooth piece
    b.sign[0] = n.y() >= 0 ? 1 : -1;
    b.sign[1] = n.z() >= 0 ? 1 : -1;
    const double h = 1e-4;
    auto at = [&](double t) { return u.value(std::cos(t) * n + std::sin(t) * d, b); };
    const double second = (at(h) - 2 * at(0) + at(-h)) / (h * h);
    // Along a geodesic the second derivative is d^T Hess d plus grad . (d^2 n/dt^2) = -n,
    // i.e. d^T (P G P - (n.g) P) d: exactly the sphere Hessian.
    EXPECT_NEAR(second, d.dot(u.sphere_hessian(n, b) * d), 1e-6 * u.terms[0].gain + 1e-12);
  }
}

TEST(Potential, EffectivePotentialTorqueIsTheEquilibriumResidual) {
  // The spin terms of U reproduce minus the precession torque of Eq. (16), written
  // separately in model/torques.
  std::mt19937_64 rng(33);
  const Coefficients k = test::paper_coefficients();
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d n = random_unit(rng);
    const double w = (i - 50) * 0.05 * k.orbit_rate;
    const Eigen::Vector3d expected = equilibrium_residual_L(k, n, w, o_hat_L);
    EXPECT_NEAR((effective_potential_terms(k, o_hat_L, w).torque(n) - expected).norm(), 0.0,
                1e-15 * k.torque_scale() * 100);
  }
}

}  // namespace
}  // namespace sailcone::model
