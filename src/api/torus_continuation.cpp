#include "sailcone/api/torus_continuation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "sailcone/exceptions.hpp"

namespace sailcone {

namespace {

double largest(const periodic::InvariantTorus& t) {
  return t.normal_exponents.front();
}

bool solved(const periodic::InvariantTorus& t) {
  return t.termination != periodic::TorusTermination::newton_failed;
}

/// The reference the pointing error is measured from at one value of the key.
Eigen::Vector3d reference_at(const config::SimulationSpec& s, const Eigen::Vector3d& start) {
  return s.reference_given ? s.metrics.reference_L : start;
}

/// The guess for `next` from the last points: their nodes extrapolated linearly when the last
/// two have the same node count, else the last one's.
periodic::InvariantTorus predicted(const std::vector<TorusBranchPoint>& pts, double next) {
  const TorusBranchPoint& b = pts.back();
  periodic::InvariantTorus g = b.torus;
  if (pts.size() >= 2) {
    const TorusBranchPoint& a = pts[pts.size() - 2];
    if (a.torus.y.size() == b.torus.y.size() && b.parameter != a.parameter) {
      const double f = (next - b.parameter) / (b.parameter - a.parameter);
      for (std::size_t j = 0; j < g.y.size(); ++j) g.y[j] = b.torus.y[j] + f * (b.torus.y[j] - a.torus.y[j]);
    }
  }
  return g;
}

}  // namespace

void TorusContinuationOptions::validate() const {
  if (parameter.empty()) throw input_error("'parameter' must name a config key, got an empty string");
  if (!std::isfinite(from) || !std::isfinite(to) || from == to) {
    throw input_error(fmt::format("'from' and 'to' must be finite and differ, got {} and {}", from, to));
  }
  if (points < 2 || points > 2001) throw input_error(fmt::format("'points' must be in [2, 2001], got {}", points));
  if (geometric && !(from > 0.0 && to > 0.0)) {
    throw input_error(fmt::format("'geometric': both ends must be positive, got {} and {}", from, to));
  }
  if (max_halvings < 0 || max_halvings > 20) {
    throw input_error(fmt::format("'max_halvings' must be in [0, 20], got {}", max_halvings));
  }
  if (max_arclength_points < 1 || max_arclength_points > 100000) {
    throw input_error(fmt::format("'max_arclength_points' must be in [1, 100000], got {}", max_arclength_points));
  }
  if (!(locate_tolerance > 0.0 && locate_tolerance <= 1.0)) {
    throw input_error(fmt::format("'locate_tolerance' must be in (0, 1], got {}", locate_tolerance));
  }
  start.validate();
  start.torus_options.validate();
}

namespace {

/// Regula falsi, the Illinois variant: a bracket [x_lo, x_hi] with f of opposite signs at its ends.
struct IllinoisBracket {
  double x_lo, x_hi, f_lo, f_hi;
  int side = 0;
  [[nodiscard]] double next() const { return x_hi - f_hi * (x_hi - x_lo) / (f_hi - f_lo); }
  /// The end whose sign f(x) shares moves to x, and the other end's value is halved when the same
  /// end moves twice running (what keeps regula falsi from stalling). True when the low end moved.
  bool update(double x, double fx) {
    if ((fx < 0.0) == (f_lo < 0.0)) {
      x_lo = x;
      f_lo = fx;
      if (side == -1) f_hi *= 0.5;
      side = -1;
      return true;
    }
    x_hi = x;
    f_hi = fx;
    if (side == 1) f_lo *= 0.5;
    side = 1;
    return false;
  }
};

/// Where the largest normal exponent changes sign between two points: regula falsi (Illinois),
/// each evaluation warm-started from the nearer end.
TorusStabilityChange locate_change(const config::SimulationFamily& family, const TorusContinuationOptions& o,
                                   const Eigen::Vector3d& start_reference, const TorusBranchPoint& a,
                                   const TorusBranchPoint& b) {
  const periodic::InvariantTorusOptions& to = o.start.torus_options;
  TorusBranchPoint lo = a, hi = b;
  IllinoisBracket br{lo.parameter, hi.parameter, largest(lo.torus), largest(hi.torus)};
  TorusBranchPoint best = std::abs(br.f_lo) < std::abs(br.f_hi) ? lo : hi;
  for (int it = 0; it < 12 && std::abs(largest(best.torus)) > o.locate_tolerance; ++it) {
    const double p = br.next();
    const config::SimulationSpec s = family(p);
    const TorusBranchPoint& near = std::abs(p - lo.parameter) < std::abs(p - hi.parameter) ? lo : hi;
    const periodic::InvariantTorus t =
        periodic::invariant_torus_from(s.plant, near.torus, reference_at(s, start_reference), to);
    if (!solved(t)) break;
    const TorusBranchPoint m{p, t};
    (br.update(p, largest(t)) ? lo : hi) = m;
    best = m;
  }
  TorusStabilityChange c{};
  c.parameter = best.parameter;
  c.loses = a.torus.stable && !b.torus.stable;
  c.largest_exponent = largest(best.torus);
  const std::vector<double>& e = best.torus.normal_exponents;
  c.exponents_at_zero = e.size() >= 2 && std::abs(e[0] - e[1]) < 1e-3 ? 2 : 1;
  return c;
}

/// Pseudo-arclength steps from the last point of r (periodic::torus_arclength_step), until the
/// branch leaves [from, to]: folds located where the tangent's parameter component vanishes,
/// stability changes between two points on one side of a fold by regula falsi on the step.
void continue_by_arclength(const config::SimulationFamily& family, const TorusContinuationOptions& o,
                           double natural_step, TorusContinuationResult& r) {
  const periodic::InvariantTorusOptions& to = o.start.torus_options;
  const Eigen::Vector3d start_reference = r.reference_L;
  const periodic::TorusFamily fam{[&](double p) { return family(p).plant; },
                                  [&](double p) { return reference_at(family(p), start_reference); }};
  const double scale = std::abs(o.to - o.from);
  const double dir = o.to > o.from ? 1.0 : -1.0;
  const double ds_max = natural_step / scale;
  const double ds_min = ds_max * std::ldexp(1.0, -12);
  TorusBranchPoint b = r.points.back();
  const std::size_t m = b.torus.y.size();
  const auto q_of = [&](const Eigen::VectorXd& t) { return t(t.size() - 1); };
  // Oriented by the last two points (the direction the natural steps went), else by `to`.
  Eigen::VectorXd orient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(5 * m + 1));
  orient(orient.size() - 1) = dir;
  if (r.points.size() >= 2 && r.points[r.points.size() - 2].torus.y.size() == m) {
    const TorusBranchPoint& a = r.points[r.points.size() - 2];
    orient = periodic::torus_branch_point(b.torus, b.parameter, scale) -
             periodic::torus_branch_point(a.torus, a.parameter, scale);
  }
  Eigen::VectorXd t;
  try {
    t = periodic::torus_branch_tangent(fam, b.torus, b.parameter, scale, orient, to);
  } catch (const std::invalid_argument& e) {
    r.stop_reason = fmt::format("natural steps failed after {} = {}, and no pseudo-arclength step: {}", o.parameter,
                                b.parameter, e.what());
    return;
  }
  double ds = ds_max / 8.0;
  std::size_t made = 0;
  std::optional<std::size_t> change_pair;  ///< the point after which the last stability change was located
  while (true) {
    if (made >= o.max_arclength_points) {
      r.stop_reason = fmt::format("stopped after {} pseudo-arclength points (max_arclength_points)", made);
      return;
    }
    periodic::TorusArclengthPoint pt;
    try {
      pt = periodic::torus_arclength_step(fam, b.torus, b.parameter, t, ds, scale, true, to);
    } catch (const std::invalid_argument& e) {
      // The step reached a value the key refuses: the branch leaves the key's range there.
      r.stop_reason = fmt::format("the branch leaves the range of {}: {}", o.parameter, e.what());
      return;
    }
    if (!pt.converged) {
      ds *= 0.5;
      if (ds < ds_min) {
        r.stop_reason = fmt::format("the pseudo-arclength corrector failed at the smallest step after {} = {}: {}",
                                    o.parameter, b.parameter, pt.message);
        return;
      }
      continue;
    }
    ++made;
    if (dir * (pt.parameter - o.to) > 0.0) {
      // Past the end: the torus at `to` itself, by Newton from the last point.
      const config::SimulationSpec s = family(o.to);
      const periodic::InvariantTorus e =
          periodic::invariant_torus_from(s.plant, b.torus, reference_at(s, start_reference), to);
      if (solved(e)) {
        if (e.stable != b.torus.stable) r.changes.push_back(locate_change(family, o, start_reference, b, {o.to, e}));
        r.points.push_back({o.to, e});
        r.stop_reason = "reached the end";
      } else {
        r.stop_reason =
            fmt::format("the branch passes {} = {}, where Newton finds no torus: {}", o.parameter, o.to, e.message);
      }
      return;
    }
    if (dir * (pt.parameter - o.from) < 0.0) {
      r.stop_reason = fmt::format("the branch turns back past `from` ({} = {})", o.parameter, o.from);
      return;
    }
    const TorusBranchPoint q{pt.parameter, pt.torus};
    const bool fold = q_of(t) * q_of(pt.tangent) < 0.0;
    if (fold) {
      // Where the tangent's parameter component vanishes: regula falsi (Illinois) on the step
      // length from b, each step without the costly finish.
      IllinoisBracket br{0.0, ds, q_of(t), q_of(pt.tangent)};
      double best_p = std::abs(br.f_lo) < std::abs(br.f_hi) ? b.parameter : pt.parameter;
      double best_f = std::min(std::abs(br.f_lo), std::abs(br.f_hi));
      for (int it = 0; it < 10 && best_f > 1e-6; ++it) {
        const double sm = br.next();
        const periodic::TorusArclengthPoint mp =
            periodic::torus_arclength_step(fam, b.torus, b.parameter, t, sm, scale, false, to);
        if (!mp.converged) break;
        const double fm = q_of(mp.tangent);
        best_p = mp.parameter;
        best_f = std::abs(fm);
        (void)br.update(sm, fm);
      }
      r.folds.push_back({best_p, best_f, r.points.size() - 1});
      // At a fold one real multiplier is at +1: a real crossing located at the pair before is
      // this one (the exponents' sign settles within their resolution of the fold).
      if (change_pair && *change_pair + 1 == r.points.size() - 1 && !r.changes.back().at_fold &&
          r.changes.back().exponents_at_zero == 1) {
        r.changes.back().parameter = best_p;
        r.changes.back().largest_exponent = 0.0;
        r.changes.back().at_fold = true;
      }
      if (b.torus.stable != q.torus.stable) {
        // A real normal multiplier through +1 at the fold itself.
        TorusStabilityChange c{};
        c.parameter = best_p;
        c.loses = b.torus.stable && !q.torus.stable;
        c.exponents_at_zero = 1;
        c.largest_exponent = 0.0;
        c.at_fold = true;
        r.changes.push_back(c);
      }
    } else if (b.torus.stable != q.torus.stable) {
      TorusStabilityChange c = locate_change(family, o, start_reference, b, q);
      if (!r.folds.empty() && r.folds.back().after_point + 1 == r.points.size() - 1 && c.exponents_at_zero == 1) {
        // The same, the crossing found at the pair after the fold's.
        c.parameter = r.folds.back().parameter;
        c.largest_exponent = 0.0;
        c.at_fold = true;
      }
      r.changes.push_back(c);
      change_pair = r.points.size() - 1;
    }
    r.points.push_back(q);
    if (o.stop_at_first_loss &&
        std::any_of(r.changes.begin(), r.changes.end(), [](const TorusStabilityChange& c) { return c.loses; })) {
      r.stop_reason = "stopped at the first loss of stability";
      return;
    }
    b = q;
    t = pt.tangent;
    if (pt.iterations <= 3) ds = std::min(1.5 * ds, ds_max);
  }
}

}  // namespace

