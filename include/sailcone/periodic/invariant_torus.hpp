// sailcone — the invariant torus of a quasi-periodic attitude response: a control torque tilted
// away from n (Fig. 10's full misalignment, rotation and tilt), where the torque turns with the
// spin angle and the response has two frequencies, the orbit's and the spin's.
//
// Method: the once-per-orbit (stroboscopic) map P of the full rigid body (sim/simulator, the
// equations behind Figs. 5-11) is autonomous, because the sun and the LVLH frame are
// T-periodic. The torus is then an invariant circle of P. It is written as a graph over the
// body's spin angle theta about n: the attitude is R(a, b) R_c R_z(theta), with R(a, b) the
// rotation by (a e1 + b e2) (e1, e2 normal to n_c = R_c z) that moves n off the reference n_c,
// and the state is y = (a, b, omega_A / omega_o) [rad; -] in inertial components. The circle is
// y = K(theta), K a trigonometric polynomial through M nodes theta_j = 2 pi j / M, and it is
// found by collocation: at every node, P(K(theta_j), theta_j) = (K(theta_j'), theta_j').
// Because theta is the state's own angle, no rotation number and no phase condition are
// unknowns, and the equations hold at resonant (phase-locked) rotation numbers too. Newton's
// Jacobian comes from central differences of P. The node count grows until the invariance
// error between the nodes meets a tolerance.
//
// Stability: the Lyapunov exponents of the linearized map along the circle (the cocycle of
// DP over the circle map theta -> theta'), by QR iteration with the first column held on the
// circle's tangent (K'(theta), 1), an invariant direction: the other five are the normal
// exponents. At zero tilt they are ln|mu| of the periodic engine's Floquet multipliers.
//
// Statistics: the pointing error's mean is the Birkhoff average of the per-orbit mean over
// the circle map's iterates; its maximum and minimum are taken over one orbit from each of 3M
// points of the circle.
//
// Paper: Fig. 10 (Lawrence & Whorton, Sec. V.D). Method: the invariant curves of maps by
// Fourier collocation (Castella & Jorba, Celest. Mech. 76, 2000; Jorba, Nonlinearity 14, 2001),
// here in the graph form a spin angle allows.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sailcone/sim/simulator.hpp"

