// Speed of the numerical engine (issue: verification): all roots for one spin <= 200 us;
// the full three-way comparison over a 2001-point grid of the paper example <= 2 s.
#include <benchmark/benchmark.h>

#include "sailcone/config/case_config.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/numeric/sphere_roots.hpp"
#include "sailcone/numeric/verification.hpp"

namespace {

using namespace sailcone;

void BM_numerical_roots_one_spin(benchmark::State& state) {
  const auto k = config::default_case().coefficients;
  const auto u = model::effective_potential_terms(k, model::sun_vector_L(model::SunDirection::orbit_normal),
                                                  -1.036 * k.orbit_rate);
  std::size_t n = 0;
  for (auto _ : state) {
    const auto roots = numeric::find_equilibria(u, {}, k.torque_scale());
    n = roots.size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["roots"] = static_cast<double>(n);
}
BENCHMARK(BM_numerical_roots_one_spin)->Unit(benchmark::kMicrosecond);

void BM_verify_paper_grid_2001(benchmark::State& state) {
  const auto k = config::default_case().coefficients;
  const auto grid = equilibria::spin_ratio_grid(-3.0, 3.0, 2001);
  for (auto _ : state) {
    numeric::VerificationTotals t;
    for (double w : grid) t.add(numeric::compare_at_spin(k, w * k.orbit_rate, numeric::default_damping_gain));
    benchmark::DoNotOptimize(t);
    if (!t.all_agree()) state.SkipWithError("verification disagreed");
  }
}
BENCHMARK(BM_verify_paper_grid_2001)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
