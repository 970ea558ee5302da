#include "sailcone/periodic/hopf_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "sailcone/exceptions.hpp"
#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/numeric/regula_falsi.hpp"
#include "sailcone/periodic/equilibrium_chart.hpp"
#include "sailcone/periodic/hopf_criticality.hpp"
#include "sailcone/periodic/kink_grazing.hpp"

namespace sailcone::periodic {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat56 = Eigen::Matrix<double, 5, 6>;

/// The eigenvalues of a chart Jacobian, with the critical one nearest `guess`: of a Hopf curve
/// the pair member with Im > 0, of a fold curve a real eigenvalue.
struct Spectrum {
  Eigen::Vector4cd values;
  int critical = -1;  ///< index of the critical eigenvalue, -1: none of the kind
};

Spectrum spectrum(const Eigen::Matrix4d& a, std::complex<double> guess, CurveType type) {
  Spectrum s;
  s.values = Eigen::EigenSolver<Eigen::Matrix4d>(a, false).eigenvalues();
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    if (type == CurveType::hopf ? s.values(i).imag() <= 1e-9 : std::abs(s.values(i).imag()) > 1e-9) continue;
    const double d = std::abs(s.values(i) - guess);
    if (d < best) {
      best = d;
      s.critical = i;
    }
  }
  return s;
}

/// What a step of the tracer holds fixed besides the chart: the critical eigenvalue it follows
/// (a Hopf curve), and the bordering vectors of the fold function (fold and branch-point curves):
/// b and c, the left and right null vectors of the chart Jacobian at the step's start.
struct Anchor {
  std::complex<double> lambda;
  Eigen::Vector4d b = Eigen::Vector4d::Zero(), c = Eigen::Vector4d::Zero();
};

/// The bordering vectors at a chart Jacobian: its left and right singular vectors of the least
/// singular value (Govaerts' choice, as MatCont updates them after each point).
void set_border(Anchor& anchor, const Eigen::Matrix4d& a) {
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  anchor.b = svd.matrixU().col(3);
  anchor.c = svd.matrixV().col(3);
}

/// The minimally augmented fold function (Govaerts 2000; MatCont's LP curve): g of
///   [A b; c^T 0] [v; g] = [0; 1],
/// zero exactly where A is singular, and smooth there while A's rank is 3, through a
/// Bogdanov-Takens point (a double zero eigenvalue), where the real eigenvalue nearest zero is not.
double fold_function(const Eigen::Matrix4d& a, const Anchor& anchor) {
  Eigen::Matrix<double, 5, 5> m;
  m.topLeftCorner<4, 4>() = a;
  m.topRightCorner<4, 1>() = anchor.b;
  m.bottomLeftCorner<1, 4>() = anchor.c.transpose();
  m(4, 4) = 0.0;
  Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
  rhs(4) = 1.0;
  return m.partialPivLu().solve(rhs)(4);
}

/// On a Hopf curve: the critical pair's frequency over omega_o (the pair with Im > 0 nearest the
/// imaginary axis), NaN when there is none.
double pair_frequency(const HopfCurvePoint& p) {
  double best = std::numeric_limits<double>::infinity(), w = std::numeric_limits<double>::quiet_NaN();
  for (const auto& l : p.eigenvalues) {
    if (l.imag() > 1e-9 && std::abs(l.real()) < best) {
      best = std::abs(l.real());
      w = l.imag();
    }
  }
  return w;
}

class Tracer {
 public:
  Tracer(const PlantAt2& plant_at, const HopfCurveOptions& o) : plant_at_(plant_at), o_(o) {}

  [[nodiscard]] double p1(double s1) const { return o_.p1_min + s1 * (o_.p1_max - o_.p1_min); }
  [[nodiscard]] double p2(double s2) const { return o_.p2_min + s2 * (o_.p2_max - o_.p2_min); }

  /// The augmented residual at z = (y, s1, s2) in the chart at `center`.
  std::optional<Vec5> residual(const Vec6& z, const Eigen::Vector3d& center, const Anchor& anchor) const {
    PlantWithSpin ps;
    try {
      ps = plant_at_(p1(z(4)), p2(z(5)));
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
    const ForcedSystem sys(ps.plant);
    const EquilibriumChart chart(sys, center, ps.omega_n);
    const Eigen::Vector4d y = z.head<4>();
    const Eigen::Vector4d f = chart.field(y);
    const Eigen::Matrix4d a = chart_jacobian(chart, y);
    Vec5 r;
    if (o_.type == CurveType::nonsmooth_fold) {
      r << f, kink_value(sys, chart, y);
    } else if (o_.type == CurveType::hopf) {
      const Spectrum s = spectrum(a, anchor.lambda, o_.type);
      if (s.critical < 0) return std::nullopt;
      r << f, s.values(s.critical).real();
    } else {
      r << f, fold_function(a, anchor);
    }
    return r;
  }

  /// The chart Jacobian at y by central differences.
  static Eigen::Matrix4d chart_jacobian(const EquilibriumChart& chart, const Eigen::Vector4d& y) {
    Eigen::Matrix4d a;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d e = Eigen::Vector4d::Zero();
      e(k) = 1e-6;
      a.col(k) = (chart.field(y + e) - chart.field(y - e)) / 2e-6;
    }
    return a;
  }

