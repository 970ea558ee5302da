// sailcone façade — continuing one periodic response of a `simulate` config in any scalar
// config key: the start (the response the simulation settles on, the one nearest the control
// target, or given nodes) chosen by a periodic analysis (api/periodic_analysis), then the
// pseudo-arclength continuation and the location of its folds, period doublings,
// Neimark-Sacker and Hopf points (periodic/branch_continuation), the key varied through the
// config layer's setter (config/simulation_document).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/periodic/branch_continuation.hpp"
#include "sailcone/periodic/period_doubling_branch.hpp"

namespace sailcone {

struct ContinuationOptions {
  std::string parameter;  ///< config key path, e.g. simulation.imperfections.sun_offset_deg
  double from = 0.0;      ///< in the key's own unit
  double to = 0.0;
  std::size_t max_points = 200;  ///< [-] 2 to 10000 branch points
  /// [-] the longest arclength step, as a fraction of |to - from| (the parameter and the
  /// scaled node coordinates together), in [1e-4, 1]; steps grow by 1.3 up to it.
  double max_step = 0.1;
  periodic::PeriodicOptions solver;
  /// The response to follow. Empty: the one the config's simulation settles on (else the first
  /// stable one) of a full periodic analysis at `from`; given: Newton from these nodes (a
  /// response of a neighbouring config) at `from`, with the analysis only if that fails.
  std::vector<periodic::ReducedState> start_nodes;
  /// Start on the response that continues the unperturbed equilibrium nearest the control
  /// target (controls.target_L), not the simulation's.
  bool start_at_target = false;
  /// The response to start on, chosen by the user (`continue --start`): the id of the
  /// equilibrium it continues ("III.A.2+", as the rest of the tool names them) or its index in
  /// `sailcone periodic`'s list (periodic_orbits) for the config at `from`. Empty: as above.
  std::string start;
  /// Stop at the first bifurcation found (once it is located).
  bool stop_at_first_bifurcation = false;
  /// At every period doubling found, switch onto the branch of responses of twice the period
  /// born there and follow it over the range (`continue --switch-at-period-doubling`).
  bool switch_at_period_doubling = false;
  /// Called with (per mille of the range or of max_points covered, 1000) before each step and
  /// at the end; optional (the CLI's progress bar).
  std::function<void(std::size_t, std::size_t)> progress;
  void validate() const;  ///< throws std::invalid_argument naming the field
};

using BranchPoint = periodic::BranchPoint;
using Bifurcation = periodic::Bifurcation;

/// The branch of period 2 T switched onto at one period doubling of the continued branch.
struct DoubledBranchResult {
  std::size_t bifurcation = 0;  ///< the period doubling's index in ContinuationResult::bifurcations
  std::optional<periodic::DoubledBranch> branch;
  std::string failure;  ///< why there is none, when branch is empty
};

struct ContinuationResult {
  std::vector<BranchPoint> points;
  std::vector<Bifurcation> bifurcations;
  /// With switch_at_period_doubling: one per period doubling, in order.
  std::vector<DoubledBranchResult> doubled_branches;
  std::string start;        ///< which response was continued
  std::string stop_reason;  ///< "reached the end", "max_points", or why it stopped
  bool autonomous;
  Eigen::Vector3d reference_L;  ///< [-] the pointing errors' reference
};

/// Continues a response of the simulate config `config` in options.parameter. Throws
/// std::invalid_argument for a key that does not exist or is not a number, a value outside the
/// key's range, or a branch whose first points estimate more right-hand sides than
/// simulation.max_rhs_evaluations; std::runtime_error when there is no periodic response at
/// `from`, and periodic::budget_exceeded when the work passes 4 times that limit.
[[nodiscard]] ContinuationResult continue_response(const config::SimulationDocument& config,
                                                   const ContinuationOptions& options);

}  // namespace sailcone
