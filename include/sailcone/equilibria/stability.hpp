// sailcone — closed-form Lyapunov stability margins, Eqs. (57)-(64).
// Each margin is the curvature of V_2 (Eq. 34, docs/corrections.md §7-8) along one tangent direction
// at the equilibrium, divided by sin^2 beta for the beta-direction of type III (so that it
// matches the paper's printed condition). Where the equilibrium sits on a kink of V_2
// (n.v = 0: types I, II.B, III.B; n.s = 0: type II), the printed conditions are already
// the worse one-sided branch because tau_am, tau_sm >= 0 (docs/corrections.md §11).
// Deviations from the printed text, each re-derived:
//  - 58b = 3 tau_gm - tau_sm - omega_o^2 I_T - omega_no omega_o I_n, the r-direction
//    curvature of type I.B; the paper omits it because it is implied by 58a when
//    3 tau_gm >= -tau_am (always for an oblate craft).
//  - 64a carries sign(cos beta) on tau_sm like (62)-(63); the paper's text drops it.
// Under the damping control (66) the conditions are necessary and sufficient (Sec. V.B).
#pragma once

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"

namespace sailcone::equilibria {

/// Margins and verdict of an equilibrium of the given type, cos-beta sign and spin
/// omega_n [rad/s]. A margin within constants::marginal_relative_tolerance * omega_o^2 I_n
/// of zero makes the verdict marginal unless another margin is clearly negative.
[[nodiscard]] StabilityMargins closed_form_margins(const model::Coefficients& k, EquilibriumType type,
                                                   int cos_beta_sign, double omega_n);

/// The verdict for a pair of margins with the tolerance above.
[[nodiscard]] Verdict verdict_from_margins(const std::array<Margin, 2>& m, double torque_scale);

}  // namespace sailcone::equilibria
