// J2 nodal precession and the sun-synchronous inclination: at 700 km and 1000 km against the
// closed form cos i = -(2/3) (dOmega/dt) a^(7/2) (1 - e^2)^2 / (J2 R^2 sqrt(mu)) with
// dOmega/dt = 360 deg / 365.2422 d, evaluated here independently; the rate at that
// inclination is one turn per tropical year; an orbit too high is refused.
#include "sailcone/astro/orbit_precession.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sailcone/constants.hpp"

namespace sailcone::astro {
namespace {

OrbitShape earth_orbit(double altitude, double e = 0.0) {
  return {constants::earth_radius + altitude, e, constants::earth_mu, constants::earth_radius, constants::earth_j2};
}

double formula_inclination(double altitude, double e) {
  const double a = constants::earth_radius + altitude;
  const double rate = 2.0 * M_PI / (365.2422 * 86400.0);
  const double c = -(2.0 / 3.0) * rate * std::pow(a, 3.5) * std::pow(1.0 - e * e, 2) /
                   (1.08263e-3 * 6378137.0 * 6378137.0 * std::sqrt(3.986004418e14));
  return std::acos(c);
}

TEST(OrbitPrecession, SunSynchronousInclinationAgainstTheFormula) {
  for (const double h : {700e3, 1000e3}) {
    for (const double e : {0.0, 0.05}) {
      const double i = sun_synchronous_inclination(earth_orbit(h, e));
      EXPECT_NEAR(i, formula_inclination(h, e), 1e-12) << h << " " << e;
      EXPECT_NEAR(nodal_precession_rate(earth_orbit(h, e), i), sun_synchronous_node_rate(), 1e-18);
    }
  }
  // The commonly quoted values: 98.19 deg at 700 km, 99.48 deg at 1000 km (circular).
  EXPECT_NEAR(sun_synchronous_inclination(earth_orbit(700e3)) * constants::deg_per_rad, 98.19, 0.01);
  EXPECT_NEAR(sun_synchronous_inclination(earth_orbit(1000e3)) * constants::deg_per_rad, 99.48, 0.01);
  // One turn per tropical year: 0.9856 deg/day.
  EXPECT_NEAR(sun_synchronous_node_rate() * 86400.0 * constants::deg_per_rad, 0.98565, 1e-5);
}

TEST(OrbitPrecession, PrecessionIsWestwardForProgradeOrbitsAndZeroForPolar) {
  EXPECT_LT(nodal_precession_rate(earth_orbit(700e3), 51.6 * constants::rad_per_deg), 0.0);
  EXPECT_NEAR(nodal_precession_rate(earth_orbit(700e3), M_PI / 2), 0.0, 1e-20);
  // ISS-like 400 km, 51.6 deg: about -5 deg/day.
  EXPECT_NEAR(
      nodal_precession_rate(earth_orbit(400e3), 51.6 * constants::rad_per_deg) * 86400.0 * constants::deg_per_rad, -5.0,
      0.1);
}

TEST(OrbitPrecession, TooHighForSunSynchronousIsRefused) {
  try {
    (void)sun_synchronous_inclination(earth_orbit(7000e3));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("inclination: \"sun_synchronous\" needs an orbit below ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("got 7000 km"), std::string::npos) << e.what();
  }
  // The limit it states is the altitude where the retrograde polar rate just matches the sun's
  // (cos i = -1): inclination pi just below it, refused just above.
  double limit_km = 0.0;
  try {
    (void)sun_synchronous_inclination(earth_orbit(1e308));
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.find("inf"), std::string::npos) << w;  // issue 32 item 16: no infinity, no 300 digits
    EXPECT_LT(w.size(), 200u) << w;
    limit_km = std::stod(w.substr(w.find("below ") + 6));
  }
  // (acos near -1 is steep: 0.1 km below the limit the inclination is already 179.6 deg.)
  EXPECT_GT(sun_synchronous_inclination(earth_orbit((limit_km - 1e-3) * 1e3)), M_PI - 0.02);
  EXPECT_THROW((void)sun_synchronous_inclination(earth_orbit((limit_km + 1.0) * 1e3)), std::invalid_argument);
}

}  // namespace
}  // namespace sailcone::astro
