#include "sailcone/periodic/periodic_orbit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/internal/hybrid_integration.hpp"
#include "sailcone/internal/parallel_for.hpp"
#include "sailcone/model/cone_clock.hpp"
#include "sailcone/periodic/rhs_budget.hpp"

namespace sailcone::periodic {

namespace odeint = boost::numeric::odeint;

namespace {

constexpr int max_dim = 5;
constexpr double pi = constants::pi;
using Augmented = std::array<double, 7 * (1 + max_dim)>;
using Plain = std::array<double, 7>;

/// A chart of the reduced state space centred on `base`: c = (a, b) the gnomonic
/// coordinates of n in the tangent plane, (c2, c3) the tangent-plane coordinates of
/// omega_BL / omega_o, and c4 = (omega_n - omega_n0) / omega_o when the spin is a state.
struct Chart {
  ReducedState base;
  Eigen::Vector3d e1, e2;
  int dim;
  double w_o;

  Chart(const ReducedState& z, int d, double orbit_rate) : base(z), dim(d), w_o(orbit_rate) {
    const Eigen::Vector3d& n = z.n_L;
    const Eigen::Vector3d ref = Eigen::Vector3d::Unit(axis(n));
    e1 = (ref - n.dot(ref) * n).normalized();
    e2 = n.cross(e1);
  }

  /// The axis least aligned with n: a well-conditioned basis wherever n is (and a jump of the
  /// basis where two of n's components pass each other in size).
  static Eigen::Index axis(const Eigen::Vector3d& n) {
    Eigen::Index least = 0;
    n.cwiseAbs().minCoeff(&least);
    return least;
  }

  [[nodiscard]] ReducedState point(const Eigen::VectorXd& c) const {
    ReducedState z;
    z.n_L = (base.n_L + c(0) * e1 + c(1) * e2).normalized();
    const Eigen::Vector3d w = base.omega_BL_L + w_o * (c(2) * e1 + c(3) * e2);
    z.omega_BL_L = w - z.n_L.dot(w) * z.n_L;
    z.omega_n = base.omega_n + (dim == 5 ? w_o * c(4) : 0.0);
    return z;
  }

  [[nodiscard]] Eigen::VectorXd coords(const ReducedState& z) const {
    Eigen::VectorXd c(dim);
    const double along = z.n_L.dot(base.n_L);
    c(0) = z.n_L.dot(e1) / along;
    c(1) = z.n_L.dot(e2) / along;
    const Eigen::Vector3d& n = z.n_L;
    Eigen::Matrix<double, 3, 2> a;
    a.col(0) = e1 - n.dot(e1) * n;
    a.col(1) = e2 - n.dot(e2) * n;
    const Eigen::Vector3d rhs = z.omega_BL_L - (base.omega_BL_L - n.dot(base.omega_BL_L) * n);
    const Eigen::Vector2d w = (a.transpose() * a).ldlt().solve(a.transpose() * rhs) / w_o;
    c(2) = w(0);
    c(3) = w(1);
    if (dim == 5) c(4) = (z.omega_n - base.omega_n) / w_o;
    return c;
  }
};

Vector7 plain_vector(const Plain& a) {
  return Eigen::Map<const Vector7>(a.data());
}

/// Dormand-Prince 5(4) with error control.
template <class State, class Rhs>
void integrate_dopri5(const Rhs& rhs, State& x, double u0, double u1, double atol, double rtol) {
  odeint::integrate_adaptive(odeint::make_controlled(atol, rtol, odeint::runge_kutta_dopri5<State>()), rhs, x, u0, u1,
                             (u1 - u0) / 64.0);
}

/// The sides of the torques' kinks along a propagation: integrate_hybrid's `sides`.
struct KinkSides {
  const ForcedSystem* sys;
  template <class State>
  unsigned operator()(const State& s, double u) const {
    return sys->kink_sides(u, Eigen::Map<const Vector7>(s.data()));
  }
};

/// The variational columns' error tolerance relative to the state's: 3e-9 relative against
/// the state's 1e-11. At zero perturbation the multipliers then match exp(lambda T) to 1.7e-9
/// (3.2e-9 at 1000). A Jacobian costs 10 plain residuals at 300, 16 at 100, 35 at 1.
constexpr double variational_tolerance_weight = 300.0;

/// odeint's error checker with one tolerance for the state (the first 7 components) and a
/// looser one (x weight) for the variational columns.
class SplitErrorChecker {
 public:
  using value_type = double;
  using algebra_type = odeint::array_algebra;
  using operations_type = odeint::default_operations;
  SplitErrorChecker(double atol = 1e-13, double rtol = 1e-11, double weight = 1.0)
      : atol_(atol), rtol_(rtol), weight_(weight) {}
  template <class State, class Deriv, class Err, class Time>
  double error(algebra_type&, const State& x_old, const Deriv& dxdt_old, Err& x_err, Time dt) const {
    double worst = 0.0;
    for (std::size_t i = 0; i < x_err.size(); ++i) {
      const double w = i < 7 ? 1.0 : weight_;
      const double scale = w * (atol_ + rtol_ * (std::abs(x_old[i]) + std::abs(dt) * std::abs(dxdt_old[i])));
      worst = std::max(worst, std::abs(x_err[i]) / scale);
    }
    return worst;
  }

