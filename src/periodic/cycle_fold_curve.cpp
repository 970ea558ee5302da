#include "sailcone/periodic/cycle_fold_curve.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/numeric/regula_falsi.hpp"

namespace sailcone::periodic {

namespace {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Vec2 = Eigen::Vector2d;

/// A converged point of the fold curve.
struct FoldState {
  std::vector<ReducedState> nodes;
  Vec2 s;        ///< the box's scaled coordinates
  VecX v, w;     ///< right and left null vectors of J (c^T v = b^T w = 1)
  VecX tangent;  ///< (dX, ds1, ds2), unit, in the charts of `nodes`
  PeriodicOrbit orbit;
  double a = 0.0;  ///< the fold's quadratic coefficient
};

class FoldTracer {
 public:
  FoldTracer(const ForcedPlantAt2& plant_at, const CycleFoldCurveOptions& o, int n)
      : plant_at_(plant_at), o_(o), n_(n) {}

  [[nodiscard]] double p1(double s1) const { return o_.p1_min + s1 * (o_.p1_max - o_.p1_min); }
  [[nodiscard]] double p2(double s2) const { return o_.p2_min + s2 * (o_.p2_max - o_.p2_min); }
  [[nodiscard]] ForcedSystem system(const Vec2& s) const { return ForcedSystem(plant_at_(p1(s(0)), p2(s(1)))); }

  /// F at the nodes displaced by `delta` in their charts, at s.
  [[nodiscard]] VecX residual(const std::vector<ReducedState>& nodes, const Vec2& s, const VecX& delta) const {
    const ForcedSystem sys = system(s);
    const auto e = shooting_equations(sys, delta.size() ? displace_nodes(sys, nodes, delta) : nodes, o_.solver, false);
    if (!e.finite) throw std::invalid_argument("the shooting equations are not finite there");
    return e.residual;
  }

  /// (v, w, g) of the bordered system.
  struct Bordered {
    VecX v, w;
    double g;
  };
  [[nodiscard]] Bordered bordered(const MatX& j, const VecX& b, const VecX& c) const {
    MatX m(n_ + 1, n_ + 1);
    m.topLeftCorner(n_, n_) = j;
    m.topRightCorner(n_, 1) = b;
    m.bottomLeftCorner(1, n_) = c.transpose();
    m(n_, n_) = 0.0;
    VecX e = VecX::Zero(n_ + 1);
    e(n_) = 1.0;
    const VecX x = m.fullPivLu().solve(e);
    const VecX y = m.transpose().fullPivLu().solve(e);
    return {x.head(n_), y.head(n_), x(n_)};
  }

  /// dF/ds (n x 2), by central differences.
  [[nodiscard]] MatX parameter_jacobian(const std::vector<ReducedState>& nodes, const Vec2& s) const {
    MatX fs(n_, 2);
    for (int k = 0; k < 2; ++k) {
      Vec2 a = s, b = s;
      a(k) += kEpsS;
      b(k) -= kEpsS;
      fs.col(k) = (residual(nodes, a, VecX()) - residual(nodes, b, VecX())) / (2.0 * kEpsS);
    }
    return fs;
  }

  /// dg/dz = -w^T (dJ/dz) v, z = (X, s), from mixed second differences of F along v.
  [[nodiscard]] VecX g_row(const std::vector<ReducedState>& nodes, const Vec2& s, const VecX& f0, const VecX& v,
                           const VecX& w) const {
    VecX row(n_ + 2);
    const VecX dv = kDelta * v;
    const VecX f_v = residual(nodes, s, dv);
    for (int j = 0; j < n_; ++j) {
      VecX e = VecX::Zero(n_);
      e(j) = kEpsX;
      const VecX mixed = residual(nodes, s, e + dv) - residual(nodes, s, e) - f_v + f0;
      row(j) = -w.dot(mixed) / (kEpsX * kDelta);
    }
    for (int k = 0; k < 2; ++k) {
      Vec2 t = s;
      t(k) += kEpsS;
      const VecX mixed = residual(nodes, t, dv) - residual(nodes, t, VecX()) - f_v + f0;
      row(n_ + k) = -w.dot(mixed) / (kEpsS * kDelta);
    }
    return row;
  }

