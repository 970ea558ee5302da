// Issue 12's speed targets: Fig. 8's periodic response with its Floquet multipliers
// (target <= 20 ms; a steady state by transient simulation takes 20-40 orbits), and the
// whole `sailcone periodic` analysis of Fig. 8 (10 starts continued, plus the simulation), and
// a 100-point continuation in the sun offset (target <= 2 s).
// Wall time (UseRealTime): the engine integrates its starts and segments on every core.
#include <benchmark/benchmark.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "sailcone/api/bifurcation_curve.hpp"
#include "sailcone/api/continuation.hpp"
#include "sailcone/api/equilibrium_diagram.hpp"
#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/api/quasi_periodic_response.hpp"
#include "sailcone/api/torus_continuation.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/simulation_document.hpp"

namespace {

using namespace sailcone;

const config::SimulationSpec& fig8() {
  static const config::SimulationSpec spec = config::load_simulation_file(
      std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json");
  return spec;
}

void BM_fig8_periodic_response(benchmark::State& state) {
  const auto& spec = fig8();
  const periodic::ForcedSystem sys(spec.plant);
  const periodic::ReducedState start{spec.plant.controls.target_L, Eigen::Vector3d::Zero(),
                                     spec.plant.controls.spin_setpoint};
  for (auto _ : state) {
    const periodic::PeriodicOrbit o = periodic::refine_periodic_orbit(sys, {start});
    if (!o.converged()) state.SkipWithError("no convergence");
    benchmark::DoNotOptimize(o.multipliers.data());
  }
}
BENCHMARK(BM_fig8_periodic_response)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_fig8_periodic_analysis(benchmark::State& state) {
  for (auto _ : state) {
    const PeriodicAnalysis a = periodic_responses(fig8());
    benchmark::DoNotOptimize(a.responses.data());
  }
}
BENCHMARK(BM_fig8_periodic_analysis)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

/// Fig. 8's response continued in the sun offset from 10 to 60 deg in 100 points (steps of at
/// most 1/200 of the range). The start, found by the periodic analysis at 10 deg, is outside
/// the timing: it is the `periodic` analysis above.
void BM_continuation_100_points_in_sun_offset(benchmark::State& state) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json");
  const nlohmann::json config = nlohmann::json::parse(in);
  ContinuationOptions o;
  o.parameter = "simulation.imperfections.sun_offset_deg";
  o.from = 10.0;
  o.to = 60.0;
  o.max_points = 100;
  o.max_step = 0.005;
  const ContinuationResult first = continue_response(config::SimulationDocument(config, "fig8"), o);
  if (first.points.size() != 100) state.SkipWithError("the branch did not reach 100 points");
  o.start_nodes = first.points.front().orbit.nodes;
  for (auto _ : state) {
    const ContinuationResult r = continue_response(config::SimulationDocument(config, "fig8"), o);
    benchmark::DoNotOptimize(r.points.data());
  }
  state.counters["points"] = static_cast<double>(first.points.size());
  state.counters["reached"] = first.points.back().parameter;
}
BENCHMARK(BM_continuation_100_points_in_sun_offset)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

/// Fig. 4 by continuation (`continue --all-branches`): every branch of equilibria of Fig. 5's
/// plant in the spin from -3 to 1.5, from I.A and I.B, with every event located and switched
/// at: five branches, about 780 points. The config is re-read at every parameter value, as the
/// command does.
void BM_all_branches_fig4_in_spin(benchmark::State& state) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig5-type-IA-acquisition.json");
  const nlohmann::json config = nlohmann::json::parse(in);
  ContinuationOptions o;
  o.parameter = "simulation.initial.spin_ratio";
  o.from = -3.0;
  o.to = 1.5;
  o.max_points = 5000;
  std::size_t points = 0;
  std::size_t events = 0;
  for (auto _ : state) {
    const EquilibriumDiagramResult r = continue_all_branches(config::SimulationDocument(config, "fig5"), o);
    points = 0;
    for (const auto& b : r.diagram.branches) points += b.points.size();
    events = r.diagram.events.size();
    benchmark::DoNotOptimize(r.diagram.branches.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["events"] = static_cast<double>(events);
}
BENCHMARK(BM_all_branches_fig4_in_spin)->Unit(benchmark::kMillisecond)->UseRealTime();

/// A 100-point Hopf curve (`continue --parameter2 ... --follow hopf`): the target's Hopf point of
/// Fig. 7 rotated -6 deg followed in (k_d, misalignment rotation) in [1e-4, 3e-2] x [-40, 0] deg in steps of
/// at most 0.012, with l1 at every point; the one-parameter run that finds the start included.
void BM_hopf_curve_100_points(benchmark::State& state) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-misaligned-minus-6deg.json");
  const nlohmann::json config = nlohmann::json::parse(in);
  BifurcationCurveOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 3e-2;
  o.to = 1e-4;
  o.start = "III.A.2+";
  o.parameter2 = "simulation.imperfections.misalign_rotation_deg";
  o.from2 = -40.0;
  o.to2 = 0.0;
  o.max_points = 100;
  o.max_step = 0.012;
  std::size_t points = 0;
  for (auto _ : state) {
    const BifurcationCurveResult r = continue_bifurcation_curve(config::SimulationDocument(config, "fig7-6"), o);
    points = r.curve.points.size();
    benchmark::DoNotOptimize(r.curve.points.data());
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_hopf_curve_100_points)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

/// A 100-point Neimark-Sacker curve (`continue --parameter2 ... --follow neimark_sacker`): Fig. 10's
/// forced case with the rotation alone, its target's Neimark-Sacker point followed in (k_d, rotation) in
/// [1e-4, 3e-2] x [-30, 0] deg in steps of at most 0.01, with d at every point (every point's response is
/// a shooting solve, and d needs the period map's third derivatives); the one-parameter run included.
void BM_neimark_sacker_curve_100_points(benchmark::State& state) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json");
  nlohmann::json config = nlohmann::json::parse(in);
  config["simulation"]["imperfections"]["misalign_tilt_deg"] = 0.0;
  config["simulation"]["imperfections"]["misalign_rotation_deg"] = -6.0;
  BifurcationCurveOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 3e-2;
  o.to = 1e-4;
  o.parameter2 = "simulation.imperfections.misalign_rotation_deg";
  o.from2 = -30.0;
  o.to2 = 0.0;
  o.follow = "neimark_sacker";
  o.max_points = 100;
  o.max_step = 0.01;
  std::size_t points = 0;
  for (auto _ : state) {
    const BifurcationCurveResult r = continue_bifurcation_curve(config::SimulationDocument(config, "fig10"), o);
    points = r.neimark_sacker_curve.points.size();
    benchmark::DoNotOptimize(r.neimark_sacker_curve.points.data());
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_neimark_sacker_curve_100_points)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

/// A period-doubling curve of about 100 points (`continue --parameter2 ... --follow
/// period_doubling`): the slowly spinning sail's doubling (analysis/period-doubling-slow-spin.json)
/// followed in (k_d, sun offset) in [2e-4, 1.2e-3] x [20, 80] deg in steps of at most 0.01, with
/// the flip coefficient c at every point; the one-parameter run included.
void BM_period_doubling_curve_100_points(benchmark::State& state) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/period-doubling-slow-spin.json");
  const nlohmann::json config = nlohmann::json::parse(in);
  BifurcationCurveOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 1.2e-3;
  o.to = 2e-4;
  o.parameter2 = "simulation.imperfections.sun_offset_deg";
  o.from2 = 20.0;
  o.to2 = 80.0;
  o.follow = "period_doubling";
  o.max_points = 100;
  o.max_step = 0.01;
  std::size_t points = 0;
  for (auto _ : state) {
    const BifurcationCurveResult r = continue_bifurcation_curve(config::SimulationDocument(config, "pd"), o);
    points = r.period_doubling_curve.points.size();
    benchmark::DoNotOptimize(r.period_doubling_curve.points.data());
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_period_doubling_curve_100_points)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

/// Fig. 10's full misalignment (rotation and tilt): the invariant torus alone, from a state after
/// the long simulation's 80 orbits (collocation at 11 nodes, the normal exponents over 40000
/// iterates, the statistics over 33 orbits): what `periodic` adds to the long simulation.
void BM_invariant_torus_fig10(benchmark::State& state) {
  const config::SimulationSpec spec =
      config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json");
  sim::IntegrationOptions io = spec.integration;
  io.duration_orbits = 80.0;
  io.samples_per_orbit = 1.0;
  const sim::State x = sim::simulate(spec.plant, spec.initial, io).samples.back().state;
  long rhs = 0;
  for (auto _ : state) {
    const periodic::InvariantTorus t = periodic::invariant_torus(spec.plant, x, spec.metrics.reference_L);
    rhs = t.rhs_evaluations;
    benchmark::DoNotOptimize(t.normal_exponents.data());
  }
  state.counters["rhs"] = static_cast<double>(rhs);
}
BENCHMARK(BM_invariant_torus_fig10)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

/// `continue` on Fig. 10's full misalignment: the torus in k_d from 5e-3 to 5e-4 in 10 points,
/// with its torus Neimark-Sacker point located (the long simulation at the start included).
void BM_torus_continuation_fig10_10_points(benchmark::State& state) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json");
  const nlohmann::json config = nlohmann::json::parse(in);
  TorusContinuationOptions o;
  o.parameter = "simulation.controls.damping_gain";
  o.from = 5e-3;
  o.to = 5e-4;
  o.points = 10;
  std::size_t changes = 0;
  for (auto _ : state) {
    const TorusContinuationResult r = continue_torus(config::SimulationDocument(config, "fig10"), o);
    changes = r.changes.size();
    benchmark::DoNotOptimize(r.points.data());
  }
  state.counters["changes"] = static_cast<double>(changes);
}
BENCHMARK(BM_torus_continuation_fig10_10_points)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace
