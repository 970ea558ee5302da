// sailcone periodic, private — the tracer of a curve of periodic responses of the forced case on which
// one Floquet multiplier sits on the unit circle, in two plant parameters: a complex pair
// (periodic/neimark_sacker_curve) or a real one at -1 (periodic/period_doubling_curve). Both
// are the zero set of g = |mu_c| - 1 on the response manifold (the shooting Jacobian is regular
// there: no multiplier at +1), traced by pseudo-arclength in the box's scaled coordinates with
// a secant corrector; the followed multiplier is kept by continuity of its position (the
// method is described in periodic/neimark_sacker_curve.hpp). A header of src/, not installed.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Core>

#include "sailcone/exceptions.hpp"
#include "sailcone/numeric/regula_falsi.hpp"

#include "sailcone/periodic/hopf_curve.hpp"
#include "sailcone/periodic/neimark_sacker_curve.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"

namespace sailcone::periodic::detail {

using Vec2 = Eigen::Vector2d;

/// Which multiplier a curve follows.
enum class CriticalKind { complex_pair, real_negative };

/// A response on (or near) the curve, in the box's scaled coordinates.
struct CycleCurveState {
  Vec2 s;
  PeriodicOrbit orbit;
  /// The followed member of the pair, by continuity: it may be the one with Im < 0, past a point
  /// where the pair went through -1 or +1 together (a 1:2 or 1:1 resonance on the curve).
  std::complex<double> mu;
  double g = 0.0;  ///< |mu| - 1
};

class CycleCurveTracer {
 public:
  /// `kind`: the multiplier followed (a complex pair, or a real one on the negative axis).
  CycleCurveTracer(const ForcedPlantAt2& plant_at, const NeimarkSackerCurveOptions& o, CriticalKind kind)
      : plant_at_(plant_at), o_(o), kind_(kind) {}

  [[nodiscard]] double p1(double s1) const { return o_.p1_min + s1 * (o_.p1_max - o_.p1_min); }
  [[nodiscard]] double p2(double s2) const { return o_.p2_min + s2 * (o_.p2_max - o_.p2_min); }

  /// The response at s from `nodes`, and the multiplier of the followed kind nearest `near`
  /// (of a pair, either member). nullopt: the plant refuses s, Newton fails, or there is no
  /// multiplier of that kind (`lost` is then set: a pair met on the real axis, or the real one
  /// left it).
  std::optional<CycleCurveState> at(const Vec2& s, const std::vector<ReducedState>& nodes, std::complex<double> near,
                                    bool* lost = nullptr) const {
    CycleCurveState st;
    st.s = s;
    try {
      const ForcedSystem sys(plant_at_(p1(s(0)), p2(s(1))));
      st.orbit = refine_periodic_orbit(sys, nodes, o_.solver);
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
    if (!st.orbit.converged()) return std::nullopt;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& m : st.orbit.multipliers) {
      if (!of_kind(m)) continue;
      if (std::abs(m - near) < best) {
        best = std::abs(m - near);
        st.mu = m;
      }
    }
    if (!std::isfinite(best)) {
      if (lost) *lost = true;
      return std::nullopt;
    }
    st.g = std::abs(st.mu) - 1.0;
    return st;
  }

  /// grad g at a state, by forward differences in the scaled coordinates.
  std::optional<Vec2> gradient(const CycleCurveState& x) const {
    constexpr double h = 1e-5;
    Vec2 grad;
    for (int k = 0; k < 2; ++k) {
      Vec2 s = x.s;
      s(k) += h;
      const auto y = at(s, x.orbit.nodes, x.mu);
      if (!y) return std::nullopt;
      grad(k) = (y->g - x.g) / h;
    }
    if (!(grad.norm() > 0.0) || !grad.allFinite()) return std::nullopt;
    return grad;
  }

  /// g = 0 on the line s = base + alpha * dir, from alpha = 0, by secant steps; `slope` is
  /// dg/dalpha at the start (grad g . dir).
  /// `near`: where the followed multiplier is expected at `base` (default: where it is at `from`).
  std::optional<CycleCurveState> correct(const Vec2& base, const Vec2& dir, double slope, const CycleCurveState& from,
                                         std::optional<std::complex<double>> near = std::nullopt) const {
    if (!(std::abs(slope) > 0.0)) return std::nullopt;
    double alpha = 0.0;
    std::optional<CycleCurveState> x = at(base, from.orbit.nodes, near ? *near : from.mu);
    if (!x) return std::nullopt;
    for (int it = 0; it < 10; ++it) {
      if (std::abs(x->g) <= o_.tolerance) return x;
      const double step = -x->g / slope;
      if (!std::isfinite(step) || std::abs(step) > 0.5) return std::nullopt;
      const double alpha_next = alpha + step;
      auto y = at(base + alpha_next * dir, x->orbit.nodes, x->mu);
      if (!y) return std::nullopt;
      if (std::abs(alpha_next - alpha) > 0.0 && std::isfinite(y->g - x->g) && y->g != x->g) {
        slope = (y->g - x->g) / (alpha_next - alpha);
      }
      alpha = alpha_next;
      x = std::move(y);
    }
    return std::abs(x->g) <= o_.tolerance ? x : std::nullopt;
  }

