#include "sailcone/equilibria/stability.hpp"

#include <cmath>

#include "sailcone/constants.hpp"

namespace sailcone::equilibria {

Verdict verdict_from_margins(const std::array<Margin, 2>& m, double torque_scale) {
  const double tol = constants::marginal_relative_tolerance * torque_scale;
  bool marginal = false;
  for (const Margin& c : m) {
    if (c.value < -tol) return Verdict::unstable;
    if (c.value <= tol) marginal = true;
  }
  return marginal ? Verdict::marginal : Verdict::stable;
}

StabilityMargins closed_form_margins(const model::Coefficients& k, EquilibriumType type, int cos_beta_sign,
                                     double omega_n) {
  const double am = k.tau_am;
  const double sm = k.tau_sm;
  const double gm3 = 3.0 * k.tau_gm();
  const double st = k.orbit_rate * k.orbit_rate * k.inertia_transverse;  // omega_o^2 I_T
  const double w = omega_n * k.orbit_rate * k.inertia_normal;            // omega_no omega_o I_n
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
  return {m, verdict_from_margins(m, k.torque_scale())};
}

}  // namespace sailcone::equilibria
