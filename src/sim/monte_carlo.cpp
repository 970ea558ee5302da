#include "sailcone/sim/monte_carlo.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/parallel_for.hpp"

#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

namespace sailcone::sim {

namespace {

double draw(const std::optional<Distribution>& d, double nominal, std::mt19937_64& rng) {
  if (!d) return nominal;
  switch (d->kind) {
    case DistributionKind::fixed:
      return d->a;
    case DistributionKind::uniform:
      return std::uniform_real_distribution<double>(d->a, d->b)(rng);
    case DistributionKind::normal: {
      std::normal_distribution<double> normal(d->a, d->b);
      // Truncated to [lower, upper] by redrawing (the config keeps the mean inside and the
      // deviation at most the range's width, so a draw lands inside with probability >= 0.34).
      for (int tries = 0; tries < 10000; ++tries) {
        const double x = normal(rng);
        if (x >= d->lower && x <= d->upper) return x;
      }
      return std::clamp(d->a, d->lower, d->upper);
    }
  }
  return nominal;
}

}  // namespace

MonteCarloResult run_monte_carlo(const Plant& base, double base_beta, double base_phi, const Eigen::Vector3d& w_bl,
                                 double omega_n, const IntegrationOptions& integration, const MetricsOptions& metrics,
                                 const MonteCarloSpec& spec, unsigned threads,
                                 const std::function<void(std::size_t, std::size_t)>& progress,
                                 const std::function<bool()>& cancel) {
  MonteCarloResult out;
  out.runs.resize(spec.runs);
  // Every draw first, in run order: the result is the same for any thread count.
  std::mt19937_64 rng(spec.seed);
  for (MonteCarloRun& r : out.runs) {
    r.initial_beta = std::clamp(draw(spec.initial_beta, base_beta, rng), 0.0, 3.141592653589793);
    r.initial_phi = draw(spec.initial_phi, base_phi, rng);
    r.imperfections = base.imperfections;
    r.imperfections.spin_setpoint_error = draw(spec.spin_setpoint_error, base.imperfections.spin_setpoint_error, rng);
    r.imperfections.misalign_rotation = draw(spec.misalign_rotation, base.imperfections.misalign_rotation, rng);
    r.imperfections.misalign_tilt = draw(spec.misalign_tilt, base.imperfections.misalign_tilt, rng);
    r.imperfections.sun_offset = std::abs(draw(spec.sun_offset, base.imperfections.sun_offset, rng));
  }
  threads = internal::resolve_threads(threads, spec.runs);
  out.threads = threads;
  std::atomic<std::size_t> done{0};
  std::atomic<long> calls{0};
  std::mutex progress_mutex;
  const std::thread::id caller = std::this_thread::get_id();
  internal::parallel_for(spec.runs, threads, [&](std::size_t i) {
    MonteCarloRun& r = out.runs[i];
    Plant p = base;
    p.imperfections = r.imperfections;
    const Trajectory tr = [&] {
      // Which run failed is half the message: its draws are in the inputs of that index.
      try {
        return simulate(p, initial_state(p, r.initial_beta, r.initial_phi, w_bl, omega_n), integration);
      } catch (const std::invalid_argument& e) {
        throw input_error(fmt::format("monte_carlo run {}: {}", i, e.what()));
      } catch (const std::runtime_error& e) {
        throw analysis_error(fmt::format("monte_carlo run {}: {}", i, e.what()));
      }
    }();
    r.metrics = run_metrics(p, tr, metrics);
    const Eigen::Vector3d& n = tr.samples.back().snapshot.n_L;
    r.final_error = std::atan2(n.cross(metrics.reference_L).norm(), n.dot(metrics.reference_L));
    r.reached_target = r.final_error <= spec.target_tolerance;
    calls += tr.rhs_calls;
    const std::size_t d = ++done;
    if (progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      progress(d, spec.runs);
    }
    // Only the calling thread asks: a hook may need that thread (Python's signal check does).
    // The throw cancels the runs not yet started; the loop rethrows it here.
    if (cancel && std::this_thread::get_id() == caller && cancel()) throw monte_carlo_cancelled();
  });
  std::size_t reached = 0;
  for (const auto& r : out.runs) reached += r.reached_target ? 1 : 0;
  out.share_reached = spec.runs ? static_cast<double>(reached) / static_cast<double>(spec.runs) : 0.0;
  out.rhs_calls = calls;
  return out;
}

MonteCarloStatistics monte_carlo_statistics(const MonteCarloResult& r, const std::vector<double>& tolerances) {
  auto collect = [&](auto f) {
    std::vector<double> v;
    v.reserve(r.runs.size());
    for (const MonteCarloRun& run : r.runs) {
      if (const std::optional<double> x = f(run)) v.push_back(*x);
    }
    return sample_statistics(std::move(v));
  };
  MonteCarloStatistics s;
  s.final_error = collect([](const MonteCarloRun& x) { return std::optional<double>(x.final_error); });
  s.final_beta = collect([](const MonteCarloRun& x) { return std::optional<double>(x.metrics.final_beta); });
  s.steady_mean_error =
      collect([](const MonteCarloRun& x) { return std::optional<double>(x.metrics.steady_mean_error); });
  s.steady_ripple = collect([](const MonteCarloRun& x) { return std::optional<double>(x.metrics.steady_ripple); });
  s.peak_control_torque =
      collect([](const MonteCarloRun& x) { return std::optional<double>(x.metrics.peak_control_torque); });
  s.mean_control_torque =
      collect([](const MonteCarloRun& x) { return std::optional<double>(x.metrics.mean_control_torque); });
  for (std::size_t t = 0; t < tolerances.size(); ++t) {
    std::size_t never = 0;
    for (const MonteCarloRun& run : r.runs) never += run.metrics.settle.at(t).orbit ? 0 : 1;
    s.settle.push_back(
        {tolerances[t], collect([t](const MonteCarloRun& x) { return x.metrics.settle.at(t).orbit; }), never});
  }
  return s;
}

}  // namespace sailcone::sim
