#include "sailcone/trade/design_optimization.hpp"

#include <cmath>

#include "sailcone/constants.hpp"
#include "sailcone/control/controlled_margins.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/numeric/nlopt_optimizer.hpp"

namespace sailcone::trade {

namespace {

using equilibria::EquilibriumType;
constexpr double pi = constants::pi;
constexpr int scan_points = 256;

struct Evaluation {
  equilibria::Equilibrium e;
  double k_min;
  std::string_view binding;
  model::OrbitEffect effect;
  double spin_ratio;
};

Evaluation evaluate(const model::Coefficients& k, const model::OrbitEffectInputs& in, EquilibriumType t, double beta) {
  Evaluation v{};
  v.e = equilibria::type_iii_equilibrium_at(k, t, beta);
  const auto g = control::closed_form_min_gain(k, v.e);
  v.k_min = g.k_min;
  v.binding = g.binding;
  v.effect = model::orbit_effect(in, v.e.n_L, Eigen::Vector3d(0.0, 0.0, 1.0));
  v.spin_ratio = v.e.omega_n / k.orbit_rate;
  return v;
}

bool feasible(const Evaluation& v, const OptimizationSpec& lim) {
  return v.k_min <= lim.gain_bound * (1.0 + 1e-9) &&
         (!lim.max_spin_ratio || std::abs(v.spin_ratio) <= *lim.max_spin_ratio * (1.0 + 1e-9));
}

}  // namespace

RaisingOptimum optimize_raising(const model::Coefficients& k, const model::OrbitEffectInputs& in,
                                const OptimizationSpec& lim) {
  RaisingOptimum best;
  double best_rate = 0.0;
  for (const EquilibriumType t : {EquilibriumType::iii_a_1, EquilibriumType::iii_a_2, EquilibriumType::iii_b_plus,
                                  EquilibriumType::iii_b_minus}) {
    for (const int sign : {1, -1}) {
      // The open interval of beta with this sign of cos beta, kept off the type I/II ends.
      const double lo = sign > 0 ? 1e-6 : pi / 2 + 1e-6;
      const double hi = sign > 0 ? pi / 2 - 1e-6 : pi - 1e-6;
      if (equilibria::branch_stiffness(k, t, sign) == 0.0) continue;  // a degenerate continuum
      double scan_best_rate = 0.0;
      std::optional<double> scan_best;
      for (int j = 0; j < scan_points; ++j) {
        const double b = lo + (hi - lo) * (j + 0.5) / scan_points;
        const Evaluation v = evaluate(k, in, t, b);
        ++best.evaluations;
        if (feasible(v, lim) && v.effect.semimajor_rate > scan_best_rate) {
          scan_best_rate = v.effect.semimajor_rate;
          scan_best = b;
        }
      }
      if (!scan_best) continue;
      // Polish within one scan cell either side: the optimum may sit on a constraint.
      const double cell = (hi - lo) / scan_points;
      numeric::NloptOptimizer opt(NLOPT_LN_COBYLA, 1);
      opt.set_bounds({std::max(lo, *scan_best - 2 * cell)}, {std::min(hi, *scan_best + 2 * cell)});
      opt.set_relative_x_tolerance(1e-12);
      opt.set_max_evaluations(400);
      const double rate_scale = std::abs(scan_best_rate);
      opt.add_inequality_constraint(
          [&](const std::vector<double>& x) {
            return (evaluate(k, in, t, x[0]).k_min - lim.gain_bound) / lim.gain_bound;
          },
          1e-12);
      if (lim.max_spin_ratio) {
        opt.add_inequality_constraint(
            [&](const std::vector<double>& x) {
              return std::abs(evaluate(k, in, t, x[0]).spin_ratio) - *lim.max_spin_ratio;
            },
            1e-12);
      }
      const auto r = opt.maximize(
          [&](const std::vector<double>& x) { return evaluate(k, in, t, x[0]).effect.semimajor_rate / rate_scale; },
          {*scan_best});
      best.evaluations += r.evaluations;
      double b = *scan_best;
      const Evaluation polished = evaluate(k, in, t, r.x[0]);
      if (feasible(polished, lim) && polished.effect.semimajor_rate > scan_best_rate) b = r.x[0];
      const Evaluation v = evaluate(k, in, t, b);
      if (v.effect.semimajor_rate > best_rate) {
        best_rate = v.effect.semimajor_rate;
        best.found = true;
        best.equilibrium = v.e;
        best.spin_ratio = v.spin_ratio;
        best.k_min = v.k_min;
        best.binding = std::string(v.binding);
        best.effect = v.effect;
        const bool on_gain = v.k_min >= lim.gain_bound * (1.0 - 1e-6);
        const bool on_spin = lim.max_spin_ratio && std::abs(v.spin_ratio) >= *lim.max_spin_ratio * (1.0 - 1e-6);
        best.active_constraint = on_gain ? "gain_bound" : (on_spin ? "max_spin_ratio" : "none (interior maximum)");
      }
    }
  }
  if (!best.found) {
    best.reason =
        "no type III equilibrium raises the orbit (solar plus drag along-track force > 0) with k_min "
        "within the gain bound";
  }
  return best;
}

}  // namespace sailcone::trade
