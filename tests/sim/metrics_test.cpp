// Run metrics and the robustness cases of Sec. V.D: Fig. 8's steady error and ripple within
// the paper's stated bounds, from the shipped config analysis/fig8-*.json.
#include "sailcone/sim/metrics.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/output/simulation_output.hpp"

namespace sailcone::sim {
namespace {

constexpr double deg = constants::pi / 180.0;

config::SimulationSpec shipped(const std::string& name) {
  return config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name + ".json");
}

TEST(Metrics, Fig8SteadyOffsetAndRippleWithinThePapersBounds) {
  // Sec. V.D / Fig. 8: 40 deg sun offset and a spin setpoint 50 % too large: "pointing error
  // has an offset of approximately 4 deg and an orbit-periodic ripple of less than 2 deg".
  const auto spec = shipped("fig8-robust-sun-offset-spin-error");
  const auto tr = simulate(spec.plant, spec.initial, spec.integration);
  const auto m = run_metrics(spec.plant, tr, spec.metrics);
  EXPECT_NEAR(m.steady_mean_error, 4.0 * deg, 1.0 * deg);
  EXPECT_LT(m.steady_ripple, 2.0 * deg);
  EXPECT_NEAR(m.control_dominant_frequency, 1.0, 0.01);  // orbit-periodic
  EXPECT_NEAR(tr.samples.back().snapshot.omega_n / spec.plant.coefficients.orbit_rate, -1.5 * 1.036, 0.01);
  // Issue 14, words that mislead: with the sun off the normal no equilibrium exists, so the
  // text says so and gives the distance to the reference (not "none, 3.14 rad away").
  EXPECT_FALSE(m.equilibria_exist);
  EXPECT_TRUE(m.nearest.empty());
  EXPECT_NEAR(m.final_error, m.steady_mean_error, 0.5 * deg);
  EXPECT_TRUE(m.steady_oscillation);  // 0.99 deg p-p: the dominant frequency is meaningful
  EXPECT_FALSE(m.energy_conserved);   // damped, controlled, forced
  const std::string text = output::metrics_text(m);
  EXPECT_NE(text.find("no equilibrium exists (the sun is off the orbit normal"), std::string::npos) << text;
  EXPECT_NE(text.find("dominant 1.00 cycles/orbit"), std::string::npos) << text;
  EXPECT_EQ(text.find("3.14e+00"), std::string::npos) << text;
  EXPECT_EQ(text.find("V ("), std::string::npos) << text;
  // Like with like (issue 14): the steady means of |control| and |environment| over the same
  // window. The paper says the control torques dominate; an independent simulation of this case
  // gives 7.2e-6 vs 7.7e-6 N m, i.e. they are comparable: within 3 % of those.
  EXPECT_NEAR(m.steady_control_torque, 7.2e-6, 0.03 * 7.2e-6);
  EXPECT_NEAR(m.steady_environment_torque, 7.7e-6, 0.03 * 7.7e-6);
  double c = 0.0, e = 0.0;
  std::size_t n = 0;
  for (const auto& p : tr.samples) {
    if (p.t_orbits < tr.samples.back().t_orbits - spec.metrics.last_orbits) continue;
    const auto& q = p.snapshot;
    c += (q.tau_spin_L + q.tau_damping_L + q.tau_potential_L).norm();
    e += (q.tau_aero_L + q.tau_solar_L + q.tau_gravity_L).norm();
    ++n;
  }
  EXPECT_NEAR(m.steady_control_torque, c / static_cast<double>(n), 1e-18);
  EXPECT_NEAR(m.steady_environment_torque, e / static_cast<double>(n), 1e-18);
  EXPECT_NE(text.find("steady torques (means over the window): control 7.2"), std::string::npos) << text;
}

TEST(Metrics, ASettledRunHasNoDominantFrequencyAndAFreeRunReportsItsEnergy) {
  // Fig. 5 settles on I.A (ripple ~0): a dominant frequency of its torque would be noise.
  const auto spec = shipped("fig5-type-IA-acquisition");
  const auto tr = simulate(spec.plant, spec.initial, spec.integration);
  const auto m = run_metrics(spec.plant, tr, spec.metrics);
  EXPECT_TRUE(m.equilibria_exist);
  EXPECT_FALSE(m.steady_oscillation);
  EXPECT_EQ(output::metrics_text(m).find("dominant"), std::string::npos);
  // Without damping, spin or potential control and with the sun on the normal V (Eq. 53) is a
  // constant of the motion: its drift is reported, with its unit, and is small.
  Plant free = spec.plant;
  free.controls = {};
  IntegrationOptions io = spec.integration;
  io.duration_orbits = 2.0;
  const auto tf = simulate(free, spec.initial, io);
  const auto mf = run_metrics(free, tf, spec.metrics);
  EXPECT_TRUE(mf.energy_conserved);
  EXPECT_LT(mf.energy_drift, 1e-6);
  EXPECT_NE(output::metrics_text(mf).find("V (Eq. 53, conserved here) drifts by"), std::string::npos);
}

TEST(Metrics, Fig5SettlesAndReachesTheStableIA) {
  const auto spec = shipped("fig5-type-IA-acquisition");
  const auto tr = simulate(spec.plant, spec.initial, spec.integration);
  const auto m = run_metrics(spec.plant, tr, spec.metrics);
  EXPECT_EQ(m.reached, "I.A");       // the signed id: type I carries no sign (A/B is it)
  EXPECT_TRUE(m.reached_is_stable);  // the analysis engine calls it stable
  ASSERT_TRUE(m.settle.front().orbit.has_value());
  EXPECT_LT(*m.settle.front().orbit, 14.0);  // Fig. 5: "in approximately 14 orbits"
  EXPECT_GT(*m.settle.front().orbit, 8.0);
  EXPECT_LT(m.final_beta, 0.01);
}

TEST(Metrics, Fig7ReachesTheControlledOrbitRaiser) {
  const auto spec = shipped("fig7-potential-control");
  const auto tr = simulate(spec.plant, spec.initial, spec.integration);
  const auto m = run_metrics(spec.plant, tr, spec.metrics);
  EXPECT_EQ(m.reached, "III.A.2+");
  EXPECT_TRUE(m.reached_is_stable);
  EXPECT_NEAR(m.final_beta, 0.524, 0.01);
  EXPECT_NEAR(std::abs(m.final_phi), constants::pi, 0.01);
}

TEST(Metrics, InitialAttitudeAsAnOffsetFromAnEquilibrium) {
  nlohmann::json j = nlohmann::json::parse(config::embedded_default_config());
  j["simulation"] = nlohmann::json::parse(
      R"({"initial": {"offset_from": {"beta": 0.524, "phi": 3.141592653589793}, "offset_deg": 0.5729577951308232,
                      "offset_direction_deg": 0, "spin_ratio": -1.036}})");
  const auto spec = config::parse_simulation(j, "test");
  EXPECT_NEAR(spec.initial_beta, 0.534, 1e-12);  // 0.01 rad toward larger beta, as Fig. 6
  EXPECT_NEAR(std::abs(spec.initial_phi), constants::pi, 1e-12);
  j["simulation"]["initial"]["offset_direction_deg"] = 90;
  const auto side = config::parse_simulation(j, "test");
  EXPECT_NEAR(side.initial_beta, 0.524, 1e-4);
  EXPECT_GT(std::abs(std::remainder(side.initial_phi - constants::pi, 2 * constants::pi)), 0.015);
}

