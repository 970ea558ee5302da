#include "sailcone/numeric/equilibrium_branches.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "sailcone/exceptions.hpp"
#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/numeric/sphere_roots.hpp"
#include "sailcone/numeric/stability.hpp"

namespace sailcone::numeric {

namespace {

constexpr std::size_t max_terms = model::max_potential_terms;
constexpr double kink_tolerance = 1e-9;  ///< [-] |n.a| below it: on the kink

/// One smooth piece: a sign for every signed-quadratic term, and the kinks the branch lies on.
struct Side {
  model::Branch signs;
  std::array<bool, max_terms> sliding{};
  [[nodiscard]] bool slides() const {
    return std::any_of(sliding.begin(), sliding.end(), [](bool b) { return b; });
  }
};

/// A point in (n, q), q = (p - from) / (to - from).
struct Pt {
  Eigen::Vector3d n;
  double q;
};

/// A unit direction in (n, q): n-part tangent to the sphere.
struct Dir {
  Eigen::Vector3d n;
  double q;
  [[nodiscard]] double dot(const Dir& o) const { return n.dot(o.n) + q * o.q; }
};

std::size_t first_sliding(const Side& s) {
  return static_cast<std::size_t>(std::find(s.sliding.begin(), s.sliding.end(), true) - s.sliding.begin());
}

Pt advance(const Pt& x, const Dir& d, double s) {
  return {(x.n + s * d.n).normalized(), x.q + s * d.q};
}

double distance(const Pt& a, const Pt& b) {
  return std::hypot((a.n - b.n).norm(), a.q - b.q);
}

/// Whether the step x -> y passes through p (a branch coming back to its first point).
bool passes_near(const Pt& x, const Pt& y, const Pt& p, double h) {
  const Eigen::Vector4d a(x.n.x(), x.n.y(), x.n.z(), x.q);
  const Eigen::Vector4d b(y.n.x(), y.n.y(), y.n.z(), y.q);
  const Eigen::Vector4d c(p.n.x(), p.n.y(), p.n.z(), p.q);
  const Eigen::Vector4d d = b - a;
  const double u = (c - a).dot(d) / d.squaredNorm();
  if (u <= 0.0 || u > 1.0) return false;
  return (a + u * d - c).norm() < 0.02 * h + 1e-9;
}

/// The residual and its Jacobian in the tangent basis (e1, e2) at n and in q, scaled by the
/// torque scale omega_o^2 I_n.
struct Lin {
  Eigen::Vector2d f;
  Eigen::Matrix<double, 2, 3> a;
  Eigen::Vector3d e1, e2;
  [[nodiscard]] Eigen::Vector3d coords(const Dir& d) const { return {d.n.dot(e1), d.n.dot(e2), d.q}; }
  [[nodiscard]] Dir dir(const Eigen::Vector3d& c) const {
    Dir d{c.x() * e1 + c.y() * e2, c.z()};
    const double len = std::sqrt(d.dot(d));
    d.n /= len;
    d.q /= len;
    return d;
  }
};

struct Tests {
  double fold = 0.0;
  double bp = 0.0;
  double hopf = 0.0;
  std::array<double, max_terms> kink{};                  ///< n.a of a signed term not slid on
  std::array<std::array<double, 2>, max_terms> slide{};  ///< det J_n with the term's sign +1, -1
};

enum class TestKind { fold, bp, hopf, kink, slide };

struct Crossing {
  TestKind kind;
  std::size_t term = 0;
  int side = 0;  ///< slide: 0 for +1, 1 for -1
  double s = 0.0;
  Pt x{};
};

struct Start {
  Pt x;
  Dir d;
  Side side;
  std::size_t event;
};

struct PointDir {
  Pt x;
  Dir d;
};

class Tracer {
 public:
  Tracer(const ProblemAt& problem, const EquilibriumBranchOptions& o)
      : problem_(problem), o_(o), span_(o.to - o.from), names_(problem(o.from).kink_names) {}

  EquilibriumDiagram run(const std::vector<Eigen::Vector3d>& starts);

 private:
  const EquilibriumProblem& at(double q) const {
    for (const auto& c : cache_) {
      if (c.first == q) return c.second;
    }
    cache_[next_] = {q, problem_(o_.from + q * span_)};
    const EquilibriumProblem& p = cache_[next_].second;
    next_ = (next_ + 1) % cache_.size();
    return p;
  }
  [[nodiscard]] double parameter(double q) const { return o_.from + q * span_; }

