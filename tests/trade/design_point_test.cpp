// One design point (trade/design_point): the invariants of what it reports, checked with
// tools that do not share its closed forms.
#include "sailcone/trade/design_point.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/atmosphere/solar_activity.hpp"
#include "sailcone/control/min_gain.hpp"
#include "sailcone/model/sun.hpp"
#include "sailcone/model/torques.hpp"
#include "trade/trade_fixture.hpp"

namespace sailcone::trade {
namespace {

TEST(DesignPoint, EveryEquilibriumBalancesTheFullTorque) {
  // Residual of Eq. (16) with the environment torques of Eqs. (17)-(23), at every point.
  // Tolerance 1e-12 of omega_o^2 I_n: rounding of the closed-form beta (Eqs. 28-30).
  const config::TradeConfig tc = test::small_trade(6, 5);
  for (std::size_t i = 0; i < point_count(tc.spec); ++i) {
    const DesignPointResult r = evaluate_design_point(tc.spec, i);
    ASSERT_TRUE(r.error.empty()) << r.error;
    EXPECT_EQ(r.method, "closed_form");
    ASSERT_GE(r.equilibria.size(), 2u);
    const double w = r.point.spin_ratio * r.coefficients.orbit_rate;
    for (const EquilibriumOutcome& e : r.equilibria) {
      const double res = model::equilibrium_residual_L(r.coefficients, e.n_L, w, Eigen::Vector3d(0, 0, 1)).norm();
      EXPECT_LT(res, 1e-12 * r.coefficients.torque_scale()) << i << " " << e.id;
    }
  }
}

TEST(DesignPoint, BestRaisingIsStableRaisingAndFastest) {
  const config::TradeConfig tc = test::small_trade(6, 5);
  std::size_t with_best = 0;
  for (std::size_t i = 0; i < point_count(tc.spec); ++i) {
    const DesignPointResult r = evaluate_design_point(tc.spec, i);
    double fastest = 0.0;
    for (const EquilibriumOutcome& e : r.equilibria) {
      if (e.verdict == equilibria::Verdict::stable && e.effect.along_track_total > 0.0) {
        fastest = std::max(fastest, e.effect.semimajor_rate);
      }
    }
    if (fastest == 0.0) {
      EXPECT_FALSE(r.best_raising) << i;
      continue;
    }
    ++with_best;
    ASSERT_TRUE(r.best_raising);
    EXPECT_EQ(r.equilibria[*r.best_raising].effect.semimajor_rate, fastest);
    EXPECT_EQ(r.stable_class(), r.equilibria[*r.best_raising].id);
  }
  EXPECT_GT(with_best, 0u);  // the study has raising designs (high altitude, little drag)
}

TEST(DesignPoint, KnownMapCellAgainstADirectMinGainRun) {
  // Cell (800 km, r_c = 0.155 m): the numerical engine's k_min (where the Hessian of
  // V_2 + Psi_c turns positive definite, control/min_gain) matches the cell's closed form
  // to 1e-6 relative, and the cell's spin is the one the target needs.
  const config::TradeConfig tc = test::small_trade(6, 5);
  const std::size_t index = 3 * 5 + 3;
  const DesignPointResult r = evaluate_design_point(tc.spec, index);
  ASSERT_DOUBLE_EQ(r.point.design.orbit.altitude, 800e3);
  ASSERT_NEAR(r.point.design.sailcraft.cm_offset, 0.155, 1e-15);
  ASSERT_TRUE(r.target);
  ASSERT_TRUE(r.target->error.empty());
  control::TargetSpec spec;
  spec.type = equilibria::EquilibriumType::iii_a_2;
  spec.beta = 30.0 * 3.141592653589793 / 180.0;
  const control::Target t = control::resolve_target(r.coefficients, model::SunDirection::orbit_normal, spec);
  const control::MinGainResult g = control::min_gain(r.coefficients, model::SunDirection::orbit_normal, t, 3e-3);
  EXPECT_TRUE(g.agree);
  EXPECT_NEAR(r.target->spin_ratio, t.omega_n / r.coefficients.orbit_rate, 1e-12);
  const double scale = std::max(r.target->k_min, 1e-9 * r.coefficients.torque_scale());
  EXPECT_NEAR(r.target->k_min, g.k_min_hessian, 1e-6 * scale);
  EXPECT_NEAR(r.target->k_min, g.k_min_eigen, 1e-6 * scale);
  EXPECT_GT(r.target->k_min, 0.0);
}

TEST(DesignPoint, SunOffTheNormalUsesTheNumericalEngine) {
  nlohmann::json j = test::small_trade_json(2, 2);
  j["trade"]["sweep"]["cm_offset"] = 0.095;
  j["sun_direction"] = "anti_orbit_normal";
  j["trade"].erase("target");
  j["trade"]["sweep"].erase("target_beta_deg");
  const config::TradeConfig tc = config::parse_trade(j, "t");
  const DesignPointResult r = evaluate_design_point(tc.spec, 0);
  EXPECT_EQ(r.method, "numerical");
  ASSERT_FALSE(r.equilibria.empty());
  const double w = r.point.spin_ratio * r.coefficients.orbit_rate;
  for (const EquilibriumOutcome& e : r.equilibria) {
    EXPECT_LT(model::equilibrium_residual_L(r.coefficients, e.n_L, w, Eigen::Vector3d(0, 0, -1)).norm(),
              1e-8 * r.coefficients.torque_scale());
  }
}

}  // namespace
}  // namespace sailcone::trade

