// Speed of the attitude simulator (issue: simulation): the Fig. 5 run, 14 orbits at
// relative tolerance 1e-10, target <= 5 ms; reports the right-hand-side calls.
#include <benchmark/benchmark.h>

#include "sailcone/constants.hpp"
#include "sailcone/io/config.hpp"
#include "sailcone/sim/simulator.hpp"

namespace {

using namespace sailcone;

void BM_fig5_run_14_orbits(benchmark::State& state) {
  const auto k = io::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}};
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