  Lin linearize(const Pt& x, const model::Branch& signs) const;
  bool correct(Pt& x, const Pt& base, const Dir& d, double h, const Side& side) const;
  Dir tangent(const Lin& l, const Dir* prev) const;
  Tests tests(const Pt& x, const Side& side, const Dir& t, Dir* t_out) const;
  double value(const Tests& t, const Crossing& c) const;
  bool locate(const Pt& x, const Dir& t, double h, const Side& side, double f0, double f1, Crossing& c) const;
  EquilibriumBranchPoint point(const Pt& x, std::optional<std::size_t> event) const;
  /// The null direction of the Jacobian (with `signs`) at x that is not `own` (a branch point).
  Dir other_null_direction(const Pt& x, const model::Branch& signs, const Dir& own) const;
  std::size_t add_event(BranchEvent e, const Pt& x);
  /// Where a branch arriving at a kink from side `sign` meets the branch that lies on it
  /// (through x, along `along`): the zero of that side's one-sided test on the sliding branch.
  std::optional<Pt> refine_arrival(const Pt& x, const Dir& along, const Side& sliding, std::size_t term,
                                   int sign) const;
  bool covered(const Start& s) const;
  void trace(std::size_t bi, Pt x, Dir t, Side side);
  [[nodiscard]] Side side_at(const Eigen::Vector3d& n) const;

