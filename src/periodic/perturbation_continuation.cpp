#include "sailcone/periodic/perturbation_continuation.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/model/orbit_effect.hpp"
#include "sailcone/model/orbit_motion.hpp"
#include "sailcone/model/solar_force.hpp"

namespace sailcone::periodic {

namespace {

constexpr double smallest_step = 1.0 / 1024.0;

/// Secant predictor: the nodes extrapolated linearly from the last two points, by `ratio`
/// of the last step (n renormalized, omega_BL made transverse again).
std::vector<ReducedState> extrapolate(const std::vector<ReducedState>& prev, const std::vector<ReducedState>& cur,
                                      double ratio) {
  if (prev.size() != cur.size()) return cur;
  std::vector<ReducedState> out(cur.size());
  for (std::size_t i = 0; i < cur.size(); ++i) {
    ReducedState z;
    z.n_L = (cur[i].n_L + ratio * (cur[i].n_L - prev[i].n_L)).normalized();
    const Eigen::Vector3d w = cur[i].omega_BL_L + ratio * (cur[i].omega_BL_L - prev[i].omega_BL_L);
    z.omega_BL_L = w - z.n_L.dot(w) * z.n_L;
    z.omega_n = cur[i].omega_n + ratio * (cur[i].omega_n - prev[i].omega_n);
    out[i] = z;
  }
  return out;
}

/// Natural continuation in lambda with an adaptive step; the intermediate points to a
/// looser tolerance, the last to the requested one.
ContinuedResponse continue_in_perturbation(const sim::Plant& plant, const ReducedState& start,
                                           const PeriodicOptions& opt) {
  ContinuedResponse c;
  std::vector<ReducedState> nodes{start};
  std::vector<ReducedState> previous;  // the point before `nodes`, for the secant
  double lambda = 0.0, step = 0.25, last_step = 0.0;
  PeriodicOptions loose = opt;
  loose.tolerance = std::max(opt.tolerance, 1e-8);
  // Newton from the previous point converges in 2-4 iterations when the step is small
  // enough; more means the step is too long, and a shorter one is cheaper than persisting.
  loose.max_iterations = std::min(opt.max_iterations, 8);
  while (lambda < 1.0) {
    const double next = std::min(1.0, lambda + step);
    // The last point on the plant itself (its samples and multipliers are the response's).
    const ForcedSystem sys(next < 1.0 ? scaled_perturbation(plant, next) : plant);
    const std::vector<ReducedState> guess =
        last_step > 0.0 ? extrapolate(previous, nodes, (next - lambda) / last_step) : nodes;
    // The points on the way carry only their nodes to the next: no monodromy, no samples.
    PeriodicOrbit o = next < 1.0 ? converge_nodes(sys, guess, loose) : refine_periodic_orbit(sys, guess, opt);
    // A Newton that lands far from where it started has jumped to another response.
    const bool jumped = o.converged() && (o.nodes.front().n_L - nodes.front().n_L).norm() > 0.3;
    if (o.converged() && !jumped) {
      last_step = next - lambda;
      lambda = next;
      previous = nodes.size() == o.nodes.size() ? nodes : std::vector<ReducedState>{};
      if (previous.empty()) last_step = 0.0;
      nodes = o.nodes;
      step = std::min(0.5, step * 1.5);
      if (lambda >= 1.0) c.orbit = std::move(o);
      continue;
    }
    step *= 0.5;
    if (step < smallest_step) {
      c.reached = lambda;
      c.reason = jumped ? "Newton jumped to another response (the branch folds or turns back)"
                        : fmt::format("Newton failed for every step below {:.4g} ({}): a fold, or the branch ends",
                                      smallest_step, termination_text(o.termination));
      return c;
    }
  }
  c.reached = 1.0;
  return c;
}

}  // namespace

sim::Plant scaled_perturbation(const sim::Plant& plant, double lambda) {
  if (!(lambda >= 0.0 && lambda <= 1.0)) {
    throw input_error(fmt::format("lambda: must be in [0, 1], got {}", lambda));
  }
  sim::Plant p = plant;
  p.imperfections.spin_setpoint_error *= lambda;
  p.imperfections.misalign_rotation *= lambda;
  p.imperfections.misalign_tilt *= lambda;
  p.orbit.eccentricity *= lambda;       // the paper's circle is the unperturbed orbit
  p.orbit.density_variation *= lambda;  // and its density constant
  // The sun against the normal (offset pi) is the unperturbed case of its own.
  const double base = plant.imperfections.sun_offset > 0.5 * constants::pi ? constants::pi : 0.0;
  p.imperfections.sun_offset = base + lambda * (plant.imperfections.sun_offset - base);
  return p;
}

ContinuedResponse continue_from_unperturbed(const sim::Plant& plant, const ReducedState& start,
                                            const PeriodicOptions& options) {
  options.validate();
  return continue_in_perturbation(plant, start, options);
}

double response_raise_rate(const model::Design& d, const sim::Plant& plant,
                           const std::vector<ResponseSample>& samples) {
  if (samples.empty()) return std::nan("");
  const model::OrbitEffectInputs in = model::orbit_effect_inputs(d);
  const model::OrbitMotion& o = plant.orbit;
  const double w_o = plant.coefficients.orbit_rate;
  const double e = o.eccentricity;
  const double a = d.orbit.body_radius + d.orbit.altitude;
  const double p_semi = a * (1.0 - e * e);
  const double h = std::sqrt(d.orbit.gravitational_parameter * p_semi);
  const Eigen::Vector3d s_A = model::sun_A(o, plant.imperfections.sun_offset);
  // Each uniform sample stands for the cell of time around it. The solar force is off in the
  // shadow: a cell that the shadow's entry or exit cuts counts its sunlit part only, the
  // boundary located by bisection, so the sunlit time is exact (a plain sample count put
  // 0.18889 of an orbit in the shadow where the cylinder gives 0.18948).
  const double dt = samples.size() > 1 ? samples[1].t - samples[0].t : 0.0;
  auto dark = [&](double t) {
    const model::OrbitPoint p = model::orbit_point(o, w_o * t, w_o);
    return model::in_shadow(o, p, model::sun_L(s_A, p.latitude_argument));
  };
  auto sunlit_fraction = [&](double t) {
    const double a0 = t - 0.5 * dt, a1 = t + 0.5 * dt;
    const bool d0 = dark(a0), dm = dark(t), d1 = dark(a1);
    if (d0 == dm && dm == d1) return dm ? 0.0 : 1.0;
    // One boundary in the half cell where the indicator changes (the shadow arc is far longer
    // than a cell).
    double lo = d0 != dm ? a0 : t, hi = d0 != dm ? t : a1;
    const bool d_lo = dark(lo);
    for (int k = 0; k < 60; ++k) {
      const double m = 0.5 * (lo + hi);
      (dark(m) == d_lo ? lo : hi) = m;
    }
    const double cut = 0.5 * (lo + hi);
    // Sunlit: the part of the cell on the lit side of the cut.
    return d_lo ? (a1 - cut) / dt : (cut - a0) / dt;
  };
  double sum = 0.0;
  for (const ResponseSample& x : samples) {
    const model::OrbitPoint pt = model::orbit_point(o, w_o * x.t, w_o);
    const Eigen::Vector3d s_L = model::sun_L(s_A, pt.latitude_argument);
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    const double lit = !o.shadow ? 1.0 : (dt > 0.0 ? sunlit_fraction(x.t) : (model::in_shadow(o, pt, s_L) ? 0.0 : 1.0));
    if (lit > 0.0) {
      f += lit * model::solar_force_L(x.n_L, s_L, in.solar_pressure, in.sail_area, in.specular_fraction);
    }
    // Drag: -1/2 rho C_D v^2 A |v.n| v_hat, with rho v^2 scaled along the orbit as tau_am is.
    const double q = 0.5 * in.density * in.drag_coefficient * in.speed * in.speed * in.sail_area * pt.aero_scale;
    f -= q * std::abs(pt.v_hat_L.dot(x.n_L)) * pt.v_hat_L;
    const double p_over_r = 1.0 + e * std::cos(pt.true_anomaly);
    sum += 2.0 * a * a / h * (e * std::sin(pt.true_anomaly) * f.x() + p_over_r * f.y()) / in.mass;
  }
  return sum / static_cast<double>(samples.size()) * model::seconds_per_day / 1e3;
}

}  // namespace sailcone::periodic