  /// A multiplier of the followed kind: off the real axis, or on its negative half.
  [[nodiscard]] bool of_kind(const std::complex<double>& m) const {
    const bool on_axis = std::abs(m.imag()) <= 1e-7 * std::abs(m);
    return kind_ == CriticalKind::complex_pair ? !on_axis : on_axis && m.real() < 0.0;
  }

  /// Where `test` changes sign between the consecutive curve points a and b: the curve's point
  /// on the chord's normal through a + l (b - a), by the same secant corrector, with l chosen by
  /// numeric::regula_falsi (MatCont locates its test functions' zeros on the curve
  /// so). Nothing where a correction fails: the caller then interpolates between a and b.
  [[nodiscard]] std::optional<CycleCurveState> locate(const CycleCurveState& a, const CycleCurveState& b,
                                                      const std::function<double(const CycleCurveState&)>& test) const {
    const double fa = test(a), fb = test(b);
    if (!std::isfinite(fa) || !std::isfinite(fb) || (fa > 0.0) == (fb > 0.0)) return std::nullopt;
    const Vec2 chord = b.s - a.s;
    if (!(chord.norm() > 0.0)) return std::nullopt;
    const Vec2 normal = Vec2(-chord(1), chord(0)).normalized();
    const auto grad = gradient(a);
    if (!grad) return std::nullopt;
    const double slope = grad->dot(normal);
    std::optional<CycleCurveState> best;
    const auto f_at = [&](double l) -> std::optional<double> {
      // The followed multiplier expected between its places at a and b.
      auto y = correct(a.s + l * chord, normal, slope, a, a.mu + l * (b.mu - a.mu));
      if (!y) return std::nullopt;
      const double f = test(*y);
      best = std::move(y);
      return f;
    };
    if (!numeric::regula_falsi(f_at, 0.0, 1.0, fa, fb, {16, 1e-8})) return std::nullopt;
    return best;
  }

  /// The product of |m| - 1 over the multipliers of x other than the followed one (and, of a pair,
  /// its conjugate): its sign changes where one of them crosses the unit circle.
  [[nodiscard]] static double others_on_circle(const CycleCurveState& x) {
    double p = 1.0;
    bool skipped = false;
    for (const auto& m : x.orbit.multipliers) {
      if (std::abs(m - x.mu) < 1e-12 * std::max(1.0, std::abs(m)) && !skipped) {
        skipped = true;
        continue;
      }
      if (x.mu.imag() != 0.0 && std::abs(m - std::conj(x.mu)) < 1e-12 * std::max(1.0, std::abs(m))) continue;
      p *= std::abs(m) - 1.0;
    }
    return p;
  }

  [[nodiscard]] const ForcedPlantAt2& plant_at() const { return plant_at_; }
  [[nodiscard]] const NeimarkSackerCurveOptions& options() const { return o_; }

  /// The curve's point at fixed p2 from a response at or near (p1, p2) (`nodes`): its multiplier
  /// of the followed kind nearest the unit circle (of a pair, the member with Im > 0), corrected
  /// onto the circle in p1. Throws input_error saying which step failed.
  [[nodiscard]] CycleCurveState start(const std::vector<ReducedState>& nodes, double p1, double p2) const {
    const bool pair = kind_ == CriticalKind::complex_pair;
    const Vec2 s0((p1 - o_.p1_min) / (o_.p1_max - o_.p1_min), (p2 - o_.p2_min) / (o_.p2_max - o_.p2_min));
    // The start: the response there, its multiplier nearest the unit circle.
    std::optional<CycleCurveState> x0;
    {
      CycleCurveState probe;
      probe.orbit.nodes = nodes;
      double best = std::numeric_limits<double>::infinity();
      try {
        const ForcedSystem sys(plant_at_(p1, p2));
        probe.orbit = refine_periodic_orbit(sys, nodes, o_.solver);
      } catch (const std::invalid_argument&) {
        throw input_error(fmt::format("start: the plant refuses ({}, {})", p1, p2));
      }
      if (!probe.orbit.converged()) throw input_error("start: Newton does not converge on the given response");
      for (const auto& m : probe.orbit.multipliers) {
        const bool candidate = pair ? m.imag() > 1e-7 * std::abs(m) : of_kind(m);
        if (candidate && std::abs(std::abs(m) - 1.0) < best) {
          best = std::abs(std::abs(m) - 1.0);
          probe.mu = m;
        }
      }
      if (!std::isfinite(best)) {
        throw input_error(pair ? "start: the response has no complex pair of multipliers"
                               : "start: the response has no real negative multiplier");
      }
      probe.s = s0;
      probe.g = std::abs(probe.mu) - 1.0;
      x0 = at(s0, probe.orbit.nodes, probe.mu);
    }
    if (!x0) {
      throw input_error(pair ? "start: no response with a complex pair at the start"
                             : "start: no response with a real negative multiplier at the start");
    }
    // Onto the curve at fixed p2 (the start was located to the one-parameter run's accuracy).
    const auto g0 = gradient(*x0);
    if (!g0) throw input_error("start: |mu| - 1 has no gradient at the start");
    const auto on = correct(s0, Vec2(1.0, 0.0), (*g0)(0), *x0);
    if (!on) {
      throw input_error(pair ? "start: the corrector does not bring the pair onto the unit circle in p1"
                             : "start: the corrector does not bring the multiplier to -1 in p1");
    }
    return *on;
  }

