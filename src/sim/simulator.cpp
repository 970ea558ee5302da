#include "sailcone/sim/simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/numeric/odeint.hpp>

#include "sailcone/constants.hpp"

namespace sailcone::sim {

namespace odeint = boost::numeric::odeint;

namespace {

/// The integrator works on w / omega_o so that one absolute tolerance fits every component.
struct Scaled {
  AttitudeDynamics* dyn;
  double w_o;
  void operator()(const State& y, State& dydt, double t) const {
    State x = y;
    for (int i = 4; i < 7; ++i) x[static_cast<std::size_t>(i)] *= w_o;
    (*dyn)(x, dydt, t);
    for (int i = 4; i < 7; ++i) dydt[static_cast<std::size_t>(i)] /= w_o;
  }
};

}  // namespace

Trajectory simulate(const Plant& plant, const State& initial, const IntegrationOptions& opt) {
  if (!(opt.duration_orbits > 0.0) || !(opt.samples_per_orbit > 0.0)) {
    throw std::invalid_argument("simulate: duration and sample density must be > 0");
  }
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
  auto observe = [&](const State& ys, double t) {
    for (const double v : ys) {
      if (!std::isfinite(v)) {
        // Stop at once: a trajectory of NaN is not an answer (a gain or an inertia far out of
        // scale makes the equations overflow or too stiff for the integrator).
        throw std::runtime_error(fmt::format(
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
    const Eigen::Vector3d& n = s.snapshot.n_L;
    s.beta = std::atan2(std::hypot(n.x(), n.y()), n.z());  // accurate near the poles, unlike acos
    s.phi = std::atan2(-s.snapshot.n_L.x(), s.snapshot.n_L.y());
    traj.samples.push_back(s);
  };
  auto stepper = odeint::make_dense_output(opt.absolute_tolerance, opt.relative_tolerance,
                                           odeint::runge_kutta_dopri5<State>());
  const Scaled rhs{&dyn, w_o};
  try {
    odeint::integrate_times(stepper, rhs, y, times.begin(), times.end(), 1e-3 * period, observe);
  } catch (const odeint::step_adjustment_error& e) {
    const double t_last = traj.samples.empty() ? 0.0 : traj.samples.back().t_orbits;
    throw std::runtime_error(fmt::format("simulate: the integrator cannot meet its tolerance after t = {:.6g} orbits ({})",
                                         t_last, e.what()));
  }
  traj.rhs_calls = dyn.calls();
  return traj;
}

}  // namespace sailcone::sim
