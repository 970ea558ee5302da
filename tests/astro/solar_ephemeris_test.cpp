// The low-precision sun against independent values, each to the 0.01 deg the Astronomical
// Almanac states for its formulae: Meeus' accurate (VSOP87) apparent sun of Example 25.b, and
// the 2024 equinox and solstices (published instants, UTC, to the minute), where the
// declination is 0 and +-epsilon and the right ascension 0, 90 and 270 deg.
#include "sailcone/astro/solar_ephemeris.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::astro {
namespace {

constexpr double deg = constants::rad_per_deg;
constexpr double tol = 0.01 * deg;

double ra_diff(double a, double b) {
  return std::remainder(a - b, 2.0 * constants::pi);
}

TEST(SolarEphemeris, MeeusExample25b) {
  // 1992 October 13.0 TD: alpha = 13h13m30.749s = 198.37812 deg, delta = -7 deg 47' 01.74" = -7.78382 deg.
  const SunPosition p = sun_position(julian_date(1992, 10, 13));
  EXPECT_NEAR(ra_diff(p.right_ascension, 198.37812 * deg), 0.0, tol);
  EXPECT_NEAR(p.declination, -7.78382 * deg, tol);
  EXPECT_NEAR(p.distance, 0.99766, 1e-4);  // Meeus: R = 0.99760 AU (accurate), 0.99766 (low accuracy)
  EXPECT_NEAR(p.s_ECI.norm(), 1.0, 1e-15);
}

TEST(SolarEphemeris, EquinoxAndSolsticesOf2024) {
  const double eps = (23.439 - 4e-7 * (julian_date(2024, 6, 20) - j2000)) * deg;
  // March equinox 2024-03-20 03:06 UTC.
  const SunPosition m = sun_position(parse_iso8601_utc("2024-03-20T03:06Z", "t"));
  EXPECT_NEAR(m.declination, 0.0, tol);
  EXPECT_NEAR(ra_diff(m.right_ascension, 0.0), 0.0, tol / std::cos(eps));
  // June solstice 2024-06-20 20:51 UTC.
  const SunPosition j = sun_position(parse_iso8601_utc("2024-06-20T20:51Z", "t"));
  EXPECT_NEAR(j.declination, eps, tol);
  EXPECT_NEAR(ra_diff(j.right_ascension, 90.0 * deg), 0.0, 2.0 * tol);
  // December solstice 2024-12-21 09:21 UTC.
  const SunPosition d = sun_position(parse_iso8601_utc("2024-12-21T09:21Z", "t"));
  EXPECT_NEAR(d.declination, -eps, tol);
  EXPECT_NEAR(ra_diff(d.right_ascension, 270.0 * deg), 0.0, 2.0 * tol);
}

TEST(SolarEphemeris, OutsideItsRangeIsRefused) {
  EXPECT_THROW((void)sun_position(julian_date(2051, 1, 1), "orbit.epoch"), std::invalid_argument);
  try {
    (void)sun_position(julian_date(1949, 12, 31), "orbit.epoch");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("orbit.epoch: the solar ephemeris holds from 1950-01-01 to 2050-01-01"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace sailcone::astro
