#include "sailcone/numeric/sphere_roots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Dense>

#include "sailcone/constants.hpp"

namespace sailcone::numeric {

namespace {

struct Field {
  const model::Potential& u;
  const ExtraTorque& extra;
  double relative_tolerance;  // of the local torque scale below
  double base_scale;          // [N m] omega_o^2 I_n

  /// [N m] the residual a root may keep: relative to the sum of the magnitudes of the
  /// terms that make up G at n (rounding in their cancellation), not to one global scale,
  /// so that a huge aerodynamic term loosens the test only where it acts.
  double tolerance(const Eigen::Vector3d& n) const {
    double sum = base_scale;
    double stiffness = 0.0;  // ~ |dG/dn|: what rounding of n itself (a few ulps) costs
    for (std::size_t i = 0; i < u.count; ++i) {
      const model::PotentialTerm& t = u.terms[i];
      const double x = t.axis_L.dot(n);
      const double w = t.kind == model::TermKind::linear ? 1.0 : std::abs(x);
      sum += std::abs(t.gain) * w * (t.axis_L - x * n).norm();
      stiffness += std::abs(t.gain);
    }
    if (extra) sum += extra(n).norm();
    return relative_tolerance * sum + 16.0 * std::numeric_limits<double>::epsilon() * stiffness;
  }
  /// |G| small enough for a root at n; the local tolerance is only computed when |G| is
  /// below its upper bound (every term's weight is at most 1), which keeps Newton cheap.
  bool is_root(const Eigen::Vector3d& n, double gn) const {
    if (gn > upper_tolerance) return false;
    return gn <= tolerance(n);
  }
  double upper_tolerance = std::numeric_limits<double>::infinity();
  void set_upper_tolerance() {
    double gains = 0.0;
    for (std::size_t i = 0; i < u.count; ++i) gains += std::abs(u.terms[i].gain);
    upper_tolerance =
        extra ? std::numeric_limits<double>::infinity()
              : relative_tolerance * (base_scale + gains) + 16.0 * std::numeric_limits<double>::epsilon() * gains;
  }

