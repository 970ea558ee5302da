// Mission geometry in the dynamics and the season sweep (api/season_analysis):
//  * e = 0 given explicitly is the paper's circle to the last bit (simulate and periodic);
//  * a slightly eccentric orbit's periodic response (reduced dynamics in L with its varying
//    rate, rho(r) v^2 and mu / r^3) agrees with the full rigid-body simulator's steady state
//    (inertial-frame equations, independent of the reduced model) to 1e-5 deg in mean and ripple (the issue asks 0.01);
//  * a season's per-date responses agree with long simulations on three dates, one of them in
//    the eclipse season;
//  * the raising rate of an attitude held fixed on the circle is Gauss' along-track rate of
//    model/orbit_effect (the trade's figure);
//  * bad dates and unplaced orbits are refused naming the flag or key;
//  * a tilted control torque's season follows the invariant torus, checked against long
//    simulations on two eclipse-season dates, and a season of tori at zero tilt is the periodic
//    season.
#include "sailcone/api/season_analysis.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/api/quasi_periodic_response.hpp"
#include "sailcone/api/simulation_run.hpp"
#include "sailcone/astro/calendar.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/model/orbit_effect.hpp"
#include "sailcone/model/torques.hpp"
#include "sailcone/periodic/perturbation_continuation.hpp"
#include "support/sanitizer_scale.hpp"

namespace sailcone {
namespace {

using nlohmann::json;
constexpr double deg = constants::deg_per_rad;
// [deg] The issue asks 0.01 deg; the two integrations agree to about 2e-8 deg (measured), so a
// tolerance far tighter than the ask still leaves a margin of 500 for the sanitizer builds.
constexpr double tolerance_deg = 1e-5;

json load(const std::string& name) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name);
  return json::parse(in);
}

struct Steady {
  double mean, p2p;
};

/// The pointing error over the last orbit of a simulation sampled 360 times an orbit.
Steady last_orbit(const SimulationResult& r, const Eigen::Vector3d& reference) {
  const auto& s = r.trajectory.samples;
  const double end = s.back().t_orbits;
  double sum = 0, lo = 1e9, hi = -1e9;
  int n = 0;
  for (const auto& x : s) {
    if (x.t_orbits < end - 1.0 - 1e-9) continue;
    if (x.t_orbits > end - 1e-9) continue;  // one period: [end - 1, end)
    const double e = std::atan2(x.snapshot.n_L.cross(reference).norm(), x.snapshot.n_L.dot(reference));
    sum += e, lo = std::min(lo, e), hi = std::max(hi, e), ++n;
  }
  return {sum / n * deg, (hi - lo) * deg};
}

/// The config at a date of its season: that date's plant, and the config's initial state on it.
config::SimulationSpec spec_at_date(const config::SimulationSpec& spec, double jd) {
  config::SimulationSpec at = spec;
  at.plant = plant_at_date(spec, jd, "date");
  at.initial = sim::initial_state(at.plant, spec.initial_beta, spec.initial_phi, spec.initial_omega_BL_L,
                                  spec.initial_spin_ratio * spec.c.coefficients.orbit_rate);
  return at;
}

Steady response_stats(const PeriodicResponse& r) {
  return {r.pointing_error_mean * deg, r.pointing_error_peak_to_peak * deg};
}

TEST(MissionGeometry, ZeroEccentricityIsThePapersCircleToTheBit) {
  SAILCONE_RELEASE_ONLY(
      "the eccentric orbit's rates in ForcedSystem.TheRateJacobianIsTheRatesDerivative and MissionGeometry.SmallEccentricityResponseMatchesTheFullSimulator");
  json base = load("fig8-robust-sun-offset-spin-error.json");
  base["simulation"]["duration_orbits"] = 3;
  json with = base;
  with["orbit"]["eccentricity"] = 0.0;
  with["orbit"]["argument_of_perigee_deg"] = 0.0;
  const config::SimulationSpec a = config::parse_simulation(base, "a");
  const config::SimulationSpec b = config::parse_simulation(with, "b");
  const SimulationResult ra = simulate(a), rb = simulate(b);
  ASSERT_EQ(ra.trajectory.samples.size(), rb.trajectory.samples.size());
  for (std::size_t i = 0; i < ra.trajectory.samples.size(); ++i) {
    ASSERT_EQ(ra.trajectory.samples[i].state, rb.trajectory.samples[i].state) << i;
  }
  PeriodicAnalysisOptions po;
  po.from_simulation = false;
  const PeriodicAnalysis pa = periodic_responses(a, po), pb = periodic_responses(b, po);
  ASSERT_EQ(pa.responses.size(), pb.responses.size());
  for (std::size_t i = 0; i < pa.responses.size(); ++i) {
    EXPECT_EQ(pa.responses[i].pointing_error_mean, pb.responses[i].pointing_error_mean);
    EXPECT_EQ(pa.responses[i].orbit.max_multiplier_modulus, pb.responses[i].orbit.max_multiplier_modulus);
  }
}