  /// [-] the followed kink function at chart coordinates y (the autonomous case: no time).
  [[nodiscard]] double kink_value(const ForcedSystem& sys, const EquilibriumChart& chart,
                                  const Eigen::Vector4d& y) const {
    return sys.kink_functions(0.0, chart.state(y).n_L)(o_.kink);
  }

  /// The one-sided chart Jacobian at y on the side where the kink function has the sign of
  /// `side`: central differences (1e-6) about a point 1e-5 into that side along the kink
  /// function's gradient, so that no difference crosses the kink.
  [[nodiscard]] Eigen::Matrix4d one_sided_jacobian(const ForcedSystem& sys, const EquilibriumChart& chart,
                                                   const Eigen::Vector4d& y, double side) const {
    Eigen::Vector4d grad;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d e = Eigen::Vector4d::Zero();
      e(k) = 1e-7;
      grad(k) = (kink_value(sys, chart, y + e) - kink_value(sys, chart, y - e)) / 2e-7;
    }
    if (!(grad.norm() > 0.0)) return chart_jacobian(chart, y);
    return chart_jacobian(chart, y + side * 1e-5 * grad.normalized());
  }

  /// The spectrum at a converged z, with the critical eigenvalue nearest the anchor's (a Hopf
  /// curve) or the real one nearest zero (a fold or branch-point curve).
  Spectrum spectrum_at(const Vec6& z, const Eigen::Vector3d& center, const Anchor& anchor) const {
    const PlantWithSpin ps = plant_at_(p1(z(4)), p2(z(5)));
    const ForcedSystem sys(ps.plant);
    const EquilibriumChart chart(sys, center, ps.omega_n);
    const bool fold = o_.type != CurveType::hopf;
    Spectrum s =
        spectrum(chart_jacobian(chart, z.head<4>()), fold ? std::complex<double>(0.0, 0.0) : anchor.lambda, o_.type);
    if (fold && s.critical < 0) {
      // At a Bogdanov-Takens point the double zero eigenvalue may come out of the solver as a
      // pair a rounding apart from the real axis: the eigenvalue nearest zero is the fold's.
      s.critical = 0;
      for (int i = 1; i < 4; ++i) {
        if (std::abs(s.values(i)) < std::abs(s.values(s.critical))) s.critical = i;
      }
    }
    return s;
  }

  /// The anchor for steps from the converged z: the critical eigenvalue there and, on a fold or
  /// branch-point curve, the bordering vectors of the chart Jacobian at z in the chart at `center`.
  Anchor anchor_at(const Vec6& z, const Eigen::Vector3d& center, std::complex<double> lambda) const {
    Anchor anchor{lambda};
    if (o_.type == CurveType::fold || o_.type == CurveType::branch_point) {
      const PlantWithSpin ps = plant_at_(p1(z(4)), p2(z(5)));
      const ForcedSystem sys(ps.plant);
      const EquilibriumChart chart(sys, center, ps.omega_n);
      set_border(anchor, chart_jacobian(chart, z.head<4>()));
    }
    return anchor;
  }

  std::optional<Mat56> jacobian(const Vec6& z, const Eigen::Vector3d& center, const Anchor& anchor) const {
    Mat56 j;
    for (int k = 0; k < 6; ++k) {
      Vec6 e = Vec6::Zero();
      e(k) = 1e-6;
      const auto rp = residual(z + e, center, anchor);
      const auto rm = residual(z - e, center, anchor);
      if (rp && rm) {
        j.col(k) = (*rp - *rm) / 2e-6;
      } else if (rp || rm) {
        const auto r0 = residual(z, center, anchor);
        if (!r0) return std::nullopt;
        j.col(k) = rp ? Vec5((*rp - *r0) / 1e-6) : Vec5((*r0 - *rm) / 1e-6);
      } else {
        return std::nullopt;
      }
    }
    return j;
  }

  /// Newton on (residual, t.(z - base) - h) from z.
  bool correct(Vec6& z, const Vec6& base, const Vec6& t, double h, const Eigen::Vector3d& center,
               const Anchor& anchor) const {
    for (int it = 0; it < 20; ++it) {
      const auto r = residual(z, center, anchor);
      const auto j = jacobian(z, center, anchor);
      if (!r || !j) return false;
      Eigen::Matrix<double, 6, 6> m;
      m.topRows<5>() = *j;
      m.row(5) = t.transpose();
      Vec6 rhs;
      rhs << -*r, -(t.dot(z - base) - h);
      const Vec6 step = m.fullPivLu().solve(rhs);
      if (!step.allFinite() || step.norm() > 0.5) return false;
      z += step;
      // The critical real part (or the fold function) comes from differences of differences: its
      // noise floor is about 1e-11, where Newton stops gaining.
      if (step.norm() < 1e-8 && r->norm() < 1e-9) return true;
    }
    return false;
  }

  [[nodiscard]] static Vec6 null_vector(const Mat56& j) {
    const Eigen::JacobiSVD<Mat56> svd(j, Eigen::ComputeFullV);
    return svd.matrixV().col(5);
  }

  /// A converged point: its curve record, with the chart's state.
  HopfCurvePoint record(const Vec6& z, const Eigen::Vector3d& center, const Anchor& anchor, Eigen::Vector3d& n_out,
                        std::complex<double>& lambda_out) const {
    if (o_.type == CurveType::nonsmooth_fold) return record_boundary(z, center, n_out, lambda_out);
    const Spectrum s = spectrum_at(z, center, anchor);
    const PlantWithSpin ps = plant_at_(p1(z(4)), p2(z(5)));
    const ForcedSystem sys(ps.plant);
    const EquilibriumChart chart(sys, center, ps.omega_n);
    n_out = chart.state(z.head<4>()).n_L;
    lambda_out = s.values(s.critical);
    HopfCurvePoint p;
    p.p1 = p1(z(4));
    p.p2 = p2(z(5));
    p.n_L = n_out;
    p.frequency = o_.type != CurveType::hopf ? 0.0 : lambda_out.imag() * sys.coefficients().orbit_rate;
    for (int i = 0; i < 4; ++i) p.eigenvalues.push_back(s.values(i));
    if (o_.type != CurveType::hopf) {
      Eigen::Vector4d v;
      p.fold_coefficient = fold_coefficient(chart, z.head<4>(), v);
      p.fold_null_vector_L << v(0) * chart.e1_L() + v(1) * chart.e2_L(), v(2) * chart.e1_L() + v(3) * chart.e2_L();
    } else if (o_.lyapunov) {
      if (const auto h = hopf_criticality(ps.plant, chart.state(z.head<4>())))
        p.lyapunov_coefficient = h->lyapunov_coefficient;
    }
    return p;
  }

  /// A point of a nonsmooth-fold curve: the eigenvalues of both one-sided Jacobians, and the
  /// kind of boundary equilibrium by the signs of their determinants (Feigin's condition).
  HopfCurvePoint record_boundary(const Vec6& z, const Eigen::Vector3d& center, Eigen::Vector3d& n_out,
                                 std::complex<double>& lambda_out) const {
    const PlantWithSpin ps = plant_at_(p1(z(4)), p2(z(5)));
    const ForcedSystem sys(ps.plant);
    const EquilibriumChart chart(sys, center, ps.omega_n);
    const Eigen::Vector4d y = z.head<4>();
    n_out = chart.state(y).n_L;
    lambda_out = 0.0;
    HopfCurvePoint p;
    p.p1 = p1(z(4));
    p.p2 = p2(z(5));
    p.n_L = n_out;
    p.frequency = 0.0;
    const Eigen::Matrix4d plus = one_sided_jacobian(sys, chart, y, 1.0);
    const Eigen::Matrix4d minus = one_sided_jacobian(sys, chart, y, -1.0);
    const Eigen::Vector4cd ep = Eigen::EigenSolver<Eigen::Matrix4d>(plus, false).eigenvalues();
    const Eigen::Vector4cd em = Eigen::EigenSolver<Eigen::Matrix4d>(minus, false).eigenvalues();
    for (int i = 0; i < 4; ++i) {
      p.eigenvalues.push_back(ep(i));
      p.eigenvalues_negative_side.push_back(em(i));
    }
    p.border = plus.determinant() * minus.determinant() < 0.0 ? "nonsmooth_fold" : "border_crossing";
    return p;
  }

  /// 1/2 w^T D^2 f(v, v) at y: v, w the unit right and the left null vectors of the chart
  /// Jacobian (w^T v = 1), D^2 f by a second central difference along v.
  static double fold_coefficient(const EquilibriumChart& chart, const Eigen::Vector4d& y, Eigen::Vector4d& v_out) {
    Eigen::Matrix4d a;
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d e = Eigen::Vector4d::Zero();
      e(k) = 1e-6;
      a.col(k) = (chart.field(y + e) - chart.field(y - e)) / 2e-6;
    }
    const Eigen::JacobiSVD<Eigen::Matrix4d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector4d v = svd.matrixV().col(3);
    v_out = v;
    Eigen::Vector4d w = svd.matrixU().col(3);
    w /= w.dot(v);
    constexpr double e = 1e-4;
    const Eigen::Vector4d b = (chart.field(y + e * v) + chart.field(y - e * v) - 2.0 * chart.field(y)) / (e * e);
    return 0.5 * w.dot(b);
  }

  /// The tangent's chart part carried to the chart at a new centre (through L components).
  static Vec6 rechart(const Vec6& t, const EquilibriumChart& from, const EquilibriumChart& to) {
    const Eigen::Vector3d dn = t(0) * from.e1_L() + t(1) * from.e2_L();
    const Eigen::Vector3d dw = t(2) * from.e1_L() + t(3) * from.e2_L();
    Vec6 out;
    out << dn.dot(to.e1_L()), dn.dot(to.e2_L()), dw.dot(to.e1_L()), dw.dot(to.e2_L()), t(4), t(5);
    return out / out.norm();
  }

  /// Where the test function `test` changes sign on the curve between its consecutive points a
  /// and b (test(a) and test(b) of opposite signs): the curve is followed from a toward b by the
  /// same corrector, and numeric::regula_falsi in the arclength h from a brackets the zero (MatCont locates its test
  /// functions' zeros so, on the curve, not between its points). Returns (p1, p2) there, or nothing when the bracket
  /// cannot be followed (then the caller keeps the linear interpolation).
  std::optional<Eigen::Vector2d> locate(const HopfCurvePoint& a, const HopfCurvePoint& b,
                                        const std::function<double(const HopfCurvePoint&)>& test) const {
    const double fa = test(a), fb = test(b);
    if (!std::isfinite(fa) || !std::isfinite(fb) || (fa > 0.0) == (fb > 0.0)) return std::nullopt;
    Vec6 za = Vec6::Zero();
    za(4) = (a.p1 - o_.p1_min) / (o_.p1_max - o_.p1_min);
    za(5) = (a.p2 - o_.p2_min) / (o_.p2_max - o_.p2_min);
    const Eigen::Vector2d sb((b.p1 - o_.p1_min) / (o_.p1_max - o_.p1_min),
                             (b.p2 - o_.p2_min) / (o_.p2_max - o_.p2_min));
    const Eigen::Vector3d center = a.n_L;
    std::complex<double> lambda(0.0, 0.0);
    if (o_.type == CurveType::hopf) lambda = {0.0, pair_frequency(a)};
    if (!std::isfinite(lambda.imag())) return std::nullopt;
    const Anchor anchor = anchor_at(za, center, lambda);
    const auto j = jacobian(za, center, anchor);
    if (!j) return std::nullopt;
    Vec6 t = null_vector(*j);
    const Eigen::Vector2d ds = sb - za.tail<2>();
    if (t.tail<2>().dot(ds) < 0.0) t = -t;
    const double tp = t.tail<2>().squaredNorm();
    if (tp < 1e-12) return std::nullopt;
    // The arclength to b: at least the parameters' part of a straight chord, lengthened while the
    // point it lands on is short of the sign change and not well past b.
    double h_hi = t.tail<2>().dot(ds) / tp;
    auto at = [&](double h, Vec6& z, double& f) {
      z = za + h * t;
      if (!correct(z, za, t, h, center, anchor)) return false;
      Eigen::Vector3d n;
      std::complex<double> l;
      HopfCurvePoint q = record(z, center, anchor, n, l);
      // Orient q's null vector as a's: the cusp's a takes its sign from it.
      if (q.fold_null_vector_L.dot(a.fold_null_vector_L) < 0.0) {
        q.fold_null_vector_L = -q.fold_null_vector_L;
        if (q.fold_coefficient) q.fold_coefficient = -*q.fold_coefficient;
      }
      f = test(q);
      return std::isfinite(f);
    };
    Vec6 z_hi;
    double f_hi = 0.0;
    for (int grow = 0;; ++grow) {
      if (!at(h_hi, z_hi, f_hi)) return std::nullopt;
      if ((f_hi > 0.0) != (fa > 0.0)) break;
      if (grow == 8 || (z_hi.tail<2>() - za.tail<2>()).dot(ds) > 2.0 * ds.squaredNorm()) return std::nullopt;
      h_hi *= 1.5;
    }
    Vec6 z_best = z_hi;
    const auto f_at = [&](double h) -> std::optional<double> {
      Vec6 z;
      double f = 0.0;
      if (!at(h, z, f)) return std::nullopt;
      z_best = z;
      return f;
    };
    if (!numeric::regula_falsi(f_at, 0.0, h_hi, fa, f_hi, {40, 1e-8})) return std::nullopt;
    return Eigen::Vector2d(p1(z_best(4)), p2(z_best(5)));
  }

  /// One direction from the start; the points after the start, in order, and why it stopped.
  std::string trace(Eigen::Vector3d center, std::complex<double> lambda, Vec6 t, std::vector<HopfCurvePoint>& pts,
                    Vec6 z0) const {
    double h = std::min(0.02, o_.max_step);
    Vec6 z = z0;  // in the chart at `center`: y = 0 there
    Anchor anchor = anchor_at(z, center, lambda);
    while (pts.size() < o_.max_points) {
      Vec6 pred = z + h * t;
      if (!correct(pred, z, t, h, center, anchor)) {
        h *= 0.5;
        if (h < 1e-6) return "the corrector failed at the smallest step";
        continue;
      }
      const bool out_of_box = pred(4) < -1e-12 || pred(4) > 1.0 + 1e-12 || pred(5) < -1e-12 || pred(5) > 1.0 + 1e-12;
      if (out_of_box) {
        // Land on the box: the arclength to the first side crossed, by linear interpolation.
        double f = 1.0;
        for (int k = 4; k < 6; ++k) {
          if (pred(k) > 1.0) f = std::min(f, (1.0 - z(k)) / (pred(k) - z(k)));
          if (pred(k) < 0.0) f = std::min(f, (0.0 - z(k)) / (pred(k) - z(k)));
        }
        Vec6 edge = z + f * h * t;
        if (f > 1e-9 && correct(edge, z, t, f * h, center, anchor)) {
          Eigen::Vector3d n;
          std::complex<double> l;
          pts.push_back(record(edge, center, anchor, n, l));
        }
        return "reached the parameters' box";
      }
      const auto j = jacobian(pred, center, anchor);
      if (!j) {
        return o_.type == CurveType::hopf
                   ? "no complex pair: the frequency went to zero (a Bogdanov-Takens point near)"
                   : "no simple real eigenvalue near zero: it met another (a Bogdanov-Takens point near)";
      }
      Vec6 tn = null_vector(*j);
      if (tn.dot(t) < 0.0) tn = -tn;
      if (tn.dot(t) < 0.9) {  // turned too far in one step: it may have jumped
        h *= 0.5;
        if (h < 1e-6) return "the curve turns too sharply to follow";
        continue;
      }
      Eigen::Vector3d n;
      std::complex<double> l;
      pts.push_back(record(pred, center, anchor, n, l));
      // Re-centre the chart on the new equilibrium.
      const PlantWithSpin ps = plant_at_(p1(pred(4)), p2(pred(5)));
      const ForcedSystem sys(ps.plant);
      const EquilibriumChart old_chart(sys, center, ps.omega_n);
      const EquilibriumChart new_chart(sys, n, ps.omega_n);
      t = rechart(tn, old_chart, new_chart);
      center = n;
      z = pred;
      z.head<4>().setZero();
      anchor = anchor_at(z, center, l);
      h = std::min(1.3 * h, o_.max_step);
    }
    return "max_points";
  }

 private:
  const PlantAt2& plant_at_;
  const HopfCurveOptions& o_;
};

