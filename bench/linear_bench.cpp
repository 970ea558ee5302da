// The linear analysis (api/linear_analysis): one equilibrium's model, modes and margins (Fig. 7's
// III.A.2+), every equilibrium of Fig. 7 with margins (the whole `linearize` analysis), and a
// 200-point root locus in the potential gain with its crossing located.
#include <benchmark/benchmark.h>

#include "sailcone/api/linear_analysis.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/periodic/forced_system.hpp"

namespace {

using namespace sailcone;

const config::SimulationSpec& fig7() {
  static const config::SimulationSpec spec =
      config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json");
  return spec;
}

void BM_linearize_one_equilibrium(benchmark::State& state) {
  const double w_o = periodic::ForcedSystem(fig7().plant).coefficients().orbit_rate;
  linear::OperatingPoint op{fig7().plant.controls.target_L, fig7().initial_spin_ratio * w_o, {}};
  if (!linear::refine_operating_point(fig7().plant, op)) state.SkipWithError("no equilibrium");
  for (auto _ : state) {
    const linear::StateSpace s = linear::linearize_plant(fig7().plant, op);
    const auto modes = linear::modal_table(s);
    const linear::Margins m = linear::loop_margins(s);
    benchmark::DoNotOptimize(modes.data());
    benchmark::DoNotOptimize(m.loops.data());
  }
}
BENCHMARK(BM_linearize_one_equilibrium)->Unit(benchmark::kMillisecond);

void BM_linearize_fig7(benchmark::State& state) {
  for (auto _ : state) {
    const LinearAnalysis a = linearize(fig7());
    benchmark::DoNotOptimize(a.equilibria.data());
  }
}
BENCHMARK(BM_linearize_fig7)->Unit(benchmark::kMillisecond);

void BM_root_locus_potential_gain_200(benchmark::State& state) {
  RootLocusRequest q;
  q.locus.gain = linear::Gain::potential_gain;
  q.locus.from = 1e-7;
  q.locus.to = 1e-3;
  q.locus.points = 200;
  for (auto _ : state) {
    const RootLocusAnalysis r = root_locus(fig7(), q);
    benchmark::DoNotOptimize(r.locus.points.data());
  }
}
BENCHMARK(BM_root_locus_potential_gain_200)->Unit(benchmark::kMillisecond);

}  // namespace
