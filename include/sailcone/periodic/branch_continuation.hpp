// sailcone — pseudo-arclength continuation of a periodic response (periodic/periodic_orbit) in
// one scalar parameter of the plant, with the detection and location of its bifurcations (as
// AUTO-07p and BifurcationKit do for periodic orbits, here on the sphere):
//  * fold: the parameter's component of the branch tangent changes sign (a multiplier
//    through +1); the branch is followed through it;
//  * branch point: a real multiplier through +1 while the parameter's component of the tangent
//    keeps its sign (the branch passes through: another branch crosses it there, a pitchfork
//    where a symmetry holds; the branches that cross are traced by `continue --all-branches`);
//  * period doubling: a real multiplier through -1;
//  * Neimark-Sacker: a complex pair through the unit circle; with the sun on the normal the
//    responses are equilibria and this is a Hopf point (mu = exp(lambda T): a complex pair of
//    eigenvalues through the imaginary axis).
// Each is located by bisection in arclength between the two branch points that bracket it,
// to 1/1024 of that step, then by linear interpolation of the test function (the tangent's
// parameter component, or |mu| - 1 of the crossing multiplier) within the last bracket.
// The parameter enters only through `PlantAt`, the plant at a value of it: the engine knows no
// config file (the config layer builds that setter from a key path, config/simulation_document).
#pragma once

#include <complex>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/periodic/periodic_orbit.hpp"
#include "sailcone/periodic/rhs_budget.hpp"
#include "sailcone/sim/attitude_dynamics.hpp"

namespace sailcone::periodic {

/// The plant at a value of the continued parameter (in that parameter's own unit). Throws
/// std::invalid_argument for a value outside the parameter's valid range: the continuation
/// treats that as a failed step, never as a point of the branch.
using PlantAt = std::function<sim::Plant(double)>;

struct BranchOptions {
  std::string parameter;  ///< the parameter's name, for messages (a config key path)
  double from = 0.0;      ///< in the parameter's own unit
  double to = 0.0;
  std::size_t max_points = 200;  ///< [-] 2 to 10000 branch points
  /// [-] the longest arclength step, as a fraction of |to - from|; steps grow by 1.3 up to it.
  double max_step = 0.1;
  PeriodicOptions solver;
  bool stop_at_first_bifurcation = false;
  /// [-] the right-hand sides the whole branch may need: estimated after its first points and
  /// refused (input_error naming simulation.max_rhs_evaluations) above it.
  double max_rhs_evaluations = 1e9;
  /// Called with (per mille of the range or of max_points covered, 1000) before each step and
  /// at the end; optional.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct BranchPoint {
  double parameter;  ///< the parameter's value there
  PeriodicOrbit orbit;
  double pointing_error_mean;          ///< [rad]
  double pointing_error_max;           ///< [rad]
  double pointing_error_peak_to_peak;  ///< [rad]
  double beta_mean;                    ///< [rad]
};

struct Bifurcation {
  std::string type;   ///< fold, nonsmooth_fold, branch_point, period_doubling, neimark_sacker, hopf
  double parameter;   ///< where it was located
  std::size_t point;  ///< it lies between branch points point - 1 and point
  std::vector<std::complex<double>> multipliers;  ///< at the located point
  /// A nonsmooth fold: the kink function ("n.v", "n.s", "n.n_o") whose zero the response
  /// reaches where the branch turns. A turn there has no multiplier at +1: the shooting
  /// equations are not smooth on the kink, and the branch on its far side is the one that comes
  /// back (a piecewise-smooth fold, di Bernardo et al. 2008, Ch. 5). Empty otherwise.
  std::string kink;
  /// A Hopf point of the autonomous case: the first Lyapunov coefficient there
  /// (periodic/hopf_criticality) and its verdict (supercritical, subcritical, degenerate).
  std::optional<double> lyapunov_coefficient;
  std::string criticality;
  /// A Neimark-Sacker point of the forced case: the coefficient d of the period map's normal
  /// form (numeric/neimark_sacker_coefficient; < 0 supercritical: a small stable torus; > 0
  /// subcritical), in the chart at node 0, and the strong resonance (1:1 ... 1:4) it is near,
  /// if any (criticality then says "resonance 1:k" and d is not meaningful).
  std::optional<double> neimark_sacker_coefficient;
  std::string resonance;
  /// A period doubling: the coefficient c of the period map's flip normal form
  /// (numeric/period_doubling_coefficient; > 0 supercritical: a stable response of twice the
  /// period past the point; < 0 subcritical: the state leaves), in the chart at node 0.
  std::optional<double> period_doubling_coefficient;
  /// A period doubling: the located response's nodes, and the direction in the chart at node 0
  /// of the multiplier at -1 (|v| = 1): where the response of twice the period branches off.
  std::vector<ReducedState> nodes;
  Eigen::VectorXd critical_direction;
};

struct Branch {
  std::vector<BranchPoint> points;
  std::vector<Bifurcation> bifurcations;
  std::string stop_reason;  ///< "reached the end", "max_points", or why it stopped
};

/// Follows one branch from `from` to `to`. Construct, `start` from a response's nodes, then
/// `follow`. Single-threaded (the plant setter is called on the calling thread only).
class BranchContinuation {
 public:
  /// Throws what ForcedSystem throws for a plant it cannot reduce (a tilt, an asymmetric body).
  BranchContinuation(PlantAt plant_at, BranchOptions options);
  ~BranchContinuation();
  BranchContinuation(const BranchContinuation&) = delete;
  BranchContinuation& operator=(const BranchContinuation&) = delete;

  /// Sun on the normal, no misalignment: the responses are equilibria.
  [[nodiscard]] bool autonomous() const;
  /// Newton at `from` from these nodes (a response there or at a neighbouring plant). False
  /// when it does not converge: the caller chooses another start.
  [[nodiscard]] bool start(const std::vector<ReducedState>& nodes);
  /// The branch from the started point; the pointing errors are measured from `reference_L`.
  /// `budget` is the caller's bound on the whole job (its count, from before the start was
  /// searched, is what the estimate after the first points extrapolates).
  [[nodiscard]] Branch follow(const Eigen::Vector3d& reference_L, const RhsBudget& budget);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sailcone::periodic
