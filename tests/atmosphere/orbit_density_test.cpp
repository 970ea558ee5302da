// The NRLMSISE-00 density along an orbit: its average against the Harris-Priester bounds, the
// profile's interpolation, the sampling geometry of the paper's and of a placed orbit.
#include "sailcone/atmosphere/orbit_density.hpp"
#include "sailcone/astro/sidereal_time.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sailcone/atmosphere/atmosphere.hpp"
#include "sailcone/atmosphere/nrlmsise00.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/model/design.hpp"

namespace sailcone::atmosphere {
namespace {

astro::Orbit circle(double altitude) {
  return {altitude, constants::earth_mu, constants::earth_radius, 0.0, 0.0, std::nullopt};
}

TEST(OrbitDensity, MeanActivityAverageAt700kmIsInsideHarrisPriesterBounds) {
  // A sanity check, not a calibration: Harris-Priester (mean activity) brackets the density
  // between its antapex and apex columns; NRLMSISE-00's dawn-dusk average at F10.7 = 140, Ap = 15
  // must fall between them.
  const auto p =
      nrlmsise00_orbit_profile(density_orbit_geometry(circle(700e3)), solar_activity_of(SolarActivityLevel::mean));
  AtmosphereSpec lo{AtmosphereModel::harris_priester_min, 6.0, false, nullptr, std::nullopt};
  AtmosphereSpec hi{AtmosphereModel::harris_priester_max, 6.0, false, nullptr, std::nullopt};
  EXPECT_GT(p.mean, atmosphere_density(lo, 700e3));
  EXPECT_LT(p.mean, atmosphere_density(hi, 700e3));
  EXPECT_LE(p.min, p.mean);
  EXPECT_GE(p.max, p.mean);
}

TEST(OrbitDensity, ProfileInterpolatesItsSamplesAndIsPeriodic) {
  const auto p =
      nrlmsise00_orbit_profile(density_orbit_geometry(circle(700e3)), solar_activity_of(SolarActivityLevel::mean));
  ASSERT_EQ(p.log_density.size(), orbit_density_samples);
  const double step = 2.0 * constants::pi / static_cast<double>(orbit_density_samples);
  for (std::size_t k = 0; k < orbit_density_samples; k += 7) {
    EXPECT_NEAR(p.at(step * static_cast<double>(k)), std::exp(p.log_density[k]), 1e-12 * p.max);
  }
  EXPECT_NEAR(p.at(2.0 * constants::pi + 0.3), p.at(0.3), 1e-12 * p.max);
  EXPECT_NEAR(p.at(-0.3), p.at(2.0 * constants::pi - 0.3), 1e-12 * p.max);
  // the samples are the model's at the orbit's points: the first is at the node, latitude 0
  const DensityOrbitGeometry g = density_orbit_geometry(circle(700e3));
  EXPECT_TRUE(g.paper_geometry);
  EXPECT_NEAR(g.inclination, constants::pi / 2.0, 1e-15);
}

TEST(OrbitDensity, TheAverageIsTheAtmosphereDensityOfTheSpec) {
  AtmosphereSpec spec{AtmosphereModel::nrlmsise00, 6.0, false, nullptr, std::nullopt};
  spec.nrlmsise =
      AtmosphereSpec::Resolved{solar_activity_of(SolarActivityLevel::maximum), density_orbit_geometry(circle(600e3))};
  const auto p = nrlmsise00_orbit_profile(spec.nrlmsise->geometry, spec.nrlmsise->activity);
  EXPECT_EQ(atmosphere_density(spec, 600e3), p.mean);
  // and it follows the altitude it is asked at (the circle there)
  EXPECT_LT(atmosphere_density(spec, 800e3), atmosphere_density(spec, 600e3));
}

TEST(OrbitDensity, SolarMaximumIsAnOrderOfMagnitudeAboveMinimumAt700km) {
  const auto g = density_orbit_geometry(circle(700e3));
  const double lo = nrlmsise00_orbit_profile(g, solar_activity_of(SolarActivityLevel::minimum)).mean;
  const double hi = nrlmsise00_orbit_profile(g, solar_activity_of(SolarActivityLevel::maximum)).mean;
  EXPECT_GT(hi / lo, 10.0);
}

TEST(OrbitDensity, GreenwichSiderealAngleAtJ2000) {
  // IAU 1982: 280.46061837 deg at 2000-01-01 12:00 UT1.
  EXPECT_NEAR(astro::greenwich_mean_sidereal_angle(2451545.0) * constants::deg_per_rad, 280.46061837, 1e-9);
}

}  // namespace
}  // namespace sailcone::atmosphere
