#include "sailcone/periodic/branch_continuation.hpp"

#include "sailcone/numeric/neimark_sacker_coefficient.hpp"
#include "sailcone/numeric/period_doubling_coefficient.hpp"
#include "sailcone/periodic/hopf_criticality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "sailcone/exceptions.hpp"
#include "sailcone/periodic/forced_system.hpp"
#include "sailcone/periodic/kink_grazing.hpp"

namespace sailcone::periodic {

// Named, not anonymous: BranchContinuation::Impl (external linkage) holds these.
namespace branch_internal {

/// One solved point of the branch, with what the next step needs.
struct State {
  std::vector<ReducedState> nodes;
  double q;  // (p - from) / (to - from)
  PeriodicOrbit orbit;
  Eigen::MatrixXd j_y;  // d R / d chart coordinates
  Eigen::VectorXd j_q;  // d R / d q
};

class Continuer {
 public:
  Continuer(PlantAt plant_at, BranchOptions o)
      : plant_at_(std::move(plant_at)), opt_(std::move(o)), span_(opt_.to - opt_.from) {}

  [[nodiscard]] double parameter(double q) const { return opt_.from + q * span_; }
  [[nodiscard]] const BranchOptions& options() const { return opt_; }

  [[nodiscard]] sim::Plant plant(double q) const { return plant_at_(parameter(q)); }

  /// Newton on the shooting equations plus, when `tangent` is given, the arclength
  /// condition t . (X - X_pred) = 0; else at fixed q. Returns the solved point or nothing.
  std::optional<State> correct(std::vector<ReducedState> nodes, double q, const Eigen::VectorXd* tangent,
                               const State* chord = nullptr) const {
    if (chord) {
      if (auto s = chord_correct(nodes, q, tangent, *chord)) return s;
    }
    // The tangent of a step is in the charts of the point it starts from (`chord`).
    const std::vector<ReducedState>* t_nodes = tangent && chord ? &chord->nodes : nullptr;
    if (!varying_drag_) return newton_correct(std::move(nodes), q, tangent, opt_.solver, t_nodes);
    // The NRLMSISE-00 density along the orbit is a tabulated profile: the integration's error
    // floor sits near the matching tolerance, and a Newton evaluated at the options' own
    // tolerances can stall just above it. Once that fails, the integrator goes to 1/10 of them,
    // as the periodic engine does near convergence.
    if (auto s = newton_correct(nodes, q, tangent, opt_.solver, t_nodes)) return s;
    periodic::PeriodicOptions tight = opt_.solver;
    tight.relative_tolerance = std::max(1e-14, 0.1 * tight.relative_tolerance);
    tight.absolute_tolerance = std::max(1e-16, 0.1 * tight.absolute_tolerance);
    return newton_correct(std::move(nodes), q, tangent, tight, t_nodes);
  }

  /// The arclength condition's row (in the iterate's charts) and value at `nodes`, q, for the
  /// tangent t given in the charts of `t_nodes`, from the prediction (`predicted`, q_pred).
  /// Where every node keeps its chart's axis it is t . moved, `moved` the corrector's
  /// displacements summed, as the charts then differ by a turn of the order of the step. Where a
  /// chart's basis jumped (n passing where two of its components are equal in size), that sum
  /// and t are in different bases, and a tangent read in the wrong one turned the branch back on
  /// itself (a fold reported where there was none): t is carried into the iterate's charts, and
  /// the distance from the prediction measured in t's own.
  std::pair<Eigen::VectorXd, double> arclength_row(const Eigen::VectorXd& t, const std::vector<ReducedState>* t_nodes,
                                                   const std::vector<ReducedState>& predicted,
                                                   const std::vector<ReducedState>& nodes, const Eigen::VectorXd& moved,
                                                   double q, double q_pred) const {
    const Eigen::Index n = t.size() - 1;
    const Eigen::VectorXd t_y = t.head(n);
    if (!t_nodes || (same_chart_axes(*t_nodes, nodes) && same_chart_axes(*t_nodes, predicted))) {
      return {t_y, t_y.dot(moved) + t(n) * (q - q_pred)};
    }
    const ForcedSystem sys(plant(q));
    const Eigen::VectorXd away = chart_coordinates(sys, *t_nodes, nodes) - chart_coordinates(sys, *t_nodes, predicted);
    return {transport_displacement(sys, *t_nodes, nodes, t_y), t_y.dot(away) + t(n) * (q - q_pred)};
  }

