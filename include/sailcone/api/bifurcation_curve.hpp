// sailcone façade — a bifurcation point followed in two config keys (`continue --parameter K1
// --from A --to B --parameter2 K2 --follow hopf`): the first point of that type on the branch a
// one-parameter run finds in K1 (api/continuation, with its `start`), then the curve through it
// in (K1, K2) with its codimension-two points: Hopf and fold curves of the autonomous case
// (periodic/hopf_curve), Neimark-Sacker curves and folds of periodic responses of the forced case
// (periodic/neimark_sacker_curve, periodic/cycle_fold_curve).
// Period-doubling and branch-point curves are refused, naming `follow`.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "sailcone/config/simulation_document.hpp"
#include "sailcone/periodic/cycle_fold_curve.hpp"
#include "sailcone/periodic/hopf_curve.hpp"
#include "sailcone/periodic/neimark_sacker_curve.hpp"
#include "sailcone/periodic/period_doubling_curve.hpp"

namespace sailcone {

struct BifurcationCurveOptions {
  std::string parameter;  ///< K1, a config key path
  double from = 0.0;      ///< K1's range (the one-parameter run, and the curve's box), its unit
  double to = 0.0;
  std::string parameter2;  ///< K2
  /// K2's range for the curve (its unit); unset: the config's value v of K2 +- max(|v|, 1).
  std::optional<double> from2;
  std::optional<double> to2;
  std::string follow = "hopf";   ///< fold, hopf, neimark_sacker, period_doubling, branch_point
  std::string start;             ///< as ContinuationOptions::start
  std::size_t max_points = 100;  ///< [-] curve points in each direction from the start
  double max_step = 0.05;        ///< [-] see periodic::HopfCurveOptions
  std::function<void(std::size_t, std::size_t)> progress;  ///< (per mille, 1000); optional
  void validate() const;                                   ///< throws std::invalid_argument naming the field
};

struct BifurcationCurveResult {
  std::string parameter, parameter2, follow;
  double start_p1 = 0.0;  ///< where the one-parameter run located the point
  double start_p2 = 0.0;
  std::string start;          ///< the response the one-parameter run followed
  periodic::HopfCurve curve;  ///< follow = hopf or fold (the autonomous case)
  /// follow = neimark_sacker (the forced case: the sun off the normal); `curve` is then empty.
  periodic::NeimarkSackerCurve neimark_sacker_curve;
  /// follow = fold in the forced case: folds of periodic responses; `curve` is then empty.
  periodic::CycleFoldCurve cycle_fold_curve;
  /// follow = period_doubling (the forced case); `curve` is then empty.
  periodic::PeriodDoublingCurve period_doubling_curve;
  /// The forced case (the sun off the normal): the curve is neimark_sacker_curve or
  /// cycle_fold_curve.
  bool forced = false;
};

/// Throws input_error for a bad option, an unknown key, a K2 the config does not set (without
/// from2/to2), a period_doubling or branch_point type, a type the case does not have (hopf in a
/// forced case, neimark_sacker in the autonomous one), or when the one-parameter run finds no
/// point of that type in [from, to] (naming what it found).
[[nodiscard]] BifurcationCurveResult continue_bifurcation_curve(const config::SimulationDocument& config,
                                                                const BifurcationCurveOptions& options);

/// The codimension-two points and the stop reason of whichever curve `r.follow` traced.
[[nodiscard]] const std::vector<periodic::Codim2Point>& curve_codim2(const BifurcationCurveResult& r);
[[nodiscard]] const std::string& curve_stop_reason(const BifurcationCurveResult& r);

}  // namespace sailcone