  const ProblemAt& problem_;
  const EquilibriumBranchOptions& o_;
  double span_;
  std::array<std::string, max_terms> names_;  ///< the kinks' names (the problem's structure is fixed)
  mutable std::array<std::pair<double, EquilibriumProblem>, 4> cache_{{{std::numeric_limits<double>::quiet_NaN(), {}},
                                                                       {std::numeric_limits<double>::quiet_NaN(), {}},
                                                                       {std::numeric_limits<double>::quiet_NaN(), {}},
                                                                       {std::numeric_limits<double>::quiet_NaN(), {}}}};
  mutable std::size_t next_ = 0;
  EquilibriumDiagram out_;
  std::vector<std::vector<PointDir>> geometry_;  ///< each branch's points with their directions
  std::vector<Pt> event_points_;
  std::deque<Start> queue_;
};

Lin Tracer::linearize(const Pt& x, const model::Branch& signs) const {
  const EquilibriumProblem& pr = at(x.q);
  const double scale = pr.coefficients.torque_scale();
  Lin l;
  std::tie(l.e1, l.e2) = tangent_basis(x.n);
  const Eigen::Vector3d g = pr.potential.sphere_gradient(x.n, signs) / scale;
  const Eigen::Matrix3d hs = pr.potential.sphere_hessian(x.n, signs) / scale;
  l.f << l.e1.dot(g), l.e2.dot(g);
  l.a(0, 0) = l.e1.dot(hs * l.e1);
  l.a(0, 1) = l.e1.dot(hs * l.e2);
  l.a(1, 0) = l.e2.dot(hs * l.e1);
  l.a(1, 1) = l.e2.dot(hs * l.e2);
  // dF/dq by differences in q; one-sided where the parameter's range ends.
  const double dq = 1e-6;
  auto grad = [&](double q) -> std::optional<Eigen::Vector3d> {
    try {
      return at(q).potential.sphere_gradient(x.n, signs) / scale;
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
  };
  const auto gp = grad(x.q + dq);
  const auto gm = grad(x.q - dq);
  Eigen::Vector3d dg;
  if (gp && gm) {
    dg = (*gp - *gm) / (2.0 * dq);
  } else if (gp) {
    dg = (*gp - g) / dq;
  } else if (gm) {
    dg = (g - *gm) / dq;
  } else {
    throw input_error("parameter: the problem is undefined on both sides of the point");
  }
  l.a(0, 2) = l.e1.dot(dg);
  l.a(1, 2) = l.e2.dot(dg);
  return l;
}

bool Tracer::correct(Pt& x, const Pt& base, const Dir& d, double h, const Side& side) const {
  try {
    for (int it = 0; it < 40; ++it) {
      const Lin l = linearize(x, side.signs);
      Eigen::Matrix3d m;
      m.topRows<2>() = l.a;
      m.row(2) << d.n.dot(l.e1), d.n.dot(l.e2), d.q;
      const double c = d.n.dot(x.n - base.n) + d.q * (x.q - base.q) - h;
      // Converged before solving: the bordered matrix is singular at a branch point, where a
      // predictor on a trivial branch (type I) is already exact.
      if (l.f.norm() < 1e-13 && std::abs(c) < 1e-14) return true;
      const Eigen::Vector3d rhs(-l.f.x(), -l.f.y(), -c);
      const Eigen::Vector3d step = m.fullPivLu().solve(rhs);
      if (!step.allFinite()) return false;
      x.n = (x.n + step.x() * l.e1 + step.y() * l.e2).normalized();
      x.q += step.z();
      // Near a branch point the bordered matrix is ill-conditioned and Newton slows down:
      // a small residual is enough there.
      if (l.f.norm() < 1e-12 && (step.norm() < 1e-10 || l.f.norm() < 1e-15)) return true;
      if (step.norm() > 0.5) return false;  // left the basin
    }
  } catch (const std::invalid_argument&) {
    return false;  // the parameter left its valid range
  }
  return false;
}

Dir Tracer::tangent(const Lin& l, const Dir* prev) const {
  const Eigen::Vector3d r1 = l.a.row(0).transpose();
  const Eigen::Vector3d r2 = l.a.row(1).transpose();
  Eigen::Vector3d c = r1.cross(r2);
  if (c.norm() < 1e-14 * (r1.norm() * r2.norm() + 1e-300)) {
    if (prev) return *prev;  // exactly at a branch point: keep the direction
    c = Eigen::Vector3d(0.0, 0.0, 1.0);
  }
  Dir d = l.dir(c);
  if (prev && d.dot(*prev) < 0.0) {
    d.n = -d.n;
    d.q = -d.q;
  }
  return d;
}

Tests Tracer::tests(const Pt& x, const Side& side, const Dir& t, Dir* t_out) const {
  const Lin l = linearize(x, side.signs);
  const Dir d = tangent(l, &t);
  if (t_out) *t_out = d;
  Tests r;
  r.fold = d.q;
  Eigen::Matrix3d m;
  m.topRows<2>() = l.a;
  m.row(2) = l.coords(d).transpose();
  r.bp = m.determinant();
  const model::Potential src = at(x.q).torque_source;  // a copy: linearize() below refills the cache
  for (std::size_t i = 0; i < src.count; ++i) {
    const model::PotentialTerm& term = src.terms[i];
    if (term.kind != model::TermKind::signed_quadratic) continue;
    r.kink[i] = term.axis_L.dot(x.n);
    if (!side.sliding[i]) continue;
    for (int k = 0; k < 2; ++k) {
      model::Branch b = side.signs;
      b.sign[i] = k == 0 ? +1 : -1;
      r.slide[i][static_cast<std::size_t>(k)] = linearize(x, b).a.leftCols<2>().determinant();
    }
  }
  if (!side.slides()) {
    const EquilibriumProblem& pr = at(x.q);
    const Eigen::Matrix4d a =
        damped_linearization(pr.coefficients, pr.omega_n, pr.torque_source, side.signs, x.n, pr.damping_gain) /
        pr.coefficients.orbit_rate;
    const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(a, false).eigenvalues();
    std::complex<double> prod = 1.0;
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) prod *= ev[i] + ev[j];
    }
    r.hopf = prod.real();
  }
  return r;
}

double Tracer::value(const Tests& t, const Crossing& c) const {
  switch (c.kind) {
    case TestKind::fold:
      return t.fold;
    case TestKind::bp:
      return t.bp;
    case TestKind::hopf:
      return t.hopf;
    case TestKind::kink:
      return t.kink[c.term];
    case TestKind::slide:
      return t.slide[c.term][static_cast<std::size_t>(c.side)];
  }
  return 0.0;
}

bool Tracer::locate(const Pt& x, const Dir& t, double h, const Side& side, double f0, double f1, Crossing& c) const {
  // Illinois on the test function along the corrected branch, s in (0, h).
  double a = 0.0;
  double b = h;
  double fa = f0;
  double fb = f1;
  int last = 0;
  Pt best = x;
  double sbest = 0.0;
  for (int it = 0; it < 100; ++it) {
    double s = (a * fb - b * fa) / (fb - fa);
    if (!(s > a && s < b)) s = 0.5 * (a + b);
    Pt y = advance(x, t, s);
    if (!correct(y, x, t, s, side)) {
      // Exactly at a branch point of the extension the bordered matrix is singular: the last
      // corrected point, this close, is the event.
      if (it > 0 && std::abs(s - sbest) < 1e-6 * h) break;
      return false;
    }
    const double fs = value(tests(y, side, t, nullptr), c);
    best = y;
    sbest = s;
    if (fs == 0.0 || b - a < 1e-14) break;
    if ((fs > 0) == (fb > 0)) {
      b = s;
      fb = fs;
      if (last == -1) fa *= 0.5;
      last = -1;
    } else {
      a = s;
      fa = fs;
      if (last == 1) fb *= 0.5;
      last = 1;
    }
    if (b - a < 1e-13 * h) break;
  }
  c.s = sbest;
  c.x = best;
  return true;
}

EquilibriumBranchPoint Tracer::point(const Pt& x, std::optional<std::size_t> event) const {
  const EquilibriumProblem& pr = at(x.q);
  const EigenResult e = eigen_stability(pr.coefficients, pr.omega_n, pr.torque_source, x.n, pr.damping_gain);
  const HessianResult h = hessian_stability(pr.potential, x.n, pr.coefficients.torque_scale());
  return {parameter(x.q), x.n, e.verdict, e.max_real_part, h.min_eigenvalue, event};
}

Dir Tracer::other_null_direction(const Pt& x, const model::Branch& signs, const Dir& own) const {
  const Lin l = linearize(x, signs);
  const Eigen::JacobiSVD<Eigen::Matrix<double, 2, 3>> svd(l.a, Eigen::ComputeFullV);
  // The two right singular vectors of the smallest singular values span the null space at a
  // simple branch point; remove the branch's own direction.
  const Eigen::Vector3d own_c = l.coords(own);
  Eigen::Vector3d best = svd.matrixV().col(2);
  double best_norm = -1.0;
  for (int k = 1; k < 3; ++k) {
    Eigen::Vector3d v = svd.matrixV().col(k);
    v -= v.dot(own_c) * own_c;
    if (v.norm() > best_norm) {
      best_norm = v.norm();
      best = v;
    }
  }
  return l.dir(best.normalized());
}

std::optional<Pt> Tracer::refine_arrival(const Pt& x, const Dir& along, const Side& sliding, std::size_t term,
                                         int sign) const {
  Crossing c{TestKind::slide, term, sign > 0 ? 0 : 1};
  const Dir back{-along.n, -along.q};
  for (double d = 1e-6; d <= 3e-2; d *= 4.0) {
    Pt a = advance(x, back, d);
    if (!correct(a, x, back, d, sliding)) continue;
    Pt b = advance(a, along, 2.0 * d);
    if (!correct(b, a, along, 2.0 * d, sliding)) continue;
    const double fa = value(tests(a, sliding, along, nullptr), c);
    const double fb = value(tests(b, sliding, along, nullptr), c);
    if ((fa > 0.0) != (fb > 0.0) && locate(a, along, 2.0 * d, sliding, fa, fb, c)) return c.x;
  }
  return std::nullopt;
}

std::size_t Tracer::add_event(BranchEvent e, const Pt& x) {
  for (std::size_t i = 0; i < out_.events.size(); ++i) {
    const bool same_kind = out_.events[i].type == e.type || (out_.events[i].kink == e.kink && !e.kink.empty() &&
                                                             e.type != "border_crossing" && e.type != "nonsmooth_fold");
    // Seen from two branches an event is located twice; on a branch that bifurcates there the
    // bordered matrix is singular at it and the location only good to about 1e-5.
    if (same_kind && distance(event_points_[i], x) < 1e-4) {
      for (std::size_t b : e.branches) {
        auto& bs = out_.events[i].branches;
        if (std::find(bs.begin(), bs.end(), b) == bs.end()) bs.push_back(b);
      }
      return i;
    }
  }
  out_.events.push_back(std::move(e));
  event_points_.push_back(x);
  return out_.events.size() - 1;
}

bool Tracer::covered(const Start& s) const {
  // A branch passes through the start's point and leaves it the start's way: by the chords to
  // the neighbouring points (the tangent at a branch point itself is not defined).
  auto chord = [](const Pt& a, const Pt& b) {
    Dir d{b.n - a.n, b.q - a.q};
    const double len = std::sqrt(d.dot(d));
    return len > 0.0 ? Dir{d.n / len, d.q / len} : Dir{Eigen::Vector3d::Zero(), 0.0};
  };
  for (const auto& g : geometry_) {
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (distance(g[i].x, s.x) > 1e-6) continue;
      if (i + 1 < g.size() && chord(g[i].x, g[i + 1].x).dot(s.d) > 0.9) return true;
      if (i > 0 && chord(g[i].x, g[i - 1].x).dot(s.d) > 0.9) return true;
    }
  }
  return false;
}

