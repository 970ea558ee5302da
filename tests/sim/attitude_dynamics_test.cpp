// The full rigid-body right-hand side: the torques it applies are the model's (Eqs. 17, 19,
// 21/23, 65, 66, 70), an equilibrium in L stays put, and the initial state has the asked spin.
#include "sailcone/sim/attitude_dynamics.hpp"

#include <cmath>

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sailcone/config/case_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/model/torques.hpp"
#include "sailcone/periodic/forced_system.hpp"

namespace sailcone::sim {
namespace {

Plant paper_plant() {
  const auto k = config::default_case().coefficients;
  return {k, axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
}

TEST(AttitudeDynamics, TorquesAreTheModelsOnes) {
  Plant p = paper_plant();
  p.controls.damping_gain = 3e-3;
  p.controls.potential_gain = 1e-4;
  p.controls.target_L = model::normal_from_angles(0.524, constants::pi);
  p.controls.spin_gain = 0.02;
  p.controls.spin_setpoint = -1.0 * p.coefficients.orbit_rate;
  const auto& k = p.coefficients;
  const AttitudeDynamics dyn(p);
  const State x = initial_state(p, 1.1, 0.4, Eigen::Vector3d(0.2, -0.1, 0.3) * k.orbit_rate, -1.2 * k.orbit_rate);
  const Snapshot s = dyn.snapshot(x, 0.0);
  EXPECT_NEAR((s.n_L - model::normal_from_angles(1.1, 0.4)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(s.omega_n, -1.2 * k.orbit_rate, 1e-15);
  EXPECT_NEAR(s.omega_BL_L.dot(s.n_L), 0.0, 1e-18);
  EXPECT_NEAR((s.tau_aero_L - model::aero_torque_L(k, s.n_L)).norm(), 0.0, 1e-20);
  EXPECT_NEAR((s.tau_solar_L - model::solar_torque_L(k, s.n_L, model::o_hat_L)).norm(), 0.0, 1e-20);
  // Eq. (21) with the tensor equals Eq. (23) for the axisymmetric craft.
  EXPECT_NEAR((s.tau_gravity_L - model::gravity_torque_L(k, s.n_L)).norm(), 0.0, 1e-18);
  EXPECT_NEAR((s.tau_damping_L + 3e-3 * s.omega_BL_L).norm(), 0.0, 1e-20);
  EXPECT_NEAR((s.tau_potential_L - control::control_torque_L(s.n_L, p.controls.target_L, 1e-4)).norm(), 0.0, 1e-20);
  EXPECT_NEAR((s.tau_spin_L - 0.02 * (-1.0 + 1.2) * k.orbit_rate * s.n_L).norm(), 0.0, 1e-18);
}

TEST(AttitudeDynamics, MisalignmentRotatesTheControlTorqueInTheBody) {
  Plant p = paper_plant();
  p.controls.damping_gain = 3e-3;
  const State x = initial_state(p, 1.0, 0.0, Eigen::Vector3d(0.5, 0.2, 0.0) * p.coefficients.orbit_rate, 0.0);
  const Snapshot ideal = AttitudeDynamics(p).snapshot(x, 0.0);
  p.imperfections.misalign_rotation = 6.0 * constants::pi / 180.0;  // Fig. 10
  p.imperfections.misalign_tilt = 6.0 * constants::pi / 180.0;
  const Snapshot bent = AttitudeDynamics(p).snapshot(x, 0.0);
  EXPECT_NEAR(bent.tau_damping_L.norm(), ideal.tau_damping_L.norm(), 1e-18);
  const double angle = std::acos(bent.tau_damping_L.normalized().dot(ideal.tau_damping_L.normalized()));
  EXPECT_GT(angle, 0.05);                                                                   // turned by several degrees
  EXPECT_GT(std::abs(bent.tau_damping_L.dot(bent.n_L)), 1e-3 * bent.tau_damping_L.norm());  // tilted off n
}

TEST(AttitudeDynamics, EquilibriumInLStaysAtRest) {
  // III.A.1- at -1.036 (Fig. 6's end): ^L omega_B = 0 and n fixed in L, so d(omega)/dt is
  // the rotation of omega with L, and the body rates seen in L do not change.
  const Plant p = paper_plant();
  const auto& k = p.coefficients;
  AttitudeDynamics dyn(p);
  const State x = initial_state(p, 2.0604401121835068, 0.0, Eigen::Vector3d::Zero(), -1.036 * k.orbit_rate);
  State dx{};
  dyn(x, dx, 0.0);
  // ^A omega_C = omega_o o + omega_s n is constant in L, so in C its rate equals
  // -(^C omega_L) x w = -(omega_s n) x w ... simplest: the torque balances the gyroscopic term.
  const Eigen::Vector3d w(x[4], x[5], x[6]);
  const Eigen::Vector3d w_dot(dx[4], dx[5], dx[6]);
  // In L the body's angular velocity is fixed; in C it rotates at -omega_s about n.
  const double omega_s = -1.036 * k.orbit_rate - k.orbit_rate * std::cos(2.0604401121835068);
  const Eigen::Vector3d expected = -Eigen::Vector3d(0, 0, omega_s).cross(w);
  EXPECT_NEAR((w_dot - expected).norm(), 0.0, 1e-12 * k.orbit_rate * k.orbit_rate);
}

TEST(AttitudeDynamics, InTheEarthsShadowTheSolarTorqueIsOff) {
  // Eq. (19) switched off behind the Earth (model/orbit_motion's cylinder), and only it: the sun
  // in the orbit plane along x_A (90 deg from the normal), so the sail is in shadow at half an
  // orbit (r = -x_A) and lit at the start. The periodic engine's right-hand side agrees: in
  // shadow it is the same system with tau_sm = 0.
  Plant p = paper_plant();
  p.imperfections.sun_offset = constants::pi / 2;
  p.orbit.shadow = true;
  p.orbit.semi_major_axis = constants::earth_radius + 700e3;
  p.orbit.body_radius = constants::earth_radius;
  const double w_o = p.coefficients.orbit_rate, half = constants::pi / w_o;
  const State x = initial_state(p, 0.5, 1.0, Eigen::Vector3d::Zero(), -w_o);
  const AttitudeDynamics dyn(p);
  const Snapshot lit = dyn.snapshot(x, 0.0), dark = dyn.snapshot(x, half);
  EXPECT_FALSE(lit.in_shadow);
  EXPECT_GT(lit.tau_solar_L.norm(), 0.1 * p.coefficients.tau_sm);
  EXPECT_TRUE(dark.in_shadow);
  EXPECT_EQ(dark.tau_solar_L.norm(), 0.0);
  EXPECT_GT(dark.tau_aero_L.norm(), 0.0);  // drag and gravity gradient stay on
  Plant no_sun = p;
  no_sun.coefficients.tau_sm = 0.0;
  const periodic::ForcedSystem with(p), without(no_sun);
  const periodic::ReducedState z{model::normal_from_angles(0.5, 1.0), Eigen::Vector3d(1e-4, -2e-4, 0.0), -w_o};
  const Eigen::Vector3d n = z.n_L;
  const periodic::ReducedState zt{n, z.omega_BL_L - n.dot(z.omega_BL_L) * n, z.omega_n};
  EXPECT_EQ(with.rate(constants::pi, with.to_vector(zt)), without.rate(constants::pi, without.to_vector(zt)));
  EXPECT_NE(with.rate(0.0, with.to_vector(zt)), without.rate(0.0, without.to_vector(zt)));
}

TEST(AttitudeDynamics, OnlyARigidBodysInertiaIsAccepted) {
  const auto refusal = [](const Eigen::Matrix3d& m) {
    try {
      check_inertia(m, "simulation.inertia_tensor");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal(axisymmetric_inertia(11.3, 5.67)), "accepted");
  Eigen::Matrix3d skew = axisymmetric_inertia(11.3, 5.67);
  skew(0, 1) = 0.5;
  EXPECT_EQ(refusal(skew), "simulation.inertia_tensor: must be symmetric");
  EXPECT_EQ(refusal(Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal())
                .rfind("simulation.inertia_tensor: must be positive definite", 0),
            0u);
  // I_n = 3 > I_T + I_T = 2: no body has it (a thin plate reaches I_n = 2 I_T).
  EXPECT_EQ(refusal(axisymmetric_inertia(3.0, 1.0)),
            "simulation.inertia_tensor: breaks the triangle inequality of a rigid body");
  EXPECT_EQ(refusal(axisymmetric_inertia(2.0, 1.0)), "accepted");
}

}  // namespace
}  // namespace sailcone::sim
