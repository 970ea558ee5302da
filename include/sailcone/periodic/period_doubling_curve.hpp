// sailcone — a curve of period doublings of the forced periodic responses (the sun off the
// normal, periodic/periodic_orbit) in two plant parameters: where a real Floquet multiplier sits
// at -1. The boundary of the region where a response of twice the orbit period exists
// (periodic/period_doubling_branch switches onto it at one point of the curve).
//
// Method: the same test-function continuation as the Neimark-Sacker curve
// (periodic/neimark_sacker_curve), of g(p1, p2) = |mu_c| - 1 for the real negative multiplier
// mu_c nearest -1 (followed by continuity), as MatCont's and BifurcationKit's test-function
// curves of cycles (Kuznetsov, Elements of Applied Bifurcation Theory, 3rd ed., Sec. 10.3). The
// shooting Jacobian is regular at -1, so each point's response is solved at fixed parameters.
// At every point the flip normal-form coefficient c (numeric/period_doubling_coefficient; > 0
// supercritical). Codimension-two points (MatCont's PD curve), each located by linear
// interpolation between two curve points:
//  * generalized_period_doubling: c changes sign;
//  * resonance_1_2: a second multiplier reaches -1 (the curve ends where the real one meets
//    another and leaves the axis);
//  * fold_flip: another multiplier crosses +1;
//  * flip_neimark_sacker: a complex pair crosses the unit circle.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "sailcone/periodic/hopf_curve.hpp"
#include "sailcone/periodic/neimark_sacker_curve.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"

namespace sailcone::periodic {

/// The box, the steps and the shooting, as for a Neimark-Sacker curve; `coefficient` is the flip
/// coefficient c here. The tolerance on |mu_c| - 1 is 1e-8: the real multiplier of the slowly
/// spinning sail's responses is reproduced to about 1e-9 from one shooting solve to the next
/// (the monodromy's columns carry the integrator's error), so 1e-9 is at the noise and the
/// corrector stalls there.
struct PeriodDoublingCurveOptions : NeimarkSackerCurveOptions {
  PeriodDoublingCurveOptions() { tolerance = 1e-8; }
};

struct PeriodDoublingCurvePoint {
  double p1 = 0.0, p2 = 0.0;                      ///< each in its unit
  std::vector<ReducedState> nodes;                ///< the response there
  std::vector<std::complex<double>> multipliers;  ///< [-] every non-trivial one, |mu| descending
  double critical = -1.0;                         ///< [-] the real multiplier at -1 (to the tolerance)
  std::optional<double> coefficient;              ///< [-] c of the flip normal form, in the chart at node 0
  std::string criticality;                        ///< supercritical (c > 0), subcritical, degenerate, or empty
};

struct PeriodDoublingCurve {
  std::vector<PeriodDoublingCurvePoint> points;  ///< in order along the curve
  std::vector<Codim2Point> codim2;
  std::string stop_reason;  ///< how each end stopped
};

/// The period-doubling curve through the point at (p1, p2) of the response whose shooting nodes
/// are `nodes` (a response at or near that point: it is corrected in p1 first), in both
/// directions. Throws std::invalid_argument when no period doubling is found there (no converged
/// response, or no real negative multiplier that the corrector brings to -1).
[[nodiscard]] PeriodDoublingCurve continue_period_doubling_curve(const ForcedPlantAt2& plant_at,
                                                                 const std::vector<ReducedState>& nodes, double p1,
                                                                 double p2, const PeriodDoublingCurveOptions& options);

}  // namespace sailcone::periodic