TEST(MissionGeometry, SmallEccentricityResponseMatchesTheFullSimulator) {
  // Fig. 7's design and control with the sun on the normal: on the circle an equilibrium; at
  // e = 0.01 (perigee 630 km, apogee 771 km) the density, speed, gravity gradient and L's rate
  // vary over the orbit and the response is periodic.
  json j = load("fig8-robust-sun-offset-spin-error.json");
  j["environment"] = {{"atmosphere", "vallado"}, {"solar_pressure", 4.56e-6}};
  j["orbit"]["eccentricity"] = 0.01;
  j["orbit"]["argument_of_perigee_deg"] = 30.0;
  j["simulation"]["imperfections"] = json::object();
  j["simulation"]["duration_orbits"] = 60;
  j["simulation"]["samples_per_orbit"] = 360;
  const config::SimulationSpec spec = config::parse_simulation(j, "eccentric");
  PeriodicAnalysisOptions po;
  po.from_equilibria = false;  // the response the simulation settles on
  const PeriodicAnalysis pa = periodic_responses(spec, po);
  ASSERT_EQ(pa.responses.size(), 1u);
  EXPECT_FALSE(pa.autonomous);
  const PeriodicResponse& r = pa.responses.front();
  EXPECT_EQ(r.orbit.verdict, equilibria::Verdict::stable);
  const Steady sim = last_orbit(simulate(spec), r.reference_L);
  const Steady per = response_stats(r);
  EXPECT_NEAR(per.mean, sim.mean, tolerance_deg);
  EXPECT_NEAR(per.p2p, sim.p2p, tolerance_deg);
  // The eccentricity is felt: a ripple the circle does not have.
  EXPECT_GT(per.p2p, 0.05);
}

TEST(MissionGeometry, SeasonResponsesMatchLongSimulationsOnThreeDates) {
  SAILCONE_RELEASE_ONLY("the season's dates in the other MissionGeometry tests");
  const config::SimulationSpec spec = config::parse_simulation(load("season-fig8-dawn-dusk.json"), "season");
  SeasonOptions o;
  o.from_jd = astro::julian_date(2027, 3, 20);
  o.to_jd = astro::julian_date(2027, 10, 16);
  o.step_days = 10.0;
  const SeasonAnalysis s = season_sweep(spec, o);
  ASSERT_GE(s.records.size(), 3u);
  bool eclipse_checked = false;
  for (const std::size_t i : {std::size_t{0}, std::size_t{9}, s.records.size() - 1}) {  // Mar 20, Jun 18, Oct 16
    const SeasonRecord& r = s.records[i];
    ASSERT_TRUE(r.found) << r.date;
    config::SimulationSpec at = spec_at_date(spec, r.jd);
    at.integration.duration_orbits = 60;
    at.integration.samples_per_orbit = 360;
    const Steady sim = last_orbit(simulate(at), s.reference_L);
    EXPECT_NEAR(r.pointing_error_mean * deg, sim.mean, tolerance_deg) << r.date;
    EXPECT_NEAR(r.pointing_error_peak_to_peak * deg, sim.p2p, tolerance_deg) << r.date;
    eclipse_checked = eclipse_checked || r.eclipse_fraction > 0.1;
  }
  EXPECT_TRUE(eclipse_checked);  // one date lies in the eclipse season
}

