#include "sailcone/control/controlled_margins.hpp"

#include <cmath>

#include "sailcone/equilibria/stability.hpp"

namespace sailcone::control {

std::array<double, 2> gain_sensitivity(const equilibria::Equilibrium& e) {
  if (!equilibria::is_type_iii(e.type)) return {1.0, 1.0};
  const double sb = std::sin(e.beta);
  return {1.0 / (sb * sb), 1.0};
}

equilibria::StabilityMargins controlled_margins(const model::Coefficients& k, const equilibria::Equilibrium& e,
                                                double k_n) {
  const auto base = equilibria::closed_form_margins(k, e.type, e.cos_beta_sign, e.omega_n);
  const auto s = gain_sensitivity(e);
  std::array<equilibria::Margin, 2> m = base.conditions;
  for (std::size_t i = 0; i < 2; ++i) m[i].value += k_n * s[i];
  return {m, equilibria::verdict_from_margins(m, k.torque_scale())};
}

ClosedFormMinGain closed_form_min_gain(const model::Coefficients& k, const equilibria::Equilibrium& e) {
  const auto base = equilibria::closed_form_margins(k, e.type, e.cos_beta_sign, e.omega_n);
  const auto s = gain_sensitivity(e);
  ClosedFormMinGain out{0.0, ""};
  for (std::size_t i = 0; i < 2; ++i) {
    const double need = -base.conditions[i].value / s[i];
    if (need > out.k_min) {
      out.k_min = need;
      out.binding = base.conditions[i].id;
    }
  }
  return out;
}

}  // namespace sailcone::control
