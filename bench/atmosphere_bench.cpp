// NRLMSISE-00 per call (target <= 5 us): at 700 km (the thermosphere only, the sail's case),
// at 100 km (the lower-thermosphere spline) and at 30 km (every layer).
#include <benchmark/benchmark.h>

#include <numbers>

#include "sailcone/atmosphere/nrlmsise00.hpp"

namespace {

void nrlmsise00_at(benchmark::State& state, double altitude) {
  sailcone::atmosphere::Nrlmsise00Input in{
      172,   29000.0, altitude,    60.0 * std::numbers::pi / 180.0, -70.0 * std::numbers::pi / 180.0, 16.0, 150.0,
      150.0, 4.0,     std::nullopt};
  for (auto _ : state) {
    in.local_solar_time = in.local_solar_time < 23.0 ? in.local_solar_time + 0.01 : 0.0;
    benchmark::DoNotOptimize(sailcone::atmosphere::nrlmsise00(in).drag_density);
  }
}

void BM_Nrlmsise00_700km(benchmark::State& s) {
  nrlmsise00_at(s, 700e3);
}
void BM_Nrlmsise00_100km(benchmark::State& s) {
  nrlmsise00_at(s, 100e3);
}
void BM_Nrlmsise00_30km(benchmark::State& s) {
  nrlmsise00_at(s, 30e3);
}
BENCHMARK(BM_Nrlmsise00_700km);
BENCHMARK(BM_Nrlmsise00_100km);
BENCHMARK(BM_Nrlmsise00_30km);

}  // namespace
