// sailcone — a curve of folds (limit points) of the forced periodic responses (the sun off the
// normal, periodic/periodic_orbit) in two plant parameters: where two responses meet and
// vanish, a Floquet multiplier at +1 (MatCont's LPC curve).
//
// Method: the minimally augmented system of Govaerts (Numerical Methods for Bifurcations of
// Dynamical Equilibria, SIAM 2000, Ch. 4) on the multiple-shooting equations F(X; p1, p2) = 0 of
// periodic/periodic_orbit, X the nodes' chart coordinates. The shooting Jacobian J = dF/dX is
// singular at the fold; it is bordered,
//     [ J    b ] [v]   [0]        [ J^T  c ] [w]   [0]
//     [ c^T  0 ] [g] = [1],       [ b^T  0 ] [g] = [1],
// with b, c the previous point's w, v, and g(X; p) = 0 is the fold condition. Its gradient is
// dg/dz = -w^T (dJ/dz) v, from mixed second differences of F along v and each unknown. The
// curve is traced by pseudo-arclength in (X, p1, p2) (the box's scaled coordinates, each side 1),
// Newton on [F; g; tangent], the gradient of g evaluated once per corrector (a chord row). The
// curve goes through a cusp, where it turns in the parameter plane, as a smooth point.
// Codimension-two points, where a test function changes sign between two curve points, each
// located on the curve (the curve followed again from the point before by the same corrector,
// regula falsi in the arclength; linear interpolation between the points where that fails):
//  * cusp: the fold's quadratic coefficient a = 1/2 w^T D^2F(v, v) changes sign (v, w oriented
//    continuously along the curve by the bordering: c^T v = b^T w = 1);
//  * resonance_1_1 / fold_flip / fold_neimark_sacker: another multiplier crosses the unit
//    circle (real at +1, real at -1, or a complex pair);
//  * grazing_aerodynamic / grazing_solar / grazing_potential: the fold's response touches a kink
//    surface of the torques (periodic/kink_grazing: the extreme over the period of n.v, n.s or
//    n.n_o passes through zero). There the shooting equations are not smooth, and the smooth
//    corrector may not pass: an end where it fails at its smallest step next to such a surface
//    (within 2e-3) is reported as a grazing, with the kink it meets.
#pragma once

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include "sailcone/periodic/hopf_curve.hpp"
#include "sailcone/periodic/kink_grazing.hpp"
#include "sailcone/periodic/neimark_sacker_curve.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"

namespace sailcone::periodic {

struct CycleFoldCurveOptions {
  double p1_min = 0.0, p1_max = 1.0;  ///< the box the curve stays in (each in its unit)
  double p2_min = 0.0, p2_max = 1.0;
  std::size_t max_points = 100;  ///< [-] in each direction from the start
  /// [-] the longest step in arclength: the nodes' chart coordinates (rad, rates / omega_o) and
  /// the parameters as fractions of the box's sides.
  double max_step = 0.05;
  PeriodicOptions solver;  ///< the shooting equations' segments and tolerances
  void validate() const;   ///< throws std::invalid_argument naming the field
};

struct CycleFoldCurvePoint {
  double p1 = 0.0, p2 = 0.0;                      ///< each in its unit
  std::vector<ReducedState> nodes;                ///< the response there
  std::vector<std::complex<double>> multipliers;  ///< [-] every non-trivial one, |mu| descending
  double fold_coefficient = 0.0;                  ///< [-] a = 1/2 w^T D^2F(v, v): only its sign is physical
  KinkExtremes kinks;                             ///< the kink functions' extremes over the response's period
};

struct CycleFoldCurve {
  std::vector<CycleFoldCurvePoint> points;  ///< in order along the curve
  std::vector<Codim2Point> codim2;
  std::string stop_reason;  ///< how each end stopped
};

/// The fold curve through the fold at (p1, p2) of the response whose shooting nodes are `nodes`
/// (a response at or near the fold: it is corrected onto it in p1 first), in both directions.
/// `plant_at` is called on the calling thread only. Throws std::invalid_argument when Newton on
/// the fold system does not converge there.
[[nodiscard]] CycleFoldCurve continue_cycle_fold_curve(const ForcedPlantAt2& plant_at,
                                                       const std::vector<ReducedState>& nodes, double p1, double p2,
                                                       const CycleFoldCurveOptions& options);

}  // namespace sailcone::periodic
