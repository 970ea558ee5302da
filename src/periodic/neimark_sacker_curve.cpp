#include "sailcone/periodic/neimark_sacker_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "sailcone/exceptions.hpp"
#include "sailcone/internal/parallel_for.hpp"
#include "sailcone/numeric/neimark_sacker_coefficient.hpp"

namespace sailcone::periodic {

namespace {

using Vec2 = Eigen::Vector2d;

/// A response on (or near) the curve, in the box's scaled coordinates.
struct NsState {
  Vec2 s;
  PeriodicOrbit orbit;
  /// The followed member of the pair, by continuity: it may be the one with Im < 0, past a point
  /// where the pair went through -1 or +1 together (a 1:2 or 1:1 resonance on the curve).
  std::complex<double> mu;
  double g = 0.0;  ///< |mu| - 1
};

class NsTracer {
 public:
  NsTracer(const ForcedPlantAt2& plant_at, const NeimarkSackerCurveOptions& o) : plant_at_(plant_at), o_(o) {}

  [[nodiscard]] double p1(double s1) const { return o_.p1_min + s1 * (o_.p1_max - o_.p1_min); }
  [[nodiscard]] double p2(double s2) const { return o_.p2_min + s2 * (o_.p2_max - o_.p2_min); }

  /// The response at s from `nodes`, and the complex multiplier nearest `near` (either member).
  /// nullopt: the plant refuses s, Newton fails, or there is no complex pair (`real` is then
  /// set: the pair met on the axis).
  std::optional<NsState> at(const Vec2& s, const std::vector<ReducedState>& nodes, std::complex<double> near,
                            bool* real = nullptr) const {
    NsState st;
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
      if (std::abs(m.imag()) <= 1e-7 * std::abs(m)) continue;
      if (std::abs(m - near) < best) {
        best = std::abs(m - near);
        st.mu = m;
      }
    }
    if (!std::isfinite(best)) {
      if (real) *real = true;
      return std::nullopt;
    }
    st.g = std::abs(st.mu) - 1.0;
    return st;
  }

