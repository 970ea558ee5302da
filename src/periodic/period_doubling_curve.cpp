#include "sailcone/periodic/period_doubling_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "sailcone/exceptions.hpp"
#include "sailcone/internal/parallel_for.hpp"
#include "sailcone/numeric/period_doubling_coefficient.hpp"

#include "cycle_curve_tracer.hpp"

namespace sailcone::periodic {

namespace {

using detail::CriticalKind;
using detail::CycleCurveState;
using detail::CycleCurveTracer;

/// A curve point with its flip coefficient c.
PeriodDoublingCurvePoint pd_record(const CycleCurveTracer& tr, const CycleCurveState& x) {
  const NeimarkSackerCurveOptions& o = tr.options();
  PeriodDoublingCurvePoint p;
  p.p1 = tr.p1(x.s(0));
  p.p2 = tr.p2(x.s(1));
  p.nodes = x.orbit.nodes;
  p.multipliers = x.orbit.multipliers;
  p.critical = x.mu.real();
  if (o.coefficient && x.orbit.monodromy.size() > 0) {
    const ForcedSystem sys(tr.plant_at()(p.p1, p.p2));
    const numeric::PointMap map = [&](const Eigen::VectorXd& y) { return period_map(sys, x.orbit, y, o.solver); };
    if (const auto pd = numeric::period_doubling_coefficient(map, x.orbit.monodromy)) {
      p.coefficient = pd->coefficient;
      p.criticality = pd->criticality;
    }
  }
  return p;
}

/// The multipliers other than the followed one outside the unit circle, and which kind crossed
/// between two points (the one nearest the circle at the later point).
int others_outside(const PeriodDoublingCurvePoint& p) {
  int n = 0;
  bool skipped = false;
  for (const auto& m : p.multipliers) {
    if (!skipped && std::abs(m - p.critical) < 1e-12) {
      skipped = true;
      continue;
    }
    n += std::abs(m) > 1.0 ? 1 : 0;
  }
  return n;
}

std::string other_crossing(const PeriodDoublingCurvePoint& p) {
  const std::complex<double>* best = nullptr;
  bool skipped = false;
  for (const auto& m : p.multipliers) {
    if (!skipped && std::abs(m - p.critical) < 1e-12) {
      skipped = true;
      continue;
    }
    if (!best || std::abs(std::abs(m) - 1.0) < std::abs(std::abs(*best) - 1.0)) best = &m;
  }
  if (!best || std::abs(best->imag()) > 1e-7 * std::abs(*best)) return "flip_neimark_sacker";
  return best->real() > 0.0 ? "fold_flip" : "resonance_1_2";
}

}  // namespace

PeriodDoublingCurve continue_period_doubling_curve(const ForcedPlantAt2& plant_at,
                                                   const std::vector<ReducedState>& nodes, double p1, double p2,
                                                   const PeriodDoublingCurveOptions& options) {
  options.validate();
  const CycleCurveTracer tr(plant_at, options, CriticalKind::real_negative);
  const CycleCurveTracer::Traced traced = tr.trace_both(nodes, p1, p2);
  const std::vector<const CycleCurveState*> along = traced.along();
  PeriodDoublingCurve out;
  // The coefficients are independent of each other: side by side, each into its own slot.
  out.points.resize(along.size());
  sailcone::internal::parallel_for_nested(along.size(),
                                          [&](std::size_t i) { out.points[i] = pd_record(tr, *along[i]); });
  out.stop_reason = traced.stop_reason();
  // Each sign change between two points is located on the curve (CycleCurveTracer::locate), by
  // interpolation where that fails.
  const auto coefficient_of = [&](const CycleCurveState& x) {
    const PeriodDoublingCurvePoint p = pd_record(tr, x);
    return p.coefficient ? *p.coefficient : std::numeric_limits<double>::quiet_NaN();
  };
  for (std::size_t i = 1; i < out.points.size(); ++i) {
    const PeriodDoublingCurvePoint& a = out.points[i - 1];
    const PeriodDoublingCurvePoint& b = out.points[i];
    if (a.coefficient && b.coefficient) {
      if (auto c =
              sign_change("generalized_period_doubling", i, *a.coefficient, *b.coefficient, a.p1, a.p2, b.p1, b.p2)) {
        const auto y = tr.locate(*along[i - 1], *along[i], coefficient_of);
        out.codim2.push_back(y ? Codim2Point{c->type, tr.p1(y->s(0)), tr.p2(y->s(1)), i} : *c);
      }
    }
    if (others_outside(a) != others_outside(b)) {
      const auto y = tr.locate(*along[i - 1], *along[i], CycleCurveTracer::others_on_circle);
      out.codim2.push_back(y ? Codim2Point{other_crossing(b), tr.p1(y->s(0)), tr.p2(y->s(1)), i}
                             : Codim2Point{other_crossing(b), 0.5 * (a.p1 + b.p1), 0.5 * (a.p2 + b.p2), i});
    }
  }
  // The multiplier met another real one and left the axis: a 1:2 resonance at that end.
  for (const bool front : {true, false}) {
    const std::string& why = front ? traced.why_back : traced.why_fwd;
    if (why.find("left the real axis") == std::string::npos || out.points.empty()) continue;
    const PeriodDoublingCurvePoint& e = front ? out.points.front() : out.points.back();
    out.codim2.push_back({"resonance_1_2", e.p1, e.p2, front ? 0 : out.points.size() - 1});
  }
  std::stable_sort(out.codim2.begin(), out.codim2.end(),
                   [](const Codim2Point& a, const Codim2Point& b) { return a.point < b.point; });
  return out;
}

}  // namespace sailcone::periodic