  /// v (n_ node coordinates, or a tangent's n_ + 2) given in the charts of `from` as the same
  /// displacements in the charts of `to`: itself where every node keeps its chart's axis (the
  /// charts then differ by a turn of the order of a step), carried across where a chart's basis
  /// jumped (periodic/branch_continuation's arclength_row says why).
  [[nodiscard]] VecX carried(const VecX& v, const std::vector<ReducedState>& from, const std::vector<ReducedState>& to,
                             const Vec2& s) const {
    VecX out = v;
    out.head(n_) = carry_displacement(system(s), from, to, v.head(n_));
    return out;
  }

  /// Newton on [F; g; constraint] from (nodes, s). The constraint: t^T (dz) = 0 along the
  /// predicted step's hyperplane, or, with `pin`, s(pin->first) = pin->second. t and the
  /// bordering vectors b, c are in the charts of `basis` (the nodes the step started from).
  std::optional<FoldState> correct(std::vector<ReducedState> nodes, Vec2 s, const VecX* t,
                                   std::optional<std::pair<int, double>> pin, const VecX& b_basis, const VecX& c_basis,
                                   const std::vector<ReducedState>& basis) const {
    const Vec2 s_pred = s;
    const std::vector<ReducedState> predicted = nodes;
    VecX moved = VecX::Zero(n_);
    VecX row;
    std::vector<ReducedState> row_nodes;
    try {
      for (int it = 0; it < 12; ++it) {
        const ForcedSystem sys = system(s);
        const auto e = shooting_equations(sys, nodes, o_.solver, true);
        if (!e.finite) return std::nullopt;
        const bool jumped = !same_chart_axes(basis, nodes) || !same_chart_axes(basis, predicted);
        const VecX b = carried(b_basis, basis, nodes, s), c = carried(c_basis, basis, nodes, s);
        const VecX t_here = t ? carried(*t, basis, nodes, s) : VecX();
        const Bordered bd = bordered(e.jacobian, b, c);
        const double res = e.residual.lpNorm<Eigen::Infinity>();
        // Taken once (a chord in its last row), again where the iterate's charts changed basis.
        if (row.size() == 0 || !same_chart_axes(row_nodes, nodes)) {
          row = g_row(nodes, s, e.residual, bd.v, bd.w);
          row_nodes = nodes;
        }
        if (res <= o_.solver.tolerance && std::abs(bd.g) <= kTolG) {
          FoldState st;
          st.nodes = nodes;
          st.s = s;
          st.v = bd.v;
          st.w = bd.w;
          st.orbit = orbit_at(sys, nodes, e, o_.solver);
          const MatX fs = parameter_jacobian(nodes, s);
          const VecX full_row = g_row(nodes, s, e.residual, bd.v, bd.w);
          // The tangent: the null vector of [[J, F_s], [dg/dz]], fixed by t^T tangent = 1 on the
          // way (oriented along the step), from the kernel at the start.
          MatX k(n_ + 1, n_ + 2);
          k.topLeftCorner(n_, n_) = e.jacobian;
          k.topRightCorner(n_, 2) = fs;
          k.row(n_) = full_row.transpose();
          if (t) {
            MatX a(n_ + 2, n_ + 2);
            a.topRows(n_ + 1) = k;
            a.row(n_ + 1) = t_here.transpose();
            VecX rhs = VecX::Zero(n_ + 2);
            rhs(n_ + 1) = 1.0;
            st.tangent = a.fullPivLu().solve(rhs);
          } else {
            const Eigen::JacobiSVD<MatX> svd(k, Eigen::ComputeFullV);
            st.tangent = svd.matrixV().col(n_ + 1);
          }
          if (!st.tangent.allFinite() || st.tangent.norm() == 0.0) return std::nullopt;
          st.tangent.normalize();
          if (t && st.tangent.dot(t_here) < 0.0) st.tangent = -st.tangent;
          const VecX dv = kDelta * bd.v;
          const VecX d2 = (residual(nodes, s, dv) + residual(nodes, s, -dv) - 2.0 * e.residual) / (kDelta * kDelta);
          st.a = 0.5 * bd.w.dot(d2);
          return st;
        }
        const MatX fs = parameter_jacobian(nodes, s);
        MatX a(n_ + 2, n_ + 2);
        a.topLeftCorner(n_, n_) = e.jacobian;
        a.topRightCorner(n_, 2) = fs;
        a.row(n_) = row.transpose();
        VecX rhs(n_ + 2);
        rhs.head(n_) = -e.residual;
        rhs(n_) = -bd.g;
        a.row(n_ + 1).setZero();
        if (pin) {
          a(n_ + 1, n_ + pin->first) = 1.0;
          rhs(n_ + 1) = -(s(pin->first) - pin->second);
        } else if (!jumped) {
          a.row(n_ + 1) = t->transpose();
          rhs(n_ + 1) = -(t->head(n_).dot(moved) + t->tail(2).dot(s - s_pred));
        } else {
          // Keller's condition measured in t's own charts, its row carried into the iterate's.
          const VecX away = chart_coordinates(sys, basis, nodes) - chart_coordinates(sys, basis, predicted);
          a.row(n_ + 1) = t_here.transpose();
          rhs(n_ + 1) = -(t->head(n_).dot(away) + t->tail(2).dot(s - s_pred));
        }
        const VecX x = a.fullPivLu().solve(rhs);
        if (!x.allFinite()) return std::nullopt;
        nodes = displace_nodes(sys, nodes, x.head(n_));
        moved += x.head(n_);
        s += x.tail(2);
        if ((s - s_pred).norm() > 0.5) return std::nullopt;  // ran away
      }
    } catch (const std::invalid_argument&) {
      return std::nullopt;  // the plant refuses a parameter value on the way: a failed step
    }
    return std::nullopt;
  }

