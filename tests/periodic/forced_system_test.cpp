// The reduced forced system of the periodic engine against the full rigid-body simulator
// (sim/attitude_dynamics, quaternion and body rates): the same physics, written twice. At
// random states, controls and imperfections the reduced rates must equal the time derivative
// of the simulator's reduced quantities (n_L, ^L omega_B, omega_n), taken by central
// differences of its flow.
#include "sailcone/periodic/forced_system.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sailcone/config/case_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/model/orbit_motion.hpp"
#include "sailcone/model/torques.hpp"
#include "sailcone/sim/attitude_dynamics.hpp"

namespace sailcone::periodic {
namespace {

constexpr double pi = constants::pi;

sim::Plant random_plant(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.controls.spin_gain = u(rng) < 0.5 ? 0.0 : 0.02 * u(rng);
  p.controls.spin_setpoint = (4.0 * u(rng) - 2.0) * k.orbit_rate;
  p.controls.damping_gain = 1e-2 * u(rng);
  p.controls.potential_gain = u(rng) < 0.3 ? 0.0 : 3e-4 * u(rng);
  p.controls.target_L = model::normal_from_angles(pi * u(rng), 2.0 * pi * u(rng));
  p.imperfections.spin_setpoint_error = u(rng) - 0.5;
  p.imperfections.misalign_rotation = (u(rng) - 0.5) * 0.5;
  p.imperfections.sun_offset = pi * u(rng);
  return p;
}

TEST(ForcedSystem, RatesAreTheFullSimulatorsFlowReduced) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const sim::Plant p = random_plant(rng);
    const double w_o = p.coefficients.orbit_rate;
    const ForcedSystem sys(p);
    sim::AttitudeDynamics full(p);
    const double beta = pi * u(rng), phi = 2.0 * pi * u(rng);
    const Eigen::Vector3d w_bl = w_o * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    const double omega_n = (4.0 * u(rng) - 2.0) * w_o;
    const sim::State x = sim::initial_state(p, beta, phi, w_bl, omega_n);
    // The simulator's reduced quantities at t = -h and +h along its own flow (two RK4 steps).
    auto step = [&](sim::State s, double t0, double dt) {
      sim::State k1, k2, k3, k4, tmp;
      full(s, k1, t0);
      for (int i = 0; i < 7; ++i) tmp[i] = s[i] + 0.5 * dt * k1[i];
      full(tmp, k2, t0 + 0.5 * dt);
      for (int i = 0; i < 7; ++i) tmp[i] = s[i] + 0.5 * dt * k2[i];
      full(tmp, k3, t0 + 0.5 * dt);
      for (int i = 0; i < 7; ++i) tmp[i] = s[i] + dt * k3[i];
      full(tmp, k4, t0 + dt);
      for (int i = 0; i < 7; ++i) s[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      return s;
    };
    const double h = 0.05;  // [s]: tiny against the orbit (5900 s) and the motion (~1000 s)
    const sim::Snapshot a = full.snapshot(step(x, 0.0, -h), -h);
    const sim::Snapshot b = full.snapshot(step(x, 0.0, h), h);
    const sim::Snapshot now = full.snapshot(x, 0.0);
    const ReducedState z{now.n_L, now.omega_BL_L, now.omega_n};
    const Vector7 rate = sys.rate(0.0, sys.to_vector(z)) * w_o;  // per second
    const Eigen::Vector3d n_dot = (b.n_L - a.n_L) / (2.0 * h);
    const Eigen::Vector3d w_dot = (b.omega_BL_L - a.omega_BL_L) / (2.0 * h);
    const double spin_dot = (b.omega_n - a.omega_n) / (2.0 * h);
    EXPECT_LT((rate.head<3>() - n_dot).norm(), 1e-7 * w_o)
        << trial;  // ~2e-8 of the rate: truncation of the differences
    // Compare the transverse part: the state keeps omega_BL transverse, and d/dt of the
    // simulator's projected rate has a component along n that the projection supplies.
    const Eigen::Vector3d n = now.n_L;
    const Eigen::Vector3d r_w = rate.segment<3>(3) * w_o;
    const Eigen::Vector3d r_t = r_w - n.dot(r_w) * n, s_t = w_dot - n.dot(w_dot) * n;
    EXPECT_LT((r_t - s_t).norm(), 1e-7 * w_o * w_o + 1e-6 * s_t.norm()) << trial;
    EXPECT_NEAR(rate(6) * w_o, spin_dot, 1e-8 * w_o * w_o) << trial;
  }
}

// The variational equations use the exact Jacobian of the rates. Reference: central
// differences of the rates themselves (h = 1e-6 on O(1) components: truncation ~1e-12,
// rounding ~1e-10), at random states of random plants on the circle and on an eccentric,
// shadowed orbit (the frame's varying rate and the eclipse switch), away from the kinks.
TEST(ForcedSystem, TheRateJacobianIsTheRatesDerivative) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    sim::Plant p = random_plant(rng);
    if (trial % 3 == 1) {
      p.orbit.eccentricity = 0.05 * u(rng);
      p.orbit.argument_of_perigee = 2.0 * pi * u(rng);
      p.orbit.semi_major_axis = 7078.137e3;
      p.orbit.body_radius = 6378.137e3;
      p.orbit.shadow = true;
    }
    const ForcedSystem sys(p);
    Vector7 x;
    x << model::normal_from_angles(pi * u(rng), 2.0 * pi * u(rng)) * (0.9 + 0.2 * u(rng)),
        Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5), 4.0 * u(rng) - 2.0;
    const double orbit_angle = 2.0 * pi * u(rng);
    // A kink (|n.a| for a = v, s, n_o) within the difference step: the derivative jumps there.
    const Eigen::Vector3d n = x.head<3>();
    const double near_kink = std::min({std::abs(n.dot(model::orbit_point(p.orbit, orbit_angle, 1.0).v_hat_L)),
                                       std::abs(n.dot(sys.sun_L(orbit_angle))), std::abs(n.dot(p.controls.target_L))});
    if (near_kink < 1e-3) continue;
    Matrix7 j;
    const Vector7 f = sys.rate(orbit_angle, x, j);
    EXPECT_EQ(f, sys.rate(orbit_angle, x)) << trial;  // the same rate either way, to the bit
    // The directional form (what the variational equations integrate) is J v.
    const Tangents v = Tangents::Random();
    Tangents jv;
    EXPECT_EQ(f, sys.rate(orbit_angle, x, v, jv)) << trial;
    EXPECT_LT((jv - j * v).norm(), 1e-12 * (1.0 + (j * v).norm())) << trial;
    constexpr double h = 1e-6;
    for (int c = 0; c < 7; ++c) {
      Vector7 e = Vector7::Zero();
      e(c) = h;
      const Vector7 fd = (sys.rate(orbit_angle, x + e) - sys.rate(orbit_angle, x - e)) / (2.0 * h);
      EXPECT_LT((j.col(c) - fd).norm(), 1e-7 * (1.0 + fd.norm())) << "trial " << trial << " column " << c;
    }
    ++compared;
  }
  EXPECT_GT(compared, 250);
}