  /// The whole curve through the start found from `nodes` at (p1, p2): both directions and why
  /// each stopped (see Traced).
  struct Traced;
  [[nodiscard]] Traced trace_both(const std::vector<ReducedState>& nodes, double p1, double p2) const;

  static Vec2 tangent_of(const Vec2& grad) { return Vec2(-grad(1), grad(0)).normalized(); }

  /// One direction from `x` along `t`: the points after it, and why it stopped.
  std::string trace(CycleCurveState x, Vec2 grad, Vec2 t, std::vector<CycleCurveState>& out) const {
    double h = std::min(0.02, o_.max_step);
    // The followed multiplier's turn per unit of arclength over the last step: its position at
    // the next point is predicted from it, so that it is told from its conjugate where the pair
    // passes -1 or +1 on the circle (there the two are closer than a step moves them).
    double turn = 0.0;
    while (out.size() < o_.max_points) {
      const Vec2 pred = x.s + h * t;
      const Vec2 normal = grad.normalized();
      auto y = correct(pred, normal, grad.dot(normal), x, x.mu * std::polar(1.0, turn * h));
      // A step that turns the pair by more than 0.3 rad could confuse its members: shorter.
      if (y && std::abs(std::arg(y->mu / x.mu)) > 0.3) y.reset();
      if (y && !inside_box(y->s)) {
        // Land on the side crossed first: the corrector on that side of the box.
        const auto [side, bound, f] = box_exit(x.s, y->s);
        Vec2 base = x.s + f * (y->s - x.s);
        base(side) = bound;
        Vec2 along = Vec2::Zero();
        along(1 - side) = 1.0;
        if (auto e = correct(base, along, grad(1 - side), x); e && inside_box(e->s)) out.push_back(std::move(*e));
        return "reached the parameters' box";
      }
      std::optional<Vec2> grad_next;
      if (y) grad_next = gradient(*y);
      Vec2 t_next = Vec2::Zero();
      if (grad_next) {
        t_next = tangent_of(*grad_next);
        if (t_next.dot(t) < 0.0) t_next = -t_next;
      }
      if (!y || !grad_next || t_next.dot(t) < 0.9) {
        bool lost = false;
        if (!y && h < 1e-3) {
          (void)at(pred, x.orbit.nodes, x.mu, &lost);
          if (lost) {
            return kind_ == CriticalKind::complex_pair
                       ? "the pair met on the real axis (a strong resonance 1:1 or 1:2)"
                       : "the multiplier left the real axis (it met another real one: a strong resonance 1:2 at -1)";
          }
        }
        h *= 0.5;
        if (h < 1e-5) return "the corrector failed at the smallest step";
        continue;
      }
      turn = std::arg(y->mu / x.mu) / (y->s - x.s).norm();
      x = std::move(*y);
      grad = *grad_next;
      t = t_next;
      out.push_back(x);
      h = std::min(1.3 * h, o_.max_step);
    }
    return "max_points";
  }

 private:
  const ForcedPlantAt2& plant_at_;
  const NeimarkSackerCurveOptions& o_;
  CriticalKind kind_;
};

/// A traced curve: the start, the points either side of it, and how each end stopped.
struct CycleCurveTracer::Traced {
  CycleCurveState start;
  std::vector<CycleCurveState> back, fwd;  ///< outward from the start
  std::string why_back, why_fwd;
  /// The points in order along the curve (pointers into this object).
  [[nodiscard]] std::vector<const CycleCurveState*> along() const {
    std::vector<const CycleCurveState*> out;
    for (auto it = back.rbegin(); it != back.rend(); ++it) out.push_back(&*it);
    out.push_back(&start);
    for (const CycleCurveState& x : fwd) out.push_back(&x);
    return out;
  }
  [[nodiscard]] std::string stop_reason() const { return fmt::format("one end: {}; the other: {}", why_back, why_fwd); }
};

inline CycleCurveTracer::Traced CycleCurveTracer::trace_both(const std::vector<ReducedState>& nodes, double p1,
                                                             double p2) const {
  if (nodes.empty()) throw input_error("start: no response nodes given");
  Traced t{start(nodes, p1, p2), {}, {}, {}, {}};
  const auto grad = gradient(t.start);
  if (!grad) throw input_error("start: |mu| - 1 has no gradient on the curve");
  const Vec2 t0 = tangent_of(*grad);
  t.why_back = trace(t.start, *grad, -t0, t.back);
  t.why_fwd = trace(t.start, *grad, t0, t.fwd);
  return t;
}

}  // namespace sailcone::periodic::detail
