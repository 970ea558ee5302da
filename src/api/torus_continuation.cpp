#include "sailcone/api/torus_continuation.hpp"

#include <algorithm>
#include <cmath>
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
  if (!(locate_tolerance > 0.0 && locate_tolerance <= 1.0)) {
    throw input_error(fmt::format("'locate_tolerance' must be in (0, 1], got {}", locate_tolerance));
  }
  start.validate();
  start.torus_options.validate();
}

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

  // Where the largest normal exponent changes sign between two points: regula falsi (Illinois),
  // each evaluation warm-started from the nearer end.
  const auto locate = [&](const TorusBranchPoint& a, const TorusBranchPoint& b) {
    TorusBranchPoint lo = a, hi = b;
    double flo = largest(lo.torus), fhi = largest(hi.torus);
    TorusBranchPoint best = std::abs(flo) < std::abs(fhi) ? lo : hi;
    int side = 0;
    for (int it = 0; it < 12 && std::abs(largest(best.torus)) > o.locate_tolerance; ++it) {
      const double p = hi.parameter - fhi * (hi.parameter - lo.parameter) / (fhi - flo);
      const config::SimulationSpec s = family(p);
      const TorusBranchPoint& near = std::abs(p - lo.parameter) < std::abs(p - hi.parameter) ? lo : hi;
      const periodic::InvariantTorus t =
          periodic::invariant_torus_from(s.plant, near.torus, reference_at(s, r.reference_L), to);
      if (!solved(t)) break;
      const TorusBranchPoint m{p, t};
      const double fm = largest(t);
      if ((fm < 0.0) == (flo < 0.0)) {
        lo = m;
        flo = fm;
        if (side == -1) fhi *= 0.5;
        side = -1;
      } else {
        hi = m;
        fhi = fm;
        if (side == 1) flo *= 0.5;
        side = 1;
      }
      best = m;
    }
    TorusStabilityChange c{};
    c.parameter = best.parameter;
    c.loses = a.torus.stable && !b.torus.stable;
    c.largest_exponent = largest(best.torus);
    const std::vector<double>& e = best.torus.normal_exponents;
    c.exponents_at_zero = e.size() >= 2 && std::abs(e[0] - e[1]) < 1e-3 ? 2 : 1;
    return c;
  };

  // Steps in s = the key (equal spacing) or s = ln(key) (geometric).
  const auto s_of = [&](double p) { return o.geometric ? std::log(p) : p; };
  const auto p_of = [&](double s) { return o.geometric ? std::exp(s) : s; };
  const double s_from = s_of(o.from), s_to = s_of(o.to);
  const double full = (s_to - s_from) / static_cast<double>(o.points - 1);
  double step = full;
  int halvings = 0;
  const double span = std::abs(s_to - s_from);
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
    if (q.torus.stable != r.points.back().torus.stable) r.changes.push_back(locate(r.points.back(), q));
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
  return r;
}

}  // namespace sailcone
