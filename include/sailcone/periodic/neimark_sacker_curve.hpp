// sailcone — a curve of Neimark-Sacker points of the forced periodic responses (the sun off the
// normal, periodic/periodic_orbit) in two plant parameters: where a complex pair of Floquet
// multipliers sits on the unit circle, |mu(p1, p2)| = 1. It is the forced case's stability
// boundary that `min-damping --rotation-from/--rotation-to` samples one rotation at a time (the
// autonomous case's is a Hopf curve, periodic/hopf_curve).
//
// Method: continuation of the test function g(p1, p2) = |mu_c| - 1 on the response manifold,
// as MatCont's and BifurcationKit's "test-function" curves of cycles and Kuznetsov (Elements of
// Applied Bifurcation Theory, 3rd ed., Sec. 10.3) describe: at each (p1, p2) the response is
// solved by the shooting Newton (warm-started from the previous point's nodes), its monodromy's
// pair mu_c (followed by continuity of its position) gives g, and the zero set of g is traced by
// pseudo-arclength in the box's scaled coordinates: the tangent orthogonal to grad g (forward
// differences, step 1e-5 of the box), a secant corrector on the line through the predicted point
// orthogonal to the tangent, the step growing by 1.3 up to max_step and halved on a failure. The
// shooting Jacobian stays regular along the curve (no multiplier at +1), which is what lets the
// response be solved at fixed parameters; a fold of responses (mu = +1) ends the curve.
// Codimension-two points, each located by linear interpolation between two curve points:
//  * resonance_1_3 / resonance_1_4: the pair's argument theta passes 2 pi / 3 or pi / 2;
//  * resonance_1_1 / resonance_1_2: the pair reaches +1 or -1 together. Either it passes there on
//    the circle (the followed member, kept by continuity, changes half-plane: the real interval
//    between the two resonance points that bound a thin 1:k tongue is stepped over), or it
//    becomes real and the curve ends;
//  * chenciner (generalized Neimark-Sacker): the normal-form coefficient d
//    (numeric/neimark_sacker_coefficient) changes sign;
//  * fold_neimark_sacker / flip_neimark_sacker / double_neimark_sacker: another multiplier
//    crosses the unit circle (real at +1, real at -1, or a second pair).
#pragma once

#include <complex>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/periodic/hopf_curve.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"

namespace sailcone::periodic {

/// The plant at (p1, p2), each in its own unit. Throws std::invalid_argument for a value outside
/// a parameter's range (a failed step, never a curve point). Called from several threads at
/// once (the points' coefficients are evaluated side by side): it must not mutate shared state.
using ForcedPlantAt2 = std::function<sim::Plant(double, double)>;

struct NeimarkSackerCurveOptions {
  double p1_min = 0.0, p1_max = 1.0;  ///< the box the curve stays in (each in its unit)
  double p2_min = 0.0, p2_max = 1.0;
  std::size_t max_points = 100;  ///< [-] in each direction from the start
  /// [-] the longest step in arclength, in the box's scaled coordinates (each side 1).
  double max_step = 0.05;
  double tolerance = 1e-9;  ///< [-] | |mu_c| - 1 | at a curve point
  bool coefficient = true;  ///< the normal-form coefficient d at every point (for chenciner)
  PeriodicOptions solver;   ///< the shooting at each (p1, p2)
  void validate() const;    ///< throws std::invalid_argument naming the field
};

struct NeimarkSackerCurvePoint {
  double p1 = 0.0, p2 = 0.0;                      ///< each in its unit
  std::vector<ReducedState> nodes;                ///< the response there
  std::vector<std::complex<double>> multipliers;  ///< [-] every non-trivial one, |mu| descending
  std::complex<double> critical;                  ///< [-] the pair's member with Im > 0
  double theta = 0.0;                             ///< [rad] arg of `critical`, in (0, pi)
  std::optional<double> coefficient;              ///< [-] d of the period map's normal form
  std::string criticality;                        ///< supercritical, subcritical, degenerate, "resonance 1:k", or empty
};

struct NeimarkSackerCurve {
  std::vector<NeimarkSackerCurvePoint> points;  ///< in order along the curve
  std::vector<Codim2Point> codim2;
  std::string stop_reason;  ///< how each end stopped
};

/// The Neimark-Sacker curve through the point at (p1, p2) of the response whose shooting nodes
/// are `nodes` (a response at or near that point: it is corrected in p1 first), in both
/// directions. Throws std::invalid_argument when no Neimark-Sacker point is found there (no
/// converged response, or no complex pair that the corrector brings onto the circle).
[[nodiscard]] NeimarkSackerCurve continue_neimark_sacker_curve(const ForcedPlantAt2& plant_at,
                                                               const std::vector<ReducedState>& nodes, double p1,
                                                               double p2, const NeimarkSackerCurveOptions& options);

}  // namespace sailcone::periodic
