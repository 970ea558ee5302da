#include "sailcone/sim/simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/hybrid_integration.hpp"
#include "sailcone/model/cone_clock.hpp"
#include "sailcone/model/time_breaks.hpp"

namespace sailcone::sim {

namespace odeint = boost::numeric::odeint;

namespace {

/// The integrator works on w / omega_o so that one absolute tolerance fits every component.
struct Scaled {
  AttitudeDynamics* dyn;
  double w_o;
  double max_calls = std::numeric_limits<double>::infinity();
  void operator()(const State& y, State& dydt, double t) const {
    if (const auto calls = static_cast<double>(dyn->calls()); calls > max_calls) {
      throw analysis_error(fmt::format(
          "simulate: stopped after {:.3g} right-hand-side evaluations at t = {:.6g} s, 4x the estimate's bound "
          "(simulation.max_rhs_evaluations); the motion became much faster than it started",
          calls, t));
    }
    State x = y;
    for (int i = 4; i < 7; ++i) x[static_cast<std::size_t>(i)] *= w_o;
    (*dyn)(x, dydt, t);
    for (int i = 4; i < 7; ++i) dydt[static_cast<std::size_t>(i)] /= w_o;
  }
};

State scaled_state(State y, double w_o) {
  for (int i = 4; i < 7; ++i) y[static_cast<std::size_t>(i)] /= w_o;
  return y;
}

/// The integration of a run: RKF78, with dopri5 over each step that crosses a kink of the
/// torques (internal/hybrid_integration), and every interval cut at the shadow's ends and a
/// density profile's samples with the side of the shadow held (model/time_breaks). At the
/// tolerances of Figs. 5-11 it takes half of dopri5's evaluations (Fig. 5: 17 k against
/// 34 k). Where the breaks in time are not worked out (an ellipse through an
/// altitude-tabulated atmosphere) dopri5 steps alone, its error estimate seeing every stage.
class Integrator {
 public:
  Integrator(AttitudeDynamics& dyn, const IntegrationOptions& opt)
      : dyn_(&dyn),
        w_o_(dyn.plant().coefficients.orbit_rate),
        breaks_(dyn.plant().orbit, model::sun_A(dyn.plant().orbit, dyn.plant().imperfections.sun_offset), w_o_),
        atol_(opt.absolute_tolerance),
        rtol_(opt.relative_tolerance),
        smooth_(Smooth::error_checker_type(atol_, rtol_)) {}

  /// From t0 to t1 [s], the state scaled (w / omega_o); `dt` [s] carried from call to call.
  /// Returns the time reached: t1, or earlier where `stop(t)` said so after a step.
  template <class Rhs, class Stop = internal::NeverStop>
  double advance(const Rhs& rhs, State& y, double t0, double t1, double& dt, const Stop& stop = Stop{}) {
    const auto robust = [this] { return Robust(Robust::error_checker_type(atol_, rtol_)); };
    if (!breaks_.smooth_between()) {
      auto r = robust();
      odeint::integrate_adaptive(r, rhs, y, t0, t1, dt);
      return t1;
    }
    const auto sides = [this](const State& x, double t) { return dyn_->kink_sides(x, t); };
    const std::vector<model::TimePiece> pieces = breaks_.pieces(w_o_ * t0, w_o_ * t1);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      // The ends exactly: a piece's angle divided back by omega_o need not give t0 or t1.
      const double a = i == 0 ? t0 : pieces[i].u0 / w_o_;
      const double b = i + 1 == pieces.size() ? t1 : pieces[i].u1 / w_o_;
      dyn_->hold_light(pieces[i].light);
      const double reached = internal::integrate_hybrid(smooth_, robust, sides, rhs, y, a, b, dt, stop);
      if (reached < b) {
        dyn_->hold_light(model::Light::geometry);
        return reached;
      }
    }
    dyn_->hold_light(model::Light::geometry);
    return t1;
  }

 private:
  using Smooth = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>>;
  using Robust = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<State>>;
  AttitudeDynamics* dyn_;
  double w_o_;  ///< [rad/s]
  model::TimeBreaks breaks_;
  double atol_, rtol_;
  Smooth smooth_;
};

}  // namespace

