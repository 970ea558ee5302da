#include "sailcone/trade/design_optimization.hpp"

#include <array>
#include <cmath>
#include <cstddef>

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

/// The equilibrium's k_min, raising rate and spin.
Evaluation evaluate(const model::Coefficients& k, const model::OrbitEffectInputs& in,
                    const equilibria::Equilibrium& e) {
  Evaluation v{};
  v.e = e;
  const auto g = control::closed_form_min_gain(k, v.e);
  v.k_min = g.k_min;
  v.binding = g.binding;
  v.effect = model::orbit_effect(in, v.e.n_L, Eigen::Vector3d(0.0, 0.0, 1.0));
  v.spin_ratio = v.e.omega_n / k.orbit_rate;
  return v;
}

Evaluation evaluate(const model::Coefficients& k, const model::OrbitEffectInputs& in, EquilibriumType t, double beta) {
  return evaluate(k, in, equilibria::type_iii_equilibrium_at(k, t, beta));
}

/// What the polish's objective and constraints read at one angle: evaluate's k_min, rate and
/// spin ratio by the same operations (the rate by model::semimajor_rate, orbit_effect's to the
/// bit), without the rest of the orbit effect.
struct Probe {
  double k_min;
  double rate;  ///< [m/s]
  double spin_ratio;
};

Probe probe(const model::Coefficients& k, const model::OrbitEffectInputs& in, EquilibriumType t, double beta) {
  const equilibria::Equilibrium e = equilibria::type_iii_equilibrium_at(k, t, beta);
  return {control::closed_form_min_gain(k, e).k_min, model::semimajor_rate(in, e.n_L, Eigen::Vector3d(0.0, 0.0, 1.0)),
          e.omega_n / k.orbit_rate};
}