TorusContinuationResult continue_torus(const config::SimulationDocument& config, const TorusContinuationOptions& o) {
  o.validate();
  const config::SimulationFamily family = config.family(o.parameter);
  const config::SimulationSpec first = family(o.from);
  (void)family(o.to);  // refused here, before any work, when the key's validation refuses it
  TorusContinuationResult r;
  QuasiPeriodicOptions qo = o.start;
  qo.torus = true;
  r.start = quasi_periodic_response(first, qo);
  r.reference_L = r.start.reference_L;
  if (!r.start.torus || !solved(*r.start.torus)) {
    throw std::runtime_error(
        fmt::format("continue: no invariant torus at {} = {}: {}", o.parameter, o.from,
                    r.start.torus ? r.start.torus->message : std::string("the torus was not computed")));
  }
  const periodic::InvariantTorusOptions& to = qo.torus_options;
  r.points.push_back({o.from, *r.start.torus});

  // Steps in s = the key (equal spacing) or s = ln(key) (geometric).
  const auto s_of = [&](double p) { return o.geometric ? std::log(p) : p; };
  const auto p_of = [&](double s) { return o.geometric ? std::exp(s) : s; };
  const double s_from = s_of(o.from), s_to = s_of(o.to);
  const double full = (s_to - s_from) / static_cast<double>(o.points - 1);
  double step = full;
  int halvings = 0;
  const double span = std::abs(s_to - s_from);
  bool arclength = false;
  while (true) {
    const double sp = s_of(r.points.back().parameter);
    const double left = s_to - sp;
    if (r.points.back().parameter == o.to || std::abs(left) <= 1e-12 * span) {
      r.stop_reason = "reached the end";
      break;
    }
    const double next = std::abs(left) <= std::abs(step) * (1.0 + 1e-9) ? o.to : p_of(sp + step);
    const config::SimulationSpec s = family(next);
    const periodic::InvariantTorus t =
        periodic::invariant_torus_from(s.plant, predicted(r.points, next), reference_at(s, r.reference_L), to);
    if (!solved(t)) {
      if (o.pseudo_arclength) {
        // A natural step that fails is where the branch may turn back: on by arclength.
        arclength = true;
        break;
      }
      if (halvings < o.max_halvings) {
        step *= 0.5;
        ++halvings;
        continue;
      }
      r.stop_reason = fmt::format(
          "no torus at {} = {} after {} halvings of the step (a fold of tori, or the torus stops being a graph over "
          "the spin angle): {}",
          o.parameter, next, halvings, t.message);
      break;
    }
    TorusBranchPoint q{next, t};
    if (q.torus.stable != r.points.back().torus.stable)
      r.changes.push_back(locate_change(family, o, r.reference_L, r.points.back(), q));
    r.points.push_back(std::move(q));
    if (o.stop_at_first_loss && !r.changes.empty() && r.changes.back().loses) {
      r.stop_reason = "stopped at the first loss of stability";
      break;
    }
    halvings = 0;
    step = std::abs(step * 2.0) <= std::abs(full) ? step * 2.0 : full;
    if (o.progress) {
      o.progress(static_cast<std::size_t>(std::lround(1000.0 * std::abs(s_of(next) - s_from) / span)), 1000);
    }
  }
  if (arclength) {
    r.arclength_from = r.points.size();
    // The last natural point's step in the key, as the arclength's largest step.
    const double b_p = r.points.back().parameter;
    const double natural = std::abs(p_of(s_of(b_p) + full) - b_p);
    continue_by_arclength(family, o, natural, r);
  }
  return r;
}

}  // namespace sailcone