 private:
  double atol_, rtol_, weight_;
};

/// [rad] the angle from reference_L to n_L, accurate near 0 and pi.
double pointing_error_of(const Eigen::Vector3d& n_L, const Eigen::Vector3d& reference_L) {
  return std::atan2(n_L.cross(reference_L).norm(), n_L.dot(reference_L));
}

struct PlainRhs {
  const ForcedSystem* sys;
  ForcedSystem::Light light = ForcedSystem::Light::geometry;
  void operator()(const Plain& x, Plain& dxdt, double u) const {
    const Vector7 d = sys->rate(u, plain_vector(x), light);
    Eigen::Map<Vector7>(dxdt.data()) = d;
  }
};

/// The state and `dim` columns of its variational equations, d v / du = J v with J the
/// exact Jacobian of the right-hand side (ForcedSystem::rate).
struct AugmentedRhs {
  const ForcedSystem* sys;
  int dim;
  ForcedSystem::Light light = ForcedSystem::Light::geometry;
  void operator()(const Augmented& s, Augmented& ds, double u) const {
    static_assert(max_dim == max_tangents);
    const Vector7 x = Eigen::Map<const Vector7>(s.data());
    const Tangents v = Eigen::Map<const Tangents>(s.data() + 7);  // columns past dim are zero
    Tangents jv;
    Eigen::Map<Vector7>(ds.data()) = sys->rate(u, x, v, jv, light);
    Eigen::Map<Tangents>(ds.data() + 7) = jv;
    for (int c = dim; c < max_dim; ++c) Eigen::Map<Vector7>(ds.data() + 7 * (c + 1)).setZero();
  }
};

struct Segment {
  ReducedState end;
  Eigen::VectorXd residual;  // end in the next chart's coordinates
  Eigen::MatrixXd jacobian;  // d(residual)/d(this chart's coordinates)
  bool finite = true;
};

class Shooter {
 public:
  Shooter(const ForcedSystem& s, const PeriodicOptions& o)
      : sys_(s), opt_(o), dim_(s.spin_controlled() ? 5 : 4), w_o_(s.coefficients().orbit_rate) {}

  /// Whether solve ends with the monodromy at the converged nodes (a Jacobian evaluation of
  /// its own when Newton converged on a plain residual); without it only the nodes are found.
  void want_monodromy(bool on) { monodromy_ = on; }

  [[nodiscard]] int dim() const { return dim_; }
  [[nodiscard]] int nodes() const { return opt_.segments * opt_.subharmonic; }
  [[nodiscard]] double angle(int i) const { return 2.0 * pi * opt_.subharmonic * i / nodes(); }

  ReducedState propagate(const ReducedState& z, double u0, double u1) const {
    Plain x{};
    Eigen::Map<Vector7>(x.data()) = sys_.to_vector(z);
    const double atol = opt_.absolute_tolerance * loosen_, rtol = opt_.relative_tolerance * loosen_;
    using Smooth = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<Plain>>;
    using Robust = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<Plain>>;
    using Checker = Smooth::error_checker_type;
    const auto robust = [&] { return Robust(Robust::error_checker_type(atol, rtol)); };
    double dt = (u1 - u0) / 64.0;
    for (const model::TimePiece& p : sys_.smooth_pieces(u0, u1)) {
      if (!sys_.smooth_in_time()) {
        integrate_dopri5(PlainRhs{&sys_, p.light}, x, p.u0, p.u1, atol, rtol);
        continue;
      }
      Smooth smooth(Checker(atol, rtol));
      internal::integrate_hybrid(smooth, robust, KinkSides{&sys_}, PlainRhs{&sys_, p.light}, x, p.u0, p.u1, dt);
    }
    return sys_.from_vector(plain_vector(x));
  }

