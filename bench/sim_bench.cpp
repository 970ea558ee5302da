// Speed of the attitude simulator (issue: simulation): the Fig. 5 run, 14 orbits at
// relative tolerance 1e-10, target <= 5 ms; reports the right-hand-side calls.
#include <benchmark/benchmark.h>

#include "sailcone/config/case_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/sim/monte_carlo.hpp"
#include "sailcone/sim/simulator.hpp"

#include <cmath>

namespace {

using namespace sailcone;

void BM_fig5_run_14_orbits(benchmark::State& state) {
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.controls.damping_gain = 3e-3;
  const auto x0 = sim::initial_state(p, constants::pi - 0.001, 0.0, Eigen::Vector3d::Zero(), 1.5 * k.orbit_rate);
  sim::IntegrationOptions o;
  o.duration_orbits = 14.0;
  o.samples_per_orbit = 50.0;
  o.relative_tolerance = 1e-10;
  long calls = 0;
  for (auto _ : state) {
    const auto tr = sim::simulate(p, x0, o);
    calls = tr.rhs_calls;
    benchmark::DoNotOptimize(tr.samples.back().beta);
  }
  state.counters["rhs_calls"] = static_cast<double>(calls);
}
BENCHMARK(BM_fig5_run_14_orbits)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// 1000 Monte Carlo runs of 10 orbits (Fig. 7 case, start spread over 0.1 rad around the
// target, spin error and sun offset drawn) on 1 and on 2 threads: target <= 3 s on 2 cores.
void BM_monte_carlo_1000_runs_10_orbits(benchmark::State& state) {
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.controls.damping_gain = 3e-3;
  p.controls.potential_gain = 1e-4;
  p.controls.target_L = Eigen::Vector3d(0.0, -std::sin(0.524), std::cos(0.524));
  sim::IntegrationOptions o;
  o.duration_orbits = 10.0;
  o.samples_per_orbit = 20.0;
  sim::MetricsOptions m;
  m.reference_L = p.controls.target_L;
  sim::MonteCarloSpec mc;
  mc.runs = 1000;
  mc.initial_beta = sim::Distribution{sim::DistributionKind::uniform, 0.474, 0.574};
  mc.initial_phi = sim::Distribution{sim::DistributionKind::uniform, 3.09, 3.19};
  mc.spin_setpoint_error = sim::Distribution{sim::DistributionKind::uniform, 0.0, 0.1};
  const auto threads = static_cast<unsigned>(state.range(0));
  long calls = 0;
  for (auto _ : state) {
    const auto r =
        sim::run_monte_carlo(p, 0.524, 3.14159, Eigen::Vector3d::Zero(), -1.036 * k.orbit_rate, o, m, mc, threads);
    calls = r.rhs_calls;
    benchmark::DoNotOptimize(r.share_reached);
  }
  state.counters["rhs_calls"] = static_cast<double>(calls);
}
BENCHMARK(BM_monte_carlo_1000_runs_10_orbits)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
