// sailcone — the linear model x' = A x + B u, y = C x + D u of the reduced attitude dynamics
// (Eqs. 1-10 as in model/reduced_dynamics, I_n d(omega_n)/dt = tau.n) about an equilibrium
// of the autonomous case (sun on or against the orbit normal, circular orbit), with the
// config's controls: spin control (65), damping (66) and the control potential (70), each
// turned by the control-torque misalignment about n as the periodic engine has it.
//
// State, about the operating point (n_0, omega_n0), in a chart centred on it:
//   theta_1, theta_2 [rad]  gnomonic coordinates of n along e_1, e_2 (tangent at n_0)
//   w_1, w_2 [rad/s]        e_i . omega_BL (^L omega_B, transverse to n)
//   dw_n [rad/s]            omega_n - omega_n0, only where the spin control acts: without it
//                           omega_n is conserved (no torque along n) and is a parameter
// The chart is named: "cone_clock" (e_1 = dn/dbeta, e_2 = dn/dphi / sin beta, Eq. 14), or at
// the poles (sin beta < 1e-6) "radial_along_track" (e_1 the radial direction projected on
// the tangent plane, e_2 = n_0 x e_1).
// Inputs [N m]: the control torques commanded along e_1, e_2 and (with spin control) n_0,
// added to the controller's output before the misalignment, so the loop is broken where the
// commanded torque enters the actuator. Outputs: the pointing error theta_1, theta_2 [rad]
// and the spin error dw_n [rad/s]. D = 0.
// A_open is the plant with the loop broken there (the commanded torque held at its value at
// the operating point), K the linearized control law (commanded torque = -K x), so that
// A = A_open - B K; the margins (linear/margins) use them.
// On a kink (n.v = 0 or n.s = 0, docs/corrections.md §11) the flow is piecewise smooth: the
// model is that of one one-sided branch, chosen by the operating point's `branch`.
// Derivatives: central differences of the exact equations (the state's terms are smooth on a
// branch; their truncation is O(h^2) at h = 1e-6, far below the 1e-8 the tests ask).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/sim/attitude_dynamics.hpp"

namespace sailcone::linear {

/// One state, input or output: its name, unit and meaning.
struct Signal {
  std::string name;         ///< e.g. "theta_1"
  std::string unit;         ///< e.g. "rad"
  std::string description;  ///< what it is, in which axis
};

/// Where the model is taken.
struct OperatingPoint {
  Eigen::Vector3d n_L = Eigen::Vector3d::UnitZ();  ///< [-] the equilibrium's sail normal in L
  double omega_n = 0.0;                            ///< [rad/s] its inertial spin
  model::Branch branch;                            ///< the one-sided branch of each signed term (kinks)
};

struct StateSpace {
  Eigen::MatrixXd A;       ///< closed loop; row/column units from `states`
  Eigen::MatrixXd B;       ///< per N m of each input
  Eigen::MatrixXd C;       ///< [-] picks the outputs from the state
  Eigen::MatrixXd D;       ///< zero
  Eigen::MatrixXd A_open;  ///< the plant with the loop broken at the control-torque input
  Eigen::MatrixXd K;       ///< [N m per state unit] commanded torque = -K x
  std::vector<Signal> states;
  std::vector<Signal> inputs;
  std::vector<Signal> outputs;
  std::string chart;                                ///< "cone_clock" or "radial_along_track"
  Eigen::Vector3d n_L = Eigen::Vector3d::UnitZ();   ///< [-] the operating point's normal
  Eigen::Vector3d e1_L = Eigen::Vector3d::UnitX();  ///< [-] the chart's first axis in L
  Eigen::Vector3d e2_L = Eigen::Vector3d::UnitY();  ///< [-] the second, n x e1
  double omega_n = 0.0;                             ///< [rad/s] the operating point's spin
  double orbit_rate = 0.0;                          ///< [rad/s] omega_o, for frequencies per orbit
  bool spin_state = false;                          ///< dw_n is a state (spin control on)
  /// What is not a state and why (the conserved spin without spin control).
  std::vector<std::string> trivial;
  /// [N m] largest transverse torque residual at the operating point (0 at an equilibrium).
  double residual = 0.0;
};

/// True when the plant's motion does not depend on time (sun on or against the orbit normal,
/// circular orbit, constant density), so equilibria and this model exist.
[[nodiscard]] bool autonomous(const sim::Plant& plant);

/// The chart at n: (e1, e2) and its name.
struct Chart {
  Eigen::Vector3d e1_L;
  Eigen::Vector3d e2_L;
  std::string name;
};
[[nodiscard]] Chart chart_at(const Eigen::Vector3d& n_L);

/// The linear model about `op`. Throws std::invalid_argument (naming the key) for a plant that
/// is not autonomous or not axisymmetric, or for a torque tilt.
[[nodiscard]] StateSpace linearize_plant(const sim::Plant& plant, const OperatingPoint& op);

/// [N m] the transverse torque balance at n (w = 0, omega_n): zero at an equilibrium; the
/// Newton step toward it in the chart at n uses the model's d(w')/d(theta) block.
[[nodiscard]] Eigen::Vector3d torque_residual_L(const sim::Plant& plant, const OperatingPoint& op);

/// Newton from `guess` to the equilibrium of `plant` nearby (the operating point's spin and
/// branch kept). Returns false when it does not converge within `max_iterations`.
[[nodiscard]] bool refine_operating_point(const sim::Plant& plant, OperatingPoint& guess, int max_iterations = 30);

}  // namespace sailcone::linear
