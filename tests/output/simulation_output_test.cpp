// The outputs of `simulate`: the CSV and the sailcone.trajectory document hold every sample
// with the snapshot's numbers (read back, not re-derived), the torque columns sum to the
// state's torques, units are stated, and the metrics document and text carry the metrics.
#include "sailcone/output/simulation_output.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/simulation_run.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::output {
namespace {

using nlohmann::json;

config::SimulationSpec short_fig5(double orbits = 0.5) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig5-type-IA-acquisition.json");
  json j = json::parse(in);
  j["simulation"]["duration_orbits"] = orbits;
  j["simulation"]["samples_per_orbit"] = 20;
  return config::parse_simulation(j, "fig5-short");
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  return out;
}

TEST(SimulationOutput, CsvHasOneRowPerSampleWithItsNumbers) {
  const config::SimulationSpec spec = short_fig5();
  const SimulationResult r = simulate(spec);
  std::ostringstream out;
  write_trajectory_csv(out, r.trajectory);
  std::istringstream in(out.str());
  std::string header;
  std::getline(in, header);
  const auto cols = split(header);
  ASSERT_EQ(cols.size(), 7u + 18u);
  EXPECT_EQ(cols[0], "t_orbits");
  EXPECT_EQ(cols[6], "omega_n_rad_s");
  EXPECT_EQ(cols[7], "tau_aero_r_Nm");
  EXPECT_EQ(cols.back(), "tau_potential_o_Nm");
  std::string line;
  std::size_t i = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(i, r.trajectory.samples.size());
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), cols.size());
    const auto& s = r.trajectory.samples[i];
    // Shortest round-trip formatting: the numbers read back bit for bit.
    EXPECT_EQ(std::stod(cells[0]), s.t_orbits);
    EXPECT_EQ(std::stod(cells[1]), s.beta);
    EXPECT_EQ(std::stod(cells[5]), s.snapshot.n_L.z());
    EXPECT_EQ(std::stod(cells[6]), s.snapshot.omega_n);
    EXPECT_EQ(std::stod(cells[10]), s.snapshot.tau_solar_L.x());
    EXPECT_NEAR(std::cos(std::stod(cells[1])), std::stod(cells[5]), 1e-12);  // beta is the cone angle of n_L
    ++i;
  }
  EXPECT_EQ(i, r.trajectory.samples.size());
  EXPECT_EQ(i, 11u);  // 0.5 orbit at 20 samples per orbit, both ends
}

TEST(SimulationOutput, TrajectoryJsonParsesAndMatchesTheSamples) {
  const config::SimulationSpec spec = short_fig5();
  const SimulationResult r = simulate(spec);
  std::ostringstream out;
  write_trajectory_json(out, spec, r.trajectory);
  const json j = json::parse(out.str());
  EXPECT_EQ(j["schema"], "sailcone.trajectory");
  EXPECT_EQ(j["units"]["omega_n"], "rad/s");
  EXPECT_EQ(j["rhs_calls"].get<long>(), r.trajectory.rhs_calls);
  ASSERT_EQ(j["samples"].size(), r.trajectory.samples.size());
  const auto& last = j["samples"].back();
  const auto& s = r.trajectory.samples.back();
  EXPECT_EQ(last["beta"].get<double>(), s.beta);
  EXPECT_EQ(last["n_L"][1].get<double>(), s.snapshot.n_L.y());
  EXPECT_EQ(last["tau_damping"][2].get<double>(), s.snapshot.tau_damping_L.z());
  for (const char* k : {"tau_aero", "tau_solar", "tau_gravity", "tau_spin", "tau_damping", "tau_potential"}) {
    EXPECT_EQ(last[k].size(), 3u) << k;
  }
}

