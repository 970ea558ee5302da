// Atmosphere tables (atmosphere/atmosphere): the tabulated points, continuity at every band edge,
// the orbit-averaged bulge, and the refusal outside the tables.
#include "sailcone/atmosphere/atmosphere.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace {

using namespace sailcone::atmosphere;

AtmosphereSpec spec(AtmosphereModel m) {
  AtmosphereSpec s;
  s.model = m;
  return s;
}

TEST(Atmosphere, ValladoAtTabulatedPoints) {
  // Vallado's table, typed here independently of the source: rho_0 at h_0 exactly.
  const AtmosphereSpec v = spec(AtmosphereModel::vallado);
  EXPECT_DOUBLE_EQ(atmosphere_density(v, 0.0), 1.225);
  EXPECT_DOUBLE_EQ(atmosphere_density(v, 350e3), 9.518e-12);  // the self-consistent row, not 9.158e-12
  EXPECT_DOUBLE_EQ(atmosphere_density(v, 700e3), 3.614e-14);
  EXPECT_DOUBLE_EQ(atmosphere_density(v, 1000e3), 3.019e-15);
  for (const ValladoRow& r : vallado_table()) {
    EXPECT_DOUBLE_EQ(atmosphere_density(v, r.base_altitude), r.density) << r.base_altitude;
  }
  // Inside a band: 750 km = 700 km row continued 50 km with H = 88.667 km.
  EXPECT_NEAR(atmosphere_density(v, 750e3), 3.614e-14 * std::exp(-50.0 / 88.667), 1e-27);
}

TEST(Atmosphere, ValladoContinuousAtEveryBandEdge) {
  // The table is printed to 4 significant figures; each band continued to the next base
  // meets that row to 2e-3 (the worst, 25 km: 1.4e-3) and above 100 km to 1e-4. The
  // 9.158e-12 misprint at 350 km would jump by 4 %.
  const auto t = vallado_table();
  const AtmosphereSpec v = spec(AtmosphereModel::vallado);
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double left = atmosphere_density(v, std::nextafter(t[i].base_altitude, 0.0));
    const double right = atmosphere_density(v, t[i].base_altitude);
    const double tol = t[i].base_altitude > 100e3 ? 1e-4 : 2e-3;
    EXPECT_NEAR(left / right, 1.0, tol) << "edge at " << t[i].base_altitude / 1e3 << " km";
  }
}

TEST(Atmosphere, HarrisPriesterAtTabulatedPointsAndContinuous) {
  // Montenbruck & Gill Table 3.8 [g/km^3 = 1e-12 kg/m^3], typed independently.
  const AtmosphereSpec lo = spec(AtmosphereModel::harris_priester_min);
  const AtmosphereSpec hi = spec(AtmosphereModel::harris_priester_max);
  EXPECT_NEAR(atmosphere_density(lo, 400e3), 2.249e-12, 1e-24);
  EXPECT_NEAR(atmosphere_density(hi, 400e3), 7.492e-12, 1e-24);
  EXPECT_NEAR(atmosphere_density(lo, 700e3), 0.02043e-12, 1e-27);
  EXPECT_NEAR(atmosphere_density(hi, 700e3), 0.2185e-12, 1e-27);
  EXPECT_NEAR(atmosphere_density(hi, 1000e3), 0.01810e-12, 1e-28);
  for (const HarrisPriesterRow& r : harris_priester_table()) {
    EXPECT_NEAR(atmosphere_density(lo, r.altitude) / r.density_min, 1.0, 1e-12) << r.altitude;
    EXPECT_NEAR(atmosphere_density(hi, r.altitude) / r.density_max, 1.0, 1e-12) << r.altitude;
    // Exponential interpolation: continuous at every row, to rounding.
    if (r.altitude > 100e3 && r.altitude < 1000e3) {
      const double below = atmosphere_density(lo, std::nextafter(r.altitude, 0.0));
      EXPECT_NEAR(below / r.density_min, 1.0, 1e-9) << r.altitude;
    }
  }
  // Midway in a band the density is the geometric mean of its ends.
  EXPECT_NEAR(atmosphere_density(lo, 710e3), std::sqrt(0.02043e-12 * 0.01607e-12), 1e-27);
}

TEST(Atmosphere, OrbitAveragedBulge) {
  // <((1 + cos(u)/2)/2)^(n/2)>: n = 2 gives 1/2; n = 6 gives (1 + 3 <x^2>)/8 with
  // <x^2> = 1/8, i.e. 11/64 (derived by hand).
  EXPECT_NEAR(harris_priester_orbit_bulge_factor(2.0), 0.5, 1e-14);
  EXPECT_NEAR(harris_priester_orbit_bulge_factor(6.0), 11.0 / 64.0, 1e-14);
  AtmosphereSpec avg = spec(AtmosphereModel::harris_priester_orbit_average);
  EXPECT_NEAR(atmosphere_density(avg, 700e3), (0.02043 + (0.2185 - 0.02043) * 11.0 / 64.0) * 1e-12, 1e-27);
  const double mn = atmosphere_density(spec(AtmosphereModel::harris_priester_min), 500e3);
  const double mx = atmosphere_density(spec(AtmosphereModel::harris_priester_max), 500e3);
  const double mean = atmosphere_density(avg, 500e3);
  EXPECT_GT(mean, mn);
  EXPECT_LT(mean, mx);
}

TEST(Atmosphere, OutsideTheTablesIsAnErrorUnlessExtrapolating) {
  AtmosphereSpec v = spec(AtmosphereModel::vallado);
  try {
    (void)atmosphere_density(v, 1200e3);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "orbit.altitude: the vallado atmosphere is tabulated for altitudes in [0, 1000] km, got 1200 km "
              "(set environment.extrapolate_above_table to continue the top band)");
  }
  EXPECT_THROW((void)atmosphere_density(spec(AtmosphereModel::harris_priester_min), 90e3), std::invalid_argument);
  EXPECT_THROW((void)atmosphere_density(v, std::nan("")), std::invalid_argument);
  v.extrapolate_above = true;
  EXPECT_NEAR(atmosphere_density(v, 1268e3), 3.019e-15 * std::exp(-1.0), 1e-28);
  AtmosphereSpec hp = spec(AtmosphereModel::harris_priester_max);
  hp.extrapolate_above = true;
  const double h_top = 40.0 / std::log(0.02360 / 0.01810);  // [km] scale height of the 960-1000 km band
  EXPECT_NEAR(atmosphere_density(hp, 1100e3) / (0.01810e-12 * std::exp(-100.0 / h_top)), 1.0, 1e-12);
}

TEST(Atmosphere, LabelsRoundTrip) {
  for (const std::string_view l : atmosphere_labels()) {
    ASSERT_TRUE(atmosphere_from_label(l));
    EXPECT_EQ(atmosphere_label(*atmosphere_from_label(l)), l);
  }
  EXPECT_FALSE(atmosphere_from_label("msis"));
}

}  // namespace