CostEstimate estimate_cost(const Plant& plant, const State& initial, const IntegrationOptions& opt) {
  constexpr double pilot_orbits = 0.01;
  constexpr long pilot_calls = 20000;
  AttitudeDynamics dyn(plant);
  const double w_o = plant.coefficients.orbit_rate;
  const double period = 2.0 * constants::pi / w_o;
  const double t_total = opt.duration_orbits * period;
  const double t_pilot = std::min(t_total, pilot_orbits * period);
  State y = scaled_state(initial, w_o);
  const Scaled rhs{&dyn, w_o};
  // The run's own integrator, so that the estimate is of the run.
  Integrator integrator(dyn, opt);
  const auto start = std::chrono::steady_clock::now();
  double t = 0.0;
  double dt = 1e-3 * period;
  try {
    t = integrator.advance(rhs, y, 0.0, t_pilot, dt, [&](double) { return dyn.calls() >= pilot_calls; });
  } catch (const odeint::step_adjustment_error&) {
    // The run itself reports this, with the time; the estimate is what was reached.
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CostEstimate c{};
  const double calls = static_cast<double>(std::max(dyn.calls(), 1L));
  c.rhs_evaluations = t > 0.0 ? calls * std::max(1.0, t_total / t) : calls;
  c.seconds = wall / calls * c.rhs_evaluations;
  c.body_turn_rate = std::sqrt(initial[4] * initial[4] + initial[5] * initial[5] + initial[6] * initial[6]);
  return c;
}

CostEstimate check_cost(const Plant& plant, const State& initial, const IntegrationOptions& opt) {
  if (!(opt.max_rhs_evaluations > 0.0)) throw input_error("simulate: max_rhs_evaluations must be > 0");
  const CostEstimate cost = estimate_cost(plant, initial, opt);
  if (cost.rhs_evaluations > opt.max_rhs_evaluations) {
    throw input_error(fmt::format(
        "simulation.max_rhs_evaluations: this run needs about {:.2g} right-hand-side evaluations (about {:.2g} s here; "
        "the body turns at {:.4g} rad/s = {:.4g} omega_o, and the step follows the turning), over the limit {:.3g}; shorten "
        "duration_orbits, lower the spin, or raise simulation.max_rhs_evaluations",
        cost.rhs_evaluations, cost.seconds, cost.body_turn_rate, cost.body_turn_rate / plant.coefficients.orbit_rate,
        opt.max_rhs_evaluations));
  }
  return cost;
}

Trajectory simulate(const Plant& plant, const State& initial, const IntegrationOptions& opt) {
  if (!(opt.duration_orbits > 0.0) || !(opt.samples_per_orbit > 0.0)) {
    throw input_error("simulate: duration and sample density must be > 0");
  }
  (void)check_cost(plant, initial, opt);
  AttitudeDynamics dyn(plant);
  const double w_o = plant.coefficients.orbit_rate;
  const double period = 2.0 * constants::pi / w_o;
  const auto n = static_cast<std::size_t>(std::ceil(opt.duration_orbits * opt.samples_per_orbit));
  std::vector<double> times(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    times[i] = period * opt.duration_orbits * static_cast<double>(i) / static_cast<double>(n);
  }
  State y = initial;
  for (int i = 4; i < 7; ++i) y[static_cast<std::size_t>(i)] /= w_o;
  Trajectory traj;
  traj.samples.reserve(times.size());
  const double t_total = period * opt.duration_orbits;
  const double bound = 4.0 * opt.max_rhs_evaluations;
  double last_t = 0.0;
  double last_calls = 0.0;
  auto observe = [&](const State& ys, double t) {
    // A run whose cost grows (a misalignment that drives the spin away, so the step shrinks as
    // it goes) is stopped as soon as its present rate, over the last sample interval, projects
    // past the bound: not after the bound is spent.
    const auto calls = static_cast<double>(dyn.calls());
    if (t > last_t) {
      const double projected = calls + (calls - last_calls) / (t - last_t) * (t_total - t);
      if (projected > bound) {
        const double w = std::sqrt(ys[4] * ys[4] + ys[5] * ys[5] + ys[6] * ys[6]);
        throw analysis_error(fmt::format(
            "simulation.max_rhs_evaluations: stopped at t = {:.4g} orbits of {:.4g}: {:.3g} right-hand-side "
            "evaluations so far, and at the present rate the run needs about {:.2g}, over 4x the limit (the body now "
            "turns at {:.4g} omega_o, and the step follows it); shorten duration_orbits, or raise "
            "simulation.max_rhs_evaluations",
            t / period, opt.duration_orbits, calls, projected, w));
      }
      last_t = t;
      last_calls = calls;
    }
    for (const double v : ys) {
      if (!std::isfinite(v)) {
        // Stop at once: a trajectory of NaN is not an answer (a gain or an inertia far out of
        // scale makes the equations overflow or too stiff for the integrator).
        throw analysis_error(fmt::format(
            "simulate: the state became non-finite at t = {:.6g} orbits (the gains, inertia or rates are too far out of "
            "scale for the integrator)",
            t / period));
      }
    }
    State x = ys;
    for (int i = 4; i < 7; ++i) x[static_cast<std::size_t>(i)] *= w_o;
    Sample s;
    s.t = t;
    s.t_orbits = t / period;
    s.state = x;
    s.snapshot = dyn.snapshot(x, t);
    std::tie(s.beta, s.phi) = model::cone_and_clock(s.snapshot.n_L);
    traj.samples.push_back(s);
  };
  const Scaled rhs{&dyn, w_o, 4.0 * opt.max_rhs_evaluations};
  Integrator integrator(dyn, opt);
  try {
    double dt = 1e-3 * period;
    observe(y, times.front());
    for (std::size_t i = 1; i < times.size(); ++i) {
      (void)integrator.advance(rhs, y, times[i - 1], times[i], dt);
      observe(y, times[i]);
    }
  } catch (const odeint::step_adjustment_error& e) {
    const double t_last = traj.samples.empty() ? 0.0 : traj.samples.back().t_orbits;
    throw analysis_error(fmt::format("simulate: the integrator cannot meet its tolerance after t = {:.6g} orbits ({})",
                                     t_last, e.what()));
  }
  traj.rhs_calls = dyn.calls();
  return traj;
}

}  // namespace sailcone::sim
