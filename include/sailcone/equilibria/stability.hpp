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

#include "sailcone/constants.hpp"
#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"

namespace sailcone::equilibria {

/// The coefficients Eqs. (57)-(64) are written in, taken once for a craft where many of its
/// equilibria are classified (the closed-form sweep lists up to ten at each spin).
struct MarginTerms {
  double am;            ///< [N m] tau_am
  double sm;            ///< [N m] tau_sm
  double gm3;           ///< [N m] 3 tau_gm
  double st;            ///< [N m] omega_o^2 I_T
  double orbit_rate;    ///< [rad/s] omega_o
  double inertia_n;     ///< [kg m^2] I_n
  double marginal_tol;  ///< [N m] constants::marginal_relative_tolerance omega_o^2 I_n
};

[[nodiscard]] inline MarginTerms margin_terms(const model::Coefficients& k) {
  return {k.tau_am,
          k.tau_sm,
          3.0 * k.tau_gm(),
          k.orbit_rate * k.orbit_rate * k.inertia_transverse,
          k.orbit_rate,
          k.inertia_normal,
          constants::marginal_relative_tolerance * k.torque_scale()};
}

/// The verdict for a pair of margins [N m], marginal within `tol` [N m] of zero.
[[nodiscard]] inline Verdict verdict_within(const std::array<Margin, 2>& m, double tol) {
  bool marginal = false;
  for (const Margin& c : m) {
    if (c.value < -tol) return Verdict::unstable;
    if (c.value <= tol) marginal = true;
  }
  return marginal ? Verdict::marginal : Verdict::stable;
}

/// closed_form_margins below from terms taken once (the same bits).
[[nodiscard]] inline StabilityMargins closed_form_margins(const MarginTerms& t, EquilibriumType type, int cos_beta_sign,
                                                          double omega_n) {
  const double am = t.am;
  const double sm = t.sm;
  const double gm3 = t.gm3;
  const double st = t.st;
  const double w = omega_n * t.orbit_rate * t.inertia_n;  // omega_no omega_o I_n
  const double sg = cos_beta_sign >= 0 ? 1.0 : -1.0;
  std::array<Margin, 2> m{};
  switch (type) {
    case EquilibriumType::i_a:
      m = {{{"57a", -am + sm - st + w}, {"57b", sm + gm3 - st + w}}};
      break;
    case EquilibriumType::i_b:
      m = {{{"58a", -am - sm - st - w}, {"58b", gm3 - sm - st - w}}};
      break;
    case EquilibriumType::ii_a_1:
      m = {{{"59a", am - sm + st}, {"59b", am + gm3}}};
      break;
    case EquilibriumType::ii_a_2:
      m = {{{"60a", -am - sm + st}, {"60b", -am + gm3}}};
      break;
    case EquilibriumType::ii_b_nadir:
    case EquilibriumType::ii_b_antinadir:
      m = {{{"61a", -sm - gm3 + st}, {"61b", -am - gm3}}};
      break;
    case EquilibriumType::iii_a_1:
      m = {{{"62a", am - sm * sg + st}, {"62b", am + gm3}}};
      break;
    case EquilibriumType::iii_a_2:
      m = {{{"63a", -am - sm * sg + st}, {"63b", -am + gm3}}};
      break;
    case EquilibriumType::iii_b_plus:
    case EquilibriumType::iii_b_minus:
      m = {{{"64a", -sm * sg - gm3 + st}, {"64b", -am - gm3}}};
      break;
  }
  return {m, verdict_within(m, t.marginal_tol)};
}

/// Margins and verdict of an equilibrium of the given type, cos-beta sign and spin
/// omega_n [rad/s]. A margin within constants::marginal_relative_tolerance * omega_o^2 I_n
/// of zero makes the verdict marginal unless another margin is clearly negative.
[[nodiscard]] StabilityMargins closed_form_margins(const model::Coefficients& k, EquilibriumType type,
                                                   int cos_beta_sign, double omega_n);

/// The verdict for a pair of margins with the tolerance above.
[[nodiscard]] Verdict verdict_from_margins(const std::array<Margin, 2>& m, double torque_scale);

}  // namespace sailcone::equilibria
