// sailcone — branch switching at a period doubling of a periodic response (a Floquet
// multiplier through -1, located by periodic/branch_continuation): the branch of responses of
// twice the period born there, followed with its own multipliers. As AUTO-07p and
// BifurcationKit switch at a period doubling (Kuznetsov, Elements of Applied Bifurcation
// Theory, 3rd ed., Ch. 4 (the flip) and Ch. 10 (cycles); BifurcationKit's `continuation` from a PD point):
//  * the doubled response's side comes from the flip normal form eta -> -eta + c eta^3
//    (numeric/period_doubling_coefficient): past the point (where the multiplier is below -1)
//    when c > 0, before it when c < 0;
//  * its size there from the same normal form: the second iterate's fixed points are at
//    eta^2 = alpha / c, alpha = -(mu + 1) - as measured on the response of period T at the
//    parameter chosen (a thousandth of the range from the point);
//  * the guess is the period-T response's node 0 displaced by eta along the multiplier's
//    eigenvector, and Newton solves the response of period 2 T from it; a solution whose two
//    halves coincide is the period-T response again and is refused;
//  * the branch is then followed by the same pseudo-arclength continuation, in legs: where a
//    fold turns it back past the start of a leg, the next leg follows it toward the other end.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "sailcone/periodic/branch_continuation.hpp"

namespace sailcone::periodic {

struct DoubledBranch {
  double start_parameter = 0.0;  ///< where the doubled response was first solved (beside the point)
  double amplitude_guess = 0.0;  ///< [-] eta of the normal form there, in the chart at node 0
  Branch branch;                 ///< responses of period 2 T (subharmonic 2), with their multipliers
};

/// The branch of period 2 T born at the period doubling `pd` (a bifurcation of a branch of
/// period-T responses followed with `options` over [options.from, options.to]); pointing errors
/// from reference_L. nullopt with the reason in `why` when the point has no coefficient, or
/// Newton finds no doubled response beside it.
[[nodiscard]] std::optional<DoubledBranch> follow_doubled_branch(const PlantAt& plant_at, const BranchOptions& options,
                                                                 const Bifurcation& pd,
                                                                 const Eigen::Vector3d& reference_L,
                                                                 const RhsBudget& budget, std::string& why);

}  // namespace sailcone::periodic
