// sailcone — the zero of a scalar function in a bracket by the Illinois variant of regula falsi
// (Dowell & Jarratt, BIT 11, 1971): where the same end of the bracket is kept twice in a row, the
// other end's value is halved, so that the method converges superlinearly instead of creeping up
// on one end. The bifurcation-curve tracers locate their codimension-two points with it (the test
// function evaluated on points of the curve, each one a corrector's work).
#pragma once

#include <functional>
#include <optional>

namespace sailcone::numeric {

struct RegulaFalsiOptions {
  int max_evaluations = 16;  ///< [-] of f inside the bracket
  double tolerance = 1e-9;   ///< [-] the bracket's width, relative to its starting width
};

/// The zero of f between lo and hi, given f(lo) = f_lo and f(hi) = f_hi of opposite signs
/// (neither zero): the last point evaluated once the bracket is narrower than `tolerance` times
/// its starting width, or f is zero there, or max_evaluations are spent. f returns nothing where
/// it cannot be evaluated; then so does this. An iterate off the open bracket (rounding) is
/// replaced by its midpoint.
[[nodiscard]] std::optional<double> regula_falsi(const std::function<std::optional<double>(double)>& f, double lo,
                                                 double hi, double f_lo, double f_hi,
                                                 const RegulaFalsiOptions& options = {});

}  // namespace sailcone::numeric
