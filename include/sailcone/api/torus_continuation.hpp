// sailcone façade — the invariant torus of a quasi-periodic response (a control torque tilted
// away from n, Fig. 10) followed in any scalar config key: `continue` on a config the periodic
// engine refuses. The first torus is found as `periodic` finds it (api/quasi_periodic_response:
// a long simulation, then the invariant circle of the once-per-orbit map from its last state);
// each next one by Newton from the one before (periodic/invariant_torus, warm-started on the
// same chart, the nodes extrapolated from the last two tori). Newton does not need the torus to
// attract, so the branch is followed through a loss of normal stability, which is reported
// where the largest normal Lyapunov exponent crosses zero (located by the secant method).
// Natural-parameter steps while they converge. Where a step fails after its halvings (a fold of
// tori: the branch turns back in the parameter), the continuation goes on by pseudo-arclength
// steps (periodic::torus_arclength_step: the parameter an unknown, Keller's arclength
// condition), from the tangent there, oriented by the last two tori: it passes the fold, which is
// located where the tangent's parameter component vanishes (regula falsi on the step length),
// and follows the branch on until it leaves the range. Paper: Fig. 10's case; the method is the
// torus module's and AUTO-07p's / MatCont's pseudo-arclength continuation.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sailcone/api/quasi_periodic_response.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/periodic/invariant_torus.hpp"

namespace sailcone {

struct TorusContinuationOptions {
  std::string parameter;           ///< config key path, e.g. simulation.controls.damping_gain
  double from = 0.0;               ///< in the key's own unit
  double to = 0.0;                 ///< in the key's own unit
  std::size_t points = 41;         ///< [-] equally spaced values from `from` to `to`, 2 to 2001
  int max_halvings = 6;            ///< [-] halvings of a step whose Newton fails before the branch ends
  double locate_tolerance = 1e-6;  ///< [1/orbit] |largest normal exponent| at a located stability change
  bool geometric = false;          ///< the values spaced by a constant ratio, not a constant difference (both ends > 0)
  bool stop_at_first_loss = false;  ///< end the branch once a loss of stability is located (min-damping)
  /// Where natural steps fail (a fold of tori), go on by pseudo-arclength steps; false: end there.
  bool pseudo_arclength = true;
  std::size_t max_arclength_points = 400;  ///< [-] pseudo-arclength points at most, 1 to 100000
  /// The first torus's long simulation and options (its `torus_options` serve every point).
  QuasiPeriodicOptions start;
  /// Called with (points done, points) after each point; optional (the CLI's progress bar).
  std::function<void(std::size_t, std::size_t)> progress;
  void validate() const;  ///< throws std::invalid_argument naming the field, its range and the value
};

struct TorusBranchPoint {
  double parameter = 0.0;  ///< in the key's own unit
  periodic::InvariantTorus torus;
};

/// Where the torus gains or loses normal stability: the largest normal exponent crosses zero.
struct TorusStabilityChange {
  double parameter = 0.0;     ///< in the key's own unit, located
  bool loses = false;         ///< stable before (in the direction of the continuation), unstable after
  int exponents_at_zero = 1;  ///< [-] 2 when the largest two are a pair (a complex pair of normal multipliers: a torus
                              ///< Neimark-Sacker point), else 1 (a real multiplier: +1 or -1)
  double largest_exponent = 0.0;  ///< [1/orbit] at the located point (0 at a fold, by the fold's condition)
  bool at_fold = false;           ///< at a fold of tori (a real multiplier +1 where the branch turns back)
};

/// A fold of tori: the branch turns back in the parameter, a real normal multiplier at +1 there.
struct TorusFold {
  double parameter = 0.0;          ///< in the key's own unit, where the tangent's parameter component vanishes
  double tangent_parameter = 0.0;  ///< [-] that component at the located point (0 at the fold itself)
  std::size_t after_point = 0;     ///< between points[after_point] and points[after_point + 1]
};

struct TorusContinuationResult {
  std::vector<TorusBranchPoint> points;  ///< in the order of the branch (the parameter turns back at each fold)
  std::vector<TorusStabilityChange> changes;
  std::vector<TorusFold> folds;
  /// Where a natural step failed and pseudo-arclength steps took over: the index of the first
  /// point they found (points.size() when they found none); empty: natural steps all the way.
  std::optional<std::size_t> arclength_from;
  QuasiPeriodicResponse start;  ///< the long simulation at `from` that the first torus came from
  std::string stop_reason;      ///< "reached the end" or why the branch ended
  Eigen::Vector3d reference_L = Eigen::Vector3d::Zero();  ///< [-] the pointing errors' reference
};

/// Follows the invariant torus of the simulate config `config` in options.parameter. Throws
/// std::invalid_argument for a key that does not exist or is not a number, a value outside the
/// key's range, or bad options; std::runtime_error when no torus is found at `from`.
[[nodiscard]] TorusContinuationResult continue_torus(const config::SimulationDocument& config,
                                                     const TorusContinuationOptions& options);

}  // namespace sailcone
