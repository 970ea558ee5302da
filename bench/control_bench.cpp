// Speed of the min-gain analyses (issue: control potential): k_min for one target <= 1 ms
// (closed form with both numerical checks); k_min along a 2001-point branch <= 0.5 s;
// a robust gain over a 6-parameter box <= 30 s; (issue: robust design in physical terms) a
// robust gain over a 7-key physical box (c.p.-c.m. offset, f_s, C_D, both masses, area, solar
// activity through NRLMSISE-00) <= 1 s, the box's parsing (its density table) included.
#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/control/min_gain.hpp"
#include "sailcone/control/robust_gain.hpp"
#include "sailcone/equilibria/bifurcation.hpp"

namespace {

using namespace sailcone;
const auto sun = model::SunDirection::orbit_normal;

control::Target paper_target() {
  control::TargetSpec s;
  s.type = equilibria::EquilibriumType::iii_a_2;
  s.beta = 0.524;
  return control::resolve_target(config::default_case().coefficients, sun, s);
}

void BM_kmin_one_target_with_checks(benchmark::State& state) {
  const auto k = config::default_case().coefficients;
  const auto t = paper_target();
  for (auto _ : state) benchmark::DoNotOptimize(control::min_gain(k, sun, t, 3e-3));
}
BENCHMARK(BM_kmin_one_target_with_checks)->Unit(benchmark::kMicrosecond);

void BM_kmin_along_2001_point_branches(benchmark::State& state) {
  const auto k = config::default_case().coefficients;
  const auto grid = equilibria::spin_ratio_grid(-3.0, 3.0, 2001);
  for (auto _ : state) benchmark::DoNotOptimize(control::min_gain_along_branches(k, grid));
  state.counters["branches"] = 10;
}
BENCHMARK(BM_kmin_along_2001_point_branches)->Unit(benchmark::kMillisecond);

void BM_robust_gain_6_parameter_box(benchmark::State& state) {
  const auto k = config::default_case().coefficients;
  const auto t = paper_target();
  const double k_nom = control::min_gain(k, sun, t, 3e-3).k_min;
  control::ParameterBox box{
      {k.tau_am, k.tau_sm, k.inertia_normal, k.inertia_transverse, k.orbit_rate, t.omega_n}, {}, {}};
  const std::array<double, 6> rel{0.3, 0.2, 0.003, 0.003, 0.005, 0.05};
  for (std::size_t i = 0; i < 6; ++i) {
    const double a = box.nominal[i] * (1 - rel[i]), b = box.nominal[i] * (1 + rel[i]);
    box.lower[i] = std::min(a, b);
    box.upper[i] = std::max(a, b);
  }
  control::RobustGainOptions opt;
  opt.pointing_tolerance = 5.0 * 3.141592653589793 / 180.0;
  for (auto _ : state) benchmark::DoNotOptimize(control::robust_min_gain(box, sun, t.n_L, k_nom, opt));
}
BENCHMARK(BM_robust_gain_6_parameter_box)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_robust_gain_7_key_physical_box(benchmark::State& state) {
  nlohmann::json j = nlohmann::json::parse(config::embedded_default_config());
  j["environment"].erase("density");
  j["environment"]["atmosphere"] = "nrlmsise00";
  j["environment"]["solar_activity"] = {{"level", "mean"}};
  const Case c = config::parse_case(j, "msis");
  control::TargetSpec s;
  s.type = equilibria::EquilibriumType::iii_a_2;
  s.beta = 0.524;
  const control::Target t = control::resolve_target(c.coefficients, sun, s);
  const double k_nom = control::min_gain(c.coefficients, sun, t, 3e-3).k_min;
  const nlohmann::json box_json = nlohmann::json::parse(R"({
      "sailcraft": {"cm_offset": {"relative": 0.1}, "specular_fraction": {"min": 0.40, "max": 0.50},
                    "drag_coefficient": {"min": 2.0, "max": 2.4}, "sail_mass": {"relative": 0.05},
                    "bus_mass": {"relative": 0.05}, "sail_area": {"relative": 0.02}},
      "environment": {"solar_activity": {"min": 120, "max": 160}}})");
  control::RobustGainOptions opt;
  opt.pointing_tolerance = 5.0 * 3.141592653589793 / 180.0;
  for (auto _ : state) {
    const control::UncertaintyBox box = config::parse_uncertainty_box(box_json, c, t.omega_n);
    benchmark::DoNotOptimize(control::robust_min_gain(box, sun, t.n_L, k_nom, opt));
  }
}
BENCHMARK(BM_robust_gain_7_key_physical_box)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