Side Tracer::side_at(const Eigen::Vector3d& n) const {
  const EquilibriumProblem& pr = at(0.0);
  Side s;
  for (std::size_t i = 0; i < pr.torque_source.count; ++i) {
    if (pr.torque_source.terms[i].kind != model::TermKind::signed_quadratic) continue;
    const double g = pr.torque_source.terms[i].axis_L.dot(n);
    s.sliding[i] = std::abs(g) < kink_tolerance;
    s.signs.sign[i] = g < 0.0 && !s.sliding[i] ? -1 : +1;
  }
  return s;
}

void Tracer::trace(std::size_t bi, Pt x, Dir t, Side side) {
  auto& pts = out_.branches[bi].points;
  auto& geo = geometry_[bi];
  auto push = [&](const Pt& p, const Dir& d, std::optional<std::size_t> ev) {
    pts.push_back(point(p, ev));
    geo.push_back({p, d});
  };
  auto stop = [&](std::string why) { out_.branches[bi].stop_reason = std::move(why); };
  for (std::size_t i = 0; i < max_terms; ++i) {
    if (side.sliding[i]) out_.branches[bi].sliding.push_back(names_[i]);
  }
  if (pts.empty()) push(x, t, out_.branches[bi].from_event);
  const Pt first = x;
  const Dir first_dir = t;
  double h = o_.max_step / 4.0;
  if (out_.branches[bi].from_event) {
    // Switched onto at an event: its test functions vanish here, so their signs are taken a
    // short step on, and that step looks for no event.
    const double h0 = std::min(h, 1e-3);
    Pt y = advance(x, t, h0);
    if (!correct(y, x, t, h0, side)) return stop("the corrector failed on the first step from the event");
    Dir ty{};
    (void)tests(y, side, t, &ty);
    push(y, ty, std::nullopt);
    x = y;
    t = ty;
  }
  Tests prev = tests(x, side, t, nullptr);
  while (pts.size() < o_.max_points) {
    Pt y = advance(x, t, h);
    Dir ty{};
    Tests cur;
    bool ok = correct(y, x, t, h, side);
    if (ok) {
      cur = tests(y, side, t, &ty);
      ok = ty.dot(t) > 0.9;  // the step turned too far: it may have jumped branches
    }
    if (!ok) {
      h *= 0.5;
      if (h < o_.min_step) return stop("the corrector failed at the smallest step");
      continue;
    }
    // The range's end.
    if (y.q < 0.0 || y.q > 1.0) {
      const double bound = y.q > 1.0 ? 1.0 : 0.0;
      // Locate q = bound.
      double a = 0.0, b = h, fa = x.q - bound, fb = y.q - bound;
      Pt z = y;
      for (int it = 0; it < 80 && b - a > 1e-14 * h; ++it) {
        double s = (a * fb - b * fa) / (fb - fa);
        if (!(s > a && s < b)) s = 0.5 * (a + b);
        z = advance(x, t, s);
        if (!correct(z, x, t, s, side)) break;
        const double fz = z.q - bound;
        if (std::abs(fz) < 1e-15) break;
        if ((fz > 0) == (fb > 0)) {
          b = s;
          fb = fz;
        } else {
          a = s;
          fa = fz;
        }
      }
      z.q = bound;  // to rounding
      push(z, t, std::nullopt);
      return stop("reached the end of the parameter's range");
    }
    // Events in this step, earliest first.
    std::vector<Crossing> found;
    auto check = [&](TestKind k, std::size_t term, int sd, double f0, double f1) {
      if ((f0 > 0.0) == (f1 > 0.0) || f0 == 0.0) return;
      Crossing c{k, term, sd};
      if (locate(x, t, h, side, f0, f1, c)) found.push_back(c);
    };
    const model::Potential src = at(y.q).torque_source;  // a copy: locate() refills the cache
    if (!side.slides()) {
      check(TestKind::fold, 0, 0, prev.fold, cur.fold);
      check(TestKind::bp, 0, 0, prev.bp, cur.bp);
      check(TestKind::hopf, 0, 0, prev.hopf, cur.hopf);
    } else {
      check(TestKind::fold, 0, 0, prev.fold, cur.fold);
      // Along a pitchfork's bifurcating branch the one-sided determinants keep their sign;
      // the bordered one does not.
      check(TestKind::bp, 0, 0, prev.bp, cur.bp);
    }
    for (std::size_t i = 0; i < src.count; ++i) {
      if (src.terms[i].kind != model::TermKind::signed_quadratic) continue;
      if (side.sliding[i]) {
        for (int k = 0; k < 2; ++k) {
          const auto kk = static_cast<std::size_t>(k);
          check(TestKind::slide, i, k, prev.slide[i][kk], cur.slide[i][kk]);
        }
      } else if (src.terms[i].gain != 0.0) {
        check(TestKind::kink, i, 0, prev.kink[i], cur.kink[i]);
      }
    }
    std::sort(found.begin(), found.end(), [](const Crossing& a, const Crossing& b) { return a.s < b.s; });
    // A smooth event of one side's extension where the branch meets a kink belongs to the
    // extension beyond the kink (the pitchfork of the extension at a border collision): the
    // kink event is what happens there.
    // At a pitchfork the bifurcating branch turns in the parameter: its fold test changes sign
    // with the branch point's, and the event is the branch point. A smooth event of one side's
    // extension where the branch meets a kink belongs to the extension beyond the kink (the
    // pitchfork of the extension at a border collision): the kink event is what happens there.
    {
      std::vector<double> at_bp;
      std::vector<double> at_kink;
      for (const Crossing& k : found) {
        if (k.kind == TestKind::bp || k.kind == TestKind::slide) at_bp.push_back(k.s);
        if (k.kind == TestKind::kink) at_kink.push_back(k.s);
      }
      const double tol = 1e-6 * h + 1e-9;
      auto near = [tol](const std::vector<double>& v, double s0) {
        return std::any_of(v.begin(), v.end(), [&](double x) { return std::abs(x - s0) < tol; });
      };
      std::erase_if(found, [&](const Crossing& c) {
        const bool smooth = c.kind == TestKind::fold || c.kind == TestKind::bp || c.kind == TestKind::hopf;
        return (c.kind == TestKind::fold && near(at_bp, c.s)) || (smooth && !at_kink.empty() && near(at_kink, c.s));
      });
    }
    bool switched = false;
    double last_slide_s = -1.0;
    for (Crossing c : found) {
      // A fold test through zero where the Jacobian [F_n F_q] has lost rank is a branch point
      // passed along its bifurcating branch (a pitchfork turns in the parameter there).
      if (c.kind == TestKind::fold) {
        const Lin lf = linearize(c.x, side.signs);
        const Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::Matrix<double, 2, 3>>(lf.a).singularValues();
        // Along the bifurcating branch the second singular value vanishes like the distance
        // to the branch point, which the fold's location resolves to about 1e-5; at a fold
        // it stays of the first's order.
        if (sv(1) < 1e-3 * sv(0)) c.kind = TestKind::bp;
      }
      const EquilibriumProblem pc = at(c.x.q);  // a copy: tests() refills the cache
      Dir tc{};
      (void)tests(c.x, side, t, &tc);
      BranchEvent e;
      e.parameter = parameter(c.x.q);
      e.n_L = c.x.n;
      e.branch = bi;
      e.branches = {bi};
      if (c.kind == TestKind::fold) {
        e.type = "fold";
      } else if (c.kind == TestKind::hopf) {
        const Eigen::Matrix4d a =
            damped_linearization(pc.coefficients, pc.omega_n, pc.torque_source, side.signs, c.x.n, pc.damping_gain) /
            pc.coefficients.orbit_rate;
        const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(a, false).eigenvalues();
        bool pair = false;
        for (int i = 0; i < 4; ++i) {
          if (std::abs(ev[i].real()) < 1e-6 && std::abs(ev[i].imag()) > 1e-6) pair = true;
        }
        if (!pair) continue;  // a neutral saddle: real eigenvalues summing to zero
        e.type = "hopf";
        for (int i = 0; i < 4; ++i) e.eigenvalues.push_back(ev[i]);
      } else if (c.kind == TestKind::bp && !side.slides()) {
        e.type = "branch_point";
        const std::size_t id = add_event(e, c.x);
        push(event_points_[id], t, id);
        const Dir z = other_null_direction(c.x, side.signs, t);
        queue_.push_back({event_points_[id], z, side, id});
        queue_.push_back({event_points_[id], {-z.n, -z.q}, side, id});
        continue;
      } else if (c.kind == TestKind::slide || c.kind == TestKind::bp) {
        // On a branch that lies on a kink: one event however many of its tests change sign.
        if (std::abs(c.s - last_slide_s) < 1e-6 * h + 1e-12) continue;
        last_slide_s = c.s;
        const std::size_t term = c.kind == TestKind::slide ? c.term : first_sliding(side);
        model::Branch b = side.signs;
        b.sign[term] = c.side == 0 ? +1 : -1;
        const Dir z = other_null_direction(c.x, b, t);
        const Eigen::Vector3d& axis = pc.torque_source.terms[term].axis_L;
        e.kink = pc.kink_names[term];
        if (std::abs(axis.dot(z.n)) > 1e-3 * z.n.norm() && z.n.norm() > 1e-6) {
          // One side's branch crosses the kink here: the half on that side is real.
          e.type = "border_collision";
          const std::size_t id = add_event(e, c.x);
          push(event_points_[id], t, id);
          Side s2 = side;
          s2.signs = b;
          s2.sliding[term] = false;
          const double sg = (axis.dot(z.n) > 0.0) == (b.sign[term] > 0) ? 1.0 : -1.0;
          queue_.push_back({event_points_[id], {sg * z.n, sg * z.q}, s2, id});
        } else {
          e.type = "branch_point";
          const std::size_t id = add_event(e, c.x);
          push(event_points_[id], t, id);
          queue_.push_back({event_points_[id], z, side, id});
          queue_.push_back({event_points_[id], {-z.n, -z.q}, side, id});
        }
        continue;
      } else {  // a kink reached
        Side s2 = side;
        s2.signs.sign[c.term] = -side.signs.sign[c.term];
        const Lin l2 = linearize(c.x, s2.signs);
        Dir t2 = tangent(l2, &tc);
        const Eigen::Vector3d& axis = pc.torque_source.terms[c.term].axis_L;
        e.kink = pc.kink_names[c.term];
        if (std::abs(axis.dot(t2.n)) < 1e-6) {
          // The other side's branch through here lies on the kink: this branch has come
          // back to a branch that slides along it.
          e.type = "border_collision";
          Side s3 = s2;
          s3.sliding[c.term] = true;
          s3.signs.sign[c.term] = +1;
          // Located on the extension, next to its singular point, the kink point is only as
          // good as the corrector there; the sliding branch's one-sided test places it exactly.
          Pt at_kink = c.x;
          if (const auto exact = refine_arrival(c.x, t2, s3, c.term, side.signs.sign[c.term])) at_kink = *exact;
          e.parameter = parameter(at_kink.q);
          e.n_L = at_kink.n;
          const std::size_t id = add_event(e, at_kink);
          push(at_kink, t, id);
          queue_.push_back({at_kink, t2, s3, id});
          queue_.push_back({at_kink, {-t2.n, -t2.q}, s3, id});
          return stop(fmt::format("reached the kink {} on a branch that lies on it", e.kink));
        }
        if ((axis.dot(t2.n) > 0.0) != (s2.signs.sign[c.term] > 0)) {
          t2.n = -t2.n;
          t2.q = -t2.q;
        }
        e.type = t2.q * tc.q > 0.0 ? "border_crossing" : "nonsmooth_fold";
        const std::size_t id = add_event(e, c.x);
        push(c.x, t2, id);
        x = c.x;
        t = t2;
        side = s2;
        prev = tests(x, side, t, nullptr);
        prev.kink[c.term] = s2.signs.sign[c.term];
        switched = true;
        break;
      }
      const std::size_t id = add_event(e, c.x);
      push(event_points_[id], t, id);
    }
    if (switched) continue;
    if (pts.size() > 4 && t.dot(first_dir) > 0.9 && passes_near(x, y, first, h)) {
      pts.push_back(pts.front());
      geo.push_back(geo.front());
      return stop("closed loop");
    }
    push(y, ty, std::nullopt);
    x = y;
    t = ty;
    prev = cur;
    // Leaving a kink the branch was taken to lie on: it does not (an asymmetric case).
    for (std::size_t i = 0; i < src.count; ++i) {
      if (side.sliding[i] && std::abs(src.terms[i].axis_L.dot(x.n)) > 1e-7) {
        return stop(fmt::format("left the kink {} it was taken to lie on", names_[i]));
      }
    }
    h = std::min(1.3 * h, o_.max_step);
  }
  stop("max_points");
}