/// On a fold curve: the eigenvalues other than the real one nearest zero, as their product
/// (pair = false: a second one through zero, Bogdanov-Takens) or their complex pair's real part
/// (pair = true: zero-Hopf).
double fold_other(const HopfCurvePoint& p, bool pair) {
  std::size_t crit = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.eigenvalues.size(); ++i) {
    if (std::abs(p.eigenvalues[i].imag()) <= 1e-9 && std::abs(p.eigenvalues[i].real()) < best) {
      best = std::abs(p.eigenvalues[i].real());
      crit = i;
    }
  }
  std::complex<double> product = 1.0;
  double pair_real = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < p.eigenvalues.size(); ++i) {
    if (i == crit) continue;
    product *= p.eigenvalues[i];
    if (p.eigenvalues[i].imag() > 1e-9) pair_real = p.eigenvalues[i].real();
  }
  return pair ? pair_real : product.real();
}

/// On a fold curve: the real eigenvalue nearest zero other than the critical (fold's) one, or
/// NaN when there is none.
double second_real_eigenvalue(const HopfCurvePoint& p) {
  std::vector<double> real;
  for (const auto& l : p.eigenvalues) {
    if (std::abs(l.imag()) <= 1e-9) real.push_back(l.real());
  }
  if (real.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  std::sort(real.begin(), real.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  return real[1];
}

/// A fold curve's end where the corrector gave up, approaching a Bogdanov-Takens point: the
/// augmenting function (the real eigenvalue nearest zero) is not smooth where a second real
/// eigenvalue meets the fold's, so the curve stops short of it. `last` holds the curve's last
/// three points in the order it came, the end last: the second real eigenvalue at the end is
/// within kNear [omega_o] of zero and has shrunk over them.
bool approaches_bogdanov_takens(const std::vector<const HopfCurvePoint*>& last) {
  constexpr double kNear = 0.02;  // [omega_o]: a time scale of 8 orbits and more
  if (last.size() < 3) return false;
  const double a = second_real_eigenvalue(*last[0]), b = second_real_eigenvalue(*last[1]),
               c = second_real_eigenvalue(*last[2]);
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::abs(c) < kNear && std::abs(c) < std::abs(b) &&
         std::abs(b) < std::abs(a);
}

/// [omega_o] Below this frequency a Hopf curve is taken to be near a Bogdanov-Takens point: its
/// first Lyapunov coefficient grows like a power of 1/omega there (the normal form's scaling), so
/// its sign is no test of a generalized Hopf point, and an end the tracer reaches with the
/// frequency still shrinking is that point.
constexpr double kNearBogdanovTakens = 0.05;

/// [-] A fold curve's end where the corrector stalls with a kink function within this of zero is
/// on that kink (the cycle fold curve's grazing ends take the same bound).
constexpr double kBoundaryNear = 2e-3;

/// A Hopf curve's end approaching a Bogdanov-Takens point: the frequency below
/// kNearBogdanovTakens and shrinking over the last three points (in the order the curve came).
bool frequency_goes_to_zero(const std::vector<const HopfCurvePoint*>& last) {
  if (last.size() < 3) return false;
  const double a = pair_frequency(*last[0]), b = pair_frequency(*last[1]), c = pair_frequency(*last[2]);
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && c < kNearBogdanovTakens && c < b && b < a;
}

double bialternate_other(const HopfCurvePoint& p, bool pair) {
  // The eigenvalues other than the critical pair: their product (zero-Hopf) or, if they are a
  // complex pair, their real part (double Hopf).
  std::size_t crit = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.eigenvalues.size(); ++i) {
    if (p.eigenvalues[i].imag() > 0.0 && std::abs(p.eigenvalues[i].real()) < best) {
      best = std::abs(p.eigenvalues[i].real());
      crit = i;
    }
  }
  std::vector<std::complex<double>> rest;
  for (std::size_t i = 0; i < p.eigenvalues.size(); ++i) {
    if (i == crit || std::abs(p.eigenvalues[i] - std::conj(p.eigenvalues[crit])) < 1e-12) continue;
    rest.push_back(p.eigenvalues[i]);
  }
  if (rest.size() != 2) return std::numeric_limits<double>::quiet_NaN();
  const bool complex_pair = std::abs(rest[0].imag()) > 1e-9;
  if (pair) return complex_pair ? rest[0].real() : std::numeric_limits<double>::quiet_NaN();
  return complex_pair ? std::numeric_limits<double>::quiet_NaN() : (rest[0] * rest[1]).real();
}

}  // namespace

