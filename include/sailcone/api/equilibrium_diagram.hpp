// sailcone façade — the complete diagram of equilibria of a `simulate` config in any scalar
// config key (`continue --all-branches`): every equilibrium at `from` (or the one `start`
// names) traced by the piecewise-smooth continuation of numeric/equilibrium_branches, with its
// folds, branch points, Hopf points, border collisions and crossings, and a switch onto every
// branch born at one. The autonomous case only (the sun on or against the orbit normal, a
// circular orbit, no torque misalignment): there the responses are equilibria of V_2 (Eq. 34)
// plus the control potential (Eq. 68), with the damping of Eq. (66).
#pragma once

#include <string>
#include <vector>

#include "sailcone/api/continuation.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/numeric/equilibrium_branches.hpp"

namespace sailcone {

struct EquilibriumDiagramResult {
  std::string parameter;  ///< the config key continued
  double from = 0.0;      ///< in its unit
  double to = 0.0;
  numeric::EquilibriumDiagram diagram;
  /// Each branch point's equilibrium id ("III.A.1+", "I.A", or "other"), by geometry alone
  /// (numeric::classify_normal), per branch.
  std::vector<std::vector<std::string>> ids;
  /// Each branch's ids in the order it passes them ("III.A.1+ / III.A.1-").
  std::vector<std::string> labels;
  std::vector<std::string> starts;  ///< the ids of the equilibria it started from
};

/// The id of an equilibrium normal by geometry: the paper's type with the sign of cos beta for
/// type III ("III.B(+pi/2)-"), "other" for a shape the paper has no name for.
[[nodiscard]] std::string equilibrium_id_of(const Eigen::Vector3d& n_L);

/// The equilibrium problem of a simulate config (the potential, the torques on the body, the
/// spin and the damping). Throws input_error, naming the key, for a config that is not
/// autonomous or has a misaligned control torque.
[[nodiscard]] numeric::EquilibriumProblem equilibrium_problem(const config::SimulationSpec& spec);

/// Every branch of equilibria reachable from the start of options (`start`: an equilibrium id
/// of the config at `from`; empty: every equilibrium there) in options.parameter over
/// [from, to]. Uses options.parameter, from, to, max_points (per branch), max_step (capped at
/// 0.02: arclength in radians of n and fractions of |to - from|), start and progress. Throws
/// input_error for a config that is not autonomous (naming the key), an unknown key or a value
/// outside its range, a start that is not an equilibrium id or names none at `from` (with the
/// ids there).
[[nodiscard]] EquilibriumDiagramResult continue_all_branches(const config::SimulationDocument& config,
                                                             const ContinuationOptions& options);

}  // namespace sailcone