EquilibriumDiagram Tracer::run(const std::vector<Eigen::Vector3d>& starts) {
  for (const Eigen::Vector3d& n0 : starts) {
    if (!(n0.allFinite() && n0.norm() > 0.0)) throw input_error("start: must be a finite nonzero vector");
    Pt x{n0.normalized(), 0.0};
    const Side side = side_at(x.n);
    const Pt base = x;
    if (!correct(x, base, Dir{Eigen::Vector3d::Zero(), 1.0}, 0.0, side)) {
      throw input_error(
          fmt::format("start: ({:.6f}, {:.6f}, {:.6f}) is not an equilibrium at {}", n0.x(), n0.y(), n0.z(), o_.from));
    }
    Dir t = tangent(linearize(x, side.signs), nullptr);
    if (t.q < 0.0) t = {-t.n, -t.q};
    queue_.push_back({x, t, side, std::numeric_limits<std::size_t>::max()});
  }
  std::size_t traced = 0;
  while (!queue_.empty()) {
    const Start s = queue_.front();
    queue_.pop_front();
    if (covered(s)) continue;
    if (out_.branches.size() >= o_.max_branches) {
      out_.stop_reason = fmt::format("max_branches ({}) reached", o_.max_branches);
      return std::move(out_);
    }
    const std::size_t bi = out_.branches.size();
    out_.branches.emplace_back();
    geometry_.emplace_back();
    if (s.event != std::numeric_limits<std::size_t>::max()) {
      out_.branches[bi].from_event = s.event;
      auto& bs = out_.events[s.event].branches;
      if (std::find(bs.begin(), bs.end(), bi) == bs.end()) bs.push_back(bi);
    }
    trace(bi, s.x, s.d, s.side);
    ++traced;
    if (o_.progress) o_.progress(traced, traced + queue_.size());
  }
  out_.stop_reason = "every reachable branch traced";
  return std::move(out_);
}

}  // namespace

void EquilibriumBranchOptions::validate() const {
  if (!(std::isfinite(from) && std::isfinite(to) && from != to)) {
    throw input_error(fmt::format("from, to: must be finite and different, got {} and {}", from, to));
  }
  if (max_points < 2 || max_points > 100000) {
    throw input_error(fmt::format("max_points: must be in [2, 100000], got {}", max_points));
  }
  if (!(std::isfinite(max_step) && max_step >= 1e-5 && max_step <= 1.0)) {
    throw input_error(fmt::format("max_step: must be in [1e-5, 1], got {}", max_step));
  }
  if (!(std::isfinite(min_step) && min_step > 0.0 && min_step < max_step)) {
    throw input_error(fmt::format("min_step: must be in (0, max_step), got {}", min_step));
  }
  if (max_branches < 1 || max_branches > 10000) {
    throw input_error(fmt::format("max_branches: must be in [1, 10000], got {}", max_branches));
  }
}

EquilibriumDiagram trace_equilibrium_branches(const ProblemAt& problem, const std::vector<Eigen::Vector3d>& starts_L,
                                              const EquilibriumBranchOptions& options) {
  options.validate();
  Tracer t(problem, options);
  return t.run(starts_L);
}

}  // namespace sailcone::numeric
