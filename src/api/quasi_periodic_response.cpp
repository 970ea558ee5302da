#include "sailcone/api/quasi_periodic_response.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/periodic/forced_system.hpp"
#include "sailcone/sim/metrics.hpp"
#include "sailcone/sim/sample_statistics.hpp"
#include "sailcone/sim/simulator.hpp"

namespace sailcone {

namespace {

void check_range(const char* name, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi) || !std::isfinite(v)) {
    throw input_error(fmt::format("'{}' must be in [{}, {}], got {}", name, lo, hi, v));
  }
}

/// The full state as (q, omega / omega_o): every component O(1), for the Lyapunov distance.
Eigen::VectorXd scaled(const sim::State& x, double w_o) {
  Eigen::VectorXd v(7);
  for (int i = 0; i < 7; ++i) v(i) = i < 4 ? x[static_cast<std::size_t>(i)] : x[static_cast<std::size_t>(i)] / w_o;
  return v;
}

sim::State unscaled(const Eigen::VectorXd& v, double w_o) {
  sim::State x{};
  for (int i = 0; i < 7; ++i) x[static_cast<std::size_t>(i)] = i < 4 ? v(i) : v(i) * w_o;
  return x;
}

}  // namespace

void QuasiPeriodicOptions::validate() const {
  check_range("transient_orbits", transient_orbits, 0.0, 1e5);
  check_range("window_orbits", window_orbits, 1.0, 1e5);
  check_range("max_windows", max_windows, 2, 1000);
  check_range("tolerance", tolerance, 1e-9, 1.0);
  check_range("lyapunov_orbits", lyapunov_orbits, 2, 100000);
  check_range("lyapunov_separation", lyapunov_separation, 1e-12, 1e-3);
  check_range("lyapunov_stable_limit", lyapunov_stable_limit, 0.0, 10.0);
  if (torus) torus_options.validate();
  if (window_orbits != std::floor(window_orbits) || transient_orbits != std::floor(transient_orbits)) {
    // Whole orbits: each run restarts the clock at t = 0, which is the same forcing only after
    // whole orbits (the sun and the orbit are T-periodic in L).
    throw input_error(fmt::format("'transient_orbits' and 'window_orbits' must be whole orbits, got {} and {}",
                                  transient_orbits, window_orbits));
  }
}

const char* to_string(QuasiPeriodicVerdict v) {
  switch (v) {
    case QuasiPeriodicVerdict::stable:
      return "stable";
    case QuasiPeriodicVerdict::chaotic:
      return "chaotic";
    case QuasiPeriodicVerdict::not_converged:
      return "not_converged";
  }
  return "?";
}

