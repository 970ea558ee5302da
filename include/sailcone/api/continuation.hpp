// sailcone façade — pseudo-arclength continuation of a periodic response
// (periodic/periodic_orbit) in any scalar config key, with the detection and location of its
// bifurcations (as AUTO-07p and BifurcationKit do for periodic orbits, here on the sphere):
//  * fold: the parameter's component of the branch tangent changes sign (a multiplier
//    through +1); the branch is followed through it;
//  * period doubling: a real multiplier through -1;
//  * Neimark-Sacker: a complex pair through the unit circle; with the sun on the normal the
//    responses are equilibria and this is a Hopf point (mu = exp(lambda T): a complex pair of
//    eigenvalues through the imaginary axis).
// Each is located by bisection in arclength between the two branch points that bracket it,
// to 1/1024 of that step, then by linear interpolation of the test function (the tangent's
// parameter component, or |mu| - 1 of the crossing multiplier) within the last bracket.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sailcone/api/periodic_analysis.hpp"

namespace sailcone {

struct ContinuationOptions {
  std::string parameter;          ///< config key path, e.g. simulation.imperfections.sun_offset_deg
  double from = 0.0;              ///< in the key's own unit
  double to = 0.0;
  std::size_t max_points = 200;   ///< [-] 2 to 10000 branch points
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
  /// Stop at the first bifurcation found (once it is located).
  bool stop_at_first_bifurcation = false;
  /// Called with (per mille of the range or of max_points covered, 1000) before each step and
  /// at the end; optional (the CLI's progress bar).
  std::function<void(std::size_t, std::size_t)> progress;
  void validate() const;          ///< throws std::invalid_argument naming the field
};

struct BranchPoint {
  double parameter;                     ///< the key's value there
  periodic::PeriodicOrbit orbit;
  double pointing_error_mean;           ///< [rad]
  double pointing_error_max;            ///< [rad]
  double pointing_error_peak_to_peak;   ///< [rad]
  double beta_mean;                     ///< [rad]
};

struct Bifurcation {
  std::string type;        ///< fold, period_doubling, neimark_sacker, hopf
  double parameter;        ///< where it was located
  std::size_t point;       ///< it lies between branch points point - 1 and point
  std::vector<std::complex<double>> multipliers;  ///< at the located point
};

struct ContinuationResult {
  std::vector<BranchPoint> points;
  std::vector<Bifurcation> bifurcations;
  std::string start;        ///< which response was continued
  std::string stop_reason;  ///< "reached the end", "max_points", or why it stopped
  bool autonomous;
  Eigen::Vector3d reference_L;   ///< [-] the pointing errors' reference
};

/// `config` is a simulate config (JSON), `origin` its name for messages. Throws
/// std::invalid_argument for a key that does not exist or is not a number, a value outside the
/// key's range, or a branch whose first points estimate more right-hand sides than
/// simulation.max_rhs_evaluations; std::runtime_error when there is no periodic response at
/// `from`, and periodic::budget_exceeded when the work passes 4 times that limit.
[[nodiscard]] ContinuationResult continue_response(const nlohmann::json& config, const std::string& origin,
                                                   const ContinuationOptions& options);

/// The config with the key at `path` set to `value` (intermediate objects created).
[[nodiscard]] nlohmann::json with_parameter(const nlohmann::json& config, const std::string& path, double value);

}  // namespace sailcone
