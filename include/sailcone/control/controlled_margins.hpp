// sailcone — closed-form stability margins with the control potential (Sec. V.C), and the
// least gain that makes them all positive.
// At the target n = n_o the control term adds k_n to the Riemannian Hessian of V_2 in
// every tangent direction (its gradient is -k_n n_o, normal to the sphere, and its
// Euclidean Hessian -k_n n_o n_o^T vanishes on the tangent plane). So each margin of
// Eqs. (57)-(64) shifts by k_n, except the first condition of (62)-(64), which is the
// beta-curvature divided by sin^2 beta and shifts by k_n / sin^2 beta (docs/corrections.md §10; the
// paper's "add k_p to every condition" is wrong twice: the factor 2 of docs/corrections.md §9 and this).
#pragma once

#include <string_view>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"

namespace sailcone::control {

/// Margins [N m] of an equilibrium with the control potential of gain k_n [N m/rad]
/// centred on it.
[[nodiscard]] equilibria::StabilityMargins controlled_margins(const model::Coefficients& k,
                                                              const equilibria::Equilibrium& e, double k_n);

/// [-] the factor by which k_n enters each margin: 1, or 1/sin^2 beta for 62a-64a.
[[nodiscard]] std::array<double, 2> gain_sensitivity(const equilibria::Equilibrium& e);

struct ClosedFormMinGain {
  double k_min;              ///< [N m/rad] 0 when already stable
  std::string_view binding;  ///< the condition that sets k_min ("63a", ...), "" when 0
};

/// The least k_n above which every margin is positive.
[[nodiscard]] ClosedFormMinGain closed_form_min_gain(const model::Coefficients& k, const equilibria::Equilibrium& e);

}  // namespace sailcone::control