  /// grad g at a state, by forward differences in the scaled coordinates.
  std::optional<Vec2> gradient(const NsState& x) const {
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
  std::optional<NsState> correct(const Vec2& base, const Vec2& dir, double slope, const NsState& from,
                                 std::optional<std::complex<double>> near = std::nullopt) const {
    if (!(std::abs(slope) > 0.0)) return std::nullopt;
    double alpha = 0.0;
    std::optional<NsState> x = at(base, from.orbit.nodes, near ? *near : from.mu);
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

  static Vec2 tangent_of(const Vec2& grad) { return Vec2(-grad(1), grad(0)).normalized(); }

  /// One direction from `x` along `t`: the points after it, and why it stopped.
  std::string trace(NsState x, Vec2 grad, Vec2 t, std::vector<NsState>& out) const {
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
        bool real = false;
        if (!y && h < 1e-3) {
          (void)at(pred, x.orbit.nodes, x.mu, &real);
          if (real) return "the pair met on the real axis (a strong resonance 1:1 or 1:2)";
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

  [[nodiscard]] NeimarkSackerCurvePoint record(const NsState& x) const {
    NeimarkSackerCurvePoint p;
    p.p1 = p1(x.s(0));
    p.p2 = p2(x.s(1));
    p.nodes = x.orbit.nodes;
    p.multipliers = x.orbit.multipliers;
    p.critical = x.mu.imag() > 0.0 ? x.mu : std::conj(x.mu);
    p.theta = std::arg(p.critical);
    if (o_.coefficient && x.orbit.monodromy.size() > 0) {
      const ForcedSystem sys(plant_at_(p.p1, p.p2));
      const numeric::PointMap map = [&](const Eigen::VectorXd& y) { return period_map(sys, x.orbit, y, o_.solver); };
      if (const auto ns = numeric::neimark_sacker_coefficient(map, x.orbit.monodromy)) {
        p.coefficient = ns->coefficient;
        p.criticality = ns->criticality;
      }
    }
    return p;
  }

 private:
  const ForcedPlantAt2& plant_at_;
  const NeimarkSackerCurveOptions& o_;
};

/// The multipliers other than the followed pair: how many lie outside the unit circle, and the
/// one nearest the circle at the later point (which kind crossed).
int others_outside(const NeimarkSackerCurvePoint& p) {
  int n = 0;
  for (const auto& m : p.multipliers) {
    if (std::abs(m - p.critical) < 1e-12 || std::abs(m - std::conj(p.critical)) < 1e-12) continue;
    n += std::abs(m) > 1.0 ? 1 : 0;
  }
  return n;
}

std::string other_crossing(const NeimarkSackerCurvePoint& p) {
  const std::complex<double>* best = nullptr;
  for (const auto& m : p.multipliers) {
    if (std::abs(m - p.critical) < 1e-12 || std::abs(m - std::conj(p.critical)) < 1e-12) continue;
    if (!best || std::abs(std::abs(m) - 1.0) < std::abs(std::abs(*best) - 1.0)) best = &m;
  }
  if (!best) return "double_neimark_sacker";
  if (std::abs(best->imag()) > 1e-7 * std::abs(*best)) return "double_neimark_sacker";
  return best->real() > 0.0 ? "fold_neimark_sacker" : "flip_neimark_sacker";
}

}  // namespace

void NeimarkSackerCurveOptions::validate() const {
  validate_curve_box(p1_min, p1_max, p2_min, p2_max, max_points, max_step);
  if (!(std::isfinite(tolerance) && tolerance >= 1e-13 && tolerance <= 1e-3)) {
    throw input_error(fmt::format("tolerance: must be in [1e-13, 1e-3], got {}", tolerance));
  }
  solver.validate();
}

NeimarkSackerCurve continue_neimark_sacker_curve(const ForcedPlantAt2& plant_at, const std::vector<ReducedState>& nodes,
                                                 double p1, double p2, const NeimarkSackerCurveOptions& options) {
  options.validate();
  if (nodes.empty()) throw input_error("start: no response nodes given");
  const NsTracer tr(plant_at, options);
  const Vec2 s0((p1 - options.p1_min) / (options.p1_max - options.p1_min),
                (p2 - options.p2_min) / (options.p2_max - options.p2_min));
  // The start: the response there, its pair nearest the unit circle.
  std::optional<NsState> x0;
  {
    NsState probe;
    probe.orbit.nodes = nodes;
    double best = std::numeric_limits<double>::infinity();
    try {
      const ForcedSystem sys(plant_at(p1, p2));
      probe.orbit = refine_periodic_orbit(sys, nodes, options.solver);
    } catch (const std::invalid_argument&) {
      throw input_error(fmt::format("start: the plant refuses ({}, {})", p1, p2));
    }
    if (!probe.orbit.converged()) throw input_error("start: Newton does not converge on the given response");
    for (const auto& m : probe.orbit.multipliers) {
      if (m.imag() > 1e-7 * std::abs(m) && std::abs(std::abs(m) - 1.0) < best) {
        best = std::abs(std::abs(m) - 1.0);
        probe.mu = m;
      }
    }
    if (!std::isfinite(best)) throw input_error("start: the response has no complex pair of multipliers");
    probe.s = s0;
    probe.g = std::abs(probe.mu) - 1.0;
    x0 = tr.at(s0, probe.orbit.nodes, probe.mu);
  }
  if (!x0) throw input_error("start: no response with a complex pair at the start");
  // Onto the curve at fixed p2 (the start was located to the one-parameter run's accuracy).
  const auto g0 = tr.gradient(*x0);
  if (!g0) throw input_error("start: |mu| - 1 has no gradient at the start");
  const auto start = tr.correct(s0, Vec2(1.0, 0.0), (*g0)(0), *x0);
  if (!start) throw input_error("start: the corrector does not bring the pair onto the unit circle in p1");
  const auto grad = tr.gradient(*start);
  if (!grad) throw input_error("start: |mu| - 1 has no gradient on the curve");
  const Vec2 t0 = NsTracer::tangent_of(*grad);
  std::vector<NsState> back, fwd;
  const std::string why_back = tr.trace(*start, *grad, -t0, back);
  const std::string why_fwd = tr.trace(*start, *grad, t0, fwd);
  NeimarkSackerCurve out;
  std::vector<const NsState*> along;
  for (auto it = back.rbegin(); it != back.rend(); ++it) along.push_back(&*it);
  along.push_back(&*start);
  for (const NsState& x : fwd) along.push_back(&x);
  // Each point's d is independent of the others (and most of the work: the period map's third
  // derivatives), so the points are recorded side by side, each into its own slot.
  out.points.resize(along.size());
  internal::parallel_for_nested(along.size(), [&](std::size_t i) { out.points[i] = tr.record(*along[i]); });
  out.stop_reason = fmt::format("one end: {}; the other: {}", why_back, why_fwd);

  auto between = [&](std::size_t i, double f0, double f1, const char* type) {
    const NeimarkSackerCurvePoint& a = out.points[i - 1];
    const NeimarkSackerCurvePoint& b = out.points[i];
    if (auto c = sign_change(type, i, f0, f1, a.p1, a.p2, b.p1, b.p2)) out.codim2.push_back(*c);
  };
  constexpr double pi = std::numbers::pi;
  for (std::size_t i = 1; i < out.points.size(); ++i) {
    const NeimarkSackerCurvePoint& a = out.points[i - 1];
    const NeimarkSackerCurvePoint& b = out.points[i];
    between(i, a.theta - 2.0 * pi / 3.0, b.theta - 2.0 * pi / 3.0, "resonance_1_3");
    between(i, a.theta - pi / 2.0, b.theta - pi / 2.0, "resonance_1_4");
    if (a.coefficient && b.coefficient && a.criticality.rfind("resonance", 0) != 0 &&
        b.criticality.rfind("resonance", 0) != 0) {
      between(i, *a.coefficient, *b.coefficient, "chenciner");
    }
    if (others_outside(a) != others_outside(b)) {
      out.codim2.push_back({other_crossing(b), 0.5 * (a.p1 + b.p1), 0.5 * (a.p2 + b.p2), i});
    }
  }
  // The followed member changes half-plane: the pair went through -1 (1:2) or +1 (1:1) together,
  // on the circle. Located where Im mu = 0 by linear interpolation.
  for (std::size_t i = 1; i < along.size(); ++i) {
    const std::complex<double> a = along[i - 1]->mu, b = along[i]->mu;
    if ((a.imag() > 0.0) == (b.imag() > 0.0)) continue;
    const double w = a.imag() / (a.imag() - b.imag());
    const NeimarkSackerCurvePoint& pa = out.points[i - 1];
    const NeimarkSackerCurvePoint& pb = out.points[i];
    out.codim2.push_back({a.real() + b.real() < 0.0 ? "resonance_1_2" : "resonance_1_1", pa.p1 + w * (pb.p1 - pa.p1),
                          pa.p2 + w * (pb.p2 - pa.p2), i});
  }
  // A pair that met the axis: the end where it did, 1:1 at +1, 1:2 at -1.
  for (const bool front : {true, false}) {
    const std::string& why = front ? why_back : why_fwd;
    if (why.find("real axis") == std::string::npos || out.points.empty()) continue;
    const NeimarkSackerCurvePoint& e = front ? out.points.front() : out.points.back();
    out.codim2.push_back(
        {e.theta < pi / 2.0 ? "resonance_1_1" : "resonance_1_2", e.p1, e.p2, front ? 0 : out.points.size() - 1});
  }
  std::stable_sort(out.codim2.begin(), out.codim2.end(),
                   [](const Codim2Point& a, const Codim2Point& b) { return a.point < b.point; });
  return out;
}

}  // namespace sailcone::periodic