TEST(MissionGeometry, RaiseRateOfAFixedAttitudeIsGaussAlongTrack) {
  const config::SimulationSpec spec = config::parse_simulation(load("fig8-robust-sun-offset-spin-error.json"), "fig8");
  sim::Plant plant = spec.plant;
  plant.imperfections.sun_offset = 0.0;  // s = o, where orbit_effect applies
  const Eigen::Vector3d n = model::normal_from_angles(0.524, constants::pi);
  std::vector<periodic::ResponseSample> samples;
  const double period = 2 * constants::pi / plant.coefficients.orbit_rate;
  for (int i = 0; i < 360; ++i) samples.push_back({period * i / 360.0, 0.524, constants::pi, n, 0.0});
  const model::OrbitEffect e = model::orbit_effect(model::orbit_effect_inputs(*spec.c.design), n, model::o_hat_L);
  EXPECT_NEAR(periodic::response_raise_rate(*spec.c.design, plant, samples), e.delta_a_per_day / 1e3,
              1e-12 * std::abs(e.delta_a_per_day));
}

TEST(MissionGeometry, TheRaiseRateCountsTheSunlitTimeExactly) {
  // The audit of issue 32: 360 samples once put 0.18889 of an orbit in the shadow against the
  // cylinder's 0.18948 (0.08 % on eclipse dates). With the cells cut at the shadow's entry and
  // exit, 360 samples of a fixed attitude give the rate of 400 000 samples to 1e-5 (the cut cells
  // and the drag kink leave O(dt^2), 2.5e-6 here; the uncut count was off by 7.4e-4).
  const config::SimulationSpec spec = config::parse_simulation(load("fig8-robust-sun-offset-spin-error.json"), "fig8");
  sim::Plant plant = spec.plant;
  plant.orbit.shadow = true;
  plant.imperfections.sun_offset = 75.0 * constants::rad_per_deg;  // the sun 15 deg from the orbit plane
  const Eigen::Vector3d n = model::normal_from_angles(0.524, constants::pi);
  const double period = 2 * constants::pi / plant.coefficients.orbit_rate;
  auto rate = [&](int count) {
    std::vector<periodic::ResponseSample> samples;
    for (int i = 0; i < count; ++i) samples.push_back({period * i / count, 0.524, constants::pi, n, 0.0});
    return periodic::response_raise_rate(*spec.c.design, plant, samples);
  };
  const double dense = rate(400000);
  const double r360 = rate(360);
  EXPECT_NEAR(r360, dense, 1e-5 * std::abs(dense)) << r360 << " vs " << dense;
  // The sunlit and shadowed rates differ: the shadow matters here.
  sim::Plant lit = plant;
  lit.orbit.shadow = false;
  std::vector<periodic::ResponseSample> samples;
  for (int i = 0; i < 360; ++i) samples.push_back({period * i / 360, 0.524, constants::pi, n, 0.0});
  EXPECT_GT(std::abs(periodic::response_raise_rate(*spec.c.design, lit, samples) - dense), 1e-2 * std::abs(dense));
}

TEST(MissionGeometry, SeasonRefusesUnplacedOrbitsAndBadDates) {
  const config::SimulationSpec circle =
      config::parse_simulation(load("fig8-robust-sun-offset-spin-error.json"), "fig8");
  auto message = [](auto f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message([&] { (void)season_sweep(circle); }).find("orbit.inclination_deg"), std::string::npos);
  const config::SimulationSpec spec = config::parse_simulation(load("season-fig8-dawn-dusk.json"), "season");
  SeasonOptions o;
  o.from_jd = astro::julian_date(2049, 6, 1);  // a year on passes the ephemeris' 2050 end
  EXPECT_NE(message([&] { (void)resolved_season_dates(spec, o); }).find("(the default: a year after `from`)"),
            std::string::npos);
  o.from_jd = astro::julian_date(1949, 1, 1);
  EXPECT_NE(message([&] { (void)resolved_season_dates(spec, o); }).find("from: the solar ephemeris holds"),
            std::string::npos);
  o.from_jd = astro::julian_date(2027, 5, 1);
  o.to_jd = astro::julian_date(2027, 4, 1);
  EXPECT_NE(message([&] { (void)resolved_season_dates(spec, o); }).find("to: must be after"), std::string::npos);
  o.to_jd.reset();
  o.step_days = 0.0;
  EXPECT_NE(message([&] { (void)resolved_season_dates(spec, o); }).find("step_days: must be in"), std::string::npos);
}

}  // namespace
}  // namespace sailcone

