#include "sailcone/control/robust_gain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "sailcone/control/potential_control.hpp"
#include "sailcone/exceptions.hpp"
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
  std::vector<double> x;
  PointEvaluation eval;
};

/// Outside the physical region: far below any violation a real body can have (>= -1), so the
/// maximizer never settles there and the sampling skips it.
constexpr double outside_region = -1e6;

/// The box's point at unit-cube coordinates u.
std::vector<double> box_point(const UncertaintyBox& box, const std::vector<double>& u) {
  std::vector<double> x(box.dimensions());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = box.lower[i] + u[i] * (box.upper[i] - box.lower[i]);
  return x;
}

/// Worst case over the box at gain k: corners (up to 8 dimensions), then NLopt global + local
/// from the best.
WorstCase worst_case(const UncertaintyBox& box, model::SunDirection sun, const Eigen::Vector3d& n_o, double k,
                     const RobustGainOptions& opt, double scale, long& evals, std::string& gcode, std::string& lcode) {
  const std::size_t d = box.dimensions();
  auto eval_x = [&](const std::vector<double>& x) -> std::pair<std::optional<std::array<double, 6>>, PointEvaluation> {
    const auto p = box.to_parameters(x);
    if (!p) return {std::nullopt, {outside_region, std::numeric_limits<double>::quiet_NaN(), 0.0}};
    return {p, evaluate_point(*p, sun, n_o, k, opt.pointing_tolerance, scale)};
  };
  // Work in unit-cube coordinates so that the parameters are commensurate.
  auto f = [&](const std::vector<double>& u) {
    ++evals;
    return eval_x(box_point(box, u)).second.violation;
  };
  const auto nominal = eval_x(box.nominal);
  WorstCase best{nominal.first.value_or(box.nominal_parameters()), box.nominal, nominal.second};
  std::vector<double> best_u(d, 0.5);
  if (d <= 8) {
    for (unsigned mask = 0; mask < (1u << d); ++mask) {
      std::vector<double> u(d);
      for (unsigned i = 0; i < d; ++i) u[i] = (mask >> i) & 1u ? 1.0 : 0.0;
      const double v = f(u);
      if (v > best.eval.violation) {
        best_u = u;
        best.x = box_point(box, u);
        const auto e = eval_x(best.x);
        best.p = *e.first;
        best.eval = e.second;
      }
    }
  }
  // A box with no dimension (`"sailcraft": {}`) is the nominal point itself; NLopt takes none.
  if (d == 0) {
    gcode = lcode = "not run: the box has no dimension";
    return best;
  }
  const std::vector<double> lo(d, 0.0), hi(d, 1.0);
  numeric::NloptOptimizer global(NLOPT_GN_DIRECT_L, static_cast<unsigned>(d));
  global.set_bounds(lo, hi);
  global.set_max_evaluations(opt.global_evaluations);
  const auto g = global.maximize(f, std::vector<double>(d, 0.5));
  gcode = g.code_text;
  std::vector<double> start = g.value > best.eval.violation ? g.x : best_u;
  // DIRECT can return a point a rounding outside the unit cube (1.0000000000000002), which a
  // local method refuses as a start (INVALID_ARGS): the cause of issue 32 item 10.
  for (double& u : start) u = std::clamp(u, 0.0, 1.0);
  // BOBYQA needs two dimensions at least (NLopt answers INVALID_ARGS for one); a single
  // uncertain parameter is polished by COBYLA instead (Nelder-Mead fails from a bound in 1-D).
  numeric::NloptOptimizer local(d >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA, static_cast<unsigned>(d));
  local.set_bounds(lo, hi);
  local.set_max_evaluations(opt.local_evaluations);
  local.set_relative_x_tolerance(1e-6);
  const auto l = local.maximize(f, start);
  lcode = l.code_text;
  for (const auto& cand : {g.x, l.x}) {
    const std::vector<double> x = box_point(box, cand);
    const auto e = eval_x(x);
    if (e.first && e.second.violation > best.eval.violation) best = {*e.first, x, e.second};
  }
  return best;
}