void validate_curve_box(double p1_min, double p1_max, double p2_min, double p2_max, std::size_t max_points,
                        double max_step) {
  for (const double v : {p1_min, p1_max, p2_min, p2_max}) {
    if (!std::isfinite(v)) throw input_error(fmt::format("p1_min, p1_max, p2_min, p2_max: must be finite, got {}", v));
  }
  if (!(p1_max > p1_min) || !(p2_max > p2_min)) {
    throw input_error(
        fmt::format("p1_min < p1_max and p2_min < p2_max: got [{}, {}] and [{}, {}]", p1_min, p1_max, p2_min, p2_max));
  }
  if (max_points < 2 || max_points > 10000) {
    throw input_error(fmt::format("max_points: must be in [2, 10000], got {}", max_points));
  }
  if (!(std::isfinite(max_step) && max_step >= 1e-4 && max_step <= 1.0)) {
    throw input_error(fmt::format("max_step: must be in [1e-4, 1], got {}", max_step));
  }
}

bool inside_box(const Eigen::Vector2d& s) {
  return s.minCoeff() >= -1e-12 && s.maxCoeff() <= 1.0 + 1e-12;
}

BoxExit box_exit(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  BoxExit e;
  e.fraction = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    for (const double bound : {0.0, 1.0}) {
      const double d = to(k) - from(k);
      if ((bound == 0.0 ? to(k) < 0.0 : to(k) > 1.0) && d != 0.0 && (bound - from(k)) / d < e.fraction) {
        e = {k, bound, (bound - from(k)) / d};
      }
    }
  }
  return e;
}

