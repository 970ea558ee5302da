// sailcone — whether a period doubling (flip) of a map is soft or hard: a real multiplier of the
// period map of a forced periodic response crosses -1, and a response of twice the period is
// born there. The coefficient c of the map's normal form eta -> -eta + c eta^3 (Kuznetsov,
// Elements of Applied Bifurcation Theory, 3rd ed.: the generic flip of Ch. 4, and the n-dimensional
// formula of Ch. 5 for maps):
//   c = 1/6 <p, C(q,q,q)> - 1/2 <p, B(q, (A - I)^-1 B(q,q))>
// with A q = -q, A^T p = -p, <p, q> = 1, <q, q> = 1, and B, C the second and third derivatives
// of the map at its fixed point. Then the map's second iterate is eta -> eta - 2 c eta^3 + ...
// past the point (the multiplier below -1), so c > 0: supercritical (a stable response of twice
// the period, its two halves apart by a distance growing like the square root of the distance
// past the point); c < 0: subcritical (the doubled response exists before the point, unstable,
// and past it the state leaves).
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "sailcone/numeric/neimark_sacker_coefficient.hpp"

namespace sailcone::numeric {

struct PeriodDoublingCoefficient {
  double multiplier;   ///< [-] the real multiplier nearest -1 where evaluated (-1 at the exact point)
  double coefficient;  ///< [-] c (with <q, q> = 1), in the units of P's argument
  /// supercritical (c > 0), subcritical (c < 0) or degenerate (|c| < 1e-8).
  std::string criticality;
  Eigen::VectorXd eigenvector;  ///< [-] q, the multiplier's eigenvector (|q| = 1)
};

/// c at the fixed point y = 0 of P, whose Jacobian there is `a` (the monodromy), for its real
/// negative multiplier nearest -1; nullopt when `a` has none. `h` is the step of the differences
/// in y (P's argument should be O(1)).
[[nodiscard]] std::optional<PeriodDoublingCoefficient> period_doubling_coefficient(const PointMap& map,
                                                                                   const Eigen::MatrixXd& a,
                                                                                   double h = 2e-3);

}  // namespace sailcone::numeric