  /// One direction from `x` along `t`: the points after it, and why it stopped.
  std::string trace(FoldState x, VecX t, std::vector<FoldState>& out) const {
    double h = std::min(0.02, o_.max_step);
    int creeping = 0;  // accepted steps running shorter than kCreep: the curve is not getting on
    while (out.size() < o_.max_points) {
      std::optional<FoldState> y;
      Vec2 s_pred = x.s + h * t.tail(2);
      try {
        const ForcedSystem sys = system(x.s);
        y = correct(displace_nodes(sys, x.nodes, h * t.head(n_)), s_pred, &t, std::nullopt, x.w, x.v, x.nodes);
      } catch (const std::invalid_argument&) {
        y.reset();
      }
      if (y && !inside_box(y->s)) {
        // Land on the side crossed first, the corrector pinned to it.
        const auto [side, bound, f] = box_exit(x.s, y->s);
        std::optional<FoldState> e;
        try {
          const ForcedSystem sys = system(x.s);
          e = correct(displace_nodes(sys, x.nodes, f * h * t.head(n_)), x.s + f * h * t.tail(2), &t,
                      std::make_pair(side, bound), x.w, x.v, x.nodes);
        } catch (const std::invalid_argument&) {
          e.reset();
        }
        if (e && inside_box(e->s)) out.push_back(std::move(*e));
        return "reached the parameters' box";
      }
      // The turn of the tangent, both in y's charts.
      if (!y || y->tangent.dot(carried(t, x.nodes, y->nodes, y->s)) < 0.9) {
        h *= 0.5;
        if (h < 1e-6) return "the corrector failed at the smallest step";
        continue;
      }
      t = y->tangent;
      x = *y;
      out.push_back(std::move(*y));
      creeping = h < kCreep ? creeping + 1 : 0;
      if (creeping >= kCreepSteps) return kStalled;
      h = std::min(1.3 * h, o_.max_step);
    }
    return "max_points";
  }