  Segment segment(const Chart& from, const Chart& to, double u0, double u1, bool with_jacobian) const {
    Segment s;
    if (!with_jacobian) {
      s.end = propagate(from.base, u0, u1);
      s.finite = s.end.n_L.allFinite() && s.end.omega_BL_L.allFinite() && std::isfinite(s.end.omega_n);
      if (s.finite) s.residual = to.coords(s.end);
      return s;
    }
    Augmented a{};
    Eigen::Map<Vector7>(a.data()) = sys_.to_vector(from.base);
    constexpr double h = 1e-7;
    for (int j = 0; j < dim_; ++j) {
      Eigen::VectorXd c = Eigen::VectorXd::Zero(dim_);
      c(j) = h;
      const Vector7 plus = sys_.to_vector(from.point(c));
      c(j) = -h;
      const Vector7 minus = sys_.to_vector(from.point(c));
      Eigen::Map<Vector7>(a.data() + 7 * (j + 1)) = (plus - minus) / (2.0 * h);
    }
    // The variational columns' error is controlled 300x more loosely than the state's: with
    // one tolerance on all 42 components dopri5 took 3x the steps of the state alone (the
    // Jacobian cost 35 plain residuals), and with none the columns drift wherever the state
    // is steady (an equilibrium: any step is exact for it, not for its linearization).
    const SplitErrorChecker checker(opt_.absolute_tolerance * loosen_, opt_.relative_tolerance * loosen_,
                                    variational_tolerance_weight);
    using Smooth = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<Augmented>, SplitErrorChecker>;
    using Robust = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<Augmented>, SplitErrorChecker>;
    const auto robust = [&] { return Robust(checker); };
    double dt = (u1 - u0) / 64.0;
    for (const model::TimePiece& p : sys_.smooth_pieces(u0, u1)) {
      if (!sys_.smooth_in_time()) {
        Robust r = robust();
        odeint::integrate_adaptive(r, AugmentedRhs{&sys_, dim_, p.light}, a, p.u0, p.u1, (p.u1 - p.u0) / 64.0);
        continue;
      }
      Smooth smooth(checker);
      internal::integrate_hybrid(smooth, robust, KinkSides{&sys_}, AugmentedRhs{&sys_, dim_, p.light}, a, p.u0, p.u1,
                                 dt);
    }
    const Vector7 x = Eigen::Map<const Vector7>(a.data());
    s.end = sys_.from_vector(x);
    s.finite = x.allFinite();
    if (!s.finite) return s;
    s.residual = to.coords(s.end);
    s.jacobian.resize(dim_, dim_);
    for (int j = 0; j < dim_; ++j) {
      const Vector7 v = Eigen::Map<const Vector7>(a.data() + 7 * (j + 1));
      const double nv = v.norm();
      if (nv == 0.0) {
        s.jacobian.col(j).setZero();
        continue;
      }
      const double e = 1e-7;
      s.jacobian.col(j) = (to.coords(sys_.from_vector(x + e * v / nv)) - to.coords(sys_.from_vector(x - e * v / nv))) *
                          (nv / (2.0 * e));
    }
    return s;
  }

  /// Matching residuals (and Jacobians) of every segment; false when a state is not finite.
  bool evaluate(const std::vector<Chart>& charts, bool with_jacobian, std::vector<Segment>& out) const {
    const int m = nodes();
    out.resize(static_cast<std::size_t>(m));
    // The segments are independent integrations: side by side, on the threads of the job (each
    // one's numbers do not depend on where it runs), within the job's right-hand-side bound.
    const RhsBudget::Shared shared;
    internal::parallel_for_nested(static_cast<std::size_t>(m), [&](std::size_t i) {
      const RhsBudget::Shared::Task task(shared);
      const int k = static_cast<int>(i);
      out[i] = segment(charts[i], charts[static_cast<std::size_t>((k + 1) % m)], angle(k), angle(k + 1), with_jacobian);
    });
    return std::all_of(out.begin(), out.end(), [](const Segment& s) { return s.finite; });
  }

  [[nodiscard]] std::vector<Chart> charts(const std::vector<ReducedState>& z) const {
    std::vector<Chart> c;
    c.reserve(z.size());
    for (const ReducedState& s : z) c.emplace_back(s, dim_, w_o_);
    return c;
  }

