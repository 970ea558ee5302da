// Every periodic response of a simulate config (issue 12): Fig. 8's set, tied to the paper's
// equilibria; with the sun on the normal the responses are the equilibria themselves.
#include "sailcone/api/periodic_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/numeric/verification.hpp"
#include "sailcone/periodic/rhs_budget.hpp"

namespace sailcone {
namespace {

constexpr double deg = 180.0 / constants::pi;

config::SimulationSpec shipped(const std::string& name) {
  return config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name);
}

bool from_simulation(const PeriodicResponse& r) {
  return std::find(r.found_from.begin(), r.found_from.end(), "simulation end state") != r.found_from.end();
}

TEST(PeriodicAnalysis, Fig8TheSimulationSettlesOnTheContinuedTarget) {
  const auto spec = shipped("fig8-robust-sun-offset-spin-error.json");
  const PeriodicAnalysis a = periodic_responses(spec);
  EXPECT_FALSE(a.autonomous);
  EXPECT_NEAR(a.period, 2.0 * constants::pi / spec.c.coefficients.orbit_rate, 1e-9);
  const auto settled = std::find_if(a.responses.begin(), a.responses.end(), from_simulation);
  ASSERT_NE(settled, a.responses.end());
  // The response the simulation reaches is the one continued from III.A.2 (cos b > 0), the
  // controlled target of Fig. 7, and no other start reaches the same response.
  ASSERT_TRUE(settled->continues.has_value());
  EXPECT_EQ(*settled->continues, "III.A.2+");
  EXPECT_EQ(settled->found_from.size(), 2u);
  EXPECT_EQ(settled->orbit.verdict, equilibria::Verdict::stable);
  EXPECT_NEAR(settled->pointing_error_mean * deg, 4.1668, 1e-3);
  EXPECT_NEAR(settled->pointing_error_peak_to_peak * deg, 0.9946, 1e-3);
  EXPECT_EQ(settled->samples.size(), 360u);
  // Every response is distinct, converged, and either stable or not; none has NaN.
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    EXPECT_TRUE(a.responses[i].orbit.converged());
    EXPECT_TRUE(std::isfinite(a.responses[i].pointing_error_max));
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT((a.responses[i].orbit.nodes.front().n_L - a.responses[j].orbit.nodes.front().n_L).norm(), 1e-6);
    }
  }
  EXPECT_EQ(a.responses.size() + a.lost.size(), 10u);  // the unperturbed controlled case has 10 equilibria
}