  /// Where `test` changes sign between the consecutive curve points a and b: the curve is
  /// followed again from a toward b by the same corrector, at arclengths h chosen by
  /// numeric::regula_falsi (as MatCont locates its test functions' zeros on the curve). Nothing
  /// where the bracket cannot be followed: the caller then interpolates between a and b.
  std::optional<FoldState> locate(const FoldState& a, const FoldState& b,
                                  const std::function<double(const FoldState&)>& test) const {
    const double fa = test(a), fb = test(b);
    if (!std::isfinite(fa) || !std::isfinite(fb) || (fa > 0.0) == (fb > 0.0)) return std::nullopt;
    try {
      const ForcedSystem sys = system(a.s);
      VecX chord(n_ + 2);
      chord.head(n_) = chart_coordinates(sys, a.nodes, b.nodes);
      chord.tail(2) = b.s - a.s;
      VecX t = a.tangent;
      if (t.dot(chord) < 0.0) t = -t;
      double h_hi = t.dot(chord);
      if (!(h_hi > 0.0)) return std::nullopt;
      const auto at = [&](double h) {
        return correct(displace_nodes(sys, a.nodes, h * t.head(n_)), a.s + h * t.tail(2), &t, std::nullopt, a.w, a.v,
                       a.nodes);
      };
      std::optional<FoldState> hi;
      double f_hi = 0.0;
      for (int grow = 0;; ++grow) {
        hi = at(h_hi);
        if (!hi) return std::nullopt;
        f_hi = test(*hi);
        if (!std::isfinite(f_hi)) return std::nullopt;
        if ((f_hi > 0.0) != (fa > 0.0)) break;
        if (grow == 4) return std::nullopt;
        h_hi *= 1.5;
      }
      std::optional<FoldState> best = hi;
      const auto f_at = [&](double h) -> std::optional<double> {
        auto y = at(h);
        if (!y) return std::nullopt;
        const double f = test(*y);
        best = std::move(y);
        return f;
      };
      if (!numeric::regula_falsi(f_at, 0.0, h_hi, fa, f_hi, {16, 1e-7})) return std::nullopt;
      return best;
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
  }

  static constexpr const char* kStalled = "the steps collapsed (10 running under 1e-4 of the box)";
  static constexpr double kCreep = 1e-4;  // [-] arclength, of the box's sides
  static constexpr int kCreepSteps = 10;

  static constexpr double kEpsX = 1e-3;   // [-] chart coordinates, for the mixed differences
  static constexpr double kEpsS = 1e-5;   // [-] of the box's sides
  static constexpr double kDelta = 1e-3;  // [-] along v
  static constexpr double kTolG = 1e-7;   // [-] the fold condition

 private:
  const ForcedPlantAt2& plant_at_;
  const CycleFoldCurveOptions& o_;
  int n_;
};

/// The multipliers other than the fold's (the real one nearest +1): how many lie outside the
/// unit circle, and which kind is nearest it.
std::vector<std::complex<double>> others(const std::vector<std::complex<double>>& multipliers) {
  std::vector<std::complex<double>> r = multipliers;
  auto fold = std::min_element(r.begin(), r.end(),
                               [](const auto& x, const auto& y) { return std::abs(x - 1.0) < std::abs(y - 1.0); });
  if (fold != r.end()) r.erase(fold);
  return r;
}

}  // namespace

void CycleFoldCurveOptions::validate() const {
  validate_curve_box(p1_min, p1_max, p2_min, p2_max, max_points, max_step);
  solver.validate();
}

CycleFoldCurve continue_cycle_fold_curve(const ForcedPlantAt2& plant_at, const std::vector<ReducedState>& nodes,
                                         double p1, double p2, const CycleFoldCurveOptions& options) {
  options.validate();
  if (nodes.empty()) throw input_error("start: no response nodes given");
  const Vec2 s0((p1 - options.p1_min) / (options.p1_max - options.p1_min),
                (p2 - options.p2_min) / (options.p2_max - options.p2_min));
  ForcedSystem sys0 = [&] {
    try {
      return ForcedSystem(plant_at(p1, p2));
    } catch (const std::invalid_argument&) {
      throw input_error(fmt::format("start: the plant refuses ({}, {})", p1, p2));
    }
  }();
  const int n = static_cast<int>(nodes.size()) * shooting_dimension(sys0);
  const FoldTracer tr(plant_at, options, n);
  // The bordering vectors at the start: the singular vectors of J's smallest singular value.
  const auto e0 = shooting_equations(sys0, nodes, options.solver, true);
  if (!e0.finite || e0.jacobian.rows() != n)
    throw input_error("start: the shooting equations fail on the given response");
  const Eigen::JacobiSVD<MatX> svd(e0.jacobian, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const VecX c0 = svd.matrixV().col(n - 1);
  const VecX b0 = svd.matrixU().col(n - 1);
  // Onto the fold at fixed p2 (the start was located to the one-parameter run's accuracy).
  const auto start = tr.correct(nodes, s0, nullptr, std::make_pair(1, s0(1)), b0, c0, nodes);
  if (!start) throw input_error("start: Newton on the fold system does not converge from the located fold");
  std::vector<FoldState> back, fwd;
  const std::string why_back = tr.trace(*start, -start->tangent, back);
  const std::string why_fwd = tr.trace(*start, start->tangent, fwd);
  CycleFoldCurve out;
  auto record = [&](const FoldState& x) {
    CycleFoldCurvePoint p;
    p.p1 = tr.p1(x.s(0));
    p.p2 = tr.p2(x.s(1));
    p.nodes = x.nodes;
    p.multipliers = x.orbit.multipliers;
    p.fold_coefficient = x.a;
    // Its samples over the period, for the kinks it crosses or touches.
    const ForcedSystem sys = tr.system(x.s);
    p.kinks = kink_extremes(sys, sample_response(sys, x.orbit, Eigen::Vector3d::UnitY(), options.solver));
    out.points.push_back(std::move(p));
  };
  // The back direction's a and v are oriented from the start's bordering as well: continuous.
  std::vector<const FoldState*> states;  // out.points' states, in their order
  for (auto it = back.rbegin(); it != back.rend(); ++it) states.push_back(&*it);
  states.push_back(&*start);
  for (const FoldState& x : fwd) states.push_back(&x);
  for (const FoldState* x : states) record(*x);
  static constexpr const char* grazing_types[3] = {"grazing_aerodynamic", "grazing_solar", "grazing_potential"};
  // An end where the smooth corrector gave up next to a kink surface: the fold meets a grazing.
  constexpr double grazing_tolerance = 2e-3;
  const auto at_end = [&](const std::string& why, const CycleFoldCurvePoint& p, std::size_t index) {
    if (why != "the corrector failed at the smallest step" && why != FoldTracer::kStalled) return why;
    const std::optional<NearestKink> k = nearest_kink(p.kinks, grazing_tolerance);
    if (!k) return why;
    out.codim2.push_back({grazing_types[k->kink], p.p1, p.p2, index});
    return fmt::format(
        "{}, where the response grazes the {} kink {} = 0 (its {} over the period {:.2g}): the shooting equations are "
        "not smooth there, and the smooth fold condition does not carry the curve past it",
        why, kink_name(k->kink), kink_function_name(k->kink), k->at_min ? "least value" : "largest value", k->value);
  };
  const std::string end_back = at_end(why_back, out.points.front(), 0);
  const std::string end_fwd = at_end(why_fwd, out.points.back(), out.points.size() - 1);
  out.stop_reason = fmt::format("one end: {}; the other: {}", end_back, end_fwd);
  // Codimension-two points where a test function changes sign between two points, located on
  // the curve (FoldTracer::locate), by linear interpolation where that fails.
  using StateTest = std::function<double(const FoldState&)>;
  const auto kinks_of = [&](const FoldState& x) {
    const ForcedSystem sys = tr.system(x.s);
    return kink_extremes(sys, sample_response(sys, x.orbit, Eigen::Vector3d::UnitY(), options.solver));
  };
  const auto between = [&](std::size_t i, const char* type, double fa, double fb, const StateTest& test) {
    const CycleFoldCurvePoint& a = out.points[i - 1];
    const CycleFoldCurvePoint& b = out.points[i];
    const auto c = sign_change(type, i, fa, fb, a.p1, a.p2, b.p1, b.p2);
    if (!c) return;
    if (const auto y = tr.locate(*states[i - 1], *states[i], test)) {
      out.codim2.push_back({type, tr.p1(y->s(0)), tr.p2(y->s(1)), i});
    } else {
      out.codim2.push_back(*c);
    }
  };
  // The product of |mu| - 1 over the multipliers other than the fold's: its sign changes where
  // one of them crosses the unit circle.
  const auto circle_test = [](const std::vector<std::complex<double>>& multipliers) {
    double p = 1.0;
    for (const auto& m : others(multipliers)) p *= std::abs(m) - 1.0;
    return p;
  };
  for (std::size_t i = 1; i < out.points.size(); ++i) {
    const CycleFoldCurvePoint& a = out.points[i - 1];
    const CycleFoldCurvePoint& b = out.points[i];
    between(i, "cusp", a.fold_coefficient, b.fold_coefficient, [](const FoldState& x) { return x.a; });
    auto outside = [](const std::vector<std::complex<double>>& m) {
      return std::count_if(m.begin(), m.end(), [](const auto& x) { return std::abs(x) > 1.0; });
    };
    const auto oa = others(a.multipliers), ob = others(b.multipliers);
    if (outside(oa) != outside(ob) && !ob.empty()) {
      const auto m = *std::min_element(ob.begin(), ob.end(), [](const auto& x, const auto& y) {
        return std::abs(std::abs(x) - 1.0) < std::abs(std::abs(y) - 1.0);
      });
      const char* type = std::abs(m.imag()) > 1e-7 * std::abs(m) ? "fold_neimark_sacker"
                         : m.real() > 0.0                        ? "resonance_1_1"
                                                                 : "fold_flip";
      const double ca = circle_test(a.multipliers), cb = circle_test(b.multipliers);
      const auto y = (ca > 0.0) != (cb > 0.0)
                         ? tr.locate(*states[i - 1], *states[i],
                                     [&](const FoldState& x) { return circle_test(x.orbit.multipliers); })
                         : std::nullopt;
      out.codim2.push_back(y ? Codim2Point{type, tr.p1(y->s(0)), tr.p2(y->s(1)), i}
                             : Codim2Point{type, 0.5 * (a.p1 + b.p1), 0.5 * (a.p2 + b.p2), i});
    }
    // A kink function's extreme through zero between the two points: the response starts or
    // stops crossing that kink surface.
    for (int k = 0; k < 3; ++k) {
      for (const bool at_min : {true, false}) {
        const double fa = at_min ? a.kinks.min(k) : a.kinks.max(k);
        const double fb = at_min ? b.kinks.min(k) : b.kinks.max(k);
        between(i, grazing_types[k], fa, fb, [&, k, at_min](const FoldState& x) {
          const KinkExtremes e = kinks_of(x);
          return at_min ? e.min(k) : e.max(k);
        });
      }
    }
  }
  return out;
}

}  // namespace sailcone::periodic
