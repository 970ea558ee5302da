// Issue 12's speed targets: Fig. 8's periodic response with its Floquet multipliers
// (target <= 20 ms; a steady state by transient simulation takes 20-40 orbits), and the
// whole `sailcone periodic` analysis of Fig. 8 (10 starts continued, plus the simulation).
#include <benchmark/benchmark.h>

#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/config/simulation_config.hpp"

namespace {

using namespace sailcone;

const config::SimulationSpec& fig8() {
  static const config::SimulationSpec spec =
      config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json");
  return spec;
}

void BM_fig8_periodic_response(benchmark::State& state) {
  const auto& spec = fig8();
  const periodic::ForcedSystem sys(spec.plant);
  const periodic::ReducedState start{spec.plant.controls.target_L, Eigen::Vector3d::Zero(), spec.plant.controls.spin_setpoint};
  for (auto _ : state) {
    const periodic::PeriodicOrbit o = periodic::refine_periodic_orbit(sys, {start});
    if (!o.converged()) state.SkipWithError("no convergence");
    benchmark::DoNotOptimize(o.multipliers.data());
  }
}
BENCHMARK(BM_fig8_periodic_response)->Unit(benchmark::kMillisecond);

void BM_fig8_periodic_analysis(benchmark::State& state) {
  for (auto _ : state) {
    const PeriodicAnalysis a = periodic_responses(fig8());
    benchmark::DoNotOptimize(a.responses.data());
  }
}
BENCHMARK(BM_fig8_periodic_analysis)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