TEST(PeriodicAnalysis, TheStartsOnTwoThreadsGiveTheSameBitsAsOnOne) {
  const auto spec = shipped("fig8-robust-sun-offset-spin-error.json");
  PeriodicAnalysisOptions one, two;
  one.threads = 1;
  two.threads = 2;
  std::size_t calls = 0, last = 0;
  two.progress = [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(done, last + 1);  // in order, however the threads finish
    last = done;
    EXPECT_EQ(total, 11u);
  };
  const PeriodicAnalysis a = periodic_responses(spec, one);
  const PeriodicAnalysis b = periodic_responses(spec, two);
  EXPECT_EQ(calls, 11u);  // ten equilibria and the simulation
  ASSERT_EQ(a.responses.size(), b.responses.size());
  ASSERT_EQ(a.lost.size(), b.lost.size());
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    const PeriodicResponse& x = a.responses[i];
    const PeriodicResponse& y = b.responses[i];
    EXPECT_EQ(x.continues, y.continues);
    EXPECT_EQ(x.found_from, y.found_from);
    ASSERT_EQ(x.orbit.nodes.size(), y.orbit.nodes.size());
    for (std::size_t k = 0; k < x.orbit.nodes.size(); ++k) {
      EXPECT_EQ(x.orbit.nodes[k].n_L, y.orbit.nodes[k].n_L) << i << " node " << k;
      EXPECT_EQ(x.orbit.nodes[k].omega_BL_L, y.orbit.nodes[k].omega_BL_L) << i << " node " << k;
    }
    EXPECT_EQ(x.orbit.multipliers, y.orbit.multipliers) << i;
    EXPECT_EQ(x.pointing_error_mean, y.pointing_error_mean) << i;
  }
  PeriodicAnalysisOptions bad;
  bad.threads = 1025;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(PeriodicAnalysis, WithTheSunOnTheNormalTheResponsesAreTheEquilibria) {
  const auto spec = shipped("fig7-potential-control.json");
  PeriodicAnalysisOptions o;
  o.from_simulation = false;
  const PeriodicAnalysis a = periodic_responses(spec, o);
  EXPECT_TRUE(a.autonomous);
  const auto& c = spec.plant.controls;
  const auto eqs =
      numeric::numerical_equilibria(spec.c.coefficients, model::SunDirection::orbit_normal, c.spin_setpoint,
                                    c.damping_gain, {}, {control::control_term(c.target_L, c.potential_gain)});
  ASSERT_EQ(a.responses.size(), eqs.size());
  EXPECT_TRUE(a.lost.empty());
  for (const PeriodicResponse& r : a.responses) {
    EXPECT_LT(r.pointing_error_peak_to_peak, 1e-8);  // constant in L
    ASSERT_TRUE(r.continues_n_L.has_value());
    EXPECT_LT((r.orbit.nodes.front().n_L - *r.continues_n_L).norm(), 1e-9);
    // The Floquet verdict is the numerical engine's eigenvalue verdict.
    const auto e = std::min_element(eqs.begin(), eqs.end(), [&](const auto& x, const auto& y) {
      return (x.n_L - *r.continues_n_L).norm() < (y.n_L - *r.continues_n_L).norm();
    });
    EXPECT_EQ(r.orbit.verdict, e->eigen.verdict) << *r.continues;
    // Named once: an untyped equilibrium's id ("equilibrium at beta = ...") is not prefixed again.
    ASSERT_FALSE(r.found_from.empty());
    const std::string named = r.continues->starts_with("equilibrium ") ? *r.continues : "equilibrium " + *r.continues;
    EXPECT_EQ(r.found_from.front(), named + " of the unperturbed case, continued");
  }
}

TEST(PeriodicAnalysis, ATorqueTiltIsRefusedNamingTheKey) {
  const auto spec = shipped("fig10-torque-misalignment.json");
  try {
    (void)periodic_responses(spec);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("simulation.imperfections.misalign_tilt_deg:", 0), 0u) << e.what();
  }
}

TEST(PeriodicAnalysis, AFastSpinIsRefusedBeforeTheWorkWithItsEstimate) {
  // Issue 32 item 12: Fig. 7 at initial.spin_ratio 1e4 ran for minutes. The pilot (1/100 orbit
  // with the nutation excited) puts one orbit at a number of right-hand sides that grows with
  // the spin; at 3e4 the analysis' starts now need ~5e8 (RKF78 where the torques are smooth,
  // the continuation's points on the way without their monodromy), under the default limit of
  // 1e9, and run; at 1e5 they need over 1e9: refused at once, naming the key and the spin.
  auto spec = shipped("fig7-potential-control.json");
  spec.initial_spin_ratio = 1e5;
  const PeriodicCost c = periodic_analysis_cost(spec);
  EXPECT_NEAR(c.spin_ratio, 1e5, 1e-6);
  EXPECT_GT(c.rhs_evaluations, 1e9);
  try {
    (void)periodic_responses(spec);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("simulation.max_rhs_evaluations: this periodic analysis needs about ", 0), 0u) << m;
    EXPECT_NE(m.find("spins at 1e+05 omega_o"), std::string::npos) << m;
  }
  // The paper's spin is far inside the limit, and the estimate is within a factor of 4 of
  // what the analysis uses (Fig. 8: 5.2e5 estimated, 5.0e5 used, measured).
  const auto fig8 = shipped("fig8-robust-sun-offset-spin-error.json");
  const PeriodicCost c8 = periodic_analysis_cost(fig8);
  EXPECT_LT(c8.rhs_evaluations, 1e-2 * fig8.integration.max_rhs_evaluations);
  PeriodicAnalysisOptions o;
  o.from_simulation = false;
  std::size_t calls = 0, last_done = 0, last_total = 0;
  o.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_GT(done, last_done);  // progress moves forward
    ++calls, last_done = done, last_total = total;
  };
  const std::uint64_t before = periodic::rhs_evaluations();
  (void)periodic_responses(fig8, o);
  const auto used = static_cast<double>(periodic::rhs_evaluations() - before);
  const double estimate = periodic_analysis_cost(fig8, o).rhs_evaluations;
  EXPECT_GT(used, estimate / 4.0);
  EXPECT_LT(used, estimate * 4.0);
  EXPECT_EQ(last_done, last_total);  // one call a start, the last one says all are done
  EXPECT_EQ(calls, last_total);
}