namespace sailcone::trade {
namespace {

TEST(DesignPoint, SolarActivityAxisAndRobustGainPerPoint) {
  // trade.sweep.f107 moves the NRLMSISE-00 density (tau_am rises with the flux); trade.uncertainty
  // gives each point's target its robust k_min over the box read around that point, no lower than
  // the point's own k_min, and the same as a direct robust search on that point's case.
  nlohmann::json j = test::small_trade_json(1, 1);
  j["environment"] = {{"atmosphere", "nrlmsise00"}, {"solar_activity", {{"level", "mean"}}}};
  j["trade"]["sweep"].erase("altitude");
  j["trade"]["sweep"].erase("cm_offset");
  j["trade"]["sweep"]["f107"] = {80.0, 200.0};
  j["trade"]["uncertainty"] = {{"box", {{"sailcraft", {{"cm_offset", {{"relative", 0.1}}}}}}},
                               {"pointing_tolerance_deg", 5.0}};
  const config::TradeConfig tc = config::parse_trade(j, "t");
  ASSERT_TRUE(tc.spec.robust);
  const DesignPointResult lo = evaluate_design_point(tc.spec, 0);
  const DesignPointResult hi = evaluate_design_point(tc.spec, 1);
  ASSERT_TRUE(lo.error.empty()) << lo.error;
  EXPECT_EQ(lo.point.design.environment.atmosphere->nrlmsise->activity.f107, 80.0);
  EXPECT_EQ(hi.point.design.environment.atmosphere->nrlmsise->activity.f107a, 200.0);
  EXPECT_EQ(hi.point.design.environment.atmosphere->nrlmsise->activity.ap, 15.0);  // the base level's
  EXPECT_GT(hi.coefficients.tau_am, 5.0 * lo.coefficients.tau_am);
  for (const DesignPointResult* r : {&lo, &hi}) {
    ASSERT_TRUE(r->target && r->target->robust);
    const RobustOutcome& ro = *r->target->robust;
    ASSERT_TRUE(ro.error.empty()) << ro.error;
    EXPECT_TRUE(ro.found);
    EXPECT_TRUE(ro.confirmed);
    EXPECT_GE(ro.gain, r->target->k_min);
    ASSERT_EQ(ro.worst_point.size(), 1u);
    EXPECT_EQ(ro.worst_point[0].first, "sailcraft.cm_offset");
  }
}

TEST(DesignPoint, AProfileOfActivityIsReadAtEachPointsEpoch) {
  // The shipped prediction as a trade axis through the epoch: each point's activity is the
  // profile's at its own date; an epoch outside the table is refused when the config is read.
  nlohmann::json j = test::small_trade_json(1, 1);
  j["orbit"] = {{"altitude", 700e3}, {"inclination", "sun_synchronous"}, {"ltan_hours", 18.0}, {"epoch", "2030-01-01"}};
  j["environment"] = {{"atmosphere", "nrlmsise00"}, {"solar_activity", {{"profile", "predicted"}}}};
  j["trade"]["sweep"].erase("altitude");
  j["trade"]["sweep"].erase("cm_offset");
  j["trade"]["sweep"]["epoch"] = {"2030-01-01", "2034-06-01"};
  j["trade"]["season"] = {{"step_days", 120}};
  const config::TradeConfig tc = config::parse_trade(j, "t");
  const auto profile = atmosphere::predicted_solar_activity_profile();
  for (std::size_t i = 0; i < 2; ++i) {
    const DesignPoint p = design_point(tc.spec, i);
    ASSERT_TRUE(p.design.environment.atmosphere->nrlmsise);
    EXPECT_EQ(p.design.environment.atmosphere->nrlmsise->activity.f107,
              atmosphere::solar_activity_at(*profile, p.design.orbit.placement->epoch_jd, "k").f107);
  }
  j["trade"]["sweep"]["epoch"] = {"2030-01-01", "2045-06-01"};
  try {
    (void)config::parse_trade(j, "t");
    ADD_FAILURE() << "an epoch past the profile was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("trade.sweep.epoch: the date 2045-06-01T00:00:00Z is outside", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace sailcone::trade
