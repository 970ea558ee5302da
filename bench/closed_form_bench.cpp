// Speed of the closed-form analysis (issue: foundation): all equilibria and their margins
// for 10^6 spin values, single-threaded. Target: <= 0.1 s in Release.
#include <benchmark/benchmark.h>

#include "sailcone/api/equilibrium_table.hpp"
#include "sailcone/config/case_config.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/equilibria/closed_form.hpp"

namespace {

void BM_all_equilibria_and_margins_1e6_spins(benchmark::State& state) {
  const auto c = sailcone::config::default_case();
  const auto& k = c.coefficients;
  const auto grid = sailcone::equilibria::spin_ratio_grid(-3.0, 3.0, 1'000'000);
  for (auto _ : state) {
    std::size_t stable = 0;
    for (double w : grid) {
      const auto set = sailcone::equilibria::closed_form_equilibria(k, w * k.orbit_rate);
      for (const auto& e : set) {
        stable += e.margins.verdict == sailcone::equilibria::Verdict::stable ? 1u : 0u;
      }
    }
    benchmark::DoNotOptimize(stable);
  }
  state.counters["spins"] = static_cast<double>(grid.size());
  state.counters["ns_per_spin"] = benchmark::Counter(
      static_cast<double>(grid.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_all_equilibria_and_margins_1e6_spins)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The same 10^6 spins kept as a table of columns (sailcone::equilibrium_table, what the
// Python module's equilibria_grid returns without copying): the cost of storing every row.
void BM_equilibrium_table_1e6_spins(benchmark::State& state) {
  const auto c = sailcone::config::default_case();
  const auto grid = sailcone::equilibria::spin_ratio_grid(-3.0, 3.0, 1'000'000);
  for (auto _ : state) {
    const sailcone::EquilibriumTable t = sailcone::equilibrium_table(c, grid);
    benchmark::DoNotOptimize(t.stable.data());
    state.counters["rows"] = static_cast<double>(t.rows());
  }
}
BENCHMARK(BM_equilibrium_table_1e6_spins)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_one_spin(benchmark::State& state) {
  const auto c = sailcone::config::default_case();
  const auto& k = c.coefficients;
  double w = -1.036 * k.orbit_rate;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w);
    auto set = sailcone::equilibria::closed_form_equilibria(k, w);
    benchmark::DoNotOptimize(set);
  }
}
BENCHMARK(BM_one_spin);

}  // namespace
