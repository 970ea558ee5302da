#include "sailcone/control/robust_gain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sailcone/control/potential_control.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/numeric/nlopt_optimizer.hpp"
#include "sailcone/numeric/sphere_roots.hpp"
#include "sailcone/numeric/stability.hpp"

namespace sailcone::control {

namespace {

model::Coefficients coefficients_of(const std::array<double, 6>& p) {
  return {p[0], p[1], p[2], p[3], p[4]};
}

struct WorstCase {
  std::array<double, 6> p;
  PointEvaluation eval;
};

/// Worst case over the box at gain k: corners, then NLopt global + local from the best.
WorstCase worst_case(const ParameterBox& box, model::SunDirection sun, const Eigen::Vector3d& n_o,
                     double k, const RobustGainOptions& opt, double scale, long& evals,
                     std::string& gcode, std::string& lcode) {
  // Work in unit-cube coordinates so that the parameters are commensurate.
  auto to_params = [&](const std::vector<double>& u) {
    std::array<double, 6> p{};
    for (std::size_t i = 0; i < 6; ++i) p[i] = box.lower[i] + u[i] * (box.upper[i] - box.lower[i]);
    return p;
  };
  auto f = [&](const std::vector<double>& u) {
    ++evals;
    return evaluate_point(to_params(u), sun, n_o, k, opt.pointing_tolerance, scale).violation;
  };
  WorstCase best{box.nominal, evaluate_point(box.nominal, sun, n_o, k, opt.pointing_tolerance, scale)};
  std::vector<double> best_u(6, 0.5);
  for (unsigned mask = 0; mask < 64; ++mask) {
    std::vector<double> u(6);
    for (unsigned i = 0; i < 6; ++i) u[i] = (mask >> i) & 1u ? 1.0 : 0.0;
    const double v = f(u);
    if (v > best.eval.violation) {
      best_u = u;
      best.p = to_params(u);
      best.eval = evaluate_point(best.p, sun, n_o, k, opt.pointing_tolerance, scale);
    }
  }
  const std::vector<double> lo(6, 0.0), hi(6, 1.0);
  numeric::NloptOptimizer global(NLOPT_GN_DIRECT_L, 6);
  global.set_bounds(lo, hi);
  global.set_max_evaluations(opt.global_evaluations);
  const auto g = global.maximize(f, std::vector<double>(6, 0.5));
  gcode = g.code_text;
  std::vector<double> start = g.value > best.eval.violation ? g.x : best_u;
  numeric::NloptOptimizer local(NLOPT_LN_BOBYQA, 6);
  local.set_bounds(lo, hi);
  local.set_max_evaluations(opt.local_evaluations);
  local.set_relative_x_tolerance(1e-6);
  const auto l = local.maximize(f, start);
  lcode = l.code_text;
  for (const auto& cand : {g.x, l.x}) {
    const auto p = to_params(cand);
    const auto e = evaluate_point(p, sun, n_o, k, opt.pointing_tolerance, scale);
    if (e.violation > best.eval.violation) best = {p, e};
  }
  return best;
}

void record_worst(RobustGainResult& r, double k, const WorstCase& w) {
  r.k_robust = k;
  r.worst = w.p;
  r.worst_pointing_error = w.eval.pointing_error;
  r.worst_hessian_min = w.eval.hessian_min;
  r.worst_violation = w.eval.violation;
}

}  // namespace

PointEvaluation evaluate_point(const std::array<double, 6>& p, model::SunDirection sun,
                               const Eigen::Vector3d& n_o, double k_n, double tol, double scale) {
  const model::Coefficients k = coefficients_of(p);
  model::Potential u = model::effective_potential_terms(k, model::sun_vector_L(sun), p[5]);
  const model::PotentialTerm c = control_term(n_o, k_n);
  u.add(c.kind, c.axis_L, c.gain);
  const auto root = numeric::newton_root(u, {}, n_o, k.torque_scale());
  if (!root) return {1e3, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const double err = std::acos(std::clamp(root->n_L.dot(n_o), -1.0, 1.0));
  const double hmin = numeric::hessian_stability(u, root->n_L, k.torque_scale()).min_eigenvalue;
  return {std::max(err / tol - 1.0, -hmin / (1e-3 * scale)), err, hmin};
}

RobustGainResult robust_min_gain(const ParameterBox& box, model::SunDirection sun, const Eigen::Vector3d& n_o,
                                 double k_nominal, const RobustGainOptions& opt) {
  RobustGainResult r{};
  r.k_nominal = k_nominal;
  r.global_algorithm = "NLOPT_GN_DIRECT_L";
  r.local_algorithm = "NLOPT_LN_BOBYQA";
  const double scale = coefficients_of(box.nominal).torque_scale();
  long evals = 0;
  std::string gcode, lcode;
  auto feasible = [&](double k, WorstCase& w) {
    w = worst_case(box, sun, n_o, k, opt, scale, evals, gcode, lcode);
    return w.eval.violation <= 0.0;
  };
  WorstCase w{};
  double lo = k_nominal;
  double hi = std::max(2.0 * k_nominal, 1e-3 * scale);
  int guard = 0;
  while (!feasible(hi, w)) {
    lo = hi;
    hi *= 2.0;
    if (++guard > 60) {
      r.found = false;
      record_worst(r, hi, w);
      r.evaluations = evals;
      return r;
    }
  }
  WorstCase at_hi = w;
  for (int it = 0; it < 60 && hi - lo > opt.relative_tolerance * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (feasible(mid, w)) {
      hi = mid;
      at_hi = w;
    } else {
      lo = mid;
    }
  }
  // Confirm by sampling; a violation found there raises the gain and repeats.
  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int round = 0; round < 8; ++round) {
    double max_v = -std::numeric_limits<double>::infinity();
    double max_e = 0.0;
    for (std::size_t s = 0; s < opt.confirm_samples; ++s) {
      std::array<double, 6> p{};
      for (std::size_t i = 0; i < 6; ++i) p[i] = box.lower[i] + u01(rng) * (box.upper[i] - box.lower[i]);
      const auto e = evaluate_point(p, sun, n_o, hi, opt.pointing_tolerance, scale);
      ++evals;
      max_v = std::max(max_v, e.violation);
      max_e = std::max(max_e, e.pointing_error);
      if (e.violation > at_hi.eval.violation) at_hi = {p, e};
    }
    r.samples_checked = opt.confirm_samples;
    r.sampled_max_violation = max_v;
    r.sampled_max_pointing_error = max_e;
    if (max_v <= 0.0) break;
    hi *= 1.0 + 10.0 * opt.relative_tolerance;
    (void)feasible(hi, at_hi);
  }
  r.found = true;
  record_worst(r, hi, at_hi);
  r.last_global_code = gcode;
  r.last_local_code = lcode;
  r.evaluations = evals;
  return r;
}

}  // namespace sailcone::control