  /// Newton with a reused (chord) Jacobian: the segment Jacobians cost 2 dim + 1 right-hand
  /// sides per stage and the plain residual 1, so after a Jacobian step the next steps reuse
  /// its factorization for as long as each one still halves the residual. The
  /// integrator's tolerances follow the residual (follow_residual). The monodromy is always
  /// evaluated at the converged nodes, to the full tolerances.
  PeriodicOrbit solve(std::vector<ReducedState> z) const {
    const int m = nodes();
    const int d = dim_;
    PeriodicOrbit orbit;
    orbit.subharmonic = opt_.subharmonic;
    orbit.period = opt_.subharmonic * sys_.period();
    orbit.nodes = z;
    std::vector<Segment> seg;
    bool with_jacobian = true;  // whether seg holds the Jacobians at z
    Eigen::FullPivLU<Eigen::MatrixXd> lu;
    auto stack = [&](const std::vector<Segment>& s) {
      Eigen::VectorXd r(m * d);
      for (int i = 0; i < m; ++i) r.segment(i * d, d) = s[static_cast<std::size_t>(i)].residual;
      return r;
    };
    auto factor = [&]() {
      Eigen::MatrixXd j = Eigen::MatrixXd::Zero(m * d, m * d);
      for (int i = 0; i < m; ++i) {
        j.block(i * d, i * d, d, d) += seg[static_cast<std::size_t>(i)].jacobian;
        j.block(i * d, ((i + 1) % m) * d, d, d) -= Eigen::MatrixXd::Identity(d, d);
      }
      lu.compute(j);
    };
    int jacobians = 0;
    Eigen::VectorXd r;
    double res = 0.0;
    // with_jacobian: seg holds the Jacobians at z; tight: it was integrated to the options'
    // own tolerances (only such a residual can say "converged").
    bool tight = true;
    auto jacobian_at = [&](double expected) {
      if (expected <= opt_.tolerance)
        tighten();
      else
        follow_residual(expected);
      if (!evaluate(charts(z), true, seg)) return false;
      with_jacobian = true;
      tight = loosen_ <= 1.0;
      ++jacobians;
      factor();
      r = stack(seg);
      res = r.lpNorm<Eigen::Infinity>();
      return true;
    };
    // The first residual at the loosest tolerance; again, tighter, when it is small.
    follow_residual(1.0);
    double used = loosen_;
    for (;;) {
      if (!evaluate(charts(z), false, seg)) {
        orbit.termination = Termination::diverged;
        return orbit;
      }
      r = stack(seg);
      res = r.lpNorm<Eigen::Infinity>();
      used = loosen_;
      follow_residual(res);
      if (loosen_ >= used) break;
    }
    with_jacobian = false;
    tight = used <= 1.0;
    if (res > opt_.tolerance && !jacobian_at(res)) {
      orbit.termination = Termination::diverged;
      return orbit;
    }
    for (int it = 0;; ++it) {
      orbit.newton_residual = res;
      orbit.iterations = it;
      orbit.nodes = z;
      if (opt_.trace) opt_.trace(it, res);
      if (res <= opt_.tolerance && tight && !with_jacobian && monodromy_) {
        // Converged on a plain residual (integrated to 1/10 of the tolerances): the Jacobians
        // and the monodromy at these nodes, to the tolerances themselves. The residual stays
        // the plain one, the more accurate of the two.
        const double plain = res;
        if (!jacobian_at(0.0)) {
          orbit.termination = Termination::diverged;
          return orbit;
        }
        res = plain;
      } else if (res <= opt_.tolerance && !tight) {
        // A loose residual cannot say "converged": again, to 1/10 of the tolerances.
        follow_residual(0.0);
        if (!evaluate(charts(z), false, seg)) {
          orbit.termination = Termination::diverged;
          return orbit;
        }
        with_jacobian = false;
        tight = true;
        r = stack(seg);
        res = r.lpNorm<Eigen::Infinity>();
        continue;
      }
      if (res <= opt_.tolerance && !monodromy_) {
        orbit.termination = Termination::converged;
        return orbit;
      }
      if (res <= opt_.tolerance) {
        orbit.termination = Termination::converged;
        Eigen::MatrixXd mono = Eigen::MatrixXd::Identity(d, d);
        for (int i = 0; i < m; ++i) mono = seg[static_cast<std::size_t>(i)].jacobian * mono;
        orbit.monodromy = mono;
        return orbit;
      }
      // max_iterations bounds the Jacobian evaluations (Newton steps); the chord steps between
      // them are cheap, and bounded as well.
      if (jacobians > opt_.max_iterations || it >= 4 * opt_.max_iterations) {
        orbit.termination = Termination::no_convergence;
        return orbit;
      }
      const Eigen::VectorXd step = lu.solve(-r);
      if (!step.allFinite()) {
        orbit.termination = Termination::no_convergence;
        return orbit;
      }
      const std::vector<Chart> ch = charts(z);
      follow_residual(res);
      // Backtracking: the full step unless it makes the matching worse.
      double lambda = 1.0;
      std::vector<ReducedState> trial(z.size());
      std::vector<Segment> ts;
      double tr = std::numeric_limits<double>::infinity();
      bool ok = false;
      for (int k = 0; k < 10; ++k, lambda *= 0.5) {
        for (int i = 0; i < m; ++i) {
          trial[static_cast<std::size_t>(i)] = ch[static_cast<std::size_t>(i)].point(lambda * step.segment(i * d, d));
        }
        if (!evaluate(charts(trial), false, ts)) continue;
        ok = true;
        tr = 0.0;
        for (const Segment& s : ts) tr = std::max(tr, s.residual.lpNorm<Eigen::Infinity>());
        if (tr < res) break;
      }
      const bool contracted = ok && lambda == 1.0 && tr <= 0.5 * res;
      z = trial;
      if (contracted) {
        seg = ts;
        with_jacobian = false;
        tight = loosen_ <= 1.0;
        r = stack(seg);
        res = tr;
        continue;
      }
      // A poor step: a fresh Jacobian at the new nodes.
      if (!jacobian_at(ok ? tr : res)) {
        orbit.termination = Termination::diverged;
        orbit.nodes = z;
        return orbit;
      }
    }
  }