TEST(Metrics, BadSimulationConfigsNameTheKey) {
  auto error_of = [](const std::string& sim) {
    nlohmann::json j = nlohmann::json::parse(config::embedded_default_config());
    j["simulation"] = nlohmann::json::parse(sim);
    try {
      (void)config::parse_simulation(j, "test");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of(R"({"initial": {"beta": 4}})"),
            "simulation.initial.beta: must be in [0, 3.141592653589793] [rad], got 4");
  EXPECT_EQ(error_of(R"({"initial": {"beta": 1, "beta_deg": 50}})"),
            "simulation.initial: give beta or beta_deg, not both");
  EXPECT_EQ(error_of(R"({"initial": {"beta": 1}, "controls": {"dampin_gain": 1}})"),
            "simulation.controls.dampin_gain: unknown key; did you mean 'damping_gain'?");
  EXPECT_EQ(error_of(R"({"initial": {"beta": 1}, "controls": {"potential_gain": 1e-4}})"),
            "simulation.controls.target: required with a potential gain");
  EXPECT_EQ(error_of(R"({"initial": {"beta": 1}, "imperfections": {"sun_offset": 40}})"),
            "simulation.imperfections.sun_offset: unknown key; did you mean 'sun_offset_deg'?");
  EXPECT_EQ(error_of(R"({"initial": {"beta": 1}, "inertia_tensor": [[1, 0, 0], [0, 1, 0], [0, 0, 3]]})"),
            "simulation.inertia_tensor: breaks the triangle inequality of a rigid body");
  EXPECT_EQ(error_of(R"({"initial": {"beta": "wide"}})"),
            "simulation.initial.beta: must be a number [rad], got a string \"wide\"");
  EXPECT_EQ(error_of(R"({"initial": {"beta": 1}, "duration_orbits": -1})"),
            "simulation.duration_orbits: must be in [1e-06, 10000] [orbits], got -1");
}

}  // namespace
}  // namespace sailcone::sim
