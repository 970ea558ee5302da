// Speed of trade studies (issue: trade studies): 1e5 design points with the full
// equilibrium and stability analysis at one spin <= 5 s on 2 cores, and >= 1.8x from 1 to
// 2 threads. Measured twice: the runner alone (analysis and record formatting, output to
// memory), and the whole `sailcone trade` command (records on disk, summary and maps).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>
#include <nlohmann/json.hpp>

#include "sailcone/cli/app.hpp"
#include "sailcone/config/case_config.hpp"
#include "sailcone/config/trade_config.hpp"
#include "sailcone/output/trade_output.hpp"
#include "sailcone/trade/design_optimization.hpp"
#include "sailcone/trade/trade_runner.hpp"

namespace {

using namespace sailcone;

/// 100 altitudes x 100 c.m. offsets x 10 sail areas, spin -1, target III.A.2 at 30 deg.
nlohmann::json study_1e5() {
  nlohmann::json j = nlohmann::json::parse(config::embedded_default_config());
  j["environment"] = {{"atmosphere", "harris_priester_orbit_average"}};
  j["trade"] = {{"sweep",
                 {{"altitude", {{"from", 500e3}, {"to", 1000e3}, {"count", 100}}},
                  {"cm_offset", {{"from", 0.01}, {"to", 0.2}, {"count", 100}}},
                  {"sail_area", {{"from", 20}, {"to", 80}, {"count", 10}}},
                  {"spin_ratio", -1.0},
                  {"target_beta_deg", 30.0}}},
                {"target", "III.A.2"}};
  return j;
}

void BM_trade_runner_1e5_points(benchmark::State& state) {
  const config::TradeConfig tc = config::parse_trade(study_1e5(), "bench");
  trade::RunOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = 0;
    trade::run_trade(
        tc.spec, o, [](const trade::DesignPointResult& r) { return output::trade_record(r); },
        [&](std::size_t, std::size_t, const std::string& t) { bytes += t.size(); });
  }
  state.counters["points"] = static_cast<double>(trade::point_count(tc.spec));
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_trade_runner_1e5_points)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_trade_command_1e5_points(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / ("sailcone_bench_trade_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto cfg = dir / "trade.json";
  std::ofstream(cfg) << study_1e5().dump();
  const std::string threads = std::to_string(state.range(0));
  for (auto _ : state) {
    std::ostringstream out, err;
    if (cli::run({"trade", cfg.string(), "--out", (dir / "out").string(), "--force", "--threads", threads}, out, err) !=
        0) {
      state.SkipWithError(err.str().c_str());
      break;
    }
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_trade_command_1e5_points)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

void BM_design_optimization_one_point(benchmark::State& state) {
  nlohmann::json j = nlohmann::json::parse(config::embedded_default_config());
  j["orbit"]["altitude"] = 1000e3;
  j["environment"] = {{"atmosphere", "harris_priester_orbit_average"}};
  const model::Case c = config::parse_case(j, "bench");
  const auto in = model::orbit_effect_inputs(*c.design);
  for (auto _ : state) benchmark::DoNotOptimize(trade::optimize_raising(c.coefficients, in, {1e-4, std::nullopt}));
}
BENCHMARK(BM_design_optimization_one_point)->Unit(benchmark::kMicrosecond);

}  // namespace
