#include "sailcone/periodic/forced_system.hpp"
#include "sailcone/periodic/rhs_budget.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/reduced_dynamics.hpp"
#include "sailcone/model/torques.hpp"

namespace sailcone::periodic {

ForcedSystem::ForcedSystem(const sim::Plant& plant) : plant_(plant), k_(plant.coefficients) {
  if (plant.imperfections.misalign_tilt != 0.0) {
    throw input_error(fmt::format(
        "simulation.imperfections.misalign_tilt_deg: a tilt of the control torque away from n ({} deg) makes the torque "
        "turn with the spin angle, so the response is quasi-periodic (orbit and spin frequencies), not orbit-periodic; "
        "the periodic engine takes misalign_rotation_deg only (use simulate for a tilt)",
        plant.imperfections.misalign_tilt * 180.0 / constants::pi));
  }
  const Eigen::Matrix3d& i = plant.inertia_C;
  const double scale = i.cwiseAbs().maxCoeff();
  const bool axisymmetric = std::abs(i(0, 0) - i(1, 1)) <= 1e-12 * scale && std::abs(i(0, 1)) <= 1e-12 * scale &&
                            std::abs(i(0, 2)) <= 1e-12 * scale && std::abs(i(1, 2)) <= 1e-12 * scale;
  if (!axisymmetric) {
    throw input_error(
        "simulation.inertia_tensor: the periodic engine needs a body axisymmetric about n (I_xx = I_yy, no products of "
        "inertia); with another tensor the spin angle enters the gravity-gradient torque (use simulate)");
  }
  k_.inertia_transverse = i(0, 0);
  k_.inertia_normal = i(2, 2);
  sun_A_ = model::sun_A(plant.orbit, plant.imperfections.sun_offset);
}

double ForcedSystem::period() const {
  return 2.0 * constants::pi / k_.orbit_rate;
}

bool ForcedSystem::autonomous() const {
  const double d = plant_.imperfections.sun_offset;
  return (d == 0.0 || d == constants::pi) && !plant_.orbit.varying_drag();
}

Eigen::Vector3d ForcedSystem::sun_L(double u) const {
  // The sun is fixed in A (as sim::AttitudeDynamics has it); L turns about o, with r at the
  // argument of latitude theta(u) (u the mean anomaly; theta = u on the paper's circle).
  return model::sun_L(sun_A_, model::orbit_point(plant_.orbit, u, k_.orbit_rate).latitude_argument);
}

Vector7 ForcedSystem::to_vector(const ReducedState& z) const {
  const double w_o = k_.orbit_rate;
  Vector7 x;
  x << z.n_L, z.omega_BL_L / w_o, z.omega_n / w_o;
  return x;
}

ReducedState ForcedSystem::from_vector(const Vector7& x) const {
  const double w_o = k_.orbit_rate;
  ReducedState z;
  z.n_L = x.head<3>().normalized();
  const Eigen::Vector3d w = x.segment<3>(3) * w_o;
  z.omega_BL_L = w - z.n_L.dot(w) * z.n_L;
  z.omega_n = x(6) * w_o;
  return z;
}

Vector7 ForcedSystem::rate(double u, const Vector7& x) const {
  return evaluate(u, x, nullptr);
}

Vector7 ForcedSystem::rate(double u, const Vector7& x, Matrix7& jacobian) const {
  return evaluate(u, x, &jacobian);
}

namespace {
using Block = Eigen::Matrix<double, 3, 7>;  // d(3-vector)/dx
using Row = Eigen::Matrix<double, 1, 7>;    // d(scalar)/dx

Block cross_columns(const Block& a, const Eigen::Vector3d& b) {  // column j: a_j x b
  Block r;
  for (int j = 0; j < 7; ++j) r.col(j) = a.col(j).cross(b);
  return r;
}
}  // namespace

Vector7 ForcedSystem::evaluate(double u, const Vector7& x, Matrix7* jacobian) const {
  detail::count_rhs();
  const double w_o = k_.orbit_rate;
  const sim::Controls& c = plant_.controls;
  const Eigen::Vector3d n = x.head<3>();
  const Eigen::Vector3d w_raw = x.segment<3>(3) * w_o;
  const Eigen::Vector3d w = w_raw - n.dot(w_raw) * n;  // ^L omega_B: the transverse part
  const double omega_n = x(6) * w_o;

  const model::OrbitPoint p = model::orbit_point(plant_.orbit, u, w_o);
  const Eigen::Vector3d s_L = model::sun_L(sun_A_, p.latitude_argument);
  // The environment's terms: the torque is theirs, and so is its Jacobian.
  model::Potential env;
  Eigen::Vector3d t_env;
  if (plant_.orbit.varying_drag()) {
    const model::PotentialTerm aero{model::TermKind::signed_quadratic, p.v_hat_L, k_.tau_am * p.aero_scale};
    const model::PotentialTerm gravity{model::TermKind::quadratic, model::r_hat_L, 3.0 * k_.tau_gm() * p.gravity_scale};
    t_env = model::term_torque(aero, n) + model::term_torque(gravity, n);
    const bool lit = !model::in_shadow(plant_.orbit, p, s_L);
    if (lit) t_env += model::solar_torque_L(k_, n, s_L);
    if (jacobian != nullptr) {
      env.add(aero.kind, aero.axis_L, aero.gain);
      env.add(gravity.kind, gravity.axis_L, gravity.gain);
      if (lit) env.add(model::TermKind::signed_quadratic, s_L, k_.tau_sm);
    }
  } else if (model::in_shadow(plant_.orbit, p, s_L)) {
    t_env = model::aero_torque_L(k_, n) + model::gravity_torque_L(k_, n);
    if (jacobian != nullptr) {
      env.add(model::TermKind::signed_quadratic, model::v_hat_L, k_.tau_am);
      env.add(model::TermKind::quadratic, model::r_hat_L, 3.0 * k_.tau_gm());
    }
  } else {
    t_env = model::environment_torque_L(k_, n, s_L);
    if (jacobian != nullptr) env = model::environment_potential(k_, s_L);
  }
  const double setpoint = c.spin_setpoint * (1.0 + plant_.imperfections.spin_setpoint_error);
  const Eigen::Vector3d t_ctl0 = [&] {
    Eigen::Vector3d t = c.spin_gain * (setpoint - omega_n) * n - c.damping_gain * w;
    if (c.potential_gain > 0.0) t += control::control_torque_L(n, c.target_L, c.potential_gain);
    return t;
  }();
  Eigen::Vector3d t_ctl = t_ctl0;
  const double rho = plant_.imperfections.misalign_rotation;
  if (rho != 0.0) {
    // Rodrigues about n: the body-frame rotation about z = n, seen in L.
    t_ctl = std::cos(rho) * t_ctl + std::sin(rho) * n.cross(t_ctl) + (1.0 - std::cos(rho)) * n.dot(t_ctl) * n;
  }
  const Eigen::Vector3d tau = t_env + t_ctl;
  const double tau_n = tau.dot(n);
  const double frame_rate = plant_.orbit.eccentric() ? p.frame_rate : w_o;
  const double frame_acceleration = plant_.orbit.eccentric() ? p.frame_acceleration : 0.0;
  const model::ReducedRates r = plant_.orbit.eccentric() ? model::reduced_dynamics(k_, omega_n, n, w, tau - tau_n * n,
                                                                                   p.frame_rate, p.frame_acceleration)
                                                         : model::reduced_dynamics(k_, omega_n, n, w, tau - tau_n * n);
  Vector7 dx;
  dx << r.n_dot_L / w_o, r.omega_BL_dot_L / (w_o * w_o), tau_n / (k_.inertia_normal * w_o * w_o);
  if (jacobian == nullptr) return dx;

  // Forward-mode derivatives along the 7 components of x, term by term as above.
  Block d_n = Block::Zero();
  d_n.leftCols<3>().setIdentity();
  Block d_w_raw = Block::Zero();
  d_w_raw.middleCols<3>(3) = w_o * Eigen::Matrix3d::Identity();
  const Block d_w = d_w_raw - n * (w_raw.transpose() * d_n + n.transpose() * d_w_raw) - n.dot(w_raw) * d_n;
  Row d_omega_n = Row::Zero();
  d_omega_n(6) = w_o;
  Block d_ctl0 = c.spin_gain * ((setpoint - omega_n) * d_n - n * d_omega_n) - c.damping_gain * d_w;
  if (c.potential_gain > 0.0) d_ctl0 += control::control_torque_jacobian_L(n, c.target_L, c.potential_gain) * d_n;
  Block d_ctl = d_ctl0;
  if (rho != 0.0) {
    const double cr = std::cos(rho);
    const double sr = std::sin(rho);
    Block n_cross_d = Block::Zero();
    for (int j = 0; j < 7; ++j) n_cross_d.col(j) = n.cross(d_ctl0.col(j));
    d_ctl = cr * d_ctl0 + sr * (cross_columns(d_n, t_ctl0) + n_cross_d) +
            (1.0 - cr) * (n * (t_ctl0.transpose() * d_n + n.transpose() * d_ctl0) + n.dot(t_ctl0) * d_n);
  }
  const Block d_tau = env.torque_jacobian(n) * d_n + d_ctl;
  const Row d_tau_n = tau.transpose() * d_n + n.transpose() * d_tau;
  const Block d_tau_perp = d_tau - n * d_tau_n - tau_n * d_n;
  const model::ReducedRateTangents<7> t = model::reduced_dynamics_tangents<7>(
      k_, omega_n, n, w, frame_rate, frame_acceleration, d_omega_n, d_n, d_w, d_tau_perp);
  jacobian->topRows<3>() = t.n_dot_L / w_o;
  jacobian->middleRows<3>(3) = t.omega_BL_dot_L / (w_o * w_o);
  jacobian->row(6) = d_tau_n / (k_.inertia_normal * w_o * w_o);
  return dx;
}

}  // namespace sailcone::periodic