namespace sailcone {
namespace {

TEST(MissionGeometry, ASeasonTooLongForTheLimitIsRefusedFromItsFirstDates) {
  // Issue 32 item 12: a century of daily dates ran for hours with no bound. The first dates
  // give the cost of a date (here ~1e5 right-hand sides, measured); a span that would need more
  // than simulation.max_rhs_evaluations stops after its third date with the estimate and the
  // key. The same span within the limit runs, with progress reported date by date.
  config::SimulationSpec spec = config::parse_simulation(load("season-fig8-dawn-dusk.json"), "season");
  spec.integration.max_rhs_evaluations = 2e7;
  SeasonOptions o;
  o.from_jd = astro::julian_date(2027, 3, 20);
  o.to_jd = *o.from_jd + 3650.0;  // ten years, daily: about 3.6e8
  try {
    (void)season_sweep(spec, o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("simulation.max_rhs_evaluations: this season needs about ", 0), 0u) << m;
    EXPECT_NE(m.find("3651 dates"), std::string::npos) << m;
    EXPECT_NE(m.find("shorten the span (`from`, `to`), lengthen `step_days`"), std::string::npos) << m;
  }
  o.to_jd = *o.from_jd + 4.0;
  std::vector<std::size_t> seen;
  o.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 5u);
    seen.push_back(done);
  };
  const SeasonAnalysis a = season_sweep(spec, o);
  EXPECT_EQ(a.records.size(), 5u);
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
}