/// The scan's angles on one sign of cos beta, with their cosines and sines: the four branch types
/// share them (their sincos was a fifth of the optimization's time).
struct ScanAngles {
  std::array<double, scan_points> beta, cos_beta, sin_beta;
  double lo, hi;
};
ScanAngles scan_angles(int sign) {
  ScanAngles a{};
  // The open interval of beta with this sign of cos beta, kept off the type I/II ends.
  a.lo = sign > 0 ? 1e-6 : pi / 2 + 1e-6;
  a.hi = sign > 0 ? pi / 2 - 1e-6 : pi - 1e-6;
  for (int j = 0; j < scan_points; ++j) {
    const double b = a.lo + (a.hi - a.lo) * (j + 0.5) / scan_points;
    a.beta[j] = b;
    a.cos_beta[j] = std::cos(b);
    a.sin_beta[j] = std::sin(b);
  }
  return a;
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
  // The same angles for every design: taken once (their 1024 sin and cos were a sixth of a point).
  static const std::array<ScanAngles, 2> angles{scan_angles(1), scan_angles(-1)};
  // The scans first, every branch: each one's best feasible point. A branch whose best point,
  // plus the most its rate can gain within the polish's reach (model::semimajor_rate_lipschitz
  // times two cells), stays below another branch's best point cannot be the answer, and its
  // polish is skipped: the same optimum, fewer COBYLA runs.
  struct Scanned {
    EquilibriumType t;
    double lo, hi;  ///< [rad] the branch's interval of beta
    double beta;    ///< [rad] its best feasible scan point
    double rate;    ///< [m/s] the semimajor rate there
  };
  std::array<Scanned, 8> scanned{};
  std::size_t n_scanned = 0;
  double top_rate = 0.0;
  for (const EquilibriumType t : {EquilibriumType::iii_a_1, EquilibriumType::iii_a_2, EquilibriumType::iii_b_plus,
                                  EquilibriumType::iii_b_minus}) {
    for (const int sign : {1, -1}) {
      const ScanAngles& a = angles[sign > 0 ? 0 : 1];
      const double lo = a.lo, hi = a.hi;
      if (equilibria::branch_stiffness(k, t, sign) == 0.0) continue;  // a degenerate continuum
      // The scan's answer: the feasible point of greatest rate > 0 (the first of equal ones).
      // The rates first, for every point; then k_min only where it can change the answer.
      std::array<Eigen::Vector3d, scan_points> normal_L;
      for (std::size_t j = 0; j < scan_points; ++j) {
        normal_L[j] = equilibria::type_iii_normal_L(t, a.cos_beta[j], a.sin_beta[j]);
      }
      std::array<double, scan_points> rate{};
      model::semimajor_rates(in, normal_L, Eigen::Vector3d(0.0, 0.0, 1.0), rate);
      best.evaluations += scan_points;
      const auto feasible_at = [&](std::size_t j) {
        return feasible(
            evaluate(k, in, equilibria::type_iii_equilibrium_at(k, t, a.beta[j], a.cos_beta[j], a.sin_beta[j])), lim);
      };
      double scan_best_rate = 0.0;
      std::optional<double> scan_best;
      // Points in decreasing rate (the first of equal ones first): the first feasible one is
      // the answer, and where the bound does not bind it is the first tried. A few tries, then
      // the plain pass, which asks k_min of each point that beats the best so far: the same
      // answer either way.
      constexpr int ranked_tries = 8;
      std::array<bool, scan_points> tried{};
      bool settled = false;
      for (int n = 0; n < ranked_tries && !settled; ++n) {
        std::size_t top = scan_points;
        for (std::size_t j = 0; j < scan_points; ++j) {
          if (!tried[j] && rate[j] > 0.0 && (top == scan_points || rate[j] > rate[top])) top = j;
        }
        if (top == scan_points) {
          settled = true;  // no untried point raises the orbit
          break;
        }
        tried[top] = true;
        if (feasible_at(top)) {
          scan_best_rate = rate[top];
          scan_best = a.beta[top];
          settled = true;
        }
      }
      for (std::size_t j = 0; !settled && j < scan_points; ++j) {
        if (rate[j] > scan_best_rate && feasible_at(j)) {
          scan_best_rate = rate[j];
          scan_best = a.beta[j];
        }
      }
      if (!scan_best) continue;
      scanned[n_scanned++] = {t, lo, hi, *scan_best, scan_best_rate};
      top_rate = std::max(top_rate, scan_best_rate);
    }
  }
  const double slope = model::semimajor_rate_lipschitz(in);
  for (std::size_t i = 0; i < n_scanned; ++i) {
    const EquilibriumType t = scanned[i].t;
    const double lo = scanned[i].lo, hi = scanned[i].hi;
    const double scan_best = scanned[i].beta;
    const double scan_best_rate = scanned[i].rate;
    // Polish within two scan cells either side: the optimum may sit on a constraint.
    const double cell = (hi - lo) / scan_points;
    // The most this branch can reach within the polish's bounds (2 cells either side). The
    // margin covers the rates' rounding: slope times one radian bounds the forces' terms.
    const double reach = slope * 2.0 * cell;
    if (scan_best_rate + reach + 1e-9 * slope < top_rate) continue;
    numeric::NloptOptimizer opt(NLOPT_LN_COBYLA, 1);
    opt.set_bounds({std::max(lo, scan_best - 2 * cell)}, {std::min(hi, scan_best + 2 * cell)});
    opt.set_relative_x_tolerance(1e-12);
    opt.set_max_evaluations(400);
    const double rate_scale = std::abs(scan_best_rate);
    // COBYLA asks the objective and each constraint at the same x: one evaluation serves them.
    double memo_x = std::nan("");
    Probe memo{};
    const auto at = [&](double x) -> const Probe& {
      if (!(x == memo_x)) {
        memo = probe(k, in, t, x);
        memo_x = x;
      }
      return memo;
    };
    opt.add_inequality_constraint(
        [&](const std::vector<double>& x) { return (at(x[0]).k_min - lim.gain_bound) / lim.gain_bound; }, 1e-12);
    if (lim.max_spin_ratio) {
      opt.add_inequality_constraint(
          [&](const std::vector<double>& x) { return std::abs(at(x[0]).spin_ratio) - *lim.max_spin_ratio; }, 1e-12);
    }
    const auto r = opt.maximize([&](const std::vector<double>& x) { return at(x[0]).rate / rate_scale; }, {scan_best});
    best.evaluations += r.evaluations;
    double b = scan_best;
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
  if (!best.found) {
    best.reason =
        "no type III equilibrium raises the orbit (solar plus drag along-track force > 0) with k_min "
        "within the gain bound";
  }
  return best;
}

}  // namespace sailcone::trade