std::optional<Codim2Point> sign_change(const char* type, std::size_t i, double f0, double f1, double a1, double a2,
                                       double b1, double b2) {
  if (!std::isfinite(f0) || !std::isfinite(f1) || (f0 > 0.0) == (f1 > 0.0)) return std::nullopt;
  const double w = f0 / (f0 - f1);
  return Codim2Point{type, a1 + w * (b1 - a1), a2 + w * (b2 - a2), i};
}

void HopfCurveOptions::validate() const {
  validate_curve_box(p1_min, p1_max, p2_min, p2_max, max_points, max_step);
  if (kink < 0 || kink > 2) throw input_error(fmt::format("kink: must be 0 (n.v), 1 (n.s) or 2 (n.n_o), got {}", kink));
}

HopfCurve continue_hopf_curve(const PlantAt2& plant_at, const Eigen::Vector3d& near_L, double p1, double p2,
                              const HopfCurveOptions& options) {
  options.validate();
  const Tracer tr(plant_at, options);
  const PlantWithSpin ps = plant_at(p1, p2);
  const ForcedSystem sys(ps.plant);
  const auto n0 = equilibrium_near(sys, near_L, ps.omega_n);
  if (!n0) throw input_error("start: no equilibrium near the given normal at the Hopf point's parameters");
  const Eigen::Matrix4d a0 = EquilibriumChart(sys, *n0, ps.omega_n).jacobian(1e-6);
  const bool boundary = options.type == CurveType::nonsmooth_fold;
  const bool fold = !boundary && options.type != CurveType::hopf;  // a real eigenvalue at zero: fold or branch point
  const Spectrum s0 = spectrum(a0, fold ? std::complex<double>(0.0, 0.0) : std::complex<double>(0.0, 1.0),
                               boundary ? CurveType::fold : options.type);
  if (s0.critical < 0 && !boundary) {
    throw input_error(fold ? "start: the equilibrium has no real eigenvalue (not a fold or branch point)"
                           : "start: the equilibrium has no complex pair (not a Hopf point)");
  }
  // The critical eigenvalue nearest the axis (none on a nonsmooth-fold curve: its augmenting
  // function is the kink function).
  std::complex<double> lambda = boundary || s0.critical < 0 ? std::complex<double>(0.0, 0.0) : s0.values(s0.critical);
  for (int i = 0; i < 4; ++i) {
    const bool kind = fold ? std::abs(s0.values(i).imag()) <= 1e-9 : s0.values(i).imag() > 1e-9;
    if (!boundary && kind && std::abs(s0.values(i).real()) < std::abs(lambda.real())) lambda = s0.values(i);
  }
  Vec6 z = Vec6::Zero();
  z(4) = (p1 - options.p1_min) / (options.p1_max - options.p1_min);
  z(5) = (p2 - options.p2_min) / (options.p2_max - options.p2_min);
  // Refine onto the curve at fixed p2 (the start was located to the one-parameter run's accuracy).
  Vec6 pin = Vec6::Zero();
  pin(5) = 1.0;
  Vec6 z_start = z;
  const Anchor anchor0 = tr.anchor_at(z, *n0, lambda);
  if (!tr.correct(z_start, z, pin, 0.0, *n0, anchor0)) {
    throw input_error(boundary ? "start: Newton on the boundary-equilibrium system does not converge from the "
                                 "located nonsmooth fold"
                      : fold   ? "start: Newton on the fold system does not converge from the located point"
                               : "start: Newton on the Hopf system does not converge from the located Hopf point");
  }
  const auto j0 = tr.jacobian(z_start, *n0, anchor0);
  if (!j0) throw input_error("start: the augmented system is undefined at the start");
  const Vec6 t0 = Tracer::null_vector(*j0);
  HopfCurve out;
  Eigen::Vector3d n_start;
  std::complex<double> l_start;
  const HopfCurvePoint first = tr.record(z_start, *n0, anchor0, n_start, l_start);
  Vec6 zc = z_start;
  zc.head<4>().setZero();
  const EquilibriumChart c0(sys, *n0, ps.omega_n);
  const PlantWithSpin ps1 = plant_at(first.p1, first.p2);
  const ForcedSystem sys1(ps1.plant);
  const EquilibriumChart c1(sys1, n_start, ps1.omega_n);
  std::vector<HopfCurvePoint> back, fwd;
  const std::string why_back = tr.trace(n_start, l_start, -Tracer::rechart(t0, c0, c1), back, zc);
  const std::string why_fwd = tr.trace(n_start, l_start, Tracer::rechart(t0, c0, c1), fwd, zc);
  out.points.assign(back.rbegin(), back.rend());
  out.points.push_back(first);
  out.points.insert(out.points.end(), fwd.begin(), fwd.end());
  out.stop_reason = fmt::format("one end: {}; the other: {}", why_back, why_fwd);
  // Codimension-two points between consecutive points where a test function changes sign,
  // located on the curve (Tracer::locate), or by linear interpolation where that fails.
  using Test = std::function<double(const HopfCurvePoint&)>;
  auto between = [&](std::size_t i, const Test& test, const char* type) {
    const HopfCurvePoint& a = out.points[i - 1];
    const HopfCurvePoint& b = out.points[i];
    const double f0 = test(a), f1 = test(b);
    if (!std::isfinite(f0) || !std::isfinite(f1) || (f0 > 0.0) == (f1 > 0.0)) return false;
    if (const auto at = tr.locate(a, b, test)) {
      out.codim2.push_back({type, (*at)(0), (*at)(1), i});
    } else {
      const double w = f0 / (f0 - f1);
      out.codim2.push_back({type, a.p1 + w * (b.p1 - a.p1), a.p2 + w * (b.p2 - a.p2), i});
    }
    return true;
  };
  const auto nan = std::numeric_limits<double>::quiet_NaN();
  const Test product_of_others = [](const HopfCurvePoint& p) { return fold_other(p, false); };
  const Test other_pair = [](const HopfCurvePoint& p) { return fold_other(p, true); };
  const Test fold_coefficient = [nan](const HopfCurvePoint& p) { return p.fold_coefficient.value_or(nan); };
  const Test lyapunov = [nan](const HopfCurvePoint& p) {
    return pair_frequency(p) > kNearBogdanovTakens ? p.lyapunov_coefficient.value_or(nan) : nan;
  };
  const Test zero_hopf = [](const HopfCurvePoint& p) { return bialternate_other(p, false); };
  const Test double_hopf = [](const HopfCurvePoint& p) { return bialternate_other(p, true); };
  if (fold) {
    // Orient v continuously along the curve (outward from the start), and a with it.
    const std::size_t s0 = back.size();
    auto orient = [&](std::size_t from, std::size_t to) {
      HopfCurvePoint& q = out.points[to];
      if (q.fold_null_vector_L.dot(out.points[from].fold_null_vector_L) < 0.0) {
        q.fold_null_vector_L = -q.fold_null_vector_L;
        if (q.fold_coefficient) q.fold_coefficient = -*q.fold_coefficient;
      }
    };
    for (std::size_t i = s0 + 1; i < out.points.size(); ++i) orient(i - 1, i);
    for (std::size_t i = s0; i-- > 0;) orient(i + 1, i);
  }
  // Nonsmooth-fold curves: each side's determinant (a smooth fold of that side on the kink) and
  // the product of its complex pairs' real parts (a Hopf point of that side on the kink).
  const auto side_eigenvalues = [](const HopfCurvePoint& p, bool plus) -> const std::vector<std::complex<double>>& {
    return plus ? p.eigenvalues : p.eigenvalues_negative_side;
  };
  const auto side_det = [&](bool plus) {
    return Test([&, plus](const HopfCurvePoint& p) {
      std::complex<double> d = 1.0;
      for (const auto& l : side_eigenvalues(p, plus)) d *= l;
      return side_eigenvalues(p, plus).empty() ? nan : d.real();
    });
  };
  const auto side_pairs = [&](bool plus) {
    return Test([&, plus](const HopfCurvePoint& p) {
      double prod = 1.0;
      bool any = false;
      for (const auto& l : side_eigenvalues(p, plus)) {
        if (l.imag() > 1e-9) {
          prod *= l.real();
          any = true;
        }
      }
      return any ? prod : nan;
    });
  };
  // Fold curves: the kink functions at a point (NaN where one is absent), for a fold whose
  // equilibrium reaches a kink of the torques (a boundary fold: the smooth fold curve ends there).
  const auto kink_at = [&](int k) {
    return Test([&, k](const HopfCurvePoint& p) {
      try {
        const ForcedSystem s(plant_at(p.p1, p.p2).plant);
        return s.kink_functions(0.0, p.n_L)(k);
      } catch (const std::invalid_argument&) {
        return nan;
      }
    });
  };
  for (std::size_t i = 1; i < out.points.size(); ++i) {
    if (options.type == CurveType::fold) {
      for (int k = 0; k < 3; ++k) between(i, kink_at(k), "boundary_fold");
    }
    if (boundary) {
      for (const bool plus : {true, false}) {
        between(i, side_det(plus), "boundary_fold");
        between(i, side_pairs(plus), "boundary_hopf");
      }
      continue;
    }
    if (fold) {
      const bool bogdanov_takens = between(i, product_of_others, "bogdanov_takens");
      // On a branch-point curve a is zero by the symmetry: its sign is noise, not a cusp. At a
      // Bogdanov-Takens point w^T v goes through zero (v is then in A's range), so a, normalized
      // by it, changes sign through a pole: that is the Bogdanov-Takens point, not a cusp.
      if (options.type == CurveType::fold && !bogdanov_takens) between(i, fold_coefficient, "cusp");
      between(i, other_pair, "zero_hopf");
      continue;
    }
    between(i, lyapunov, "generalized_hopf");
    between(i, zero_hopf, "zero_hopf");
    between(i, double_hopf, "double_hopf");
  }
  std::string why_ends[2] = {why_back, why_fwd};
  for (int k = 0; k < 2; ++k) {
    std::string& why = why_ends[k];
    const bool back_end = k == 0;
    const HopfCurvePoint& end = back_end ? out.points.front() : out.points.back();
    const std::size_t index = back_end ? 0 : out.points.size() - 1;
    if (why.rfind("no complex pair", 0) == 0 || why.rfind("no simple real eigenvalue", 0) == 0) {
      out.codim2.push_back({"bogdanov_takens", end.p1, end.p2, index});
      continue;
    }
    const bool gave_up = why.rfind("the corrector failed", 0) == 0 || why.rfind("the curve turns too sharply", 0) == 0;
    if (gave_up && options.type == CurveType::fold) {
      // The field is not smooth on a kink, and the smooth corrector stalls where the fold's
      // equilibrium reaches one: that end is a boundary fold, the end of this smooth fold curve.
      bool on_kink = false;
      for (int k = 0; k < 3 && !on_kink; ++k) {
        const double h = kink_at(k)(end);
        if (std::isfinite(h) && std::abs(h) < kBoundaryNear) {
          why += fmt::format(
              ", where the fold's equilibrium reaches the kink {} = 0 ({:.2g}): a boundary fold, where "
              "the curve of nonsmooth folds (follow nonsmooth_fold) goes on",
              kink_function_name(k), h);
          out.codim2.push_back({"boundary_fold", end.p1, end.p2, index});
          on_kink = true;
        }
      }
      if (on_kink) continue;
    }
    if (!gave_up || out.points.size() < 3) continue;
    const std::size_t m = out.points.size();
    const std::vector<const HopfCurvePoint*> last =
        back_end ? std::vector<const HopfCurvePoint*>{&out.points[2], &out.points[1], &out.points[0]}
                 : std::vector<const HopfCurvePoint*>{&out.points[m - 3], &out.points[m - 2], &out.points[m - 1]};
    if (!fold && !boundary && frequency_goes_to_zero(last)) {
      why +=
          fmt::format(", where the pair's frequency ({:.3g} omega_o) is going to zero (a Bogdanov-Takens point near)",
                      pair_frequency(end));
      out.codim2.push_back({"bogdanov_takens", end.p1, end.p2, index});
    } else if (fold && approaches_bogdanov_takens(last)) {
      why += fmt::format(
          ", where a second real eigenvalue ({:.3g} omega_o) is going to zero to meet the fold's (a Bogdanov-Takens "
          "point near)",
          second_real_eigenvalue(end));
      out.codim2.push_back({"bogdanov_takens", end.p1, end.p2, index});
    }
  }
  out.stop_reason = fmt::format("one end: {}; the other: {}", why_ends[0], why_ends[1]);
  return out;
}

}  // namespace sailcone::periodic