std::string quasi_periodic_reason(const sim::Plant& plant) {
  try {
    (void)periodic::ForcedSystem(plant);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

QuasiPeriodicResponse quasi_periodic_response(const config::SimulationSpec& spec, const QuasiPeriodicOptions& options) {
  options.validate();
  const sim::Plant& plant = spec.plant;
  const double w_o = plant.coefficients.orbit_rate;
  QuasiPeriodicResponse r{};
  r.method =
      options.torus
          ? "invariant torus: the invariant circle of the once-per-orbit map of the full rigid body, a graph over the "
            "spin angle, by trigonometric collocation (its normal Lyapunov exponents for stability); cross-checked by a "
            "long simulation: pointing-error statistics in successive windows after a transient, and the largest "
            "Lyapunov exponent (Benettin)"
          : "long simulation of the full rigid body (not an invariant torus): pointing-error statistics in "
            "successive windows after a transient, and the largest Lyapunov exponent (Benettin) for stability";
  r.why = quasi_periodic_reason(plant);
  r.transient_orbits = options.transient_orbits;
  r.tolerance = options.tolerance;
  r.lyapunov_orbits = options.lyapunov_orbits;

  // Refuse before the work: the pilot's rate times every orbit of every run.
  sim::IntegrationOptions io = spec.integration;
  const double orbits =
      options.transient_orbits + options.window_orbits * options.max_windows + 2.0 * options.lyapunov_orbits;
  io.duration_orbits = orbits;
  const sim::CostEstimate cost = sim::estimate_cost(plant, spec.initial, io);
  if (cost.rhs_evaluations > spec.integration.max_rhs_evaluations) {
    throw input_error(fmt::format(
        "simulation.max_rhs_evaluations: the long simulation of this quasi-periodic response needs about {:.2g} "
        "right-hand-side evaluations ({:.0f} orbits at most), over the limit {:.3g}; raise "
        "simulation.max_rhs_evaluations",
        cost.rhs_evaluations, orbits, spec.integration.max_rhs_evaluations));
  }

  long rhs = 0;
  sim::State x = spec.initial;
  if (options.transient_orbits > 0.0) {
    io.duration_orbits = options.transient_orbits;
    io.samples_per_orbit = 1.0;
    const sim::Trajectory t = sim::simulate(plant, x, io);
    rhs += t.rhs_calls;
    x = t.samples.back().state;
  }
  r.reference_L = spec.metrics.reference_L;
  r.reference_source = spec.reference_given ? "simulation.metrics.reference (or the control target)" : "";

  io = spec.integration;
  io.duration_orbits = options.window_orbits;
  double at = options.transient_orbits;
  std::vector<double> previous_error;
  for (int w = 0; w < options.max_windows; ++w) {
    const sim::Trajectory t = sim::simulate(plant, x, io);
    rhs += t.rhs_calls;
    if (!spec.reference_given && w == 0) {
      r.reference_L = t.samples.front().snapshot.n_L;
      r.reference_source = "its own attitude at the end of the transient (no reference given)";
    }
    std::vector<double> err = sim::pointing_errors(t, r.reference_L);
    err.erase(err.begin());                          // the window's first sample is the previous window's last
    const auto stats = sim::sample_statistics(err);  // the Monte Carlo summary's statistics
    PointingWindow pw{};
    pw.from_orbit = at;
    pw.to_orbit = at + options.window_orbits;
    pw.mean = stats->mean;
    pw.max = stats->max;
    pw.peak_to_peak = stats->max - stats->min;
    r.windows.push_back(pw);
    at = pw.to_orbit;
    x = t.samples.back().state;
    r.last_window.assign(t.samples.begin() + 1, t.samples.end());
    previous_error.swap(err);
    r.last_window_error = previous_error;
    if (r.windows.size() >= 2) {
      const PointingWindow& a = r.windows[r.windows.size() - 2];
      r.converged = std::abs(a.mean - pw.mean) <= options.tolerance && std::abs(a.max - pw.max) <= options.tolerance &&
                    std::abs(a.peak_to_peak - pw.peak_to_peak) <= options.tolerance;
      if (r.converged) break;
    }
  }
  const PointingWindow& a = r.windows[r.windows.size() - 2];
  const PointingWindow& b = r.windows.back();
  r.pointing_error_mean = 0.5 * (a.mean + b.mean);
  r.pointing_error_max = std::max(a.max, b.max);
  const double lo = std::min(a.max - a.peak_to_peak, b.max - b.peak_to_peak);
  r.pointing_error_peak_to_peak = r.pointing_error_max - lo;

  // The largest Lyapunov exponent from where the statistics end, one orbit per interval.
  sim::IntegrationOptions one = spec.integration;
  one.duration_orbits = 1.0;
  one.samples_per_orbit = 1.0;
  const auto flow = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    const sim::Trajectory t = sim::simulate(plant, unscaled(v, w_o), one);
    rhs += t.rhs_calls;
    return scaled(t.samples.back().state, w_o);
  };
  const auto unit_quaternion = [](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    Eigen::VectorXd u = v;
    u.head<4>().normalize();
    return u;
  };
  numeric::LyapunovOptions lo_opt;
  lo_opt.intervals = options.lyapunov_orbits;
  lo_opt.separation = options.lyapunov_separation;
  const numeric::LyapunovEstimate le =
      numeric::largest_lyapunov_exponent(flow, scaled(x, w_o), lo_opt, unit_quaternion);
  // The windows end on whole orbits, so x is a point of the once-per-orbit map near the torus.
  if (options.torus) {
    r.torus = periodic::invariant_torus(plant, x, r.reference_L, options.torus_options);
    rhs += r.torus->rhs_evaluations;
  }
  r.lyapunov_exponent = le.exponent;
  r.lyapunov_exponent_first_half = le.exponent_first_half;
  r.lyapunov_exponent_per_second = le.exponent * w_o / (2.0 * constants::pi);
  r.rhs_evaluations = rhs;
  if (!r.converged) {
    r.verdict = QuasiPeriodicVerdict::not_converged;
  } else {
    r.verdict =
        le.exponent <= options.lyapunov_stable_limit ? QuasiPeriodicVerdict::stable : QuasiPeriodicVerdict::chaotic;
  }
  return r;
}

}  // namespace sailcone
