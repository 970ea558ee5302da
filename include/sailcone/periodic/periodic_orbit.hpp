// sailcone — periodic attitude responses of the forced reduced dynamics
// (periodic/forced_system) and their Floquet stability. The responses the paper shows only
// as simulations: the orbit normal away from the sun (Sec. V.D, Figs. 8-9) and misaligned
// control torques (Fig. 10, rotation part).
//
// Method (as in AUTO-07p / MatCont / BifurcationKit for forced systems, here on the sphere):
//  * Multiple shooting over one period k T (T the orbit period, k = 1 or a subharmonic), M
//    segments per period. Each node is a point of the reduced state space written in a
//    chart centred on it: n by the gnomonic (tangent-plane) chart, so there is no
//    singularity at beta = 0 or pi; omega_BL by its coordinates in the tangent plane; the
//    spin omega_n when the spin control (65) makes it a state. Newton on the block-cyclic
//    matching conditions, with a backtracking line search.
//  * The segment Jacobians from the variational equations, integrated with the state (the
//    right-hand side's exact directional derivatives; the columns' error held to 300x the
//    state's tolerance); the monodromy matrix is their product.
//  * The integrator: Runge-Kutta-Fehlberg 7(8) where the torques are smooth, each step that
//    crosses a kink of |n.v|, |n.s|, |n.n_o| taken again by Dormand-Prince 5(4) (RKF78's error
//    estimate, from four of its stages, does not see a kink), and every segment cut at the
//    shadow's entry and exit (a jump of the solar torque). Dopri5 alone where the density
//    varies along the orbit through a table (docs/explanation/periodic.md).
//  * Newton is inexact and chord: far from the solution the integrator's tolerances follow the
//    residual, and a factorized Jacobian is reused while each step halves the residual; the
//    monodromy is always evaluated at the converged nodes to the full tolerances.
//  * Floquet multipliers: its eigenvalues. Stable when every non-trivial multiplier has
//    |mu| < 1 - marginal_tolerance, unstable when one has |mu| > 1 + marginal_tolerance,
//    marginal otherwise. Trivial multipliers: with the spin control off, omega_n is
//    conserved (no torque along n); it is a parameter of the response, not a state, and its
//    multiplier is exactly 1 (listed in `trivial`). The forced system (sun off the normal) has
//    no phase invariance and hence no other trivial multiplier; with the sun on the normal the
//    orbit-periodic responses found are equilibria, whose multipliers are exp(lambda T) of
//    the damped linearization (numeric/stability).
// Kinks (docs/corrections.md §11): the aerodynamic torque has a kink where n.v = 0; a response that crosses
// it is found all the same (the flow is Lipschitz), but its multipliers then come from a
// piecewise-smooth flow and the central differences straddle the kink (stated per response:
// `crosses_kink`).
#pragma once

#include <complex>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/periodic/forced_system.hpp"

