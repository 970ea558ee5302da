// The cylindrical shadow: the closed-form eclipse fraction of a circular orbit against the
// shadow test sampled along the orbit, over a year of a dawn-dusk sun-synchronous orbit at
// 700 km (the real sun from the ephemeris, the node drifting with J2), through the eclipse
// season; and the limits (no eclipse above beta*, half an orbit at infinite radius).
#include "sailcone/astro/eclipse.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/orbit_precession.hpp"
#include "sailcone/astro/solar_ephemeris.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::astro {
namespace {

double sampled_fraction(double a, double inclination, double raan, const Eigen::Vector3d& s) {
  // Perifocal axes of a circular orbit: the node line and its 90 deg companion.
  const Eigen::Vector3d node(std::cos(raan), std::sin(raan), 0.0);
  const Eigen::Vector3d h = orbit_normal_ECI(inclination, raan);
  const Eigen::Vector3d y = h.cross(node);
  constexpr int n = 200000;
  int shadow = 0;
  for (int k = 0; k < n; ++k) {
    const double u = 2.0 * constants::pi * (k + 0.5) / n;
    shadow += in_cylindrical_shadow(a * (std::cos(u) * node + std::sin(u) * y), s, constants::earth_radius);
  }
  return static_cast<double>(shadow) / n;
}

TEST(Eclipse, ClosedFormAgainstSamplingOverAYear) {
  const double a = constants::earth_radius + 700e3;
  const OrbitShape shape{a, 0.0, constants::earth_mu, constants::earth_radius, constants::earth_j2};
  const double i = sun_synchronous_inclination(shape);
  const double jd0 = julian_date(2025, 3, 20);
  // Ascending node at 18:00 local time (dawn-dusk): 90 deg east of the sun at the start.
  const double raan0 = sun_position(jd0).right_ascension + constants::pi / 2;
  double longest = 0.0;
  int eclipsed_dates = 0;
  for (int day = 0; day < 365; day += 14) {
    const double jd = jd0 + day;
    const double raan = raan0 + nodal_precession_rate(shape, i) * day * constants::day;
    const Eigen::Vector3d s = sun_position(jd).s_ECI;
    const double beta = sun_beta_angle(orbit_normal_ECI(i, raan), s);
    const double closed = cylindrical_eclipse_fraction(a, beta, constants::earth_radius);
    EXPECT_NEAR(closed, sampled_fraction(a, i, raan, s), 2e-5) << "day " << day;
    longest = std::max(longest, closed);
    eclipsed_dates += closed > 0.0;
  }
  // A dawn-dusk orbit keeps the sun near its normal: lit most of the year, with a short
  // shadow season (around the June solstice for this node) of short eclipses.
  EXPECT_GT(eclipsed_dates, 0);
  EXPECT_LT(eclipsed_dates, 14);
  EXPECT_LT(longest, 0.25);
}

TEST(Eclipse, Limits) {
  const double R = constants::earth_radius, a = R + 700e3;
  const double beta_star = std::asin(R / a);
  EXPECT_EQ(cylindrical_eclipse_fraction(a, beta_star + 1e-6, R), 0.0);
  EXPECT_GT(cylindrical_eclipse_fraction(a, beta_star - 1e-3, R), 0.0);
  // Sun in the orbit plane: the shadow spans 2 asin(R/a) of the circle.
  EXPECT_NEAR(cylindrical_eclipse_fraction(a, 0.0, R), std::asin(R / a) / constants::pi, 1e-15);
  EXPECT_NEAR(cylindrical_eclipse_fraction(1e12 * R, 0.0, R), 0.0, 1e-9);
  EXPECT_FALSE(in_cylindrical_shadow({a, 0.0, 0.0}, {1.0, 0.0, 0.0}, R));  // sunlit side
  EXPECT_TRUE(in_cylindrical_shadow({-a, 0.0, 0.0}, {1.0, 0.0, 0.0}, R));  // behind the Earth
  EXPECT_FALSE(in_cylindrical_shadow({-a, 1.01 * R, 0.0}, {1.0, 0.0, 0.0}, R));
}

}  // namespace
}  // namespace sailcone::astro
