#include "sailcone/equilibria/stability.hpp"

#include "sailcone/constants.hpp"

namespace sailcone::equilibria {

Verdict verdict_from_margins(const std::array<Margin, 2>& m, double torque_scale) {
  return verdict_within(m, constants::marginal_relative_tolerance * torque_scale);
}

StabilityMargins closed_form_margins(const model::Coefficients& k, EquilibriumType type, int cos_beta_sign,
                                     double omega_n) {
  return closed_form_margins(margin_terms(k), type, cos_beta_sign, omega_n);
}

}  // namespace sailcone::equilibria
