// The reduced rigid-body dynamics (Eqs. 1-10 in L): equilibria are rest points, V = V_1 + V_2
// is conserved without damping (Eq. 53) and decays as -k_d |omega_BL|^2 with it (Eq. 67).
#include "sailcone/model/reduced_dynamics.hpp"

#include <random>

#include <gtest/gtest.h>

#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/torques.hpp"
#include "support/paper_reference.hpp"

namespace sailcone::model {
namespace {

TEST(ReducedDynamics, ClosedFormEquilibriaAreRestPoints) {
  const Coefficients k = test::paper_coefficients();
  for (double ratio : {-2.0, -1.036, -0.1, 0.0, 0.5, 1.5}) {
    const double w = ratio * k.orbit_rate;
    for (const auto& e : equilibria::closed_form_equilibria(k, w)) {
      const auto r = reduced_dynamics(k, w, e.n_L, Eigen::Vector3d::Zero(), environment_torque_L(k, e.n_L, o_hat_L));
      EXPECT_NEAR(r.n_dot_L.norm(), 0.0, 1e-20);
      EXPECT_LE(r.omega_BL_dot_L.norm(), 1e-12 * k.orbit_rate * k.orbit_rate);
    }
  }
}

TEST(ReducedDynamics, EnergyRateIsZeroWithoutDampingAndMinusKdOmegaSquaredWithIt) {
  // dV/dt = I_T omega . d(omega)/dt + grad U . dn/dt with V_1 = 1/2 I_T |omega_BL|^2 and
  // U the effective potential (V_2), at random states: Eq. (53), and Eq. (67) with damping.
  const Coefficients k = test::paper_coefficients();
  std::mt19937_64 rng(41);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    Eigen::Vector3d w = k.orbit_rate * Eigen::Vector3d(g(rng), g(rng), g(rng));
    w -= n.dot(w) * n;
    const double omega_n = g(rng) * k.orbit_rate;
    const Potential u = effective_potential_terms(k, o_hat_L, omega_n);
    for (double k_d : {0.0, 3e-3}) {
      const Eigen::Vector3d tau = environment_potential(k, o_hat_L).torque(n) - k_d * w;
      const auto r = reduced_dynamics(k, omega_n, n, w, tau);
      EXPECT_NEAR(r.n_dot_L.dot(n), 0.0, 1e-18);
      EXPECT_NEAR(r.omega_BL_dot_L.dot(n) + w.dot(r.n_dot_L), 0.0, 1e-15);  // omega_BL stays transverse
      const double v_dot = k.inertia_transverse * w.dot(r.omega_BL_dot_L) + u.gradient(n).dot(r.n_dot_L);
      EXPECT_NEAR(v_dot, -k_d * w.squaredNorm(), 1e-12 * k.torque_scale() * k.orbit_rate);
    }
  }
}

}  // namespace
}  // namespace sailcone::model
