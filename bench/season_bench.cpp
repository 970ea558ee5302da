// Issue 16's speed target: a one-year season sweep at one-day steps (366 dates) for the Fig. 8
// design in its dawn-dusk orbit (analysis/season-fig8-dawn-dusk.json), shadow included:
// <= 10 s on one core. The sweep is serial; this measures it whole, the first date's full
// periodic analysis (with its simulation) included.
// Wall time (UseRealTime): the engine integrates its starts and segments on every core.
// Also: the same orbit's season with Fig. 10's tilted torque, by its invariant torus (issue 27).
#include <benchmark/benchmark.h>

#include "sailcone/api/season_analysis.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/trade_config.hpp"
#include "sailcone/trade/design_point.hpp"

namespace {

using namespace sailcone;

void BM_season_year_daily_fig8(benchmark::State& state) {
  const config::SimulationSpec spec =
      config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/season-fig8-dawn-dusk.json");
  for (auto _ : state) {
    const SeasonAnalysis s = season_sweep(spec);
    if (s.records.size() != 366) state.SkipWithError("expected 366 dates");
    benchmark::DoNotOptimize(s.records.data());
  }
}
BENCHMARK(BM_season_year_daily_fig8)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The season of a quasi-periodic response: Fig. 10's full misalignment (a tilted torque) on the
// same orbit (analysis/season-fig10-dawn-dusk.json), its invariant torus followed from date to
// date. Monthly dates over the year (14), the first date's long simulation and torus included.
void BM_season_year_monthly_fig10_torus(benchmark::State& state) {
  const config::SimulationSpec spec =
      config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/season-fig10-dawn-dusk.json");
  SeasonOptions o;
  o.step_days = 30.0;
  for (auto _ : state) {
    const SeasonAnalysis s = season_sweep(spec, o);
    if (!s.quasi_periodic || s.records.size() != 14) state.SkipWithError("expected 14 dates of tori");
    benchmark::DoNotOptimize(s.records.data());
  }
}
BENCHMARK(BM_season_year_monthly_fig10_torus)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

namespace {

// One point of analysis/trade-season-sun-synchronous.json with its season (the worst date and
// the target's response there): the cost a 10^4-point trade pays per point. Arg: the point
// (0: 600 km, LTAN 15 h, in eclipse at its worst date; 3: 600 km, dawn-dusk).
void BM_trade_season_point(benchmark::State& state) {
  const sailcone::config::TradeConfig tc = sailcone::config::load_trade_file(
      std::string(SAILCONE_SOURCE_DIR) + "/analysis/trade-season-sun-synchronous.json");
  for (auto _ : state) {
    const auto r = sailcone::trade::evaluate_design_point(tc.spec, static_cast<std::size_t>(state.range(0)));
    if (!r.season || !r.season->found) state.SkipWithError("no season response");
    benchmark::DoNotOptimize(r.season->raise_rate_km_per_day);
  }
}
BENCHMARK(BM_trade_season_point)->Arg(0)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
