#include "sailcone/periodic/neimark_sacker_curve.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "sailcone/exceptions.hpp"
#include "sailcone/internal/parallel_for.hpp"
#include "sailcone/numeric/neimark_sacker_coefficient.hpp"

#include "cycle_curve_tracer.hpp"

namespace sailcone::periodic {

namespace {

using detail::CriticalKind;
using detail::CycleCurveState;
using detail::CycleCurveTracer;

/// A curve point with its normal-form coefficient d.
NeimarkSackerCurvePoint ns_record(const CycleCurveTracer& tr, const CycleCurveState& x) {
  const NeimarkSackerCurveOptions& o = tr.options();
  NeimarkSackerCurvePoint p;
  p.p1 = tr.p1(x.s(0));
  p.p2 = tr.p2(x.s(1));
  p.nodes = x.orbit.nodes;
  p.multipliers = x.orbit.multipliers;
  p.critical = x.mu.imag() > 0.0 ? x.mu : std::conj(x.mu);
  p.theta = std::arg(p.critical);
  if (o.coefficient && x.orbit.monodromy.size() > 0) {
    const ForcedSystem sys(tr.plant_at()(p.p1, p.p2));
    const numeric::PointMap map = [&](const Eigen::VectorXd& y) { return period_map(sys, x.orbit, y, o.solver); };
    if (const auto ns = numeric::neimark_sacker_coefficient(map, x.orbit.monodromy)) {
      p.coefficient = ns->coefficient;
      p.criticality = ns->criticality;
    }
  }
  return p;
}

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
  const CycleCurveTracer tr(plant_at, options, CriticalKind::complex_pair);
  const CycleCurveTracer::Traced traced = tr.trace_both(nodes, p1, p2);
  const std::vector<const CycleCurveState*> along = traced.along();
  NeimarkSackerCurve out;
  // Each point's d is independent of the others (and most of the work: the period map's third
  // derivatives), so the points are recorded side by side, each into its own slot.
  out.points.resize(along.size());
  internal::parallel_for_nested(along.size(), [&](std::size_t i) { out.points[i] = ns_record(tr, *along[i]); });
  out.stop_reason = traced.stop_reason();

  // Each sign change of a test function between two points is located on the curve
  // (CycleCurveTracer::locate), by linear interpolation where that fails.
  using Test = std::function<double(const CycleCurveState&)>;
  auto between = [&](std::size_t i, double f0, double f1, const char* type, const Test& test) {
    const NeimarkSackerCurvePoint& a = out.points[i - 1];
    const NeimarkSackerCurvePoint& b = out.points[i];
    const auto c = sign_change(type, i, f0, f1, a.p1, a.p2, b.p1, b.p2);
    if (!c) return;
    const auto y = tr.locate(*along[i - 1], *along[i], test);
    out.codim2.push_back(y ? Codim2Point{type, tr.p1(y->s(0)), tr.p2(y->s(1)), i} : *c);
  };
  constexpr double pi = std::numbers::pi;
  const auto theta_of = [](const CycleCurveState& x) { return std::arg(x.mu.imag() > 0.0 ? x.mu : std::conj(x.mu)); };
  const auto coefficient_of = [&](const CycleCurveState& x) {
    const NeimarkSackerCurvePoint p = ns_record(tr, x);
    return p.coefficient && p.criticality.rfind("resonance", 0) != 0 ? *p.coefficient
                                                                     : std::numeric_limits<double>::quiet_NaN();
  };
  for (std::size_t i = 1; i < out.points.size(); ++i) {
    const NeimarkSackerCurvePoint& a = out.points[i - 1];
    const NeimarkSackerCurvePoint& b = out.points[i];
    between(i, a.theta - 2.0 * pi / 3.0, b.theta - 2.0 * pi / 3.0, "resonance_1_3",
            [&](const CycleCurveState& x) { return theta_of(x) - 2.0 * pi / 3.0; });
    between(i, a.theta - pi / 2.0, b.theta - pi / 2.0, "resonance_1_4",
            [&](const CycleCurveState& x) { return theta_of(x) - pi / 2.0; });
    if (a.coefficient && b.coefficient && a.criticality.rfind("resonance", 0) != 0 &&
        b.criticality.rfind("resonance", 0) != 0) {
      between(i, *a.coefficient, *b.coefficient, "chenciner", coefficient_of);
    }
    if (others_outside(a) != others_outside(b)) {
      const auto y = tr.locate(*along[i - 1], *along[i], CycleCurveTracer::others_on_circle);
      out.codim2.push_back(y ? Codim2Point{other_crossing(b), tr.p1(y->s(0)), tr.p2(y->s(1)), i}
                             : Codim2Point{other_crossing(b), 0.5 * (a.p1 + b.p1), 0.5 * (a.p2 + b.p2), i});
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
    const std::string& why = front ? traced.why_back : traced.why_fwd;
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
