// Torque profile (trade/torque_profile): crossovers where the coefficients are equal, and
// the Sec. I statement that the three torques are comparable near 700 km.
#include "sailcone/trade/torque_profile.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::trade {
namespace {

TEST(TorqueProfile, CrossoversAreWhereTheCoefficientsMeet) {
  nlohmann::json j = nlohmann::json::parse(config::embedded_default_config());
  j["environment"] = {{"atmosphere", "vallado"}};
  const model::Case c = config::parse_case(j, "t");
  const TorqueProfile p = torque_profile(*c.design, 150e3, 1000e3, 171);
  ASSERT_TRUE(p.density_from_model);
  ASSERT_FALSE(p.crossovers.empty());
  const auto& s = c.design->sailcraft;
  for (const Crossover& x : p.crossovers) {
    // Recomputed here from Eqs. (17), (19) and the Vallado band, not through the library.
    const double a = constants::earth_radius + x.altitude;
    const double v2 = constants::earth_mu / a;
    const auto* row = &atmosphere::vallado_table()[0];
    for (const auto& r : atmosphere::vallado_table()) {
      if (r.base_altitude <= x.altitude) row = &r;
    }
    const double rho = row->density * std::exp(-(x.altitude - row->base_altitude) / row->scale_height);
    const double tau_am = 0.5 * s.cm_offset * rho * s.drag_coefficient * v2 * s.sail_area;
    const double tau_sm = s.cm_offset * (1.0 - s.specular_fraction) * 4.56e-6 * s.sail_area;
    // Tolerance 1e-6: the bisection stops at 1e-6 m in altitude, and tau_am changes by
    // dh / H ~ 1e-11 over it; the margin covers the Vallado band edge.
    if (x.pair == "aero=solar") {
      EXPECT_NEAR(tau_am / tau_sm, 1.0, 1e-6) << x.altitude;
    }
  }
}

TEST(TorqueProfile, PaperDesignTorquesComparableNear700km) {
  // Sec. I: for the paper's design, aerodynamic, solar and gravity-gradient torques are of
  // one size near 700 km. With the Harris-Priester orbit-averaged density the crossovers
  // fall within 600-800 km (measured: 664 and 728 km).
  nlohmann::json j = nlohmann::json::parse(config::embedded_default_config());
  j["environment"] = {{"atmosphere", "harris_priester_orbit_average"}};
  const model::Case c = config::parse_case(j, "t");
  const TorqueProfile p = torque_profile(*c.design, 150e3, 1000e3, 171);
  int near700 = 0;
  for (const Crossover& x : p.crossovers) {
    if (x.altitude > 600e3 && x.altitude < 800e3) ++near700;
  }
  EXPECT_GE(near700, 2);
}

}  // namespace
}  // namespace sailcone::trade
