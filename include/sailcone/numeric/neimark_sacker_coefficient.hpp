// sailcone — whether a Neimark-Sacker point of a map (the period map of a forced periodic
// response whose pair of Floquet multipliers leaves the unit circle at e^{+-i theta}) is soft
// or hard: the coefficient d of the map's normal form (Kuznetsov, Elements of Applied
// Bifurcation Theory, 3rd ed.: §4.7, and the n-dimensional formula of Ch. 5 for maps):
//   d = 1/2 Re{ e^{-i theta} [ <p, C(q,q,qb)> + 2 <p, B(q, (I - A)^-1 B(q,qb))>
//                                   + <p, B(qb, (e^{2 i theta} I - A)^-1 B(q,q))> ] }
// with A q = e^{i theta} q, A^T p = e^{-i theta} p, <p, q> = 1, <q, q> = 1, and B, C the
// second and third derivatives of the map at its fixed point. d < 0: supercritical (a small
// stable invariant closed curve, a torus of the flow, grows like the square root of the
// distance past the point); d > 0: subcritical (the state leaves). The formula needs
// e^{i k theta} != 1 for k = 1..4: at the strong resonances 1:1, 1:2, 1:3 and 1:4 the normal
// form is another one, and the point is reported as such instead.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace sailcone::numeric {

/// A map y -> P(y) on R^n with a fixed point at y = 0.
using PointMap = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

struct NeimarkSackerCoefficient {
  double theta;        ///< [rad] the argument of the crossing pair, in (0, pi)
  double modulus;      ///< [-] its modulus where evaluated (1 at the exact point)
  double coefficient;  ///< [-] d (with <q, q> = 1), in the units of P's argument
  /// "1:1" ... "1:4" when e^{i k theta} is within 1e-3 of 1 for k = 1..4 (the coefficient is
  /// then not meaningful), else empty.
  std::string resonance;
  /// supercritical (d < 0), subcritical (d > 0), degenerate (|d| < 1e-8), or "resonance 1:k".
  std::string criticality;
};

/// d at the fixed point y = 0 of P, whose Jacobian there is `a` (the monodromy), for its
/// complex pair nearest the unit circle; nullopt when `a` has no complex pair. `h` is the step
/// of the differences in y (P's argument should be O(1)).
[[nodiscard]] std::optional<NeimarkSackerCoefficient> neimark_sacker_coefficient(const PointMap& map,
                                                                                 const Eigen::MatrixXd& a,
                                                                                 double h = 2e-3);

}  // namespace sailcone::numeric