TEST(ForcedSystem, TheSunTurnsOncePerOrbitInL) {
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.imperfections.sun_offset = 40.0 * pi / 180.0;
  const ForcedSystem sys(p);
  EXPECT_FALSE(sys.autonomous());
  EXPECT_NEAR((sys.sun_L(0.0) - sys.sun_L(2.0 * pi)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(sys.sun_L(0.3).z(), std::cos(p.imperfections.sun_offset), 1e-15);  // 40 deg from o throughout
  EXPECT_NEAR(sys.period(), 2.0 * pi / k.orbit_rate, 1e-9);
  p.imperfections.sun_offset = 0.0;
  EXPECT_TRUE(ForcedSystem(p).autonomous());
}

TEST(ForcedSystem, ATiltOrAnAsymmetricBodyIsRefusedNamingTheKey) {
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.imperfections.misalign_tilt = 0.1;
  try {
    (void)ForcedSystem(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("simulation.imperfections.misalign_tilt_deg: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("quasi-periodic"), std::string::npos);
  }
  p.imperfections.misalign_tilt = 0.0;
  p.inertia_C(0, 0) *= 1.01;
  try {
    (void)ForcedSystem(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("simulation.inertia_tensor: ", 0), 0u) << e.what();
  }
}

TEST(ForcedSystem, ItsTimeBreaksAreTheOrbitsShadowEnds) {
  // The shooting cuts at these (model/time_breaks tests the angles themselves).
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.orbit.shadow = true;
  p.orbit.semi_major_axis = 7078e3;
  p.orbit.body_radius = 6378e3;
  p.imperfections.sun_offset = 80.0 * pi / 180.0;
  const ForcedSystem sys(p);
  const model::TimeBreaks breaks(p.orbit, model::sun_A(p.orbit, p.imperfections.sun_offset), k.orbit_rate);
  ASSERT_EQ(sys.light_switches().size(), 2u);
  EXPECT_EQ(sys.light_switches(), breaks.light_switches());
  EXPECT_EQ(sys.time_breaks(), breaks.breaks());
  for (const double u : {0.0, 1.0, pi, 4.0}) EXPECT_EQ(sys.shadowed(u), breaks.shadowed(u)) << u;
}

TEST(ForcedSystem, HeldLightIsTheGeometrysOnItsSideAndKinkSidesAreTheSigns) {
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.orbit.shadow = true;
  p.orbit.semi_major_axis = 7078e3;
  p.orbit.body_radius = 6378e3;
  p.imperfections.sun_offset = 80.0 * pi / 180.0;
  p.controls.potential_gain = 1e-4;
  p.controls.target_L = model::normal_from_angles(0.524, pi);
  const ForcedSystem sys(p);
  const double w_o = k.orbit_rate;
  ReducedState z{model::normal_from_angles(1.1, 0.7), Eigen::Vector3d(0.1, -0.2, 0.05) * w_o, 1.3 * w_o};
  z.omega_BL_L -= z.n_L.dot(z.omega_BL_L) * z.n_L;
  const Vector7 x = sys.to_vector(z);
  for (const double u : {0.3, pi, 4.0}) {
    const ForcedSystem::Light side = sys.shadowed(u) ? ForcedSystem::Light::shadowed : ForcedSystem::Light::lit;
    EXPECT_EQ(sys.rate(u, x, side), sys.rate(u, x)) << u;
  }
  // In the shadow the solar torque is off: holding the light on changes the rate there.
  EXPECT_NE(sys.rate(pi, x, ForcedSystem::Light::lit), sys.rate(pi, x));
  const Eigen::Vector3d n = z.n_L;
  for (const double u : {0.3, 2.0}) {
    const unsigned want =
        (n.y() > 0.0 ? 1u : 0u) | (n.dot(sys.sun_L(u)) > 0.0 ? 2u : 0u) | (n.dot(p.controls.target_L) > 0.0 ? 4u : 0u);
    EXPECT_EQ(sys.kink_sides(u, x), want) << u;
    Vector7 mirrored = x;
    mirrored.head<3>() = -n;
    EXPECT_EQ(sys.kink_sides(u, mirrored), 7u - want) << u;
  }
}

}  // namespace
}  // namespace sailcone::periodic
