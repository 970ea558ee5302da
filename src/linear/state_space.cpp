#include "sailcone/linear/state_space.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/LU>

#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/model/reduced_dynamics.hpp"
#include "sailcone/periodic/forced_system.hpp"

namespace sailcone::linear {

namespace {

/// The equations in the chart: the plant's torques on a fixed branch, and the chart's maps.
class ChartDynamics {
 public:
  ChartDynamics(const sim::Plant& plant, const OperatingPoint& op)
      : system_(plant), plant_(plant), op_(op), chart_(chart_at(op.n_L)) {
    k_ = system_.coefficients();
    env_ = model::environment_potential(k_, system_.sun_L(0.0));
    spin_state_ = system_.spin_controlled();
    dim_ = spin_state_ ? 5 : 4;
    inputs_ = spin_state_ ? 3 : 2;
    const double rho = plant.imperfections.misalign_rotation;
    cos_rho_ = std::cos(rho);
    sin_rho_ = std::sin(rho);
    c0_ = command(op.n_L, Eigen::Vector3d::Zero(), op.omega_n);
  }

  [[nodiscard]] int dim() const { return dim_; }
  [[nodiscard]] int inputs() const { return inputs_; }
  [[nodiscard]] bool spin_state() const { return spin_state_; }
  [[nodiscard]] const Chart& chart() const { return chart_; }
  [[nodiscard]] const model::Coefficients& k() const { return k_; }

  /// The controller's commanded torque [N m] in L (before the misalignment).
  [[nodiscard]] Eigen::Vector3d command(const Eigen::Vector3d& n, const Eigen::Vector3d& w, double omega_n) const {
    const sim::Controls& c = plant_.controls;
    const double setpoint = c.spin_setpoint * (1.0 + plant_.imperfections.spin_setpoint_error);
    Eigen::Vector3d t = -c.damping_gain * w;
    if (spin_state_) t += c.spin_gain * (setpoint - omega_n) * n;
    if (c.potential_gain > 0.0) t += control::control_torque_L(n, c.target_L, c.potential_gain);
    return t;
  }

  /// The commanded torque in input coordinates (e1, e2 and n_0 components).
  [[nodiscard]] Eigen::VectorXd command_coordinates(const Eigen::VectorXd& x) const {
    const Point p = point(x);
    const Eigen::Vector3d t = command(p.n, p.w, p.omega_n);
    Eigen::VectorXd u(inputs_);
    u(0) = chart_.e1_L.dot(t);
    u(1) = chart_.e2_L.dot(t);
    if (spin_state_) u(2) = op_.n_L.dot(t);
    return u;
  }

  /// dx/dt in the chart. closed: the controller acts; open: the command is held at its value
  /// at the operating point and `u` (input coordinates) is added to it.
  [[nodiscard]] Eigen::VectorXd rate(const Eigen::VectorXd& x, const Eigen::VectorXd& u, bool closed) const {
    const Point p = point(x);
    Eigen::Vector3d cmd = closed ? command(p.n, p.w, p.omega_n) : c0_;
    cmd += u(0) * chart_.e1_L + u(1) * chart_.e2_L;
    if (spin_state_) cmd += u(2) * op_.n_L;
    const Eigen::Vector3d tau = env_.torque(p.n, op_.branch) + misaligned(p.n, cmd);
    const double tau_n = tau.dot(p.n);
    const model::ReducedRates r = model::reduced_dynamics(k_, p.omega_n, p.n, p.w, tau - tau_n * p.n);
    // The gnomonic chart's theta_i = e_i.n / (n_0.n), differentiated.
    const Eigen::Vector3d& n0 = op_.n_L;
    const double c = n0.dot(p.n);
    const double cd = n0.dot(r.n_dot_L);
    Eigen::VectorXd dx(dim_);
    dx(0) = (chart_.e1_L.dot(r.n_dot_L) * c - chart_.e1_L.dot(p.n) * cd) / (c * c);
    dx(1) = (chart_.e2_L.dot(r.n_dot_L) * c - chart_.e2_L.dot(p.n) * cd) / (c * c);
    dx(2) = chart_.e1_L.dot(r.omega_BL_dot_L);
    dx(3) = chart_.e2_L.dot(r.omega_BL_dot_L);
    if (spin_state_) dx(4) = tau_n / k_.inertia_normal;
    return dx;
  }

 private:
  struct Point {
    Eigen::Vector3d n;
    Eigen::Vector3d w;
    double omega_n;
  };

