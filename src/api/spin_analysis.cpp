#include "sailcone/api/spin_analysis.hpp"

#include <cmath>
#include <stdexcept>

#include "sailcone/api/validation.hpp"

#include <fmt/format.h>

#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone {

namespace {

Equilibrium from_closed(const equilibria::Equilibrium& e) {
  Equilibrium out{
      e.type,       e.cos_beta_sign, e.beta, e.phi, e.n_L, e.omega_n, e.margins, e.margins.verdict, Method::closed_form,
      std::nullopt, std::nullopt};
  return out;
}

Equilibrium numerical_entry(const numeric::NumericalEquilibrium& e, double omega_n) {
  // The eigenvalue verdict is the damped system's; the Hessian one is its energy check.
  return Equilibrium{e.type,          e.cos_beta_sign,   e.beta, e.phi,       e.n_L, omega_n, std::nullopt,
                     e.eigen.verdict, Method::numerical, e,      std::nullopt};
}

}  // namespace

void SpinOptions::validate() const {
  if (!(std::isfinite(damping_gain) && damping_gain > 0.0)) {
    throw input_error(fmt::format("damping_gain: must be > 0 [N m s/rad], got {}", damping_gain));
  }
}

bool SpinOptions::is_valid(std::string* error) const {
  return detail::valid_by([&] { validate(); }, error);
}

std::string Equilibrium::type_id() const {
  return type ? std::string(equilibria::type_id(*type)) : std::string("unclassified");
}

SpinAnalysis analyze_spin(const Case& c, double spin_ratio, const SpinOptions& options) {
  options.validate();
  if (!std::isfinite(spin_ratio)) {
    throw input_error(fmt::format("spin_ratio: must be a finite number (omega_no/omega_o), got {}", spin_ratio));
  }
  const model::Coefficients& k = c.coefficients;
  SpinAnalysis s;
  s.spin_ratio = spin_ratio;
  s.omega_n = spin_ratio * k.orbit_rate;
  s.method = choose_method(c);
  s.damping_gain = options.damping_gain;
  s.verified = options.verify && s.method.closed_form();
  if (!s.method.closed_form()) {
    for (const auto& e : numeric::numerical_equilibria(k, c.sun, s.omega_n, options.damping_gain)) {
      s.equilibria.push_back(numerical_entry(e, s.omega_n));
    }
  } else if (!s.verified) {
    for (const auto& e : equilibria::closed_form_equilibria(k, s.omega_n)) {
      s.closed_form.push_back(e);
      s.equilibria.push_back(from_closed(e));
    }
  } else {
    for (const auto& e : equilibria::closed_form_equilibria(k, s.omega_n)) s.closed_form.push_back(e);
    s.comparison = numeric::compare_at_spin(k, s.omega_n, options.damping_gain);
    for (const auto& m : s.comparison->matched) {
      Equilibrium e = from_closed(m.closed);
      e.check = NumericalCheck{true, m.numeric, m.location_error, m.verdicts_agree, m.marginal};
      s.equilibria.push_back(std::move(e));
    }
    for (const auto& x : s.comparison->closed_only) {
      Equilibrium e = from_closed(x);
      e.check = NumericalCheck{false, std::nullopt, 0.0, false, false};
      s.equilibria.push_back(std::move(e));
    }
    s.numerical_only = s.comparison->numeric_only;
  }
  return s;
}

}  // namespace sailcone