  /// The corrector with the previous point's Jacobian, factorized once: each iteration costs
  /// one plain residual instead of the variational equations. Gives up (for Newton) as soon as
  /// an iteration cuts the residual by less than half; the Jacobian, multipliers and d R/d q
  /// are evaluated fresh at the converged point.
  std::optional<State> chord_correct(std::vector<ReducedState> nodes, double q, const Eigen::VectorXd* tangent,
                                     const State& base) const {
    const double q_pred = q;
    const int n = static_cast<int>(nodes.size()) * dim_;
    if (base.j_y.rows() != n) return std::nullopt;
    // Its one factorization holds the tangent's row in one set of charts (arclength_row).
    if (tangent && !same_chart_axes(base.nodes, nodes)) return std::nullopt;
    Eigen::MatrixXd a;
    if (tangent) {
      a.resize(n + 1, n + 1);
      a.topLeftCorner(n, n) = base.j_y;
      a.topRightCorner(n, 1) = base.j_q;
      a.bottomLeftCorner(1, n) = tangent->head(n).transpose();
      a(n, n) = (*tangent)(n);
    } else {
      a = base.j_y;
    }
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
    Eigen::VectorXd moved = Eigen::VectorXd::Zero(n);
    double last = std::numeric_limits<double>::infinity();
    // Inexact, as the periodic solver: the residual integrated to 1e-3 of the last one (at
    // most 1e-6 relative), and to 1/10 of the options' tolerances near convergence.
    const double rtol = opt_.solver.relative_tolerance;
    auto factor_for = [&](double hint) {
      return std::clamp(1e-3 * hint, 0.1 * rtol, std::max(0.1 * rtol, 1e-6)) / rtol;
    };
    double hint = 1.0;
    for (int it = 0; it < 16; ++it) {
      const ForcedSystem sys(plant(q));
      periodic::PeriodicOptions loose = opt_.solver;
      const double factor = factor_for(hint);
      loose.relative_tolerance *= factor;
      loose.absolute_tolerance *= factor;
      const auto e = periodic::shooting_equations(sys, nodes, loose, false);
      if (!e.finite) return std::nullopt;
      const double res = e.residual.lpNorm<Eigen::Infinity>();
      if (factor_for(res) < factor) {  // too loose for this residual: again, tighter, in place
        hint = res;
        continue;
      }
      if (res <= opt_.solver.tolerance) {
        // The Jacobian (and the monodromy) to the options' tolerances; the residual stays the
        // one integrated to 1/10 of them, the more accurate.
        auto full = periodic::shooting_equations(sys, nodes, opt_.solver, true);
        if (!full.finite) return std::nullopt;
        full.residual = e.residual;
        return State{nodes, q, periodic::orbit_at(sys, nodes, full, opt_.solver), full.jacobian,
                     parameter_derivative(nodes, q, full.residual)};
      }
      hint = res;
      if (!(res < 0.5 * last)) return std::nullopt;
      last = res;
      Eigen::VectorXd delta;
      double dq = 0.0;
      if (tangent) {
        Eigen::VectorXd rhs(n + 1);
        rhs.head(n) = -e.residual;
        rhs(n) = -(tangent->head(n).dot(moved) + (*tangent)(n) * (q - q_pred));
        const Eigen::VectorXd x = lu.solve(rhs);
        delta = x.head(n);
        dq = x(n);
      } else {
        delta = lu.solve(-e.residual);
      }
      if (!delta.allFinite() || !std::isfinite(dq)) return std::nullopt;
      nodes = periodic::displace_nodes(sys, nodes, delta);
      if (tangent && !same_chart_axes(base.nodes, nodes)) return std::nullopt;
      moved += delta;
      q += dq;
      if (std::abs(parameter(q) - parameter(q_pred)) > 0.5 * std::abs(span_)) return std::nullopt;
    }
    return std::nullopt;
  }