void record_worst(RobustGainResult& r, double k, const WorstCase& w) {
  r.k_robust = k;
  r.worst = w.p;
  r.worst_point = w.x;
  r.worst_pointing_error = w.eval.pointing_error;
  r.worst_hessian_min = w.eval.hessian_min;
  r.worst_violation = w.eval.violation;
}

}  // namespace

PointEvaluation evaluate_point(const std::array<double, 6>& p, model::SunDirection sun, const Eigen::Vector3d& n_o,
                               double k_n, double tol, double scale) {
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

std::array<double, 6> UncertaintyBox::nominal_parameters() const {
  const auto p = to_parameters(nominal);
  if (!p) throw input_error("uncertainty: the nominal point is outside the physical region");
  return *p;
}

UncertaintyBox coefficient_box(const ParameterBox& b) {
  UncertaintyBox box;
  for (std::size_t i = 0; i < 6; ++i) {
    box.names.emplace_back(uncertain_parameter_names[i]);
    box.units.emplace_back(uncertain_parameter_units[i]);
  }
  box.nominal.assign(b.nominal.begin(), b.nominal.end());
  box.lower.assign(b.lower.begin(), b.lower.end());
  box.upper.assign(b.upper.begin(), b.upper.end());
  box.to_parameters = [](const std::vector<double>& x) -> std::optional<std::array<double, 6>> {
    if (x[2] > 2.0 * x[3]) return std::nullopt;  // no rigid body
    return std::array<double, 6>{x[0], x[1], x[2], x[3], x[4], x[5]};
  };
  if (b.upper[2] > 2.0 * b.lower[3]) {
    box.region_note = fmt::format(
        "the box reaches inertia_normal {} > 2 * inertia_transverse {} kg m^2, where no rigid body exists; the search and "
        "the sampling run over its intersection with I_n <= 2 I_T",
        b.upper[2], b.lower[3]);
  }
  return box;
}

RobustGainResult robust_min_gain(const ParameterBox& box, model::SunDirection sun, const Eigen::Vector3d& n_o,
                                 double k_nominal, const RobustGainOptions& opt) {
  return robust_min_gain(coefficient_box(box), sun, n_o, k_nominal, opt);
}

RobustGainResult robust_min_gain(const UncertaintyBox& box, model::SunDirection sun, const Eigen::Vector3d& n_o,
                                 double k_nominal, const RobustGainOptions& opt) {
  RobustGainResult r{};
  r.k_nominal = k_nominal;
  r.global_algorithm = "NLOPT_GN_DIRECT_L";
  r.local_algorithm = box.dimensions() >= 2 ? "NLOPT_LN_BOBYQA" : "NLOPT_LN_COBYLA";
  const std::array<double, 6> nominal = box.nominal_parameters();
  const double scale = model::Coefficients{nominal[0], nominal[1], nominal[2], nominal[3], nominal[4]}.torque_scale();
  const std::size_t d = box.dimensions();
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
    std::size_t outside = 0;
    for (std::size_t s = 0; s < opt.confirm_samples; ++s) {
      std::vector<double> x(d);
      for (std::size_t i = 0; i < d; ++i) x[i] = box.lower[i] + u01(rng) * (box.upper[i] - box.lower[i]);
      ++evals;
      const auto p = box.to_parameters(x);
      if (!p) {
        ++outside;
        continue;
      }
      const auto e = evaluate_point(*p, sun, n_o, hi, opt.pointing_tolerance, scale);
      max_v = std::max(max_v, e.violation);
      max_e = std::max(max_e, e.pointing_error);
      if (e.violation > at_hi.eval.violation) at_hi = {*p, x, e};
    }
    r.samples_checked = opt.confirm_samples;
    r.samples_outside_region = outside;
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
