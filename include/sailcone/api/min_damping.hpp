// sailcone façade — the minimum damping gain k_d (Eq. 67's damping term) that keeps the
// target stable under a control-torque misalignment, and the stability boundary in the
// (misalignment rotation, k_d) plane: the paper's "the system is sensitive to torque
// misalignments at low damping gains" (Sec. V.E, Fig. 10), made a number.
//
// Method: the target response (the periodic response, or with the sun on the orbit normal the
// equilibrium, that continues the unperturbed equilibrium nearest the control target) is
// found at the highest gain of the range and continued in simulation.controls.damping_gain
// down to the lowest (api/continuation, pseudo-arclength). The first bifurcation on the way
// down is where the target stops being stable: a Hopf point (autonomous case), a
// Neimark-Sacker point or period doubling (sun off the normal), or a fold, where the target
// ceases to exist. It is located by bisection to 1/1024 of the continuation step and linear
// interpolation of |mu| - 1 inside the last bracket. "Minimum"
// means: stable for every gain from it up to the top of the range.
// On a quasi-periodic config (a torque tilt: Fig. 10's full misalignment) the target is the
// invariant torus the simulation settles on at the top gain, continued down in geometrically spaced
// steps (api/torus_continuation); it is lost where its largest normal Lyapunov exponent
// crosses zero (regula falsi), through a torus Neimark-Sacker point or a real normal multiplier.
// For a boundary, the rotations are taken in order and each one starts from the previous
// one's target response at the top gain (Newton), so the target is followed continuously.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sailcone/api/continuation.hpp"
#include "sailcone/api/torus_continuation.hpp"
#include "sailcone/config/simulation_config.hpp"

namespace sailcone {

struct MinDampingOptions {
  double gain_from = 0.0;  ///< [N m s/rad] lowest k_d searched; 0: gain_to / 1000
  double gain_to = 0.0;    ///< [N m s/rad] highest k_d searched; 0: 10 x the config's k_d
  /// [rad] misalignment rotations about n to sweep (a boundary), in order; empty: the config's own.
  std::vector<double> rotations;
  std::size_t max_points = 400;  ///< [-] branch points per continuation, 2 to 10000
  /// [-] on a quasi-periodic config (a torque tilt): the tori, geometrically spaced from the top gain
  /// down (api/torus_continuation), 2 to 2001
  std::size_t torus_points = 41;
  periodic::PeriodicOptions solver;
  /// Called with (rotations done, rotations) before each rotation and at the end; optional (the
  /// CLI's progress bar; Python's Ctrl-C check).
  std::function<void(std::size_t, std::size_t)> progress;
  void validate() const;  ///< throws std::invalid_argument naming the field
};

enum class MinDampingStatus {
  located,            ///< the target loses stability inside the range: damping_gain_min is set
  stable_over_range,  ///< stable at every gain of the range: k_min <= gain_from
  unstable_at_top,    ///< already unstable (or marginal) at gain_to: k_min > gain_to, if any
  branch_ended        ///< the continuation stopped before gain_from (see stop_reason)
};
[[nodiscard]] std::string_view min_damping_status_text(MinDampingStatus s);

struct MinDampingPoint {
  double misalign_rotation;  ///< [rad] about n, in the spinning body frame C
  MinDampingStatus status;
  std::optional<double> damping_gain_min;  ///< [N m s/rad] when located
  std::string loss;                        ///< how it is lost: hopf, neimark_sacker, period_doubling, fold
  double max_multiplier_at_top;            ///< [-] the target's largest non-trivial |mu| at gain_to
  ContinuationResult branch;  ///< the target continued from gain_to down (for a torus: its start and stop_reason)
  /// Soft or hard, at a Hopf or Neimark-Sacker loss: supercritical (a small stable cycle or torus
  /// appears below the boundary), subcritical, degenerate, or resonance 1:k; empty otherwise.
  std::string criticality;
  /// On a quasi-periodic config: the target's invariant torus continued from gain_to down. (Last,
  /// so that the fields before it keep their order.)
  std::optional<TorusContinuationResult> torus_branch;
};

struct MinDampingResult {
  double gain_from;  ///< [N m s/rad] the range searched
  double gain_to;    ///< [N m s/rad]
  bool autonomous;   ///< sun on the normal: equilibria, Hopf points
  std::vector<MinDampingPoint> points;
  double design_damping_gain = 0.0;  ///< [N m s/rad] the config's k_d, which the figure marks
};

/// The searched range [gain_from, gain_to] [N m s/rad] with the defaults resolved against the
/// config's damping gain. Throws std::invalid_argument (naming gain_to or gain_from) when
/// the config's gain is 0 and no top is given, or the range is empty.
/// The rotations [rad] of a boundary from `from_deg` to `to_deg` [deg] in `points` (2 to 1000)
/// evenly spaced values, both ends included: what `min-damping --rotation-from --rotation-to
/// --points` and sailcone.min_damping sweep. Throws std::invalid_argument naming `points`.
[[nodiscard]] std::vector<double> rotation_sweep(double from_deg, double to_deg, std::size_t points);

[[nodiscard]] std::pair<double, double> damping_gain_range(const config::SimulationSpec& spec,
                                                           const MinDampingOptions& options);

/// `config` is a simulate config. Throws
/// std::invalid_argument for a bad option or config (naming it) or when no target response
/// exists at the top gain; std::runtime_error (an analysis result) when no periodic response
/// exists there or Newton fails there.
[[nodiscard]] MinDampingResult minimum_damping_gain(const config::SimulationDocument& config,
                                                    const MinDampingOptions& options);

}  // namespace sailcone