TEST(MissionGeometry, ANrlmsise00ProfileGivesEachDateItsOwnDensity) {
  // The dawn-dusk season with the density from the shipped predicted activity: each date's plant
  // carries the density along the orbit at that date's activity and geometry; the sweep's dates
  // must lie inside the table, refused before anything runs.
  json j = load("season-fig8-dawn-dusk.json");
  j["environment"] = {{"atmosphere", "nrlmsise00"}, {"solar_activity", {{"profile", "predicted"}}}};
  const config::SimulationSpec spec = config::parse_simulation(j, "season-msis");
  const double jan = astro::julian_date(2028, 1, 1), jul = astro::julian_date(2033, 7, 1);
  const sim::Plant a = plant_at_date(spec, jan, "from");
  const sim::Plant b = plant_at_date(spec, jul, "to");
  ASSERT_TRUE(a.orbit.density_profile && b.orbit.density_profile);
  const auto profile = atmosphere::predicted_solar_activity_profile();
  EXPECT_EQ(a.orbit.density_profile->activity.f107, atmosphere::solar_activity_at(*profile, jan, "k").f107);
  EXPECT_EQ(b.orbit.density_profile->activity.f107, atmosphere::solar_activity_at(*profile, jul, "k").f107);
  // 2033-07 is near the next predicted maximum, 2028-01 in the decline: more drag later
  EXPECT_GT(b.orbit.density_profile->mean, a.orbit.density_profile->mean);
  // the torque coefficients stay the case's: the drag scales by rho(M) / rho_case at each date
  EXPECT_EQ(a.coefficients.tau_am, spec.plant.coefficients.tau_am);
  SeasonOptions o;
  o.from_jd = astro::julian_date(2041, 6, 1);
  try {
    (void)resolved_season_dates(spec, o);
    ADD_FAILURE() << "a year past the table's end was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("to: the date 2042-06-01", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("environment.solar_activity.profile"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sailcone

namespace sailcone {
namespace {

TEST(MissionGeometry, AContinuedDateEqualsTheSameDateRunAlone) {
  // Issue 32 item 1: with NRLMSISE-00 and a profile, the date reached by continuation from the
  // previous one must be computed with its own activity and density (the substeps once kept
  // the epoch's). The second date's response of a two-date sweep is solved again from scratch
  // with that date's plant alone: the same response to 1e-8 deg; with the epoch's density
  // instead, another one (so the check can fail).
#ifdef SAILCONE_SANITIZED_TESTS
  GTEST_SKIP() << "14 s in Release (NRLMSISE-00 along the orbit); the season's code paths run under the sanitizers in "
                  "the other season tests";
#endif
  nlohmann::json j = load("season-fig8-dawn-dusk.json");
  j["environment"] = {{"atmosphere", "nrlmsise00"}, {"solar_activity", {{"profile", "predicted"}}}};
  const config::SimulationSpec spec = config::parse_simulation(j, "season-msis");
  SeasonOptions two;
  two.from_jd = astro::julian_date(2028, 1, 1);
  two.to_jd = astro::julian_date(2028, 3, 1);
  two.step_days = 60.0;
  const SeasonAnalysis a = season_sweep(spec, two);
  ASSERT_EQ(a.records.size(), 2u);
  const SeasonRecord& x = a.records.back();
  ASSERT_TRUE(x.found);
  ASSERT_TRUE(x.activity);
  EXPECT_NE(a.records.front().density, x.density);  // the two dates' densities differ
  const sim::Plant own = plant_at_date(spec, *two.to_jd, "to");
  EXPECT_EQ(own.orbit.density_profile->mean, x.density);
  auto stats = [&](const sim::Plant& p) {
    const periodic::ForcedSystem sys(p);
    const periodic::PeriodicOrbit o = periodic::refine_periodic_orbit(sys, x.orbit.nodes);
    EXPECT_TRUE(o.converged());
    return periodic::pointing_statistics(periodic::sample_response(sys, o, a.reference_L));
  };
  const periodic::PointingStatistics alone = stats(own);
  EXPECT_NEAR(x.pointing_error_mean * deg, alone.mean * deg, 1e-8);
  EXPECT_NEAR(x.pointing_error_peak_to_peak * deg, alone.peak_to_peak * deg, 1e-8);
  sim::Plant epoch = own;
  epoch.orbit.density_profile = spec.plant.orbit.density_profile;
  const periodic::PointingStatistics wrong = stats(epoch);
  EXPECT_GT(std::abs(wrong.peak_to_peak - alone.peak_to_peak) * deg, 1e-6);
}

// A control torque tilted away from n (Fig. 10's full misalignment) makes every date's response
// quasi-periodic: the season follows its invariant torus. Checked against what does not share
// the season's torus path: on two dates (one in the eclipse season) the long simulation of the
// full rigid body at that date's plant (api/quasi_periodic_response: windows of pointing-error
// statistics, converged), and its raising rate averaged over the simulation's last window.
TEST(MissionGeometry, ATiltedTorquesSeasonFollowsTheTorusAndMatchesLongSimulations) {
  SAILCONE_RELEASE_ONLY("a torus per date and two long simulations");
  const config::SimulationSpec spec = config::parse_simulation(load("season-fig10-dawn-dusk.json"), "season");
  SeasonOptions o;
  o.from_jd = astro::julian_date(2027, 5, 19);
  o.to_jd = astro::julian_date(2027, 6, 18);
  o.step_days = 15.0;
  const SeasonAnalysis s = season_sweep(spec, o);
  ASSERT_TRUE(s.quasi_periodic);
  EXPECT_NE(s.quasi_periodic_reason.find("misalign_tilt_deg"), std::string::npos) << s.quasi_periodic_reason;
  ASSERT_EQ(s.records.size(), 3u);
  for (const std::size_t i : {std::size_t{0}, std::size_t{2}}) {  // May 19 (eclipse 0.12), Jun 18 (0.19)
    const SeasonRecord& r = s.records[i];
    ASSERT_TRUE(r.found) << r.date;
    ASSERT_TRUE(r.torus.has_value()) << r.date;
    EXPECT_EQ(r.torus->termination, periodic::TorusTermination::converged) << r.torus->message;
    EXPECT_GT(r.eclipse_fraction, 0.1) << r.date;
    const config::SimulationSpec at = spec_at_date(spec, r.jd);
    QuasiPeriodicOptions qo;
    qo.torus = false;  // the long simulation alone: the cross-check
    const QuasiPeriodicResponse q = quasi_periodic_response(at, qo);
    ASSERT_TRUE(q.converged) << r.date;
    // [rad] Measured: 5e-6 in the mean, 4e-5 in the maximum and 5e-5 in the peak-to-peak (the
    // long simulation's are over the spin phases and sample instants its 40 orbits met; the
    // eclipse gives a 6 deg ripple here).
    EXPECT_NEAR(r.pointing_error_mean, q.pointing_error_mean, 5e-5) << r.date;
    EXPECT_NEAR(r.pointing_error_max, q.pointing_error_max, 2e-4) << r.date;
    EXPECT_NEAR(r.pointing_error_peak_to_peak, q.pointing_error_peak_to_peak, 2e-4) << r.date;
    EXPECT_TRUE(r.stable);
    EXPECT_EQ(q.verdict, QuasiPeriodicVerdict::stable);
    // The raising rate: Gauss' rate over the long simulation's last window (20 orbits), each
    // sample standing for its cell of time, as in the periodic engine.
    std::vector<periodic::ResponseSample> samples;
    for (const sim::Sample& x : q.last_window) samples.push_back({x.t, x.beta, x.phi, x.snapshot.n_L, 0.0});
    const double sim_rate = periodic::response_raise_rate(*spec.c.design, at.plant, samples);
    // Measured 1.6e-5 and 1.1e-4 relative: 20 orbits of a two-frequency motion.
    EXPECT_NEAR(r.raise_rate_km_per_day, sim_rate, 5e-4 * std::abs(sim_rate)) << r.date;
    EXPECT_LT(r.raise_rate_km_per_day, 0.0);
  }
}

// At zero tilt the torus is the periodic response, the same for every spin phase: a season made
// to follow tori (the start given as a torus) has the periodic season's numbers, from another
// engine (the full rigid body's once-per-orbit map, not the reduced dynamics' shooting).
TEST(MissionGeometry, ASeasonOfToriAtZeroTiltIsThePeriodicSeason) {
  SAILCONE_RELEASE_ONLY("a torus per date");
  config::SimulationSpec spec = config::parse_simulation(load("season-fig10-dawn-dusk.json"), "season");
  spec.plant.imperfections.misalign_tilt = 0.0;
  SeasonOptions o;
  o.from_jd = astro::julian_date(2027, 5, 19);
  o.to_jd = astro::julian_date(2027, 8, 17);
  o.step_days = 30.0;
  const SeasonAnalysis periodic_season = season_sweep(spec, o);
  ASSERT_FALSE(periodic_season.quasi_periodic);
  // The periodic engine's 360 samples a period for the statistics and the raising rate (the
  // torus's default is 100): the shadow's cut cells then weigh the same instants.
  o.torus.samples_per_orbit = static_cast<double>(o.solver.samples);
  const season::StartFinder torus_start = [&](const config::SimulationSpec& first) {
    QuasiPeriodicOptions qo;
    qo.torus_options = o.torus;
    const QuasiPeriodicResponse q = quasi_periodic_response(first, qo);
    season::SeasonStart st;
    st.quasi_periodic = true;
    st.quasi_periodic_reason = "the test's";
    st.period = periodic_season.period;
    st.torus = q.torus;
    st.reference_L = periodic_season.reference_L;  // the same reference for both seasons
    st.reference_source = "the periodic season's";
    st.start = "the test's torus";
    return st;
  };
  const SeasonAnalysis tori = season::season_sweep(spec, o, torus_start);
  ASSERT_TRUE(tori.quasi_periodic);
  ASSERT_EQ(tori.records.size(), periodic_season.records.size());
  ASSERT_EQ(tori.records.size(), 4u);
  for (std::size_t i = 0; i < tori.records.size(); ++i) {
    const SeasonRecord& t = tori.records[i];
    const SeasonRecord& p = periodic_season.records[i];
    ASSERT_TRUE(t.found && p.found) << p.date;
    ASSERT_TRUE(t.torus.has_value());
    // [rad] The same 360 instants of the same motion by two integrations: measured within 1.2e-11
    // (and the raising rate within 1.2e-11 km/day).
    EXPECT_NEAR(t.pointing_error_mean, p.pointing_error_mean, 1e-9) << p.date;
    EXPECT_NEAR(t.pointing_error_max, p.pointing_error_max, 1e-9) << p.date;
    EXPECT_NEAR(t.cone_mean, p.cone_mean, 1e-9) << p.date;
    EXPECT_NEAR(t.raise_rate_km_per_day, p.raise_rate_km_per_day, 1e-9 * std::abs(p.raise_rate_km_per_day)) << p.date;
    EXPECT_EQ(t.stable, p.stable) << p.date;
    // exp(largest normal exponent) against max |mu|: a complex pair's exponents converge to
    // about 2e-5 in 40000 iterates (measured 2.0e-5 to 2.1e-5 here).
    EXPECT_NEAR(std::log(season::record_max_multiplier_modulus(t)), std::log(season::record_max_multiplier_modulus(p)),
                6e-5)
        << p.date;
    EXPECT_EQ(season::record_verdict(t), season::record_verdict(p)) << p.date;
  }
  EXPECT_EQ(tori.events.size(), periodic_season.events.size());
}

}  // namespace
}  // namespace sailcone
