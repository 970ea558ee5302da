#include "sailcone/sim/attitude_dynamics.hpp"

#include <cmath>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "sailcone/control/potential_control.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/torques.hpp"

namespace sailcone::sim {

namespace {
Eigen::Quaterniond quat(const State& x) {
  return Eigen::Quaterniond(x[0], x[1], x[2], x[3]).normalized();
}

/// R_LA at argument of latitude u [rad]: the rows are r, o x r and o in A.
Eigen::Matrix3d lvlh_at(double u) {
  Eigen::Matrix3d r_la;
  r_la << std::cos(u), std::sin(u), 0.0, -std::sin(u), std::cos(u), 0.0, 0.0, 0.0, 1.0;
  return r_la;
}
}  // namespace

void check_inertia(const Eigen::Matrix3d& m, std::string_view key) {
  if ((m - m.transpose()).norm() > 1e-12 * m.norm()) throw input_error(fmt::format("{}: must be symmetric", key));
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
  if (!(ev.minCoeff() > 0.0)) {
    throw input_error(
        fmt::format("{}: must be positive definite, got eigenvalues {}, {}, {}", key, ev[0], ev[1], ev[2]));
  }
  // The largest principal moment of a rigid body is at most the sum of the other two.
  if (ev[2] > ev[0] + ev[1] + 1e-12 * ev[2]) {
    throw input_error(fmt::format("{}: breaks the triangle inequality of a rigid body", key));
  }
}

Eigen::Matrix3d axisymmetric_inertia(double i_n, double i_t) {
  return Eigen::Vector3d(i_t, i_t, i_n).asDiagonal();
}

AttitudeDynamics::AttitudeDynamics(const Plant& plant) : plant_(plant) {
  inertia_inv_ = plant_.inertia_C.inverse();
  const auto& im = plant_.imperfections;
  misalign_ = Eigen::AngleAxisd(im.misalign_tilt, Eigen::Vector3d::UnitX()).toRotationMatrix() *
              Eigen::AngleAxisd(im.misalign_rotation, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  sun_A_ = model::sun_A(plant_.orbit, im.sun_offset);
  misaligned_ = im.misalign_tilt != 0.0 || im.misalign_rotation != 0.0;
}

Eigen::Matrix3d AttitudeDynamics::lvlh_from_inertial(double t) const {
  const double w_o = plant_.coefficients.orbit_rate;
  return lvlh_at(model::orbit_point(plant_.orbit, w_o * t, w_o).latitude_argument);
}

Eigen::Vector3d AttitudeDynamics::body_torque(const Eigen::Matrix3d& r_ac, const Eigen::Vector3d& w_c, double t,
                                              model::Light light, Snapshot* out) const {
  const model::Coefficients& k = plant_.coefficients;
  const Controls& c = plant_.controls;
  const model::OrbitMotion& orbit = plant_.orbit;
  const model::OrbitPoint p = model::orbit_point(orbit, k.orbit_rate * t, k.orbit_rate);
  const Eigen::Matrix3d r_la = lvlh_at(p.latitude_argument);
  const Eigen::Matrix3d r_lc = r_la * r_ac;
  const Eigen::Vector3d n_L = r_lc.col(2);
  const Eigen::Vector3d s_L = r_la * sun_A_;
  const Eigen::Vector3d o_L(0.0, 0.0, 1.0);
  // ^L omega_C = ^A omega_C - theta' o; ^L omega_B is its part transverse to n.
  const Eigen::Vector3d w_lc_L = r_lc * w_c - p.frame_rate * o_L;
  const Eigen::Vector3d w_bl_L = w_lc_L - n_L.dot(w_lc_L) * n_L;
  const double omega_n = w_c.z();

  const bool dark = light == model::Light::geometry ? model::in_shadow(orbit, p, s_L) : light == model::Light::shadowed;
  const Eigen::Vector3d t_aero =
      orbit.varying_drag()
          ? model::term_torque({model::TermKind::signed_quadratic, p.v_hat_L, k.tau_am * p.aero_scale}, n_L)
          : model::aero_torque_L(k, n_L);
  const Eigen::Vector3d t_solar = dark ? Eigen::Vector3d::Zero() : model::solar_torque_L(k, n_L, s_L);
  // Eq. (21) with the full tensor: 3 mu / r^3 r x (I r), evaluated in C.
  const Eigen::Vector3d r_C = r_lc.transpose().col(0);
  const double gg =
      orbit.eccentric() ? 3.0 * k.orbit_rate * k.orbit_rate * p.gravity_scale : 3.0 * k.orbit_rate * k.orbit_rate;
  const Eigen::Vector3d t_grav_C = gg * r_C.cross(plant_.inertia_C * r_C);

  const double setpoint = c.spin_setpoint * (1.0 + plant_.imperfections.spin_setpoint_error);
  const Eigen::Vector3d t_spin_L = c.spin_gain * (setpoint - omega_n) * n_L;
  const Eigen::Vector3d t_damp_L = -c.damping_gain * w_bl_L;
  const Eigen::Vector3d t_pot_L =
      c.potential_gain > 0.0 ? control::control_torque_L(n_L, c.target_L, c.potential_gain) : Eigen::Vector3d::Zero();
  // The actuators' error acts in the body frame.
  const Eigen::Matrix3d r_cl = r_lc.transpose();
  if (!out) {
    // The integrator's path: the control torques summed before they change frames (one product
    // with R_CL and the misalignment instead of three; the misalignment skipped when there is
    // none). The snapshot below keeps each torque apart.
    const Eigen::Vector3d control_L = t_spin_L + t_damp_L + t_pot_L;
    if (misaligned_) return r_cl * (t_aero + t_solar) + t_grav_C + misalign_ * (r_cl * control_L);
    return r_cl * (t_aero + t_solar + control_L) + t_grav_C;
  }
  const Eigen::Vector3d spin_C = misalign_ * (r_cl * t_spin_L);
  const Eigen::Vector3d damp_C = misalign_ * (r_cl * t_damp_L);
  const Eigen::Vector3d pot_C = misalign_ * (r_cl * t_pot_L);
  out->n_L = n_L;
  out->omega_BL_L = w_bl_L;
  out->omega_n = omega_n;
  out->tau_aero_L = t_aero;
  out->tau_solar_L = t_solar;
  out->tau_gravity_L = r_lc * t_grav_C;
  out->tau_spin_L = r_lc * spin_C;
  out->tau_damping_L = r_lc * damp_C;
  out->tau_potential_L = r_lc * pot_C;
  out->s_L = s_L;
  out->in_shadow = dark;
  return r_cl * (t_aero + t_solar) + t_grav_C + spin_C + damp_C + pot_C;
}

void AttitudeDynamics::operator()(const State& x, State& dxdt, double t) {
  ++calls_;
  const Eigen::Quaterniond q = quat(x);
  const Eigen::Vector3d w(x[4], x[5], x[6]);
  const Eigen::Vector3d tau = body_torque(q.toRotationMatrix(), w, t, light_, nullptr);
  const Eigen::Vector3d w_dot = inertia_inv_ * (tau - w.cross(plant_.inertia_C * w));
  // dq/dt = 1/2 q (0, w), with the raw (unnormalized) components so the flow is smooth.
  const Eigen::Quaterniond qr(x[0], x[1], x[2], x[3]);
  const Eigen::Quaterniond dq = qr * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  dxdt = {0.5 * dq.w(), 0.5 * dq.x(), 0.5 * dq.y(), 0.5 * dq.z(), w_dot.x(), w_dot.y(), w_dot.z()};
}

Snapshot AttitudeDynamics::snapshot(const State& x, double t) const {
  Snapshot s{};
  (void)body_torque(quat(x).toRotationMatrix(), Eigen::Vector3d(x[4], x[5], x[6]), t, model::Light::geometry, &s);
  return s;
}

unsigned AttitudeDynamics::kink_sides(const State& x, double t) const {
  const model::Coefficients& k = plant_.coefficients;
  const model::OrbitPoint p = model::orbit_point(plant_.orbit, k.orbit_rate * t, k.orbit_rate);
  const Eigen::Matrix3d r_la = lvlh_at(p.latitude_argument);
  const Eigen::Vector3d n_L = r_la * quat(x).toRotationMatrix().col(2);
  // As body_torque: the drag's direction is v only where the orbit makes it vary.
  const Eigen::Vector3d& v_L = plant_.orbit.varying_drag() ? p.v_hat_L : model::v_hat_L;
  const bool potential = plant_.controls.potential_gain > 0.0;
  return model::kink_sides(n_L, v_L, r_la * sun_A_, potential ? &plant_.controls.target_L : nullptr);
}

State initial_state(const Plant& plant, double beta, double phi, const Eigen::Vector3d& omega_BL_L, double omega_n) {
  const model::Coefficients& k = plant.coefficients;
  // Body z = n; body x = the component of r (or v) normal to n. At t = 0 (perigee) L is A
  // turned by the argument of perigee (L = A on the paper's circle).
  const Eigen::Vector3d n = model::normal_from_angles(beta, phi);
  Eigen::Vector3d ref = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = (ref - n.dot(ref) * n).normalized();
  Eigen::Matrix3d r_ac;
  r_ac.col(0) = x;
  r_ac.col(1) = n.cross(x);
  r_ac.col(2) = n;
  const model::OrbitPoint p0 = model::orbit_point(plant.orbit, 0.0, k.orbit_rate);
  const Eigen::Matrix3d r_la = lvlh_at(p0.latitude_argument);
  const Eigen::Quaterniond q(p0.latitude_argument == 0.0 ? r_ac : Eigen::Matrix3d(r_la.transpose() * r_ac));
  // ^A omega_C = theta' o + ^L omega_B + omega_s n, with omega_s = omega_n - theta' o.n (in L).
  const Eigen::Vector3d o(0.0, 0.0, 1.0);
  const Eigen::Vector3d w_bl = omega_BL_L - n.dot(omega_BL_L) * n;
  const double w_l = p0.frame_rate;
  const Eigen::Vector3d w_A = w_l * o + w_bl + (omega_n - w_l * o.dot(n)) * n;
  const Eigen::Vector3d w_C = r_ac.transpose() * w_A;
  return {q.w(), q.x(), q.y(), q.z(), w_C.x(), w_C.y(), w_C.z()};
}

}  // namespace sailcone::sim