namespace sailcone::periodic {

struct InvariantTorusOptions {
  int nodes = 11;  ///< [-] collocation nodes to start with (odd, >= 5)
  int max_nodes =
      47;  ///< [-] nodes at most; the count goes M -> 2M + 1 while the error between nodes is over off_node_tolerance
  double tolerance = 1e-9;            ///< [-] Newton: the largest residual at the nodes (rad; rates / omega_o)
  double off_node_tolerance = 1e-6;   ///< [-] the largest invariance error halfway between nodes
  int max_newton = 12;                ///< [-] Newton iterations at most per node count
  double difference_step = 1e-5;      ///< [-] central-difference step in the scaled coordinates
  double relative_tolerance = 1e-12;  ///< [-] the integrator's, for the map (tighter than a simulation's)
  double absolute_tolerance = 1e-14;  ///< [-] likewise
  int guess_orbits = 60;  ///< [-] iterates of P from the given state whose points are fitted for the first guess
  int lyapunov_iterates = 40000;  ///< [-] iterates of the circle map for the exponents and the mean (a complex pair's
                                  ///< exponents converge as 1/iterates)
  double samples_per_orbit = 100.0;  ///< [-] the statistics' samples along each orbit
  void validate() const;             ///< throws std::invalid_argument naming the field, its range and the value
};

enum class TorusTermination {
  converged,      ///< the node residual and the error between nodes both met
  newton_failed,  ///< Newton did not converge (the torus may not be a graph over the spin angle, or may not exist)
  not_resolved,   ///< converged at the nodes, but the error between them stayed over off_node_tolerance at max_nodes
};
[[nodiscard]] const char* to_string(TorusTermination t);

struct InvariantTorus {
  TorusTermination termination = TorusTermination::newton_failed;
  std::string message;                                  ///< what happened, in words
  int nodes = 0;                                        ///< [-] M
  int newton_iterations = 0;                            ///< [-] over every node count
  double residual = 0.0;                                ///< [-] largest at the nodes
  double off_node_error = 0.0;                          ///< [-] largest halfway between the nodes
  Eigen::Quaterniond reference_AC{1.0, 0.0, 0.0, 0.0};  ///< R_c, body to inertial
  double orbit_rate = 0.0;                              ///< [rad/s] omega_o, the rates' scale in y
  std::vector<double> theta;                            ///< [rad] the nodes' spin angles
  std::vector<Eigen::Matrix<double, 5, 1>> y;           ///< [rad; -] K at the nodes: (a, b, omega_A / omega_o)
  std::vector<Eigen::Vector3d> n_L;                     ///< [-] the sail normal at each node (t = 0)
  double rotation_number = 0.0;              ///< [turns/orbit] the spin angle's mean advance per orbit (a lift)
  double tangent_exponent = 0.0;             ///< [1/orbit] along the circle (0 unless the circle is phase-locked)
  std::vector<double> normal_exponents;      ///< [1/orbit] the five normal Lyapunov exponents, largest first
  bool stable = false;                       ///< every normal exponent below zero
  double pointing_error_mean = 0.0;          ///< [rad] time average over the torus
  double pointing_error_max = 0.0;           ///< [rad] over the torus
  double pointing_error_peak_to_peak = 0.0;  ///< [rad] max - min over the torus
  double cone_mean = 0.0;                    ///< [rad] time average over the torus of the cone angle beta of n in L
  std::vector<double> spin_advance;          ///< [rad] theta' - theta at the nodes (continuous from node to node):
                                             ///< the circle map's increment, which torus_time_average iterates
  long rhs_evaluations = 0;                  ///< [-] right-hand sides of every orbit integrated
};

/// The invariant circle of the once-per-orbit map through (near) `near_torus`, a state at t = 0
/// after a transient; the pointing error is measured from `reference_L` (L components, t = 0).
/// Throws std::invalid_argument for bad options. A torus that cannot be computed is a result
/// (termination newton_failed), not an exception.
[[nodiscard]] InvariantTorus invariant_torus(const sim::Plant& plant, const sim::State& near_torus,
                                             const Eigen::Vector3d& reference_L,
                                             const InvariantTorusOptions& options = {});

/// The circle of `plant` by Newton from `guess` (a torus of a neighbouring plant, or its nodes
/// extrapolated): on guess's chart (reference_AC) from its node values y, with its node count to
/// start. No simulation first: the continuation's step. Throws std::invalid_argument for bad
/// options or a guess without an odd number (>= 5) of nodes.
[[nodiscard]] InvariantTorus invariant_torus_from(const sim::Plant& plant, const InvariantTorus& guess,
                                                  const Eigen::Vector3d& reference_L,
                                                  const InvariantTorusOptions& options = {});

/// A time average over the torus, and its cost.
struct TorusAverage {
  double value = 0.0;        ///< in per_orbit's unit
  long rhs_evaluations = 0;  ///< [-] of the 3M orbits it integrated
};

/// The time average along the torus of a quantity whose mean over one orbit is
/// per_orbit(trajectory): the trajectory of one orbit from a point of the circle at t = 0, with
/// options.samples_per_orbit + 1 samples uniform in time (the first is the start's, which is the
/// last of the orbit before). It is evaluated at 3M points of the circle, interpolated, and
/// averaged over options.lyapunov_iterates iterates of the circle map from theta = 0: the
/// Birkhoff average that gives the torus's own pointing-error mean. per_orbit is called from
/// several threads at once. Throws std::invalid_argument for bad options or a torus that did not
/// converge (it has no circle map).
[[nodiscard]] TorusAverage torus_time_average(const sim::Plant& plant, const InvariantTorus& torus,
                                              const InvariantTorusOptions& options,
                                              const std::function<double(const sim::Trajectory&)>& per_orbit);

/// A family of plants along a scalar parameter p (in its own unit), and the reference the
/// pointing error is measured from at each value: what a continuation of tori in p changes.
struct TorusFamily {
  std::function<sim::Plant(double)> plant_at;
  std::function<Eigen::Vector3d(double)> reference_at;
};

/// One point of a pseudo-arclength continuation of tori. The unknowns are the node values y (5M,
/// on the chart of the torus the step started from) and q = p / parameter_scale; the tangent is
/// in that order, a unit vector in the weighted norm |z|^2 = |y|^2 / M + q^2 (the nodes' mean
/// square against the parameter, so that M does not weigh the shape against p).
struct TorusArclengthPoint {
  bool converged = false;
  std::string message;      ///< what happened, in words
  double parameter = 0.0;   ///< p, in the family's own unit
  InvariantTorus torus;     ///< when converged; with its stability and statistics when the step was asked to finish
  Eigen::VectorXd tangent;  ///< [-] the unit tangent there, oriented along the branch (5M + 1)
  int iterations = 0;       ///< [-] Newton iterations
};

/// The arclength unknowns of torus t at parameter p: (its node values y, flattened; p / parameter_scale).
[[nodiscard]] Eigen::VectorXd torus_branch_point(const InvariantTorus& t, double p, double parameter_scale);

/// The branch's unit tangent at torus `at` of family.plant_at(p): the null vector of the
/// collocation equations' Jacobian in (y, q), bordered by `orient` (5M + 1: a previous tangent
/// or a secant), which fixes its sign (a positive weighted product with `orient`). Throws
/// std::invalid_argument for bad options, a torus without an odd number (>= 5) of nodes, or an
/// `orient` of the wrong size.
[[nodiscard]] Eigen::VectorXd torus_branch_tangent(const TorusFamily& family, const InvariantTorus& at, double p,
                                                   double parameter_scale, const Eigen::VectorXd& orient,
                                                   const InvariantTorusOptions& options = {});

/// One pseudo-arclength step from torus `from` at p_from along `tangent`, of length ds in the
/// weighted norm: Newton on the collocation equations and the arclength condition
/// tangent . (z - z_from) = ds (Keller's), the parameter an unknown, so that it passes a fold of
/// tori, where a natural-parameter step cannot. The node count stays that of `from` (the error
/// between the nodes is measured: not_resolved when over options.off_node_tolerance). With
/// `finish`, a converged torus gets its stability and statistics (the costly part); without, its
/// nodes, residual and tangent only. Throws std::invalid_argument as torus_branch_tangent.
[[nodiscard]] TorusArclengthPoint torus_arclength_step(const TorusFamily& family, const InvariantTorus& from,
                                                       double p_from, const Eigen::VectorXd& tangent, double ds,
                                                       double parameter_scale, bool finish,
                                                       const InvariantTorusOptions& options = {});

/// [rad/s] the torus's second frequency, the spin angle's: 2 pi rotation_number / T.
[[nodiscard]] inline double spin_frequency(const InvariantTorus& t) {
  return t.rotation_number * t.orbit_rate;
}

/// The state on the circle (t = 0) at spin angle theta [rad]: K(theta) interpolated.
[[nodiscard]] sim::State torus_state(const InvariantTorus& torus, double theta);
/// The spin angle [rad] of a state in the torus's chart: its attitude's rotation about n.
[[nodiscard]] double torus_angle(const InvariantTorus& torus, const sim::State& x);

/// The weights w_j(theta) of the trigonometric interpolant through M (odd) equally spaced nodes,
/// K(theta) = sum_j w_j(theta) K_j, and their derivatives dw_j/dtheta.
void trig_weights(int m, double theta, Eigen::VectorXd& w, Eigen::VectorXd& dw);

}  // namespace sailcone::periodic
