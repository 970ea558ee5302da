#include "sailcone/trade/design_point.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/control/controlled_margins.hpp"
#include "sailcone/control/robust_gain.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/model/sun.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone::trade {

namespace {

TargetOutcome place_target(const model::Coefficients& k, const model::OrbitEffectInputs& in, const Eigen::Vector3d& s_L,
                           equilibria::EquilibriumType type, double beta) {
  TargetOutcome t;
  const double c = std::cos(beta);
  if (!(std::abs(c) > 1e-9 && std::abs(std::sin(beta)) > 1e-9)) {
    t.error = fmt::format("a type III target needs sin b cos b != 0, got beta = {} rad", beta);
    return t;
  }
  const equilibria::Equilibrium e = equilibria::type_iii_equilibrium_at(k, type, beta);
  const auto g = control::closed_form_min_gain(k, e);
  t.id = equilibria::signed_type_id(type, e.cos_beta_sign);
  t.beta = e.beta;
  t.phi = e.phi;
  t.spin_ratio = e.omega_n / k.orbit_rate;
  t.k_min = g.k_min;
  t.binding = std::string(g.binding);
  t.verdict_without_control = e.margins.verdict;
  t.effect = model::orbit_effect(in, e.n_L, s_L);
  t.n_L = e.n_L;
  return t;
}

/// The target's robust gain at this point over the study's box (relative keys move with the
/// point's design; the box is re-read around it).
RobustOutcome robust_at(const TradeSpec& spec, const DesignPoint& point, const model::Coefficients& k,
                        const TargetOutcome& t) {
  RobustOutcome o;
  try {
    model::Case c{};
    c.design = point.design;
    c.coefficients = k;
    c.source = model::CoefficientSource::physical;
    c.sun = spec.sun;
    const control::UncertaintyBox box = spec.robust->box_at(c, t.spin_ratio * k.orbit_rate);
    control::RobustGainOptions opt;
    opt.pointing_tolerance = spec.robust->pointing_tolerance;
    const control::RobustGainResult r = control::robust_min_gain(box, spec.sun, t.n_L, t.k_min, opt);
    o.found = r.found;
    o.confirmed = r.found && r.sampled_max_violation <= 0.0;
    o.gain = r.k_robust;
    o.worst_pointing_error = r.worst_pointing_error;
    for (std::size_t i = 0; i < r.worst_point.size() && i < box.dimensions(); ++i) {
      o.worst_point.emplace_back(box.names[i], r.worst_point[i]);
    }
    o.region_note = box.region_note;
  } catch (const std::invalid_argument& e) {
    o.error = e.what();
  } catch (const std::runtime_error& e) {
    // An analysis failure at one point (the optimizer, a root not found) is that point's,
    // recorded as its robust_error; the study goes on.
    o.error = e.what();
  }
  return o;
}

}  // namespace

std::string DesignPointResult::stable_class() const {
  if (best_raising) return equilibria[*best_raising].id;
  for (const EquilibriumOutcome& e : equilibria) {
    if (e.verdict == equilibria::Verdict::stable) return e.id;
  }
  return "none";
}

DesignPointResult evaluate_design_point(const TradeSpec& spec, std::size_t index) {
  DesignPointResult r;
  try {
    r.point = design_point(spec, index);
  } catch (const std::invalid_argument& e) {
    r.point.index = index;
    r.error = e.what();
    return r;
  }
  const model::Coefficients k = model::coefficients_from_design(r.point.design);
  r.coefficients = k;
  const model::OrbitEffectInputs in = model::orbit_effect_inputs(r.point.design);
  const Eigen::Vector3d s_L = model::sun_vector_L(spec.sun);
  const double omega_n = r.point.spin_ratio * k.orbit_rate;
  const bool closed = numeric::closed_form_applicability(k, spec.sun).applicable;
  r.method = closed ? "closed_form" : "numerical";
  if (closed) {
    const auto set = equilibria::closed_form_equilibria(k, omega_n);
    r.equilibria.reserve(set.size());
    for (const equilibria::Equilibrium& e : set) {
      r.equilibria.push_back({equilibria::signed_type_id(e.type, e.cos_beta_sign), e.beta, e.phi, e.n_L,
                              e.margins.verdict, model::orbit_effect(in, e.n_L, s_L)});
    }
  } else {
    for (const auto& e : numeric::numerical_equilibria(k, spec.sun, omega_n, spec.damping_gain)) {
      r.equilibria.push_back({e.type ? equilibria::signed_type_id(*e.type, e.cos_beta_sign) : std::string("numerical"),
                              e.beta, e.phi, e.n_L, e.eigen.verdict, model::orbit_effect(in, e.n_L, s_L)});
    }
  }
  for (std::size_t i = 0; i < r.equilibria.size(); ++i) {
    const EquilibriumOutcome& e = r.equilibria[i];
    if (e.verdict != equilibria::Verdict::stable || e.effect.raises <= 0) continue;
    if (!r.best_raising || e.effect.semimajor_rate > r.equilibria[*r.best_raising].effect.semimajor_rate) {
      r.best_raising = i;
    }
  }
  if (spec.target_type && r.point.target_beta) {
    if (closed) {
      r.target = place_target(k, in, s_L, *spec.target_type, *r.point.target_beta);
    } else {
      TargetOutcome t;
      t.error =
          "the closed forms of Eqs. (28)-(30) do not apply (sun_direction), so a target by type and beta "
          "has no spin; give the target's beta, phi and spin to min-gain instead";
      r.target = t;
    }
  }
  if (spec.optimization) {
    if (closed) {
      r.optimum = optimize_raising(k, in, *spec.optimization);
    } else {
      RaisingOptimum o;
      o.reason = "the design optimization searches the closed-form branches, which do not apply (sun_direction)";
      r.optimum = o;
    }
  }
  if (spec.robust && r.target && r.target->error.empty()) r.target->robust = robust_at(spec, r.point, k, *r.target);
  if (spec.season && r.target) r.season = worst_season(spec, r.point, k, *r.target);
  return r;
}

}  // namespace sailcone::trade
