// The orbit as the attitude dynamics see it (model/orbit_motion), checked against its
// definitions by independent means: Kepler's equation solved, the frame's rate and acceleration
// against finite differences of the argument of latitude, the velocity direction against the
// finite-difference derivative of the position, rho v^2 (the scale of Eq. 17's tau_am) against
// the vis-viva speed and the atmosphere at the instantaneous altitude, (a/r)^3 (the scale of
// Eq. 23's gravity gradient) against the position, and the shadow against astro/eclipse's test in
// inertial coordinates. With e = 0 every quantity is the circle's exactly.
#include "sailcone/model/orbit_motion.hpp"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "sailcone/astro/eclipse.hpp"
#include "sailcone/atmosphere/orbit_density.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/model/torques.hpp"

namespace sailcone::model {
namespace {

constexpr double pi = constants::pi;

OrbitMotion ellipse(double e, double omega) {
  OrbitMotion o;
  o.eccentricity = e;
  o.argument_of_perigee = omega;
  o.semi_major_axis = constants::earth_radius + 700e3;
  o.body_radius = constants::earth_radius;
  return o;
}

double mean_motion(const OrbitMotion& o) {
  return std::sqrt(constants::earth_mu / (o.semi_major_axis * o.semi_major_axis * o.semi_major_axis));
}

/// Position in A [m] at mean anomaly m, from the eccentric anomaly (the textbook form, not the
/// code's true-anomaly route).
Eigen::Vector3d position_A(const OrbitMotion& o, double m) {
  const double e = o.eccentricity, a = o.semi_major_axis;
  const double big_e = astro::eccentric_anomaly(m, e);
  const Eigen::Vector3d perifocal(a * (std::cos(big_e) - e), a * std::sqrt(1 - e * e) * std::sin(big_e), 0.0);
  const double w = o.argument_of_perigee;
  return {std::cos(w) * perifocal.x() - std::sin(w) * perifocal.y(),
          std::sin(w) * perifocal.x() + std::cos(w) * perifocal.y(), 0.0};
}

TEST(OrbitMotion, TheDensityAlongTheOrbitScalesTheDragByItsRatioToThePowerOfTheVariation) {
  // tau_am's scale on the circle is (rho(M) / rho_ref)^variation: the ratio itself at variation 1
  // (to the bit: pow is not taken there), its power while a continuation turns the profile on.
  auto profile = std::make_shared<atmosphere::OrbitDensityProfile>();
  for (int k = 0; k < 12; ++k) profile->log_density.push_back(std::log(1e-13) + 0.7 * std::sin(0.5 * k));
  OrbitMotion o;
  o.density_profile = profile;
  o.reference_density = 2e-13;
  const double n = 1.06e-3;
  for (double m : {0.0, 0.4, 3.3, 6.1}) {
    const double ratio = profile->at(m) / o.reference_density;
    o.density_variation = 1.0;
    EXPECT_EQ(orbit_point(o, m, n).aero_scale, ratio) << m;
    EXPECT_EQ(orbit_point(o, m, n).aero_scale, std::pow(ratio, 1.0)) << m;
    for (double v : {0.0, 0.37, 0.999}) {
      o.density_variation = v;
      EXPECT_EQ(orbit_point(o, m, n).aero_scale, std::pow(ratio, v)) << m << " " << v;
    }
    EXPECT_EQ(orbit_point(o, m, n).gravity_scale, 1.0);
  }
}

TEST(OrbitMotion, CircleIsExactlyThePapers) {
  const OrbitMotion o;  // defaults
  const double n = 1.06e-3;
  for (double m : {0.0, 0.3, 2.0, 5.9}) {
    const OrbitPoint p = orbit_point(o, m, n);
    EXPECT_EQ(p.latitude_argument, m);
    EXPECT_EQ(p.frame_rate, n);
    EXPECT_EQ(p.frame_acceleration, 0.0);
    EXPECT_EQ(p.radius_ratio, 1.0);
    EXPECT_EQ(p.aero_scale, 1.0);
    EXPECT_EQ(p.gravity_scale, 1.0);
    EXPECT_EQ(p.v_hat_L, v_hat_L);
  }
  // The sun at azimuth 0 turns in L as the periodic engine always had it.
  const double d = 0.7, u = 1.3;
  const Eigen::Vector3d s = sun_L(sun_A(o, d), u);
  EXPECT_EQ(s, Eigen::Vector3d(std::cos(u) * std::sin(d), -std::sin(u) * std::sin(d), std::cos(d)));
}

TEST(OrbitMotion, KeplersEquationIsSolved) {
  for (double e : {0.001, 0.1, 0.3, 0.49}) {
    for (double m = -3.0; m < 9.5; m += 0.37) {
      const double big_e = astro::eccentric_anomaly(m, e);
      EXPECT_NEAR(big_e - e * std::sin(big_e), m, 1e-14 * (1 + std::abs(m))) << "e " << e << " M " << m;
    }
  }
}

TEST(OrbitMotion, FrameRateAndAccelerationAreTheDerivativesOfTheArgumentOfLatitude) {
  const OrbitMotion o = ellipse(0.2, 0.4);
  const double n = mean_motion(o);
  const double dt = 0.05;  // [s]: truncation (dt^2 theta''') and rounding both far below the tolerances
  for (double m : {0.1, 1.0, 2.5, 3.3, 5.0}) {
    auto theta = [&](double t) {
      // Unwrapped around m: the true anomaly from atan2 jumps by 2 pi at apogee.
      double th = orbit_point(o, m + n * t, n).latitude_argument;
      const double ref = orbit_point(o, m, n).latitude_argument;
      while (th - ref > pi) th -= 2 * pi;
      while (th - ref < -pi) th += 2 * pi;
      return th;
    };
    const OrbitPoint p = orbit_point(o, m, n);
    const double rate = (theta(dt) - theta(-dt)) / (2 * dt);
    const double acc = (theta(dt) - 2 * theta(0) + theta(-dt)) / (dt * dt);
    EXPECT_NEAR(p.frame_rate, rate, 1e-9 * n) << m;
    EXPECT_NEAR(p.frame_acceleration, acc, 1e-5 * n * n) << m;
  }
}

TEST(OrbitMotion, VelocityDirectionAndScalesFollowThePosition) {
  OrbitMotion o = ellipse(0.02, 1.1);  // 559 to 841 km, inside the table
  o.atmosphere = atmosphere::AtmosphereSpec{};
  o.reference_density = atmosphere::atmosphere_density(*o.atmosphere, o.semi_major_axis - o.body_radius);
  const double n = mean_motion(o);
  const double dt = 0.01;
  for (double m : {0.0, 0.8, pi, 4.4}) {
    const OrbitPoint p = orbit_point(o, m, n);
    const Eigen::Vector3d r = position_A(o, m);
    const Eigen::Vector3d v = (position_A(o, m + n * dt) - position_A(o, m - n * dt)) / (2 * dt);
    // In L: r_hat = (cos theta, sin theta), the transverse axis o x r_hat.
    const double th = std::atan2(r.y(), r.x());
    const Eigen::Vector3d v_L(std::cos(th) * v.x() + std::sin(th) * v.y(), -std::sin(th) * v.x() + std::cos(th) * v.y(),
                              0.0);
    EXPECT_NEAR((p.v_hat_L - v_L.normalized()).norm(), 0.0, 1e-9) << m;
    EXPECT_NEAR(p.radius_ratio, r.norm() / o.semi_major_axis, 1e-12) << m;
    EXPECT_NEAR(p.gravity_scale, std::pow(o.semi_major_axis / r.norm(), 3), 1e-12) << m;
    // Vis-viva for the speed, the table for the density.
    const double v2 = constants::earth_mu * (2 / r.norm() - 1 / o.semi_major_axis);
    const double rho = atmosphere::atmosphere_density(*o.atmosphere, r.norm() - o.body_radius);
    EXPECT_NEAR(p.aero_scale, rho * v2 / (o.reference_density * constants::earth_mu / o.semi_major_axis),
                1e-10 * p.aero_scale)
        << m;
    EXPECT_NEAR(std::remainder(p.latitude_argument - th, 2 * pi), 0.0, 1e-12);
  }
}

TEST(OrbitMotion, ShadowAgreesWithTheInertialCylinderTest) {
  OrbitMotion o = ellipse(0.1, 0.3);
  o.shadow = true;
  o.sun_azimuth = 2.0;
  const double d = 1.2;  // 69 deg from the normal: the orbit crosses the shadow
  const Eigen::Vector3d s = sun_A(o, d);
  const double n = mean_motion(o);
  int dark = 0;
  for (int i = 0; i < 2000; ++i) {
    const double m = 2 * pi * i / 2000.0;
    const OrbitPoint p = orbit_point(o, m, n);
    const bool expected = astro::in_cylindrical_shadow(position_A(o, m), s, o.body_radius);
    EXPECT_EQ(in_shadow(o, p, sun_L(s, p.latitude_argument)), expected) << m;
    dark += expected ? 1 : 0;
  }
  EXPECT_GT(dark, 100);
  o.shadow = false;
  EXPECT_FALSE(in_shadow(o, orbit_point(o, pi, n), sun_L(s, orbit_point(o, pi, n).latitude_argument)));
}

}  // namespace
}  // namespace sailcone::model
