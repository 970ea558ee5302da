// The orbit angles where the attitude equations are not smooth in time (model/time_breaks):
// the cylinder shadow's ends against their closed form, a density profile's samples, and the
// pieces an integration is cut into (every 2 pi_tb, each with its side of the shadow).
#include "sailcone/model/time_breaks.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "sailcone/constants.hpp"

namespace sailcone::model {
namespace {

constexpr double pi_tb = constants::pi;
constexpr double w_o = 1.0e-3;  // [rad/s] any mean motion: the angles are mean anomalies

OrbitMotion shadowed_circle() {
  OrbitMotion o;
  o.shadow = true;
  o.semi_major_axis = 7078e3;
  o.body_radius = 6378e3;
  return o;
}

TEST(TimeBreaks, LightSwitchesAreTheCylinderShadowsEntryAndExit) {
  // The circle at a = 7078 km, R = 6378 km, the sun at d = 80 deg from the orbit normal toward
  // x_A. With r = (cos u, sin u, 0) and s = (sin d, 0, cos d) in A, the cylinder shadow is
  // r.s < 0 and a sqrt(1 - (r.s)^2) < R: |cos u| sin d > sqrt(1 - (R/a)^2) with cos u < 0, the
  // arc pi_tb -+ u_e, cos u_e = sqrt(1 - (R/a)^2) / sin d.
  OrbitMotion o = shadowed_circle();
  const double a = o.semi_major_axis, r = o.body_radius, d = 80.0 * pi_tb / 180.0;
  const TimeBreaks b(o, sun_A(o, d), w_o);
  const double u_e = std::acos(std::sqrt(1.0 - (r / a) * (r / a)) / std::sin(d));
  ASSERT_EQ(b.light_switches().size(), 2u);
  EXPECT_NEAR(b.light_switches()[0], pi_tb - u_e, 1e-12);
  EXPECT_NEAR(b.light_switches()[1], pi_tb + u_e, 1e-12);
  for (const double s : b.light_switches()) {
    EXPECT_NE(b.shadowed(s - 1e-9), b.shadowed(s + 1e-9)) << s;
  }
  EXPECT_TRUE(b.shadowed(pi_tb));
  EXPECT_FALSE(b.shadowed(0.0));
  EXPECT_EQ(b.breaks(), b.light_switches());
  EXPECT_TRUE(b.smooth_between());
  // The sun on the normal: never a shadow, and none without the switch.
  EXPECT_TRUE(TimeBreaks(o, sun_A(o, 0.0), w_o).light_switches().empty());
  o.shadow = false;
  EXPECT_TRUE(TimeBreaks(o, sun_A(o, d), w_o).light_switches().empty());
}

TEST(TimeBreaks, PiecesEndOnEveryBreakOfEveryOrbitAndHoldTheirSideOfTheShadow) {
  const OrbitMotion o = shadowed_circle();
  const TimeBreaks b(o, sun_A(o, 80.0 * pi_tb / 180.0), w_o);
  const double s0 = b.light_switches()[0], s1 = b.light_switches()[1];
  // From just after the first orbit's exit to the middle of the third orbit: the breaks of
  // the second and third orbits inside, in order.
  const double u0 = s1 + 0.1, u1 = 4.0 * pi_tb + pi_tb;
  const auto pieces = b.pieces(u0, u1);
  ASSERT_EQ(pieces.size(), 4u);
  EXPECT_EQ(pieces.front().u0, u0);
  EXPECT_EQ(pieces.back().u1, u1);
  EXPECT_NEAR(pieces[0].u1, 2.0 * pi_tb + s0, 1e-12);
  EXPECT_NEAR(pieces[1].u1, 2.0 * pi_tb + s1, 1e-12);
  EXPECT_NEAR(pieces[2].u1, 4.0 * pi_tb + s0, 1e-12);
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) EXPECT_EQ(pieces[i].u1, pieces[i + 1].u0);
  EXPECT_EQ(pieces[0].light, Light::lit);
  EXPECT_EQ(pieces[1].light, Light::shadowed);
  EXPECT_EQ(pieces[2].light, Light::lit);
  EXPECT_EQ(pieces[3].light, Light::shadowed);
  // Nothing inside: one piece, the light from the geometry.
  const auto one = b.pieces(0.1, 0.2);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].light, Light::geometry);
  // A break on an end is not a cut.
  EXPECT_EQ(b.pieces(s0, s1).size(), 1u);
}

TEST(TimeBreaks, ADensityProfilesSamplesAreBreaksAndAnEllipseThroughAnAltitudeTableIsNotSmooth) {
  OrbitMotion o;
  auto profile = std::make_shared<atmosphere::OrbitDensityProfile>();
  for (int k = 0; k < 12; ++k) profile->log_density.push_back(std::log(1e-13) + 0.5 * std::sin(k));
  o.density_profile = profile;
  o.reference_density = 1e-13;
  const TimeBreaks b(o, sun_A(o, 0.0), w_o);
  ASSERT_EQ(b.breaks().size(), 12u);
  for (int k = 0; k < 12; ++k) EXPECT_DOUBLE_EQ(b.breaks()[static_cast<std::size_t>(k)], 2.0 * pi_tb * k / 12.0);
  EXPECT_TRUE(b.smooth_between());
  // The profile scaled away (the continuation's start): no breaks.
  o.density_variation = 0.0;
  EXPECT_TRUE(TimeBreaks(o, sun_A(o, 0.0), w_o).breaks().empty());
  // An ellipse through an altitude-tabulated model: its kinks are not worked out.
  OrbitMotion e;
  e.eccentricity = 0.05;
  e.semi_major_axis = 7078e3;
  e.body_radius = 6378e3;
  e.atmosphere = atmosphere::AtmosphereSpec{};
  e.reference_density = 1e-13;
  EXPECT_FALSE(TimeBreaks(e, sun_A(e, 0.0), w_o).smooth_between());
  e.atmosphere.reset();
  EXPECT_TRUE(TimeBreaks(e, sun_A(e, 0.0), w_o).smooth_between());
}

}  // namespace
}  // namespace sailcone::model
