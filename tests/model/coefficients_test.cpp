// Mass properties, orbit and moment coefficients of the paper example (Sec. V.B) against
// the independent derivation in tools/paper_example_reference.py.
#include "sailcone/model/coefficients.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sailcone/config/case_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/model/derived.hpp"
#include "support/paper_reference.hpp"

namespace sailcone::model {
namespace {

namespace ref = test::paper;

TEST(Coefficients, PaperExampleMassPropertiesPlateAndBus) {
  // Sec. II.B: flat square plate (I_n = m a^2/6) plus a point-mass bus on the normal axis.
  const auto c = config::default_case();
  const auto mp = plate_and_bus_mass_properties(c.design->sailcraft);
  EXPECT_NEAR(mp.inertia_normal, ref::inertia_normal, 1e-12 * ref::inertia_normal);
  EXPECT_NEAR(mp.inertia_transverse, ref::inertia_transverse, 1e-12 * ref::inertia_transverse);
  EXPECT_DOUBLE_EQ(mp.total_mass, 3.0);  // "total mass of 3 kg"
  // r_c = 9.5 cm: m_bus d = M r_c.
  EXPECT_NEAR(mp.bus_position * 1.3 / 3.0, 0.095, 1e-15);
}

TEST(Coefficients, PaperExampleOrbit700km) {
  const auto c = config::default_case();
  const auto orb = circular_orbit(c.design->orbit);
  EXPECT_NEAR(orb.orbit_rate, ref::orbit_rate, 1e-12 * ref::orbit_rate);
  EXPECT_NEAR(orb.speed, ref::orbit_speed, 1e-9);
  EXPECT_NEAR(orb.period, 2.0 * constants::pi / ref::orbit_rate, 1e-9);
}

TEST(Coefficients, PaperExampleCalibratedMomentCoefficients) {
  // docs/corrections.md §14: tau_am and tau_sm fixed by the paper's three facts; the config's rho and f_s
  // (printed to 17 digits by the script) must reproduce them.
  const auto k = config::default_case().coefficients;
  EXPECT_NEAR(k.tau_am, ref::tau_am, 1e-12 * ref::tau_am);
  EXPECT_NEAR(k.tau_sm, ref::tau_sm, 1e-12 * ref::tau_sm);
  EXPECT_NEAR(k.tau_gm(), ref::tau_gm, 1e-12 * ref::tau_gm);
}

TEST(Coefficients, MomentCoefficientFormulas) {
  // Eq. (17): tau_am = 1/2 r_c rho C_D v^2 A_s; Eq. (19): tau_sm = r_c (1 - f_s) P A_s.
  Design d{};
  d.sailcraft = {10.0, 1.0, 1.0, 0.2, 2.0, 0.25, std::nullopt, std::nullopt};
  d.orbit = {500e3, constants::earth_mu, constants::earth_radius, 0.0, 0.0, std::nullopt};
  d.environment = {1e-12, 4.5e-6, std::nullopt, true};
  const auto k = coefficients_from_design(d);
  const double a = constants::earth_radius + 500e3;
  const double v2 = constants::earth_mu / a;
  EXPECT_NEAR(k.tau_am, 0.5 * 0.2 * 1e-12 * 2.0 * v2 * 10.0, 1e-24);
  EXPECT_NEAR(k.tau_sm, 0.2 * 0.75 * 4.5e-6 * 10.0, 1e-20);
  EXPECT_NEAR(k.orbit_rate, std::sqrt(constants::earth_mu / (a * a * a)), 1e-18);
}

TEST(Coefficients, ExplicitInertiaOverridesTheModel) {
  Design d = config::default_case().design.value();
  d.sailcraft.inertia_normal = 20.0;
  d.sailcraft.inertia_transverse = 11.0;
  const auto k = coefficients_from_design(d);
  EXPECT_EQ(k.inertia_normal, 20.0);
  EXPECT_EQ(k.inertia_transverse, 11.0);
  EXPECT_DOUBLE_EQ(k.tau_gm(), k.orbit_rate * k.orbit_rate * 9.0);
}

TEST(Coefficients, DerivedRatiosToTorqueScale) {
  const auto c = config::default_case();
  const auto d = derive_quantities(c.design, c.coefficients);
  const double s = ref::orbit_rate * ref::orbit_rate * ref::inertia_normal;
  EXPECT_NEAR(d.torque_scale, s, 1e-12 * s);
  EXPECT_NEAR(d.tau_am_ratio, ref::tau_am / s, 1e-12);
  EXPECT_NEAR(d.tau_sm_ratio, ref::tau_sm / s, 1e-12);
  EXPECT_NEAR(d.tau_gm_ratio, 1.0 - ref::inertia_transverse / ref::inertia_normal, 1e-12);
  ASSERT_TRUE(d.orbit.has_value());
  EXPECT_NEAR(d.orbit->radius, constants::earth_radius + 700e3, 1e-6);
}

}  // namespace
}  // namespace sailcone::model