 private:
  /// Inexact Newton: far from the solution the matching conditions and their Jacobian need
  /// only a few digits, so the integrator's tolerances follow the residual (1e-3 of it, at
  /// most 1e-6 relative) and reach the options' own once it is below 1e-8. The dopri5 step
  /// count goes as tol^(-1/5): the first iterations cost ~10x less.
  /// Near convergence the plain residuals go to 1/10 of the options' tolerances: with error
  /// control on the 7 state components only they are less accurate than the variational
  /// integration (error control on all 42), and on a strongly unstable response their
  /// rounding would otherwise stall Newton at ~3e-11.
  void follow_residual(double res) const {
    const double lo = 0.1 * opt_.relative_tolerance;
    const double rtol = std::clamp(1e-3 * res, lo, std::max(lo, 1e-6));
    loosen_ = rtol / opt_.relative_tolerance;
  }
  void tighten() const { loosen_ = 1.0; }

  const ForcedSystem& sys_;
  PeriodicOptions opt_;
  int dim_;
  double w_o_;
  mutable double loosen_ = 1.0;  ///< [-] the tolerance factor of the current evaluation
  bool monodromy_ = true;
};

void classify(const ForcedSystem& sys, const PeriodicOptions& opt, PeriodicOrbit& o) {
  if (!o.converged()) return;
  Eigen::EigenSolver<Eigen::MatrixXd> es(o.monodromy, false);
  o.multipliers.clear();
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) o.multipliers.push_back(es.eigenvalues()(i));
  std::sort(o.multipliers.begin(), o.multipliers.end(), [](const auto& a, const auto& b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  o.trivial.clear();
  if (!sys.spin_controlled()) {
    // A named string: GCC 12 at -O3 reports a false -Warray-bounds on a pushed literal this long.
    static const std::string conserved =
        "1: the spin omega_n is conserved (spin control off, no torque along n), a parameter of the response";
    o.trivial.push_back(conserved);
  }
  o.max_multiplier_modulus = o.multipliers.empty() ? 0.0 : std::abs(o.multipliers.front());
  if (o.max_multiplier_modulus < 1.0 - opt.marginal_tolerance)
    o.verdict = equilibria::Verdict::stable;
  else if (o.max_multiplier_modulus > 1.0 + opt.marginal_tolerance)
    o.verdict = equilibria::Verdict::unstable;
  else
    o.verdict = equilibria::Verdict::marginal;
}

PeriodicOrbit solve_and_classify(const ForcedSystem& system, const Shooter& sh, const std::vector<ReducedState>& z,
                                 const PeriodicOptions& options);
void mark_kink(const ForcedSystem& system, const PeriodicOptions& options, PeriodicOrbit& o);

}  // namespace

void PeriodicOptions::validate() const {
  auto range = [](const char* name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) throw input_error(fmt::format("{}: must be in [{}, {}], got {}", name, lo, hi, v));
  };
  range("subharmonic", subharmonic, 1, 8);
  range("segments", segments, 1, 64);
  range("max_iterations", max_iterations, 1, 1000);
  range("tolerance", tolerance, 1e-14, 1e-3);
  range("relative_tolerance", relative_tolerance, 1e-14, 1e-4);
  range("absolute_tolerance", absolute_tolerance, 1e-16, 1e-4);
  range("marginal_tolerance", marginal_tolerance, 1e-12, 1e-1);
  range("samples", static_cast<double>(samples), 8, 1e6);
}

int shooting_dimension(const ForcedSystem& system) {
  return system.spin_controlled() ? 5 : 4;
}

ShootingEquations shooting_equations(const ForcedSystem& system, const std::vector<ReducedState>& nodes,
                                     const PeriodicOptions& options, bool with_jacobian) {
  const Shooter sh(system, options);
  if (static_cast<int>(nodes.size()) != sh.nodes()) {
    throw input_error(fmt::format("shooting_equations: {} nodes given, {} expected", nodes.size(), sh.nodes()));
  }
  ShootingEquations e;
  std::vector<Segment> seg;
  e.finite = sh.evaluate(sh.charts(nodes), with_jacobian, seg);
  if (!e.finite) return e;
  const int m = sh.nodes(), d = sh.dim();
  e.residual.resize(m * d);
  for (int i = 0; i < m; ++i) e.residual.segment(i * d, d) = seg[static_cast<std::size_t>(i)].residual;
  if (with_jacobian) {
    e.jacobian = Eigen::MatrixXd::Zero(m * d, m * d);
    e.monodromy = Eigen::MatrixXd::Identity(d, d);
    for (int i = 0; i < m; ++i) {
      e.jacobian.block(i * d, i * d, d, d) += seg[static_cast<std::size_t>(i)].jacobian;
      e.jacobian.block(i * d, ((i + 1) % m) * d, d, d) -= Eigen::MatrixXd::Identity(d, d);
      e.monodromy = seg[static_cast<std::size_t>(i)].jacobian * e.monodromy;
    }
  }
  return e;
}

std::vector<ReducedState> displace_nodes(const ForcedSystem& system, const std::vector<ReducedState>& nodes,
                                         const Eigen::VectorXd& delta) {
  const int d = shooting_dimension(system);
  std::vector<ReducedState> out(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    out[i] =
        Chart(nodes[i], d, system.coefficients().orbit_rate).point(delta.segment(static_cast<Eigen::Index>(i) * d, d));
  }
  return out;
}

bool same_chart_axes(const std::vector<ReducedState>& a, const std::vector<ReducedState>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (Chart::axis(a[i].n_L) != Chart::axis(b[i].n_L)) return false;
  }
  return true;
}

