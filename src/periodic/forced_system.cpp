#include "sailcone/periodic/forced_system.hpp"
#include "sailcone/periodic/rhs_budget.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/reduced_dynamics.hpp"
#include "sailcone/model/torques.hpp"

namespace sailcone::periodic {

ForcedSystem::ForcedSystem(const sim::Plant& plant)
    : plant_(plant),
      k_(plant.coefficients),
      sun_A_(model::sun_A(plant.orbit, plant.imperfections.sun_offset)),
      breaks_(plant.orbit, sun_A_, plant.coefficients.orbit_rate) {
  if (plant.imperfections.misalign_tilt != 0.0) {
    throw input_error(fmt::format(
        "simulation.imperfections.misalign_tilt_deg: a tilt of the control torque away from n ({} deg) makes the torque "
        "turn with the spin angle, so the response is quasi-periodic (orbit and spin frequencies), not orbit-periodic; "
        "the periodic engine takes misalign_rotation_deg only (periodic, continue, min-damping and season take a tilt "
        "by its invariant torus; simulate runs it)",
        plant.imperfections.misalign_tilt * 180.0 / constants::pi));
  }
  const Eigen::Matrix3d& i = plant.inertia_C;
  const double scale = i.cwiseAbs().maxCoeff();
  const bool axisymmetric = std::abs(i(0, 0) - i(1, 1)) <= 1e-12 * scale && std::abs(i(0, 1)) <= 1e-12 * scale &&
                            std::abs(i(0, 2)) <= 1e-12 * scale && std::abs(i(1, 2)) <= 1e-12 * scale;
  if (!axisymmetric) {
    throw input_error(
        "simulation.inertia_tensor: the periodic engine needs a body axisymmetric about n (I_xx = I_yy, no products of "
        "inertia); with another tensor the spin angle enters the gravity-gradient torque (periodic, continue, "
        "min-damping and season take it by its invariant torus; simulate runs it)");
  }
  k_.inertia_transverse = i(0, 0);
  k_.inertia_normal = i(2, 2);
  cos_rho_ = std::cos(plant.imperfections.misalign_rotation);
  sin_rho_ = std::sin(plant.imperfections.misalign_rotation);
}

unsigned ForcedSystem::kink_sides(double u, const Vector7& x) const {
  const Eigen::Vector3d n = x.head<3>();
  const model::OrbitPoint p = model::orbit_point(plant_.orbit, u, k_.orbit_rate);
  const Eigen::Vector3d& v = plant_.orbit.varying_drag() ? p.v_hat_L : model::v_hat_L;
  const bool potential = plant_.controls.potential_gain > 0.0;
  return model::kink_sides(n, v, model::sun_L(sun_A_, p.latitude_argument),
                           potential ? &plant_.controls.target_L : nullptr);
}

Eigen::Vector3d ForcedSystem::kink_functions(double u, const Eigen::Vector3d& n_L) const {
  const model::OrbitPoint p = model::orbit_point(plant_.orbit, u, k_.orbit_rate);
  const Eigen::Vector3d& v = plant_.orbit.varying_drag() ? p.v_hat_L : model::v_hat_L;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {n_L.dot(v), shadowed(u) ? nan : n_L.dot(model::sun_L(sun_A_, p.latitude_argument)),
          plant_.controls.potential_gain > 0.0 ? n_L.dot(plant_.controls.target_L) : nan};
}

bool ForcedSystem::shadowed(double u) const {
  return breaks_.shadowed(u);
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

Vector7 ForcedSystem::rate(double u, const Vector7& x, Light light) const {
  return evaluate<1>(u, x, nullptr, nullptr, light);
}

Vector7 ForcedSystem::rate(double u, const Vector7& x, Matrix7& jacobian, Light light) const {
  const Matrix7 identity = Matrix7::Identity();
  return evaluate<7>(u, x, &identity, &jacobian, light);
}

Vector7 ForcedSystem::rate(double u, const Vector7& x, const Tangents& v, Tangents& jv, Light light) const {
  return evaluate<max_tangents>(u, x, &v, &jv, light);
}

template <int N>
Vector7 ForcedSystem::evaluate(double u, const Vector7& x, const Eigen::Matrix<double, 7, N>* v,
                               Eigen::Matrix<double, 7, N>* jv, Light light) const {
  using Block = Eigen::Matrix<double, 3, N>;  // d(3-vector) along the N directions
  using Row = Eigen::Matrix<double, 1, N>;    // d(scalar) along them
  const bool tangents = jv != nullptr;
  detail::count_rhs();
  const double w_o = k_.orbit_rate;
  const sim::Controls& c = plant_.controls;
  const Eigen::Vector3d n = x.head<3>();
  const Eigen::Vector3d w_raw = x.segment<3>(3) * w_o;
  const Eigen::Vector3d w = w_raw - n.dot(w_raw) * n;  // ^L omega_B: the transverse part
  const double omega_n = x(6) * w_o;

  const model::OrbitPoint p = model::orbit_point(plant_.orbit, u, w_o);
  const Eigen::Vector3d s_L = model::sun_L(sun_A_, p.latitude_argument);
  const bool dark = light == Light::geometry ? model::in_shadow(plant_.orbit, p, s_L) : light == Light::shadowed;
  // The environment as its potential terms: the torque is theirs (the sum in the order
  // environment_torque_L adds them, so the same bits), and so is its Jacobian.
  model::Potential env;
  if (plant_.orbit.varying_drag()) {
    env.add(model::TermKind::signed_quadratic, p.v_hat_L, k_.tau_am * p.aero_scale);
    env.add(model::TermKind::quadratic, model::r_hat_L, 3.0 * k_.tau_gm() * p.gravity_scale);
    if (!dark) env.add(model::TermKind::signed_quadratic, s_L, k_.tau_sm);
  } else if (dark) {
    env.add(model::TermKind::signed_quadratic, model::v_hat_L, k_.tau_am);
    env.add(model::TermKind::quadratic, model::r_hat_L, 3.0 * k_.tau_gm());
  } else {
    model::add_environment_terms(env, k_, s_L);
  }
  const Eigen::Vector3d t_env = env.torque(n);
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
    t_ctl = cos_rho_ * t_ctl + sin_rho_ * n.cross(t_ctl) + (1.0 - cos_rho_) * n.dot(t_ctl) * n;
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
  if (!tangents) return dx;

  // Forward-mode derivatives along the N directions v, term by term as above.
  const Block d_n = v->template topRows<3>();
  const Block d_w_raw = w_o * v->template middleRows<3>(3);
  const Block d_w = d_w_raw - n * (w_raw.transpose() * d_n + n.transpose() * d_w_raw) - n.dot(w_raw) * d_n;
  const Row d_omega_n = w_o * v->row(6);
  Block d_ctl0 = c.spin_gain * ((setpoint - omega_n) * d_n - n * d_omega_n) - c.damping_gain * d_w;
  if (c.potential_gain > 0.0) d_ctl0 += control::control_torque_jacobian_L(n, c.target_L, c.potential_gain) * d_n;
  Block d_ctl = d_ctl0;
  if (rho != 0.0) {
    const double cr = cos_rho_;
    const double sr = sin_rho_;
    Block cross_terms;  // d(n x t) = dn x t + n x dt
    for (int j = 0; j < N; ++j) cross_terms.col(j) = d_n.col(j).cross(t_ctl0) + n.cross(d_ctl0.col(j));
    d_ctl = cr * d_ctl0 + sr * cross_terms +
            (1.0 - cr) * (n * (t_ctl0.transpose() * d_n + n.transpose() * d_ctl0) + n.dot(t_ctl0) * d_n);
  }
  const Block d_tau = env.torque_jacobian(n) * d_n + d_ctl;
  const Row d_tau_n = tau.transpose() * d_n + n.transpose() * d_tau;
  const Block d_tau_perp = d_tau - n * d_tau_n - tau_n * d_n;
  const model::ReducedRateTangents<N> t = model::reduced_dynamics_tangents<N>(
      k_, omega_n, n, w, frame_rate, frame_acceleration, d_omega_n, d_n, d_w, d_tau_perp);
  jv->template topRows<3>() = t.n_dot_L / w_o;
  jv->template middleRows<3>(3) = t.omega_BL_dot_L / (w_o * w_o);
  jv->row(6) = d_tau_n / (k_.inertia_normal * w_o * w_o);
  return dx;
}

}  // namespace sailcone::periodic