  Eigen::Vector3d value(const Eigen::Vector3d& n) const {
    Eigen::Vector3d g = u.sphere_gradient(n);
    if (extra) g += n.cross(extra(n));
    return g;
  }
  /// 2x2 Jacobian of G in the tangent basis (e1, e2) at n.
  Eigen::Matrix2d jacobian(const Eigen::Vector3d& n, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2) const {
    const Eigen::Matrix3d h = u.sphere_hessian(n);
    Eigen::Matrix2d j;
    j << e1.dot(h * e1), e1.dot(h * e2), e2.dot(h * e1), e2.dot(h * e2);
    if (extra) {
      const double eps = 1e-7;
      for (int c = 0; c < 2; ++c) {
        const Eigen::Vector3d d = c == 0 ? e1 : e2;
        const Eigen::Vector3d np = (n + eps * d).normalized(), nm = (n - eps * d).normalized();
        const Eigen::Vector3d dg = (np.cross(extra(np)) - nm.cross(extra(nm))) / (2 * eps);
        j(0, c) += e1.dot(dg);
        j(1, c) += e2.dot(dg);
      }
    }
    return j;
  }
};

/// Adds r unless it is a root already known: closer than merge_angle, or joined to it by a
/// segment whose midpoint is also a root to tolerance (a degenerate root, e.g. at a
/// bifurcation spin, is a small flat patch where |G| <= tol, not many roots).
void add_root(std::vector<SphereRoot>& roots, const SphereRoot& r, double merge_angle, const Field& f) {
  for (SphereRoot& o : roots) {
    const double chord = (o.n_L - r.n_L).norm();  // ~ the angle for small angles
    const bool same = chord < merge_angle || (chord < 1e-2 && [&] {
                        const Eigen::Vector3d mid = (o.n_L + r.n_L).normalized();
                        return f.is_root(mid, f.value(mid).norm());
                      }());
    if (same) {
      if (r.residual < o.residual) o = r;
      return;
    }
  }
  roots.push_back(r);
}

/// Damped Newton in the tangent plane. With `known`, a run that enters a known root's
/// capture neighbourhood stops (it would only find that root again).
std::optional<SphereRoot> newton_from(const Field& f, const Eigen::Vector3d& start, const RootOptions& opt,
                                      const std::vector<SphereRoot>* known) {
  Eigen::Vector3d n = start.normalized();
  Eigen::Vector3d g = f.value(n);
  double gn = g.norm();
  for (int it = 0; it < opt.max_iterations && !f.is_root(n, gn); ++it) {
    const auto [e1, e2] = tangent_basis(n);
    const Eigen::Matrix2d j = f.jacobian(n, e1, e2);
    const Eigen::Vector2d rhs(-e1.dot(g), -e2.dot(g));
    Eigen::Vector2d step = j.fullPivLu().solve(rhs);
    if (!step.allFinite()) break;
    const double len = step.norm();
    if (len > 0.5) step *= 0.5 / len;  // a trust region keeps seeds in their basin
    // Backtrack while the residual grows (kinks make full steps overshoot).
    double scale = 1.0;
    Eigen::Vector3d trial;
    Eigen::Vector3d gt;
    for (int k = 0; k < 8; ++k) {
      trial = (n + scale * (step.x() * e1 + step.y() * e2)).normalized();
      gt = f.value(trial);
      if (gt.norm() < gn || k == 7) break;
      scale *= 0.5;
    }
    n = trial;
    g = gt;
    gn = g.norm();
    if (known && !f.is_root(n, gn) && std::any_of(known->begin(), known->end(), [&](const SphereRoot& r) {
          return (r.n_L - n).norm() < opt.capture_chord;
        })) {
      return std::nullopt;
    }
  }
  if (f.is_root(n, gn)) return SphereRoot{n, gn, false};
  return std::nullopt;
}

}  // namespace

std::optional<SphereRoot> newton_root(const model::Potential& u, const ExtraTorque& extra, const Eigen::Vector3d& start,
                                      double torque_scale, const RootOptions& opt) {
  Field f{u, extra, opt.tolerance, torque_scale};
  f.set_upper_tolerance();
  return newton_from(f, start, opt, nullptr);
}

std::vector<Eigen::Vector3d> fibonacci_sphere(std::size_t n) {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(n);
  const double golden = constants::pi * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(n);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double t = golden * static_cast<double>(i);
    pts.emplace_back(r * std::cos(t), r * std::sin(t), z);
  }
  return pts;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> tangent_basis(const Eigen::Vector3d& n) {
  // Pick the coordinate axis least aligned with n to build e1.
  Eigen::Vector3d a = Eigen::Vector3d::UnitX();
  if (std::abs(n.x()) > std::abs(n.y()) && std::abs(n.z()) < std::abs(n.x()))
    a = Eigen::Vector3d::UnitZ();
  else if (std::abs(n.x()) > std::abs(n.y()))
    a = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = (a - n.dot(a) * n).normalized();
  return {e1, n.cross(e1)};
}

std::vector<SphereRoot> find_equilibria(const model::Potential& u, const ExtraTorque& extra, double torque_scale,
                                        const RootOptions& opt) {
  Field f{u, extra, opt.tolerance, torque_scale};
  f.set_upper_tolerance();
  std::vector<SphereRoot> roots;

  // Symmetry points: the +- axes of the terms and the +- cross products of pairs of axes
  // (where kink circles meet). Roots often sit exactly there, on kinks where Newton is slow;
  // they also cut the circle search below, so that a pair of roots on either side of one
  // cannot cancel each other's sign change.
  std::vector<Eigen::Vector3d> candidates;
  {
    std::vector<Eigen::Vector3d> axes;
    for (std::size_t i = 0; i < u.count; ++i) axes.push_back(u.terms[i].axis_L.normalized());
    for (std::size_t i = 0; i < axes.size(); ++i) {
      candidates.push_back(axes[i]);
      candidates.push_back(-axes[i]);
      for (std::size_t j = i + 1; j < axes.size(); ++j) {
        const Eigen::Vector3d c = axes[i].cross(axes[j]);
        if (c.norm() > 1e-12) {
          candidates.push_back(c.normalized());
          candidates.push_back(-c.normalized());
        }
      }
    }
    for (const Eigen::Vector3d& n : candidates) {
      const double gn = f.value(n).norm();
      if (f.is_root(n, gn)) add_root(roots, {n, gn, true}, opt.merge_angle, f);
    }
  }

  // Great circles normal to each term axis: the kink circles of the signed terms and the
  // symmetry planes of the potential, where roots sit whose basins the seeds can miss
  // (e.g. a branch just born next to a type I root). Along each circle the tangential
  // component of G changes sign at a root; the circle is cut at the roots already known on
  // it (so that a root beside a known one is not cancelled by it) and every sign change is
  // bisected; a point is accepted only if the whole field vanishes there.
  std::vector<Eigen::Vector3d> circle_axes;
  for (std::size_t i = 0; i < u.count; ++i) {
    const Eigen::Vector3d a = u.terms[i].axis_L.normalized();
    const bool seen = std::any_of(circle_axes.begin(), circle_axes.end(),
                                  [&](const Eigen::Vector3d& b) { return std::abs(std::abs(a.dot(b)) - 1.0) < 1e-12; });
    if (!seen) circle_axes.push_back(a);
  }
  const double two_pi = 2.0 * constants::pi;
  for (const Eigen::Vector3d& axis : circle_axes) {
    const auto [p, q] = tangent_basis(axis);
    auto point = [&, p = p, q = q](double th) { return Eigen::Vector3d(std::cos(th) * p + std::sin(th) * q); };
    auto along = [&, p = p, q = q](double th) {
      const Eigen::Vector3d d = -std::sin(th) * p + std::cos(th) * q;
      return f.value(point(th)).dot(d);
    };
    auto angle_of = [&, p = p, q = q](const Eigen::Vector3d& n) {
      const double th = std::atan2(n.dot(q), n.dot(p));
      return th < 0.0 ? th + two_pi : th;
    };
    // Cuts: symmetry points and known roots on this circle.
    std::vector<double> cuts;
    for (const Eigen::Vector3d& c : candidates) {
      if (std::abs(c.dot(axis)) < 1e-12) cuts.push_back(angle_of(c));
    }
    for (const SphereRoot& r : roots) {
      if (std::abs(r.n_L.dot(axis)) < 1e-9) cuts.push_back(angle_of(r.n_L));
    }
    // Scan [a, b] split at the cuts inside it; bisect (Illinois false position) every sign
    // change of the tangential component; returns the roots it added.
    auto scan = [&](const std::vector<double>& grid) {
      std::vector<double> ths = grid;
      const double gap = 1e-9;
      for (double c : cuts) {
        if (c > grid.front() && c < grid.back()) {
          ths.push_back(c - gap);
          ths.push_back(c + gap);
        }
      }
      std::sort(ths.begin(), ths.end());
      std::vector<double> found;
      double th0 = ths.front();
      double a0 = along(th0);
      for (std::size_t s = 1; s < ths.size(); ++s) {
        const double th1 = ths[s];
        const double a1 = along(th1);
        const bool straddles_cut = std::any_of(cuts.begin(), cuts.end(), [&](double c) { return c > th0 && c < th1; });
        if (th1 > th0 && !straddles_cut && (a0 == 0.0 || a0 * a1 < 0.0)) {
          double lo = th0, hi = th1, flo = a0, fhi = a1, x = th0;
          int side = 0;
          for (int k = 0; k < 100 && a0 != 0.0 && hi - lo > 1e-15; ++k) {
            x = (lo * fhi - hi * flo) / (fhi - flo);
            if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
            const double fx = along(x);
            if (fx == 0.0) break;
            if ((fx < 0.0) == (flo < 0.0)) {
              lo = x;
              flo = fx;
              if (side == -1) fhi *= 0.5;
              side = -1;
            } else {
              hi = x;
              fhi = fx;
              if (side == 1) flo *= 0.5;
              side = 1;
            }
          }
          const double th = a0 == 0.0 ? th0 : x;
          const Eigen::Vector3d n = point(th);
          const double gn = f.value(n).norm();
          if (f.is_root(n, gn)) {
            const std::size_t before = roots.size();
            add_root(roots, {n, gn, true}, opt.merge_angle, f);
            if (roots.size() > before) found.push_back(th);
          }
        }
        th0 = th1;
        a0 = a1;
      }
      return found;
    };
    std::vector<double> grid;
    for (std::size_t s = 0; s <= opt.kink_samples; ++s)
      grid.push_back(two_pi * static_cast<double>(s) / static_cast<double>(opt.kink_samples));
    const std::vector<double> found = scan(grid);
    // A root found in an interval may hide an even number of others there: rescan those
    // intervals cut at the new roots.
    for (double th : found) cuts.push_back(th);
    for (double th : found) {
      const double step = two_pi / static_cast<double>(opt.kink_samples);
      const double a = std::floor(th / step) * step;
      std::vector<double> local;
      for (int s = 0; s <= 16; ++s) local.push_back(a + step * s / 16.0);
      (void)scan(local);
    }
  }
  // Newton from the seeds last, so that seeds heading for a root already found stop early.
  for (const Eigen::Vector3d& seed : fibonacci_sphere(opt.seeds)) {
    const auto r = newton_from(f, seed, opt, &roots);
    if (r) add_root(roots, *r, opt.merge_angle, f);
  }
  return roots;
}

}  // namespace sailcone::numeric
