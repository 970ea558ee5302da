// sailcone — every branch of equilibria of the sail normal reachable from given starts, traced
// in one scalar parameter by pseudo-arclength continuation of the critical points of the
// effective potential U (V_2 of Eq. 34 as a torque balance, Eq. 16), as a piecewise-smooth
// system: U's signed-quadratic terms (aerodynamic Eq. 35, solar Eq. 36, control Eq. 68) have a
// kink where n.a = 0 (docs/corrections.md §11), and the types I and III.B of Eqs. (28)-(31)
// lie on the kink n.v = 0 for every spin. Each smooth piece is one sign of every kinked term
// (model::Branch); the events are those of AUTO-07p / MatCont (smooth) and of the
// piecewise-smooth literature (di Bernardo et al., Piecewise-smooth Dynamical Systems, 2008):
//  * fold: the tangent's parameter component changes sign;
//  * branch_point: det of the Jacobian bordered by the tangent changes sign (smooth pieces);
//    on a branch that lies on a kink (sliding along it), the one-sided Jacobians of both
//    sides become singular together with a null vector along the kink;
//  * hopf: the bialternate test function prod_{i<j} (lambda_i + lambda_j) of the damped
//    linearization changes sign at a complex pair (with full damping and torques from a
//    potential it cannot happen: Kelvin-Tait-Chetaev; the test is kept so that no verdict
//    rests on that argument);
//  * border_collision: a branch that lies on a kink meets a branch of one side's smooth
//    extension (one one-sided Jacobian singular, its null vector across the kink): a branch
//    leaves the kink into that side; the same event seen from the leaving branch when it
//    comes back to the kink;
//  * border_crossing: a branch passes through a kink and continues on the other side with
//    the parameter moving on (persistence); nonsmooth_fold: it turns back there.
// Every event is located by Illinois-bisection in arclength on its test function, and the
// branches that emerge at a branch point or a border collision are switched onto (the null
// direction of the one-sided Jacobian that is not the branch's own tangent), each traced
// once. The stability of every point is the damped eigenvalue verdict over every one-sided
// branch at it (numeric/stability), none of it from the closed forms.
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/potential.hpp"

namespace sailcone::numeric {

/// The equilibrium problem at one value of the parameter.
struct EquilibriumProblem {
  /// The torques on the body (environment, possibly plus the control potential): the
  /// eigenvalues' source. Its terms come first in `potential`, in the same order.
  model::Potential torque_source;
  /// U: torque_source plus the inertia and spin terms of V_2 (model::effective_potential_terms).
  model::Potential potential;
  model::Coefficients coefficients;
  double omega_n = 0.0;       ///< [rad/s] inertial spin
  double damping_gain = 0.0;  ///< [N m s/rad] k_d of Eq. (66), > 0
  /// A name for each signed-quadratic term's kink ("n.v", "n.s", "n.n_o"), by term index.
  std::array<std::string, model::max_potential_terms> kink_names{};
};

/// The problem at a value of the parameter (in its own unit). Throws std::invalid_argument
/// for a value outside the parameter's valid range: a failed step, never a branch point.
using ProblemAt = std::function<EquilibriumProblem(double)>;

struct EquilibriumBranchOptions {
  double from = 0.0;  ///< the parameter's range, in its own unit
  double to = 1.0;
  std::size_t max_points = 2000;  ///< [-] per branch
  /// [-] the longest step in arclength: radians of n and fractions of |to - from| together.
  double max_step = 0.02;
  double min_step = 1e-9;          ///< [-] below it a branch stops
  std::size_t max_branches = 100;  ///< [-] branches traced at most
  /// Called with (branches traced, branches known) after each branch; optional.
  std::function<void(std::size_t, std::size_t)> progress;
  void validate() const;  ///< throws std::invalid_argument naming the field
};

struct EquilibriumBranchPoint {
  double parameter;                  ///< in the parameter's unit
  Eigen::Vector3d n_L;               ///< [-] unit normal in L
  equilibria::Verdict verdict;       ///< damped eigenvalues over every one-sided branch
  double max_real_part;              ///< [-] largest Re(lambda)/omega_o there
  double min_hessian;                ///< [N m] smallest tangent-Hessian eigenvalue of U there
  std::optional<std::size_t> event;  ///< the event located at this point
};

struct EquilibriumBranch {
  std::vector<EquilibriumBranchPoint> points;
  std::vector<std::string> sliding;       ///< the kinks the branch lies on ("n.v")
  std::optional<std::size_t> from_event;  ///< where it was switched onto; none for a start
  std::string stop_reason;
};

struct BranchEvent {
  /// fold, branch_point, hopf, border_collision, border_crossing or nonsmooth_fold.
  std::string type;
  double parameter;                               ///< where it was located, in the parameter's unit
  Eigen::Vector3d n_L;                            ///< [-]
  std::string kink;                               ///< the kink of a piecewise-smooth event ("n.v"); empty otherwise
  std::size_t branch;                             ///< the branch it was located on
  std::vector<std::size_t> branches;              ///< every branch through it (switched onto or arriving)
  std::vector<std::complex<double>> eigenvalues;  ///< [-] / omega_o, hopf only
};

struct EquilibriumDiagram {
  std::vector<EquilibriumBranch> branches;
  std::vector<BranchEvent> events;
  std::string stop_reason;  ///< "every reachable branch traced" or why it stopped
};

/// Traces every branch reachable from the equilibria `starts_L` at `from` (each is refined by
/// Newton there first; a start that is no equilibrium throws std::invalid_argument naming
/// `start`). Single-threaded (the problem is built on the calling thread only).
[[nodiscard]] EquilibriumDiagram trace_equilibrium_branches(const ProblemAt& problem,
                                                            const std::vector<Eigen::Vector3d>& starts_L,
                                                            const EquilibriumBranchOptions& options);

}  // namespace sailcone::numeric