TEST(SimulationOutput, MetricsDocumentAndText) {
  const config::SimulationSpec spec = short_fig5();
  const SimulationResult r = simulate(spec);
  const json j = metrics_document(spec, r.metrics);
  EXPECT_EQ(j["schema"], "sailcone.simulation_metrics");
  EXPECT_TRUE(j["reference_given"].get<bool>());
  EXPECT_EQ(j["reference_L"][2].get<double>(), 1.0);  // reference beta = 0: n = +o
  ASSERT_EQ(j["settle"].size(), 3u);
  EXPECT_EQ(j["final_beta"].get<double>(), r.metrics.final_beta);
  EXPECT_EQ(j["steady"]["ripple_peak_to_peak"].get<double>(), r.metrics.steady_ripple);
  EXPECT_EQ(j["rhs_calls"].get<long>(), r.metrics.rhs_calls);
  // Half an orbit from 0.001 rad off I.B: nowhere near the reference yet (Fig. 5 takes ~14).
  EXPECT_TRUE(j["settle"][0]["orbit"].is_null());
  const std::string t = metrics_text(r.metrics);
  EXPECT_NE(t.find(fmt::format("final beta = {:.6f} rad", r.metrics.final_beta)), std::string::npos) << t;
  EXPECT_NE(t.find("never stays within 0.500 deg"), std::string::npos) << t;
}

TEST(SimulationOutput, MonteCarloDocumentSummarizesEveryRun) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/monte-carlo-fig8.json");
  json cfg = json::parse(in);
  cfg["simulation"]["duration_orbits"] = 0.2;
  cfg["simulation"]["samples_per_orbit"] = 10;
  const config::SimulationSpec spec = config::parse_simulation(cfg, "mc-short");
  MonteCarloOptions o;
  o.runs = 5;
  o.threads = 1;
  const MonteCarloRun mc = monte_carlo(spec, o);
  const json j = monte_carlo_document(spec, mc);
  EXPECT_EQ(j["schema"], "sailcone.monte_carlo");
  EXPECT_EQ(j["runs"].get<std::size_t>(), 5u);
  ASSERT_EQ(j["run_records"].size(), 5u);
  double lo = 1e300, hi = -1e300, mean = 0.0;
  for (const auto& run : mc.result.runs) {
    lo = std::min(lo, run.final_error);
    hi = std::max(hi, run.final_error);
    mean += run.final_error / 5.0;
  }
  const auto& d = j["distributions"]["final_error"];
  EXPECT_EQ(d["count"].get<std::size_t>(), 5u);
  EXPECT_EQ(d["min"].get<double>(), lo);
  EXPECT_EQ(d["max"].get<double>(), hi);
  EXPECT_NEAR(d["mean"].get<double>(), mean, 1e-15 + 1e-12 * std::abs(mean));
  EXPECT_LE(d["p05"].get<double>(), d["p50"].get<double>());
  EXPECT_LE(d["p50"].get<double>(), d["p95"].get<double>());
  const std::string t = monte_carlo_text(mc.result, mc.spec);
  EXPECT_NE(t.find("monte carlo: 5 runs on 1 threads"), std::string::npos) << t;
  // Issue 14: the percentiles of the JSON on the terminal too, and a CSV of the runs.
  const std::string full = monte_carlo_text(mc);
  const auto& fe = j["distributions"]["final_error"];
  EXPECT_NE(full.find(fmt::format(
                "final pointing error   p05 {:.4f} p50 {:.4f} p95 {:.4f} max {:.4f} deg",
                fe["p05"].get<double>() * constants::deg_per_rad, fe["p50"].get<double>() * constants::deg_per_rad,
                fe["p95"].get<double>() * constants::deg_per_rad, fe["max"].get<double>() * constants::deg_per_rad)),
            std::string::npos)
      << full;
  std::ostringstream csv;
  write_monte_carlo_csv(csv, mc);
  std::istringstream lines(csv.str());
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("run,initial_beta_rad,initial_phi_rad,sun_offset_rad,", 0), 0u) << header;
  std::size_t rows = 0;
  while (std::getline(lines, row)) {
    const auto& r = mc.result.runs.at(rows);
    EXPECT_EQ(row.rfind(fmt::format("{},{},{},", rows, r.initial_beta, r.initial_phi), 0), 0u) << row;
    EXPECT_NE(row.find(fmt::format(",{},{},", r.final_error, r.reached_target ? 1 : 0)), std::string::npos) << row;
    ++rows;
  }
  EXPECT_EQ(rows, 5u);
}

}  // namespace
}  // namespace sailcone::output