  std::optional<State> newton_correct(std::vector<ReducedState> nodes, double q, const Eigen::VectorXd* tangent,
                                      const periodic::PeriodicOptions& solver,
                                      const std::vector<ReducedState>* t_nodes = nullptr) const {
    const double q_pred = q;
    const std::vector<ReducedState> predicted = nodes;
    const int n = static_cast<int>(nodes.size()) * dim_;
    Eigen::VectorXd moved = Eigen::VectorXd::Zero(n);  // displacement from the prediction
    for (int it = 0; it < 10; ++it) {
      const ForcedSystem sys(plant(q));
      const auto e = periodic::shooting_equations(sys, nodes, solver, true);
      if (!e.finite) return std::nullopt;
      const Eigen::VectorXd jq = parameter_derivative(nodes, q, e.residual);
      const double res = e.residual.lpNorm<Eigen::Infinity>();
      if (res <= solver.tolerance) {
        State st{nodes, q, periodic::orbit_at(sys, nodes, e, solver), e.jacobian, jq};
        return st;
      }
      Eigen::VectorXd delta;
      double dq = 0.0;
      if (tangent) {
        const auto [row, arclength] = arclength_row(*tangent, t_nodes, predicted, nodes, moved, q, q_pred);
        Eigen::MatrixXd a(n + 1, n + 1);
        a.topLeftCorner(n, n) = e.jacobian;
        a.topRightCorner(n, 1) = jq;
        a.bottomLeftCorner(1, n) = row.transpose();
        a(n, n) = (*tangent)(n);
        Eigen::VectorXd rhs(n + 1);
        rhs.head(n) = -e.residual;
        rhs(n) = -arclength;
        const Eigen::VectorXd x = a.fullPivLu().solve(rhs);
        delta = x.head(n);
        dq = x(n);
      } else {
        delta = e.jacobian.fullPivLu().solve(-e.residual);
      }
      if (!delta.allFinite() || !std::isfinite(dq)) return std::nullopt;
      nodes = periodic::displace_nodes(sys, nodes, delta);
      moved += delta;
      q += dq;
      if (std::abs(parameter(q) - parameter(q_pred)) > 0.5 * std::abs(span_)) return std::nullopt;  // ran away
    }
    return std::nullopt;
  }

  /// d R / d q at fixed nodes, by a forward difference in the parameter from the residual
  /// already known there (h = 1e-5 of the range: truncation ~5e-6, the residuals' 1e-11
  /// noise ~1e-6; enough for the tangent and the fold test).
  Eigen::VectorXd parameter_derivative(const std::vector<ReducedState>& nodes, double q,
                                       const Eigen::VectorXd& residual) const {
    const double h = q + 1e-5 <= 1.0 + 1e-12 ? 1e-5 : -1e-5;  // stay inside the range at its end
    const auto shifted = periodic::shooting_equations(ForcedSystem(plant(q + h)), nodes, opt_.solver, false);
    return (shifted.residual - residual) / h;
  }

  /// The unit tangent of the branch at `s`, oriented along `previous` (or toward q > 0), which
  /// is in the charts of `previous_nodes` (s's when not given): carried into s's where a
  /// chart's basis jumped between them (arclength_row).
  Eigen::VectorXd tangent(const State& s, const Eigen::VectorXd* previous,
                          const std::vector<ReducedState>* previous_nodes = nullptr) const {
    const int n = static_cast<int>(s.j_y.rows());
    Eigen::VectorXd carried;
    if (previous && previous_nodes && !same_chart_axes(*previous_nodes, s.nodes)) {
      carried = *previous;
      carried.head(n) = carry_displacement(ForcedSystem(plant(s.q)), *previous_nodes, s.nodes, previous->head(n));
      previous = &carried;
    }
    Eigen::MatrixXd a(n + 1, n + 1);
    a.topLeftCorner(n, n) = s.j_y;
    a.topRightCorner(n, 1) = s.j_q;
    if (previous) {
      a.bottomRows(1) = previous->transpose();
    } else {
      a.bottomRows(1).setZero();
      a(n, n) = 1.0;
    }
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 1);
    rhs(n) = 1.0;
    Eigen::VectorXd t = a.fullPivLu().solve(rhs);
    t.normalize();
    if (previous ? t.dot(*previous) < 0.0 : t(n) < 0.0) t = -t;
    return t;
  }