Eigen::VectorXd transport_displacement(const ForcedSystem& system, const std::vector<ReducedState>& from,
                                       const std::vector<ReducedState>& to, const Eigen::VectorXd& delta) {
  const int d = shooting_dimension(system);
  const double w_o = system.coefficients().orbit_rate;
  if (from.size() != to.size() || delta.size() != static_cast<Eigen::Index>(from.size()) * d) {
    throw std::invalid_argument(fmt::format("transport_displacement: {} and {} nodes, {} values for dimension {}",
                                            from.size(), to.size(), delta.size(), d));
  }
  Eigen::VectorXd out(delta.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    const Chart a(from[i], d, w_o), b(to[i], d, w_o);
    const auto k = static_cast<Eigen::Index>(i) * d;
    const Eigen::Vector3d dn = delta(k) * a.e1 + delta(k + 1) * a.e2;
    const Eigen::Vector3d dw = delta(k + 2) * a.e1 + delta(k + 3) * a.e2;
    out(k) = dn.dot(b.e1);
    out(k + 1) = dn.dot(b.e2);
    out(k + 2) = dw.dot(b.e1);
    out(k + 3) = dw.dot(b.e2);
    if (d == 5) out(k + 4) = delta(k + 4);
  }
  return out;
}

Eigen::VectorXd carry_displacement(const ForcedSystem& system, const std::vector<ReducedState>& from,
                                   const std::vector<ReducedState>& to, const Eigen::VectorXd& delta) {
  return same_chart_axes(from, to) ? delta : transport_displacement(system, from, to, delta);
}

Eigen::VectorXd chart_coordinates(const ForcedSystem& system, const std::vector<ReducedState>& base,
                                  const std::vector<ReducedState>& nodes) {
  const int d = shooting_dimension(system);
  if (base.size() != nodes.size()) {
    throw std::invalid_argument(
        fmt::format("chart_coordinates: {} base nodes and {} nodes", base.size(), nodes.size()));
  }
  Eigen::VectorXd out(static_cast<Eigen::Index>(nodes.size()) * d);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    out.segment(static_cast<Eigen::Index>(i) * d, d) =
        Chart(base[i], d, system.coefficients().orbit_rate).coords(nodes[i]);
  }
  return out;
}

