// A mission's orbit over a year: a sun-synchronous node keeps its local time (its offset from
// the mean sun stays fixed as J2 turns it), a dawn-dusk orbit keeps the sun within about 30 deg
// of its normal while a 24 deg orbit (LightSail 2's) sees every angle, the local time places
// the node (noon: toward the mean sun), and the angle and eclipse fraction agree with their
// definitions from the vectors.
#include "sailcone/astro/mission_orbit.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/eclipse.hpp"
#include "sailcone/astro/orbit_precession.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::astro {
namespace {

constexpr double mdeg = constants::rad_per_deg;

MissionOrbit orbit(double altitude, double inclination, double raan, double epoch) {
  return {altitude, inclination, raan, epoch, constants::earth_mu, constants::earth_radius, constants::earth_j2};
}

TEST(MissionOrbit, SunSynchronousNodeKeepsItsLocalTime) {
  const double epoch = julian_date(2025, 1, 1);
  const double h = 700e3;
  const double i = sun_synchronous_inclination(
      {constants::earth_radius + h, 0.0, constants::earth_mu, constants::earth_radius, constants::earth_j2});
  const MissionOrbit o = orbit(h, i, raan_from_ltan(18.0, epoch), epoch);
  double lo = 1e9, hi = -1e9;
  for (int day = 0; day <= 365; day += 5) {
    const double jd = epoch + day;
    const SeasonGeometry g = season_geometry(o, jd);
    const double offset = std::remainder(g.raan - mean_sun_right_ascension(jd), 2.0 * constants::pi);
    EXPECT_NEAR(offset, 90.0 * mdeg, 1e-5) << day;  // 18:00 LTAN: the node 90 deg east of the mean sun
    lo = std::min(lo, g.sun_angle_to_orbit_normal);
    hi = std::max(hi, g.sun_angle_to_orbit_normal);
    // The angle is the one between the vectors; the eclipse fraction the closed form's.
    EXPECT_NEAR(g.sun_angle_to_orbit_normal, std::acos(g.h_ECI.dot(g.s_ECI)), 1e-12);
    EXPECT_DOUBLE_EQ(g.eclipse_fraction,
                     cylindrical_eclipse_fraction(constants::earth_radius + h, g.beta, constants::earth_radius));
  }
  // A dawn-dusk orbit keeps the sun near its normal: within obliquity plus (i - 90 deg), about 32 deg.
  EXPECT_LT(hi, 33.0 * mdeg);
  EXPECT_GT(hi, 25.0 * mdeg);
}

TEST(MissionOrbit, ALowInclinationOrbitSweepsWideAngles) {
  // LightSail 2: 720 km at 24 deg; its node drifts about -4.5 deg/day, a full turn in ~80 days,
  // so within each turn the sun's angle to the normal swings by about twice the inclination, and
  // over a year (the sun's declination +-23.4 deg) from about 43 deg to about 137 deg.
  const double epoch = julian_date(2025, 1, 1);
  const MissionOrbit o = orbit(720e3, 24.0 * mdeg, 0.0, epoch);
  double lo = 1e9, hi = -1e9;
  double lo80 = 1e9, hi80 = -1e9;
  for (int day = 0; day <= 365; ++day) {
    const SeasonGeometry g = season_geometry(o, epoch + day);
    lo = std::min(lo, g.sun_angle_to_orbit_normal);
    hi = std::max(hi, g.sun_angle_to_orbit_normal);
    if (day <= 80)
      lo80 = std::min(lo80, g.sun_angle_to_orbit_normal), hi80 = std::max(hi80, g.sun_angle_to_orbit_normal);
  }
  EXPECT_GT(hi80 - lo80, 40.0 * mdeg);
  EXPECT_LT(lo, 50.0 * mdeg);
  EXPECT_GT(hi, 110.0 * mdeg);
}

TEST(MissionOrbit, LocalTimePlacesTheNode) {
  const double jd = julian_date(2025, 3, 20, 12);
  EXPECT_NEAR(std::remainder(raan_from_ltan(12.0, jd) - mean_sun_right_ascension(jd), 2 * constants::pi), 0.0, 1e-12);
  EXPECT_NEAR(std::remainder(raan_from_ltan(6.0, jd) - mean_sun_right_ascension(jd), 2 * constants::pi), -90.0 * mdeg,
              1e-12);
  // At the March equinox the mean sun is near RA 0 (within the equation of time, ~2 deg).
  EXPECT_NEAR(std::remainder(mean_sun_right_ascension(jd), 2 * constants::pi), 0.0, 3.0 * mdeg);
}

TEST(MissionOrbit, EclipseEntryAndExitAreWhereTheShadowTestChanges) {
  // A dawn-dusk orbit at 700 km in the June eclipse season; entry and exit against the shadow
  // test sampled every 0.01 deg of argument of latitude, for the circle (closed form) and for a
  // nearly circular ellipse (the sampled path, to its 0.1 deg resolution).
  const double h = 700e3, epoch = julian_date(2027, 3, 20);
  MissionOrbit o = orbit(h, 98.19 * mdeg, raan_from_ltan(18.0, epoch), epoch);
  const double jd = julian_date(2027, 6, 18);
  const SeasonGeometry g = season_geometry(o, jd);
  ASSERT_GT(g.eclipse_fraction, 0.1);
  const Eigen::Vector3d x(std::cos(g.raan), std::sin(g.raan), 0.0), y = g.h_ECI.cross(x);
  const double a = constants::earth_radius + h;
  double entry = NAN, exit = NAN;
  bool was = in_cylindrical_shadow(a * x, g.s_ECI, constants::earth_radius);
  for (int i = 1; i <= 36000; ++i) {
    const double u = 2 * constants::pi * i / 36000.0;
    const bool in = in_cylindrical_shadow(a * (std::cos(u) * x + std::sin(u) * y), g.s_ECI, constants::earth_radius);
    if (in && !was) entry = u;
    if (!in && was) exit = u;
    was = in;
  }
  const double step = 2 * constants::pi / 36000.0;
  EXPECT_NEAR(std::remainder(g.eclipse_entry - entry, 2 * constants::pi), 0.0, step);
  EXPECT_NEAR(std::remainder(g.eclipse_exit - exit, 2 * constants::pi), 0.0, step);
  o.eccentricity = 1e-7;  // the sampled path, for an orbit indistinguishable from the circle
  const SeasonGeometry e = season_geometry(o, jd);
  EXPECT_NEAR(std::remainder(e.eclipse_entry - entry, 2 * constants::pi), 0.0, 0.11 * mdeg);
  EXPECT_NEAR(std::remainder(e.eclipse_exit - exit, 2 * constants::pi), 0.0, 0.11 * mdeg);
  EXPECT_NEAR(e.eclipse_fraction, g.eclipse_fraction, 1.0 / 3600);
  // No eclipse in March: NaN.
  EXPECT_TRUE(std::isnan(season_geometry(o, epoch).eclipse_entry));
}

}  // namespace
}  // namespace sailcone::astro