  /// The arclength step ds along t, or with `pin` the step that lands on q = *pin, corrected
  /// there at fixed q (the range's end is reached on it, never passed). A corrector iterate
  /// outside the key's valid values (a gain below 0 just past an end at 0) is a failed step.
  std::optional<State> step(const State& from, const Eigen::VectorXd& t, double ds,
                            std::optional<double> pin = std::nullopt) const {
    const int n = static_cast<int>(t.size()) - 1;
    try {
      const ForcedSystem sys(plant(from.q));
      const auto predicted = periodic::displace_nodes(sys, from.nodes, ds * t.head(n));
      if (pin) return correct(predicted, *pin, nullptr, &from);
      return correct(predicted, from.q + ds * t(n), &t, &from);
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
  }

  int dim_ = 4;
  bool varying_drag_ = false;  ///< NRLMSISE-00's density profile along the orbit

 private:
  PlantAt plant_at_;
  BranchOptions opt_;
  double span_;
};

int unstable_count(const PeriodicOrbit& o, double tol) {
  return static_cast<int>(std::count_if(o.multipliers.begin(), o.multipliers.end(),
                                        [&](const auto& m) { return std::abs(m) > 1.0 + tol; }));
}

/// The kind of the multiplier that crossed the unit circle between a and b: the one of b
/// closest to the circle.
std::string crossing_type(const PeriodicOrbit& b, bool autonomous) {
  const auto m = *std::min_element(b.multipliers.begin(), b.multipliers.end(), [](const auto& x, const auto& y) {
    return std::abs(std::abs(x) - 1.0) < std::abs(std::abs(y) - 1.0);
  });
  if (std::abs(m.imag()) > 1e-6 * std::abs(m)) return autonomous ? "hopf" : "neimark_sacker";
  // Through +1 while the branch keeps going the same way (a fold turns it, and is found by its
  // tangent before this): a branch point, where another branch crosses (a pitchfork where a
  // symmetry holds, as the reflection r -> -r of Fig. 7's case with the target in the plane).
  return m.real() > 0.0 ? "branch_point" : "period_doubling";
}

/// The kink function whose zero lies between two responses a turn was bracketed by: one whose
/// least or largest value over the period changes sign between them (for an equilibrium, its
/// value). Empty when none does: a smooth fold.
std::string turning_kink(const ForcedSystem& sys_a, const PeriodicOrbit& a, const ForcedSystem& sys_b,
                         const PeriodicOrbit& b, const Eigen::Vector3d& ref, const periodic::PeriodicOptions& opt) {
  const KinkExtremes ea = kink_extremes(sys_a, periodic::sample_response(sys_a, a, ref, opt));
  const KinkExtremes eb = kink_extremes(sys_b, periodic::sample_response(sys_b, b, ref, opt));
  for (int k = 0; k < 3; ++k) {
    const bool min_changes = (ea.min(k) > 0.0) != (eb.min(k) > 0.0);
    const bool max_changes = (ea.max(k) > 0.0) != (eb.max(k) > 0.0);
    if (std::isfinite(ea.min(k)) && std::isfinite(eb.min(k)) && (min_changes || max_changes)) {
      return kink_function_name(k);
    }
  }
  return {};
}

BranchPoint branch_point(const ForcedSystem& sys, double p, const PeriodicOrbit& o, const Eigen::Vector3d& ref,
                         const periodic::PeriodicOptions& opt) {
  BranchPoint b{p, o, 0.0, 0.0, 0.0, 0.0};
  const auto s = periodic::sample_response(sys, o, ref, opt);
  double lo = 1e9, hi = -1.0;
  for (const auto& x : s) {
    b.pointing_error_mean += x.pointing_error / static_cast<double>(s.size());
    b.beta_mean += x.beta / static_cast<double>(s.size());
    lo = std::min(lo, x.pointing_error);
    hi = std::max(hi, x.pointing_error);
  }
  b.pointing_error_max = hi;
  b.pointing_error_peak_to_peak = hi - lo;
  return b;
}

}  // namespace branch_internal

struct BranchContinuation::Impl {
  Impl(PlantAt plant_at, BranchOptions o) : c(std::move(plant_at), std::move(o)) {}
  branch_internal::Continuer c;
  std::optional<branch_internal::State> cur;
  bool autonomous = false;
};

BranchContinuation::BranchContinuation(PlantAt plant_at, BranchOptions options)
    : impl_(std::make_unique<Impl>(std::move(plant_at), std::move(options))) {
  branch_internal::Continuer& c = impl_->c;
  const sim::Plant p = c.plant(0.0);
  const ForcedSystem sys(p);  // refuses a tilt or an asymmetric body
  c.dim_ = shooting_dimension(sys);
  c.varying_drag_ = p.orbit.varying_drag();
  impl_->autonomous = sys.autonomous();
}

BranchContinuation::~BranchContinuation() = default;

bool BranchContinuation::autonomous() const {
  return impl_->autonomous;
}

bool BranchContinuation::start(const std::vector<ReducedState>& nodes) {
  impl_->cur = impl_->c.correct(nodes, 0.0, nullptr);
  return impl_->cur.has_value();
}

Branch BranchContinuation::follow(const Eigen::Vector3d& reference_L, const RhsBudget& budget) {
  using namespace branch_internal;
  if (!impl_->cur) throw std::logic_error("BranchContinuation::follow before a successful start");
  const Continuer& c = impl_->c;
  const BranchOptions& options = c.options();
  const double limit = options.max_rhs_evaluations;
  std::optional<State>& cur = impl_->cur;
  Branch r;
  auto record = [&](const State& s) {
    const ForcedSystem sys(c.plant(s.q));
    r.points.push_back(branch_point(sys, c.parameter(s.q), s.orbit, reference_L, options.solver));
  };
  record(*cur);
  Eigen::VectorXd t = c.tangent(*cur, nullptr);
  const double ds_max = options.max_step;
  double ds = std::min(0.02, ds_max);
  const double ds_min = std::min(1e-5, 0.1 * ds_max);
  const double tol = options.solver.marginal_tolerance;
  r.stop_reason = "max_points";
  // Points a branch needs at least: every step moves the parameter by at most max_step of the range.
  const double points_needed =
      std::min(static_cast<double>(options.max_points), std::ceil(1.0 / options.max_step) + 1.0);
  std::uint64_t used_at_second = 0;
  auto report = [&](bool last) {
    if (!options.progress) return;
    const double f = std::max(std::clamp(cur->q, 0.0, 1.0),
                              static_cast<double>(r.points.size()) / static_cast<double>(options.max_points));
    options.progress(last ? 1000 : std::min<std::size_t>(999, static_cast<std::size_t>(1000.0 * f)), 1000);
  };
  while (r.points.size() < options.max_points) {
    if (r.points.size() == 2) used_at_second = budget.used();
    if (r.points.size() == 4) {
      // The cost of a point from the two after the start (which holds the analysis).
      const double per_point = static_cast<double>(budget.used() - used_at_second) / 2.0;
      const double estimate = static_cast<double>(budget.used()) + per_point * std::max(0.0, points_needed - 4.0);
      if (estimate > limit) {
        throw input_error(fmt::format(
            "simulation.max_rhs_evaluations: this branch needs about {:.2g} right-hand-side evaluations (at least {} "
            "points at about {:.2g} each, from its first points), over the limit {:.3g}; raise `max_step`, lower "
            "`max_points`, narrow the range (`from`, `to`), or raise simulation.max_rhs_evaluations",
            estimate, static_cast<std::size_t>(points_needed), per_point, limit));
      }
    }
    report(false);
    if (cur->q >= 1.0 - 1e-9) {
      r.stop_reason = "reached the end";
      break;
    }
    // Land on the end rather than pass it: a step that would reach it is corrected at q = 1.
    const int n = static_cast<int>(t.size()) - 1;
    double h = ds;
    std::optional<double> pin;
    if (t(n) > 0.0 && cur->q + h * t(n) >= 1.0 - 1e-9) {
      h = (1.0 - cur->q) / t(n);
      pin = 1.0;
    }
    std::optional<State> next = c.step(*cur, t, h, pin);
    if (!next) {
      ds *= 0.5;
      if (ds < ds_min) {
        r.stop_reason = fmt::format("the corrector failed for every step down to {} at {} = {}", ds_min,
                                    options.parameter, c.parameter(cur->q));
        break;
      }
      continue;
    }
    if (!pin && next->q > 1.0 - 1e-4) {  // the arclength condition lands q near 1, not on it: pin it
      auto pinned = c.correct(next->nodes, 1.0, nullptr, &*next);
      if (pinned) next = pinned;
    }
    // A branch stays inside the range asked for: one that a fold turns back past the start,
    // or that the corrector carries past the end, stops there (nothing outside is reported).
    if (next->q < -1e-9 || next->q > 1.0 + 1e-9) {
      r.stop_reason = fmt::format("the branch leaves the range [{}, {}] of {} (at {}): a fold turned it back",
                                  std::min(options.from, options.to), std::max(options.from, options.to),
                                  options.parameter, c.parameter(next->q));
      break;
    }
    const Eigen::VectorXd t_next = c.tangent(*next, &t, &cur->nodes);
    // Bifurcations between cur and next.
    const bool fold = (t(n) > 0.0) != (t_next(n) > 0.0);
    const bool stability = unstable_count(cur->orbit, tol) != unstable_count(next->orbit, tol);
    if (fold || stability) {
      // Bisection in arclength from cur along t.
      double lo = 0.0, hi = h;
      std::optional<State> at = next;
      State before = *cur;
      // The test function: the tangent's parameter component for a fold; for a change of
      // stability |mu| - 1 of the multiplier that crosses (the k-th largest, k the smaller
      // unstable count).
      const int k_cross = std::min(unstable_count(cur->orbit, tol), unstable_count(next->orbit, tol));
      auto test_function = [&](const State& x) {
        if (fold) return c.tangent(x, &t, &cur->nodes)(n);
        const auto& mu = x.orbit.multipliers;
        return static_cast<std::size_t>(k_cross) < mu.size() ? std::abs(mu[static_cast<std::size_t>(k_cross)]) - 1.0
                                                             : 0.0;
      };
      for (int k = 0; k < 10; ++k) {
        const double mid = 0.5 * (lo + hi);
        auto m = c.step(*cur, t, mid);
        if (!m) break;
        const bool changed = fold ? (t(n) > 0.0) != (c.tangent(*m, &t, &cur->nodes)(n) > 0.0)
                                  : unstable_count(cur->orbit, tol) != unstable_count(m->orbit, tol);
        if (changed) {
          hi = mid;
          at = m;
        } else {
          lo = mid;
          before = *m;
        }
      }
      // Within the last bracket, the parameter where the test function is zero by linear
      // interpolation: second order in the bracket's width, not first.
      double q_located = at->q;
      const double f0 = test_function(before), f1 = test_function(*at);
      if (std::isfinite(f0) && std::isfinite(f1) && f0 != f1 && f0 * f1 <= 0.0) {
        q_located = before.q + (at->q - before.q) * f0 / (f0 - f1);
      }
      // The multipliers reported are those at the located point (|mu| = 1 there to the
      // location's accuracy), not at the bracket's end; a fold's are the bracket end's (the
      // fixed-parameter problem is singular at the fold).
      std::vector<std::complex<double>> mu = at->orbit.multipliers;
      std::vector<ReducedState> located_nodes = at->nodes;
      PeriodicOrbit located_orbit = at->orbit;
      if (!fold && q_located != at->q) {
        if (auto exact = c.correct(at->nodes, q_located, nullptr, &*at)) {
          mu = exact->orbit.multipliers;
          located_nodes = exact->nodes;
          located_orbit = exact->orbit;
        }
      }
      Bifurcation found;
      if (fold) {
        found.kink = turning_kink(ForcedSystem(c.plant(before.q)), before.orbit, ForcedSystem(c.plant(at->q)),
                                  at->orbit, reference_L, options.solver);
      }
      found.type = fold ? std::string(found.kink.empty() ? "fold" : "nonsmooth_fold")
                        : crossing_type(at->orbit, impl_->autonomous);
      found.parameter = c.parameter(q_located);
      found.point = r.points.size();
      found.multipliers = mu;
      r.bifurcations.push_back(std::move(found));
      // A Hopf point of the autonomous case: soft or hard, from the first Lyapunov coefficient
      // of the equilibrium there (the response is the equilibrium: any node is it).
      if (r.bifurcations.back().type == "hopf" && !located_nodes.empty()) {
        if (const auto h = hopf_criticality(c.plant(q_located), located_nodes.front())) {
          r.bifurcations.back().lyapunov_coefficient = h->lyapunov_coefficient;
          r.bifurcations.back().criticality = h->criticality;
        }
      }
      // A Neimark-Sacker point of the forced case: the torus born there is stable or not, from
      // the period map's normal form at the located response.
      if (r.bifurcations.back().type == "neimark_sacker" && located_orbit.monodromy.size() > 0 &&
          !located_orbit.nodes.empty()) {
        const ForcedSystem sys(c.plant(q_located));
        const periodic::PeriodicOptions& solver = c.options().solver;
        const numeric::PointMap map = [&](const Eigen::VectorXd& y) {
          return periodic::period_map(sys, located_orbit, y, solver);
        };
        if (const auto ns = numeric::neimark_sacker_coefficient(map, located_orbit.monodromy)) {
          r.bifurcations.back().neimark_sacker_coefficient = ns->coefficient;
          r.bifurcations.back().criticality = ns->criticality;
          r.bifurcations.back().resonance = ns->resonance;
        }
      }
      // A period doubling: the response of twice the period born there is stable or not, from
      // the period map's flip normal form; its direction is where a branch switch starts.
      if (r.bifurcations.back().type == "period_doubling" && located_orbit.monodromy.size() > 0 &&
          !located_orbit.nodes.empty()) {
        const ForcedSystem sys(c.plant(q_located));
        const periodic::PeriodicOptions& solver = c.options().solver;
        const numeric::PointMap map = [&](const Eigen::VectorXd& y) {
          return periodic::period_map(sys, located_orbit, y, solver);
        };
        if (const auto pd = numeric::period_doubling_coefficient(map, located_orbit.monodromy)) {
          r.bifurcations.back().period_doubling_coefficient = pd->coefficient;
          r.bifurcations.back().criticality = pd->criticality;
          r.bifurcations.back().critical_direction = pd->eigenvector;
        }
        r.bifurcations.back().nodes = located_nodes;
      }
    }
    cur = next;
    t = t_next;
    record(*cur);
    if (options.stop_at_first_bifurcation && !r.bifurcations.empty()) {
      r.stop_reason = "stopped at the first bifurcation";
      break;
    }
    ds = std::min(ds_max, ds * 1.3);
  }
  report(true);
  return r;
}

}  // namespace sailcone::periodic