PeriodicOrbit orbit_at(const ForcedSystem& system, const std::vector<ReducedState>& nodes, const ShootingEquations& e,
                       const PeriodicOptions& options) {
  PeriodicOrbit o;
  o.subharmonic = options.subharmonic;
  o.period = options.subharmonic * system.period();
  o.nodes = nodes;
  o.newton_residual = e.residual.size() ? e.residual.lpNorm<Eigen::Infinity>() : 0.0;
  o.termination =
      e.finite && o.newton_residual <= options.tolerance ? Termination::converged : Termination::no_convergence;
  o.monodromy = e.monodromy;
  classify(system, options, o);
  mark_kink(system, options, o);
  return o;
}

std::string_view termination_text(Termination t) {
  switch (t) {
    case Termination::converged:
      return "converged";
    case Termination::no_convergence:
      return "Newton did not converge";
    case Termination::diverged:
      return "the state became non-finite";
  }
  return "?";
}

namespace {
/// The nodes a Newton from known nodes starts at. A lone node (an equilibrium, constant in L)
/// stands for every node: integrating from it would carry an unstable one far away before
/// Newton starts. `who` names the caller in the refusal of no nodes.
std::vector<ReducedState> starting_nodes(const Shooter& sh, const std::vector<ReducedState>& nodes, const char* who) {
  if (nodes.empty()) throw input_error(fmt::format("{}: no nodes", who));
  if (static_cast<int>(nodes.size()) == sh.nodes()) return nodes;
  return std::vector<ReducedState>(static_cast<std::size_t>(sh.nodes()), nodes.front());
}
}  // namespace

PeriodicOrbit refine_periodic_orbit(const ForcedSystem& system, const std::vector<ReducedState>& nodes,
                                    const PeriodicOptions& options) {
  options.validate();
  const Shooter sh(system, options);
  return solve_and_classify(system, sh, starting_nodes(sh, nodes, "refine_periodic_orbit"), options);
}

PeriodicOrbit converge_nodes(const ForcedSystem& system, const std::vector<ReducedState>& nodes,
                             const PeriodicOptions& options) {
  options.validate();
  Shooter sh(system, options);
  sh.want_monodromy(false);
  return sh.solve(starting_nodes(sh, nodes, "converge_nodes"));
}

PeriodicOrbit find_periodic_orbit(const ForcedSystem& system, const ReducedState& guess,
                                  const PeriodicOptions& options) {
  options.validate();
  const Shooter sh(system, options);
  // A state on or near the response (a simulation's end): the other nodes follow the flow.
  std::vector<ReducedState> z{guess};
  for (int i = 1; i < sh.nodes(); ++i) z.push_back(sh.propagate(z.back(), sh.angle(i - 1), sh.angle(i)));
  return solve_and_classify(system, sh, z, options);
}

namespace {
PeriodicOrbit solve_and_classify(const ForcedSystem& system, const Shooter& sh, const std::vector<ReducedState>& z,
                                 const PeriodicOptions& options) {
  PeriodicOrbit o = sh.solve(z);
  classify(system, options, o);
  mark_kink(system, options, o);
  return o;
}

void mark_kink(const ForcedSystem& system, const PeriodicOptions& options, PeriodicOrbit& o) {
  if (o.converged()) {
    o.crosses_kink = false;
    double last = 0.0;
    o.samples = sample_response(system, o, Eigen::Vector3d::UnitY(), options);
    for (const ResponseSample& s : o.samples) {
      const double nv = s.n_L.y();
      if (last != 0.0 && nv * last < 0.0) o.crosses_kink = true;
      if (nv != 0.0) last = nv;
    }
  }
}
}  // namespace

