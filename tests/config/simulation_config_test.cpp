// The `simulate` config: every key lands in the plant, the initial state and the metrics in
// SI units and radians (degrees only under *_deg keys), the defaults are the documented ones,
// and each bad value is refused with its key path, its range and the value received.
#include "sailcone/config/simulation_config.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"
#include "sailcone/model/torques.hpp"
#include "sailcone/sim/attitude_dynamics.hpp"

namespace sailcone::config {
namespace {

using nlohmann::json;
constexpr double pi = constants::pi;
constexpr double deg = pi / 180.0;

json fig8() {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json");
  return json::parse(in);
}

std::string sim_error_of(const json& j) {
  try {
    (void)parse_simulation(j, "test");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(SimulationConfig, Fig8KeysLandInThePlantInSiUnits) {
  const SimulationSpec s = parse_simulation(fig8(), "fig8");
  const double w_o = s.c.coefficients.orbit_rate;
  EXPECT_EQ(s.plant.controls.damping_gain, 0.003);
  EXPECT_EQ(s.plant.controls.potential_gain, 1e-4);
  EXPECT_EQ(s.plant.controls.spin_gain, 0.01);
  EXPECT_DOUBLE_EQ(s.plant.controls.spin_setpoint, -1.036 * w_o);
  EXPECT_DOUBLE_EQ(s.plant.imperfections.sun_offset, 40.0 * deg);
  EXPECT_EQ(s.plant.imperfections.spin_setpoint_error, 0.5);
  EXPECT_LT((s.plant.controls.target_L - model::normal_from_angles(0.524, pi)).norm(), 1e-15);
  EXPECT_EQ(s.initial_beta, 0.534);
  EXPECT_EQ(s.initial_phi, pi);
  EXPECT_EQ(s.initial_spin_ratio, -1.036);
  EXPECT_EQ(s.integration.duration_orbits, 20.0);
  EXPECT_EQ(s.integration.samples_per_orbit, 100.0);
  ASSERT_EQ(s.metrics.tolerances.size(), 3u);
  EXPECT_DOUBLE_EQ(s.metrics.tolerances[2], 10.0 * deg);
  EXPECT_EQ(s.metrics.last_orbits, 3.0);
  EXPECT_TRUE(s.reference_given);  // the control target is the reference
  EXPECT_FALSE(s.monte_carlo.has_value());
  // The initial state puts n at (beta, phi) in L at t = 0.
  const sim::AttitudeDynamics f(s.plant);
  const auto snap = f.snapshot(s.initial, 0.0);
  EXPECT_LT((snap.n_L - model::normal_from_angles(0.534, pi)).norm(), 1e-12);
  EXPECT_NEAR(snap.omega_n, -1.036 * w_o, 1e-12 * w_o);
}

TEST(SimulationConfig, DefaultsAndDegreeKeys) {
  json j = fig8();
  j["simulation"] = {{"initial", {{"beta_deg", 30.0}, {"phi_deg", 90.0}}}};
  const SimulationSpec s = parse_simulation(j, "t");
  EXPECT_DOUBLE_EQ(s.initial_beta, pi / 6);
  EXPECT_DOUBLE_EQ(s.initial_phi, pi / 2);
  EXPECT_EQ(s.plant.controls.damping_gain, 0.0);
  EXPECT_EQ(s.plant.controls.potential_gain, 0.0);
  EXPECT_EQ(s.integration.duration_orbits, 10.0);
  EXPECT_EQ(s.integration.samples_per_orbit, 100.0);
  EXPECT_EQ(s.integration.relative_tolerance, 1e-10);
  EXPECT_EQ(s.metrics.tolerances.size(), 3u);
  EXPECT_FALSE(s.reference_given);
  // potential_gain_kp is k_p = k_n / 2 (docs/corrections.md §9).
  j["simulation"]["controls"] = {{"potential_gain_kp", 5e-5}, {"target", {{"beta", 0.5}}}};
  EXPECT_DOUBLE_EQ(parse_simulation(j, "t").plant.controls.potential_gain, 1e-4);
}

TEST(SimulationConfig, OffsetFromATargetMovesAlongBeta) {
  // 2 deg along direction 0 (increasing beta) from (0.524, pi): beta + 2 deg, same phi.
  json j = fig8();
  j["simulation"]["initial"] = {{"offset_from", {{"beta", 0.524}, {"phi", pi}}}, {"offset_deg", 2.0}};
  const SimulationSpec s = parse_simulation(j, "t");
  EXPECT_NEAR(s.initial_beta, 0.524 + 2.0 * deg, 1e-12);
  EXPECT_NEAR(std::abs(s.initial_phi), pi, 1e-12);
}

TEST(SimulationConfig, MonteCarloDistributionsInRadians) {
  json j = fig8();
  j["simulation"]["monte_carlo"] = {
      {"runs", 7},
      {"seed", 3},
      {"distributions",
       {{"sun_offset_deg", {{"uniform", {30.0, 50.0}}}}, {"spin_setpoint_error", {{"normal", {0.5, 0.1}}}}}}};
  const SimulationSpec s = parse_simulation(j, "t");
  ASSERT_TRUE(s.monte_carlo.has_value());
  ASSERT_TRUE(s.monte_carlo->sun_offset && s.monte_carlo->spin_setpoint_error);
  EXPECT_EQ(s.monte_carlo->runs, 7u);
  EXPECT_EQ(s.monte_carlo->seed, 3u);
  EXPECT_EQ(s.monte_carlo->sun_offset->kind, sim::DistributionKind::uniform);
  EXPECT_DOUBLE_EQ(s.monte_carlo->sun_offset->a, 30.0 * deg);
  EXPECT_DOUBLE_EQ(s.monte_carlo->sun_offset->b, 50.0 * deg);
  EXPECT_EQ(s.monte_carlo->spin_setpoint_error->kind, sim::DistributionKind::normal);
  EXPECT_EQ(s.monte_carlo->spin_setpoint_error->b, 0.1);
  // A normal draw is truncated to the key's range: spin_setpoint_error in [-1, 10].
  EXPECT_EQ(s.monte_carlo->spin_setpoint_error->lower, -1.0);
  EXPECT_EQ(s.monte_carlo->spin_setpoint_error->upper, 10.0);
}

TEST(SimulationConfig, BadValuesNameTheKeyRangeAndValue) {
  auto with = [](const std::string& section, const std::string& key, const json& v) {
    json j = fig8();
    j["simulation"][section][key] = v;
    return j;
  };
  EXPECT_EQ(sim_error_of(with("controls", "damping_gain", -1.0)),
            "simulation.controls.damping_gain: must be >= 0 [N m s/rad], got -1");
  EXPECT_EQ(sim_error_of(with("imperfections", "sun_offset_deg", 200.0)),
            "simulation.imperfections.sun_offset_deg: must be in [0, 180] [deg], got 200");
  EXPECT_EQ(sim_error_of(with("initial", "beta_deg", 10.0)), "simulation.initial: give beta or beta_deg, not both");
  EXPECT_EQ(sim_error_of(with("controls", "damping_gian", 1.0)),
            "simulation.controls.damping_gian: unknown key; did you mean 'damping_gain'?");
  EXPECT_EQ(sim_error_of(with("initial", "spin_ratio", "fast")),
            "simulation.initial.spin_ratio: must be a number [omega_n/omega_o], got a string \"fast\"");
  json j = fig8();
  j["simulation"]["controls"].erase("target");
  EXPECT_EQ(sim_error_of(j), "simulation.controls.target: required with a potential gain");
  j = fig8();
  j["simulation"]["inertia_tensor"] = {{1.0, 0.1, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.5}};
  EXPECT_EQ(sim_error_of(j), "simulation.inertia_tensor: must be symmetric");
  j["simulation"]["inertia_tensor"] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 2.5}};
  EXPECT_EQ(sim_error_of(j), "simulation.inertia_tensor: breaks the triangle inequality of a rigid body");
  j = fig8();
  j["simulation"]["duration_orbits"] = 1e4;
  j["simulation"]["samples_per_orbit"] = 1e4;
  EXPECT_EQ(sim_error_of(j),
            "simulation.samples_per_orbit: duration_orbits * samples_per_orbit must be <= 2e7 samples");
  j = fig8();
  j["simulation"]["monte_carlo"] = {{"distributions", {{"sun_offset_deg", {{"uniform", {50.0, 30.0}}}}}}};
  EXPECT_EQ(sim_error_of(j),
            "simulation.monte_carlo.distributions.sun_offset_deg.uniform: must have lower <= upper, got [50, 30]");
  j["simulation"]["monte_carlo"] = {{"runs", 2.5}};
  EXPECT_EQ(sim_error_of(j), "simulation.monte_carlo.runs: must be a whole number, got 2.5");
  // Distributions draw only values the key itself accepts (reliability catalogue, item 8).
  j["simulation"]["monte_carlo"] = {{"distributions", {{"spin_setpoint_error", {{"uniform", {-100, 100}}}}}}};
  EXPECT_EQ(sim_error_of(j),
            "simulation.monte_carlo.distributions.spin_setpoint_error.uniform: must lie within [-1, 10] "
            "like spin_setpoint_error, got [-100, 100]");
  j["simulation"]["monte_carlo"] = {{"distributions", {{"sun_offset_deg", {{"normal", {40.0, 1e308}}}}}}};
  EXPECT_EQ(
      sim_error_of(j).rfind("simulation.monte_carlo.distributions.sun_offset_deg.normal: standard deviation must be "
                            "at most the width",
                            0),
      0u)
      << sim_error_of(j);
  j["simulation"]["monte_carlo"] = {{"distributions", {{"misalign_tilt_deg", {{"fixed", 1e9}}}}}};
  EXPECT_EQ(sim_error_of(j),
            "simulation.monte_carlo.distributions.misalign_tilt_deg.fixed: must be in [-90, 90] like "
            "misalign_tilt_deg, got 1000000000");
}

}  // namespace
}  // namespace sailcone::config