namespace sailcone::periodic {

struct PeriodicOptions {
  int subharmonic = 1;                ///< [-] look for a response of period k T, k in [1, 8]
  int segments = 8;                   ///< [-] shooting segments per orbit period, in [1, 64]
  int max_iterations = 25;            ///< Newton iterations
  double tolerance = 1e-11;           ///< [-] matching residual (rad; rates / omega_o)
  double relative_tolerance = 1e-11;  ///< integrator
  double absolute_tolerance = 1e-13;  ///< integrator, on the scaled state
  double marginal_tolerance = 1e-6;   ///< [-] |mu| within 1 +- this is marginal
  std::size_t samples = 360;          ///< [-] uniform samples over one period for the statistics
  /// Called after each Newton evaluation with (iteration, max-norm residual); optional.
  std::function<void(int, double)> trace;
  void validate() const;  ///< throws std::invalid_argument naming the field
};

/// One uniform sample of a response.
struct ResponseSample {
  double t;               ///< [s] from the start of the period (orbit angle 0)
  double beta;            ///< [rad]
  double phi;             ///< [rad]
  Eigen::Vector3d n_L;    ///< [-]
  double pointing_error;  ///< [rad] from the reference
};

enum class Termination { converged, no_convergence, diverged };

struct PeriodicOrbit {
  Termination termination = Termination::no_convergence;
  int iterations = 0;
  double newton_residual = 0.0;  ///< [-] max-norm of the matching conditions at the end
  double period = 0.0;           ///< [s] k T
  int subharmonic = 1;
  std::vector<ReducedState> nodes;                ///< at orbit angles 2 pi k i / (M k)
  Eigen::MatrixXd monodromy;                      ///< [-] in the chart at node 0 (scaled coordinates)
  std::vector<std::complex<double>> multipliers;  ///< non-trivial, by |mu| descending
  std::vector<std::string> trivial;               ///< each trivial multiplier (value 1) and why
  equilibria::Verdict verdict = equilibria::Verdict::marginal;
  double max_multiplier_modulus = 0.0;  ///< [-]
  bool crosses_kink = false;            ///< n.v changes sign along the response (docs/corrections.md §11)
  /// One period, options.samples uniform, from the system and options the response was solved
  /// with (the kink check's); pointing errors from +y_L. referenced_samples re-measures them.
  std::vector<ResponseSample> samples;
  [[nodiscard]] bool converged() const { return termination == Termination::converged; }
};

/// Newton from `guess` (taken as the state at orbit angle 0; the other nodes are found by
/// integrating from it). With the spin control off, guess.omega_n is kept.
[[nodiscard]] PeriodicOrbit find_periodic_orbit(const ForcedSystem& system, const ReducedState& guess,
                                                const PeriodicOptions& options = {});

/// Newton from every node of a known response (the previous point of a continuation); a
/// single node (an equilibrium) is used at every node.
[[nodiscard]] PeriodicOrbit refine_periodic_orbit(const ForcedSystem& system, const std::vector<ReducedState>& nodes,
                                                  const PeriodicOptions& options = {});

/// refine_periodic_orbit's Newton alone: the same nodes, termination and residual, without the
/// monodromy, the multipliers, the verdict and the samples (empty or default). For the points
/// of a continuation that only carry the nodes to the next one: at a converged point the
/// monodromy costs a Jacobian evaluation, and the samples an integration of the period.
[[nodiscard]] PeriodicOrbit converge_nodes(const ForcedSystem& system, const std::vector<ReducedState>& nodes,
                                           const PeriodicOptions& options = {});

/// Uniform samples over one period of a converged response, with the pointing error from
/// reference_L [-].
[[nodiscard]] std::vector<ResponseSample> sample_response(const ForcedSystem& system, const PeriodicOrbit& orbit,
                                                          const Eigen::Vector3d& reference_L,
                                                          const PeriodicOptions& options = {});

/// The response's own samples (PeriodicOrbit::samples) with the pointing error from
/// reference_L: the same numbers as sample_response with the system and options it was solved
/// with, without integrating the period again.
[[nodiscard]] std::vector<ResponseSample> referenced_samples(const PeriodicOrbit& orbit,
                                                             const Eigen::Vector3d& reference_L);

/// The pointing error over a response's samples (uniform in time), and its mean cone angle.
struct PointingStatistics {
  double mean = 0.0;          ///< [rad]
  double max = 0.0;           ///< [rad]
  double peak_to_peak = 0.0;  ///< [rad]
  double cone_mean = 0.0;     ///< [rad] mean beta
};
[[nodiscard]] PointingStatistics pointing_statistics(const std::vector<ResponseSample>& samples);

/// The period map of a response in the chart at its node 0 (the coordinates its monodromy is
/// in): y -> the chart coordinates, one period (k T) later, of node 0 displaced by y. Its fixed
/// point is y = 0 and its Jacobian there the monodromy (what the Neimark-Sacker coefficient
/// differentiates further). Integrated at 1/100 of the options' tolerances (third differences
/// of it amplify its error).
[[nodiscard]] Eigen::VectorXd period_map(const ForcedSystem& system, const PeriodicOrbit& orbit,
                                         const Eigen::VectorXd& y, const PeriodicOptions& options = {});

/// The state after integrating from z at orbit angle u0 [rad] to u1 [rad].
[[nodiscard]] ReducedState propagate(const ForcedSystem& system, const ReducedState& z, double u0, double u1,
                                     const PeriodicOptions& options = {});

[[nodiscard]] std::string_view termination_text(Termination t);

// The building blocks, for continuation (api/continuation): the matching conditions at given
// nodes, in charts centred on them.
struct ShootingEquations {
  Eigen::VectorXd residual;   ///< [-] nodes x dim, end of segment i in node i+1's chart
  Eigen::MatrixXd jacobian;   ///< d residual / d (chart coordinates of every node); empty without
  Eigen::MatrixXd monodromy;  ///< product of the segment Jacobians (with the Jacobian)
  bool finite = true;
};
/// dim = 5 with the spin control on (omega_n a state), 4 without.
[[nodiscard]] int shooting_dimension(const ForcedSystem& system);
/// Nodes expected: options.segments * options.subharmonic, at orbit angles 2 pi k i / count.
[[nodiscard]] ShootingEquations shooting_equations(const ForcedSystem& system, const std::vector<ReducedState>& nodes,
                                                   const PeriodicOptions& options, bool with_jacobian);
/// The nodes displaced by delta (dim per node) in their own charts.
[[nodiscard]] std::vector<ReducedState> displace_nodes(const ForcedSystem& system,
                                                       const std::vector<ReducedState>& nodes,
                                                       const Eigen::VectorXd& delta);
/// Whether each node of `a` has its chart built on the same axis of L as the node of `b` at its
/// place (the axis least aligned with n). Where one does not, the chart's basis has jumped (a
/// quarter turn, or a swap) between them, and chart coordinates of one are not those of the
/// other: a vector is carried across with transport_displacement.
[[nodiscard]] bool same_chart_axes(const std::vector<ReducedState>& a, const std::vector<ReducedState>& b);
/// delta (dim per node), a displacement in the charts of `from`'s nodes, as the same
/// displacements of n, omega_BL and omega_n in the charts of `to`'s nodes (projected on their
/// tangent planes).
[[nodiscard]] Eigen::VectorXd transport_displacement(const ForcedSystem& system, const std::vector<ReducedState>& from,
                                                     const std::vector<ReducedState>& to, const Eigen::VectorXd& delta);
/// delta itself where every node of `from` and `to` has its chart on the same axis (the charts
/// then differ by a turn of the order of a step, which a predictor-corrector absorbs), else
/// transport_displacement: what a continuation does with a vector it carries from point to point.
[[nodiscard]] Eigen::VectorXd carry_displacement(const ForcedSystem& system, const std::vector<ReducedState>& from,
                                                 const std::vector<ReducedState>& to, const Eigen::VectorXd& delta);
/// The chart coordinates of `nodes` in the charts of `base`'s nodes: the inverse of
/// displace_nodes (displace_nodes(base, chart_coordinates(base, x)) is x).
[[nodiscard]] Eigen::VectorXd chart_coordinates(const ForcedSystem& system, const std::vector<ReducedState>& base,
                                                const std::vector<ReducedState>& nodes);
/// The converged response at `nodes`, from equations evaluated there with the Jacobian:
/// multipliers, verdict, kink flag.
[[nodiscard]] PeriodicOrbit orbit_at(const ForcedSystem& system, const std::vector<ReducedState>& nodes,
                                     const ShootingEquations& equations, const PeriodicOptions& options);

}  // namespace sailcone::periodic