Eigen::VectorXd period_map(const ForcedSystem& system, const PeriodicOrbit& orbit, const Eigen::VectorXd& y,
                           const PeriodicOptions& options) {
  if (orbit.nodes.empty()) throw input_error("period_map: the response has no nodes");
  PeriodicOptions o = options;
  o.subharmonic = orbit.subharmonic;
  // The normal-form coefficients take third differences of this map at steps of ~1e-3: its
  // integration error is amplified ~1e9, so the map is integrated 100x tighter than the
  // shooting (the flip coefficient of the shipped period doubling: -0.1307 at the shooting's
  // 1e-11, -0.12972 at 1e-13 and -0.12975 at 1e-12).
  o.relative_tolerance = std::max(1e-14, 1e-2 * options.relative_tolerance);
  o.absolute_tolerance = std::max(1e-16, 1e-2 * options.absolute_tolerance);
  const Shooter sh(system, o);
  const Chart c0(orbit.nodes.front(), sh.dim(), system.coefficients().orbit_rate);
  if (y.size() != sh.dim()) {
    throw input_error(fmt::format("period_map: y must have {} components, got {}", sh.dim(), y.size()));
  }
  // Segment by segment, as the shooting integrates it (the same steps, the same charts' span).
  ReducedState z = c0.point(y);
  const int m = static_cast<int>(orbit.nodes.size());
  const double span = 2.0 * pi * orbit.subharmonic;
  for (int i = 0; i < m; ++i) z = sh.propagate(z, span * i / m, span * (i + 1) / m);
  return c0.coords(z);
}

ReducedState propagate(const ForcedSystem& system, const ReducedState& z, double u0, double u1,
                       const PeriodicOptions& options) {
  return Shooter(system, options).propagate(z, u0, u1);
}

std::vector<ResponseSample> sample_response(const ForcedSystem& system, const PeriodicOrbit& orbit,
                                            const Eigen::Vector3d& reference_L, const PeriodicOptions& options) {
  std::vector<ResponseSample> out;
  if (orbit.nodes.empty()) return out;
  const double span = 2.0 * pi * orbit.subharmonic;
  const std::size_t n = options.samples;
  const double w_o = system.coefficients().orbit_rate;
  // Each segment from its own node: an unstable response (|mu| up to 1e10) would carry the
  // rounding of node 0 away over a whole period. The segments side by side, as in the shooting.
  const std::size_t m = orbit.nodes.size();
  std::vector<std::vector<ResponseSample>> parts(m);
  const RhsBudget::Shared shared;
  internal::parallel_for_nested(m, [&](std::size_t seg) {
    const RhsBudget::Shared::Task task(shared);
    std::vector<ResponseSample>& part = parts[seg];
    auto observe = [&](const Plain& s, double ui) {
      const ReducedState z = system.from_vector(plain_vector(s));
      ResponseSample r;
      r.t = ui / w_o;
      r.n_L = z.n_L;
      std::tie(r.beta, r.phi) = model::cone_and_clock(z.n_L);
      r.pointing_error = pointing_error_of(z.n_L, reference_L);
      part.push_back(r);
    };
    const double u0 = span * static_cast<double>(seg) / static_cast<double>(m);
    const double u1 = span * static_cast<double>(seg + 1) / static_cast<double>(m);
    std::vector<double> u{u0};
    for (std::size_t i = 0; i < n; ++i) {
      const double ui = span * static_cast<double>(i) / static_cast<double>(n);
      if (ui > u0 + 1e-12 && ui < u1 - 1e-12) u.push_back(ui);
    }
    Plain x{};
    Eigen::Map<Vector7>(x.data()) = system.to_vector(orbit.nodes[seg]);
    odeint::integrate_times(odeint::make_dense_output(options.absolute_tolerance, options.relative_tolerance,
                                                      odeint::runge_kutta_dopri5<Plain>()),
                            PlainRhs{&system}, x, u.begin(), u.end(), (u1 - u0) / 64.0, observe);
    // u0 itself is a sample only when the grid has a point there.
    const double index = u0 / span * static_cast<double>(n);
    if (std::abs(index - std::round(index)) > 1e-9) part.erase(part.begin());
  });
  for (std::vector<ResponseSample>& part : parts) out.insert(out.end(), part.begin(), part.end());
  return out;
}

std::vector<ResponseSample> referenced_samples(const PeriodicOrbit& orbit, const Eigen::Vector3d& reference_L) {
  std::vector<ResponseSample> out = orbit.samples;
  for (ResponseSample& r : out) r.pointing_error = pointing_error_of(r.n_L, reference_L);
  return out;
}

PointingStatistics pointing_statistics(const std::vector<ResponseSample>& samples) {
  PointingStatistics out;
  if (samples.empty()) return out;
  double lo = samples.front().pointing_error, hi = lo, sum = 0.0, cone = 0.0;
  for (const ResponseSample& x : samples) {
    lo = std::min(lo, x.pointing_error);
    hi = std::max(hi, x.pointing_error);
    sum += x.pointing_error;
    cone += x.beta;
  }
  out.mean = sum / static_cast<double>(samples.size());
  out.max = hi;
  out.peak_to_peak = hi - lo;
  out.cone_mean = cone / static_cast<double>(samples.size());
  return out;
}

}  // namespace sailcone::periodic