TEST(PeriodicAnalysis, Nrlmsise00DensityAlongTheOrbitMakesTheFig7TargetAPeriodicResponse) {
  // Fig. 7 with the density from NRLMSISE-00 at mean activity: the drag varies around the polar
  // orbit (a factor of about 3.5 between its least and greatest), so the held target is no longer
  // an equilibrium but an orbit-periodic response, continued from the constant-density one.
  auto j =
      nlohmann::json::parse(std::ifstream(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json"));
  j["environment"].erase("density");
  j["environment"]["atmosphere"] = "nrlmsise00";
  j["environment"]["solar_activity"] = {{"level", "mean"}};
  const auto spec = config::parse_simulation(j, "fig7-msis");
  ASSERT_TRUE(spec.plant.orbit.density_profile);
  EXPECT_TRUE(spec.plant.orbit.varying_drag());
  EXPECT_NEAR(spec.plant.orbit.density_profile->mean, spec.c.design->environment.density,
              1e-12 * spec.c.design->environment.density);
  // the perturbation continuation starts from a constant density
  EXPECT_FALSE(scaled_perturbation(spec.plant, 0.0).orbit.varying_drag());
  EXPECT_EQ(scaled_perturbation(spec.plant, 0.5).orbit.density_variation, 0.5);
  EXPECT_FALSE(periodic::ForcedSystem(spec.plant).autonomous());
  // the controlled equilibrium near the target (constant density), continued to the model's density
  const auto& c = spec.plant.controls;
  const auto eqs =
      numeric::numerical_equilibria(spec.c.coefficients, model::SunDirection::orbit_normal, c.spin_setpoint,
                                    c.damping_gain, {}, {control::control_term(c.target_L, c.potential_gain)});
  const auto near = std::min_element(eqs.begin(), eqs.end(), [&](const auto& x, const auto& y) {
    return (x.n_L - c.target_L).norm() < (y.n_L - c.target_L).norm();
  });
  ASSERT_NE(near, eqs.end());
  const periodic::ReducedState start{near->n_L, Eigen::Vector3d::Zero(), c.spin_setpoint};
  const periodic::ContinuedResponse r = periodic::continue_from_unperturbed(spec.plant, start);
  ASSERT_TRUE(r.orbit.has_value()) << r.reason;
  EXPECT_EQ(r.orbit->verdict, equilibria::Verdict::stable);
  // held near the target, but moving with the density over the orbit
  double lo = 1.0, hi = -1.0;
  for (const auto& z : r.orbit->nodes) {
    lo = std::min(lo, z.n_L.dot(c.target_L));
    hi = std::max(hi, z.n_L.dot(c.target_L));
  }
  EXPECT_GT(hi - lo, 1e-8);
  EXPECT_GT(lo, std::cos(10.0 / deg));
}

TEST(PeriodicAnalysis, ScaledPerturbationScalesEveryImperfection) {
  auto p = shipped("fig8-robust-sun-offset-spin-error.json").plant;
  p.imperfections.misalign_rotation = 0.1;
  const sim::Plant h = scaled_perturbation(p, 0.5);
  EXPECT_DOUBLE_EQ(h.imperfections.sun_offset, 0.5 * p.imperfections.sun_offset);
  EXPECT_DOUBLE_EQ(h.imperfections.spin_setpoint_error, 0.25);
  EXPECT_DOUBLE_EQ(h.imperfections.misalign_rotation, 0.05);
  EXPECT_THROW((void)scaled_perturbation(p, 1.5), std::invalid_argument);
  p.imperfections.sun_offset = constants::pi;  // sun against the normal: its own unperturbed case
  EXPECT_DOUBLE_EQ(scaled_perturbation(p, 0.0).imperfections.sun_offset, constants::pi);
}

}  // namespace
}  // namespace sailcone