  [[nodiscard]] Point point(const Eigen::VectorXd& x) const {
    const Eigen::Vector3d& n0 = op_.n_L;
    Point p;
    p.n = (n0 + x(0) * chart_.e1_L + x(1) * chart_.e2_L).normalized();
    // omega_BL transverse to n with e_i . omega_BL = w_i: the part along n_0 makes it so.
    const Eigen::Vector3d w = x(2) * chart_.e1_L + x(3) * chart_.e2_L;
    p.w = w - (w.dot(p.n) / n0.dot(p.n)) * n0;
    p.omega_n = op_.omega_n + (spin_state_ ? x(4) : 0.0);
    return p;
  }

  /// Rodrigues about n: the body-frame rotation of the control torque (periodic/forced_system).
  [[nodiscard]] Eigen::Vector3d misaligned(const Eigen::Vector3d& n, const Eigen::Vector3d& t) const {
    if (sin_rho_ == 0.0 && cos_rho_ == 1.0) return t;
    return cos_rho_ * t + sin_rho_ * n.cross(t) + (1.0 - cos_rho_) * n.dot(t) * n;
  }

  periodic::ForcedSystem system_;
  sim::Plant plant_;
  OperatingPoint op_;
  Chart chart_;
  model::Coefficients k_{};
  model::Potential env_;
  bool spin_state_ = false;
  int dim_ = 4;
  int inputs_ = 2;
  double cos_rho_ = 1.0;
  double sin_rho_ = 0.0;
  Eigen::Vector3d c0_;
};

/// [state unit] the difference step of each state: 1e-6 rad, 1e-6 omega_o.
Eigen::VectorXd steps(const ChartDynamics& d) {
  Eigen::VectorXd h(d.dim());
  h.setConstant(1e-6 * d.k().orbit_rate);
  h(0) = h(1) = 1e-6;
  return h;
}

}  // namespace

bool autonomous(const sim::Plant& plant) {
  const double d = plant.imperfections.sun_offset;
  return (d == 0.0 || d == constants::pi) && !plant.orbit.eccentric() && !plant.orbit.varying_drag();
}

Chart chart_at(const Eigen::Vector3d& n) {
  const double s = std::hypot(n.x(), n.y());
  if (s >= 1e-6) {
    // n = (-sin b sin phi, sin b cos phi, cos b): e1 = dn/dbeta, e2 = dn/dphi / sin b.
    const double sin_phi = -n.x() / s;
    const double cos_phi = n.y() / s;
    const double cos_b = n.z();
    const Eigen::Vector3d e1(-cos_b * sin_phi, cos_b * cos_phi, -s);
    const Eigen::Vector3d e2(-cos_phi, -sin_phi, 0.0);
    return {e1.normalized(), e2.normalized(), "cone_clock"};
  }
  const Eigen::Vector3d r = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e1 = (r - n.dot(r) * n).normalized();
  return {e1, n.cross(e1), "radial_along_track"};
}

StateSpace linearize_plant(const sim::Plant& plant, const OperatingPoint& op) {
  if (!autonomous(plant)) {
    throw input_error(fmt::format(
        "simulation.imperfections.sun_offset_deg: the linear model about an equilibrium needs the sun on (or against) "
        "the orbit normal on a circular orbit of constant density (got {} deg); elsewhere the responses are periodic "
        "and their monodromy matrices answer instead",
        plant.imperfections.sun_offset * constants::deg_per_rad));
  }
  const ChartDynamics d(plant, op);
  const int n = d.dim();
  const int m = d.inputs();
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(m);
  const Eigen::VectorXd h = steps(d);
  StateSpace s;
  s.A.resize(n, n);
  s.A_open.resize(n, n);
  s.K.resize(m, n);
  s.B.resize(n, m);
  for (int c = 0; c < n; ++c) {
    Eigen::VectorXd dx = Eigen::VectorXd::Zero(n);
    dx(c) = h(c);
    s.A.col(c) = (d.rate(x0 + dx, u0, true) - d.rate(x0 - dx, u0, true)) / (2.0 * h(c));
    s.A_open.col(c) = (d.rate(x0 + dx, u0, false) - d.rate(x0 - dx, u0, false)) / (2.0 * h(c));
    s.K.col(c) = -(d.command_coordinates(x0 + dx) - d.command_coordinates(x0 - dx)) / (2.0 * h(c));
  }
  // The inputs enter linearly: a step of the torque scale is exact to rounding.
  const double hu = d.k().torque_scale();
  for (int c = 0; c < m; ++c) {
    Eigen::VectorXd du = Eigen::VectorXd::Zero(m);
    du(c) = hu;
    s.B.col(c) = (d.rate(x0, du, false) - d.rate(x0, -du, false)) / (2.0 * hu);
  }
  const int p = d.spin_state() ? 3 : 2;
  s.C = Eigen::MatrixXd::Zero(p, n);
  s.C(0, 0) = 1.0;
  s.C(1, 1) = 1.0;
  if (d.spin_state()) s.C(2, 4) = 1.0;
  s.D = Eigen::MatrixXd::Zero(p, m);

  const Chart& ch = d.chart();
  const bool cc = ch.name == "cone_clock";
  const std::string a1 = cc ? "cone (along dn/dbeta)" : "radial (r projected on the tangent plane)";
  const std::string a2 = cc ? "clock (along dn/dphi / sin beta)" : "along n x e_1";
  s.states = {{"theta_1", "rad", "tangent coordinate of n along e_1: " + a1},
              {"theta_2", "rad", "tangent coordinate of n along e_2: " + a2},
              {"w_1", "rad/s", "e_1 . omega_BL (tip/tilt rate of the body relative to L)"},
              {"w_2", "rad/s", "e_2 . omega_BL"}};
  s.inputs = {{"tau_1", "N m", "control torque commanded along e_1 (before the misalignment)"},
              {"tau_2", "N m", "control torque commanded along e_2 (before the misalignment)"}};
  s.outputs = {{"pointing_error_1", "rad", "pointing error along e_1 (theta_1)"},
               {"pointing_error_2", "rad", "pointing error along e_2 (theta_2)"}};
  if (d.spin_state()) {
    s.states.push_back({"dw_n", "rad/s", "inertial spin about n minus its value at the operating point"});
    s.inputs.push_back({"tau_n", "N m", "control torque commanded about n (before the misalignment)"});
    s.outputs.push_back({"spin_error", "rad/s", "omega_n minus its value at the operating point"});
  } else {
    s.trivial.push_back(
        "omega_n: conserved without the spin control (no torque along n, Eq. 65 off), so it is a parameter of the "
        "model, not a state; its eigenvalue 0 is left out and the torque about n is not an input");
  }
  s.chart = ch.name;
  s.n_L = op.n_L;
  s.e1_L = ch.e1_L;
  s.e2_L = ch.e2_L;
  s.omega_n = op.omega_n;
  s.orbit_rate = d.k().orbit_rate;
  s.spin_state = d.spin_state();
  s.residual = torque_residual_L(plant, op).norm();
  return s;
}

Eigen::Vector3d torque_residual_L(const sim::Plant& plant, const OperatingPoint& op) {
  const ChartDynamics d(plant, op);
  const Eigen::VectorXd dx = d.rate(Eigen::VectorXd::Zero(d.dim()), Eigen::VectorXd::Zero(d.inputs()), true);
  // I_T d(omega_BL)/dt at rest is the net transverse torque.
  return d.k().inertia_transverse * (dx(2) * d.chart().e1_L + dx(3) * d.chart().e2_L);
}

bool refine_operating_point(const sim::Plant& plant, OperatingPoint& op, int max_iterations) {
  const double scale = periodic::ForcedSystem(plant).coefficients().torque_scale();
  for (int it = 0; it < max_iterations; ++it) {
    const ChartDynamics d(plant, op);
    const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(d.dim());
    const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(d.inputs());
    const Eigen::VectorXd r = d.rate(x0, u0, true);
    const double res = d.k().inertia_transverse * std::hypot(r(2), r(3));
    if (res <= 1e-13 * scale) return true;
    Eigen::Matrix2d j;
    for (int c = 0; c < 2; ++c) {
      Eigen::VectorXd dx = Eigen::VectorXd::Zero(d.dim());
      dx(c) = 1e-7;
      const Eigen::VectorXd diff = (d.rate(dx, u0, true) - d.rate(-dx, u0, true)) / 2e-7;
      j.col(c) = diff.segment<2>(2);
    }
    Eigen::Vector2d step = j.fullPivLu().solve(-r.segment<2>(2));
    if (!step.allFinite()) return false;
    if (step.norm() > 0.1) step *= 0.1 / step.norm();
    op.n_L = (op.n_L + step(0) * d.chart().e1_L + step(1) * d.chart().e2_L).normalized();
  }
  const ChartDynamics d(plant, op);
  const Eigen::VectorXd r = d.rate(Eigen::VectorXd::Zero(d.dim()), Eigen::VectorXd::Zero(d.inputs()), true);
  return d.k().inertia_transverse * std::hypot(r(2), r(3)) <= 1e-11 * scale;
}

}  // namespace sailcone::linear
