// sailcone — closed-form equilibria of the sail normal in L, Sec. III.B.
// Type III spin conditions (28)-(30): omega_no = cos b K / (I_n omega_o) with
//   III.A.1 (phi = 0):       K = omega_o^2 I_T + tau_am - tau_sm sgn(cos b)   (28)
//   III.A.2 (phi = pi):      K = omega_o^2 I_T - tau_am - tau_sm sgn(cos b)   (29, docs/corrections.md §3)
//   III.B (phi = +-pi/2):    K = omega_o^2 I_T - 3 tau_gm - tau_sm sgn(cos b) (30)
// so each branch (type, sign of cos b) exists for omega_no strictly between 0 and its end
// sgn(cos b) K / (I_n omega_o), Eqs. (31a)-(31f) (docs/corrections.md §3 for 31e). Type I exist at every
// spin; type II only at omega_no = 0 (cos phi sin phi = 0).
// Assumes the sun along the orbit normal (s = o, Eq. 20).
#pragma once

#include <string_view>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"

namespace sailcone::equilibria {

/// [N m] K of Eqs. (28)-(30) for a type III type and sign of cos beta (+1 or -1).
[[nodiscard]] double branch_stiffness(const model::Coefficients& k, EquilibriumType type, int cos_beta_sign);
/// [rad/s] end of the branch's existence interval, Eqs. (31a)-(31f): |cos beta| -> 1 there,
/// where the branch meets type I.A (cos b > 0) or I.B (cos b < 0).
[[nodiscard]] double branch_end_spin(const model::Coefficients& k, EquilibriumType type, int cos_beta_sign);
/// "31a" ... "31f" for the branch.
[[nodiscard]] std::string_view branch_end_equation(EquilibriumType type, int cos_beta_sign);
/// The type II equilibrium a type III branch reaches as omega_no -> 0.
[[nodiscard]] EquilibriumType type_ii_partner(EquilibriumType type);

/// The type III equilibrium of `type` at cone angle beta [rad] (sin b cos b != 0; the
/// sign of cos b picks the branch), at the spin Eqs. (28)-(30) give it, with its margins.
/// Throws std::invalid_argument when `type` is not a type III type.
[[nodiscard]] Equilibrium type_iii_equilibrium_at(const model::Coefficients& k, EquilibriumType type, double beta);
/// The same with cos_beta = std::cos(beta) and sin_beta = std::sin(beta) given, for callers that
/// place points of several branches on the same angles (the design optimization's scan).
[[nodiscard]] Equilibrium type_iii_equilibrium_at(const model::Coefficients& k, EquilibriumType type, double beta,
                                                  double cos_beta, double sin_beta);

/// [-] n_L of the type III equilibrium `type` at cone angle beta, from cos and sin of beta: the
/// n_L of type_iii_equilibrium_at (the same bits) without its spin and margins (a scan that
/// needs only the attitude).
[[nodiscard]] Eigen::Vector3d type_iii_normal_L(EquilibriumType type, double cos_beta, double sin_beta);

/// Every equilibrium at inertial spin omega_n [rad/s], with its closed-form margins.
/// Type II appear only when omega_n == 0 exactly; a type III branch whose K is zero
/// (a continuum at zero spin, excluded by the paper as non-generic) is not listed.
[[nodiscard]] EquilibriumSet closed_form_equilibria(const model::Coefficients& k, double omega_n);

}  // namespace sailcone::equilibria
