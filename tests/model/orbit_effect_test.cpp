// Orbit effect of an attitude (model/orbit_effect): the Sec. I figures and Gauss' equation.
#include "sailcone/model/orbit_effect.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "sailcone/constants.hpp"
#include "sailcone/model/coefficients.hpp"

namespace {

using namespace sailcone::model;
using sailcone::constants::pi;

// Sec. I: a perfect (f_s = 1) 40 m^2, 3 kg sail at 1 AU.
OrbitEffectInputs perfect_sail(double altitude) {
  sailcone::astro::Orbit o{altitude,    sailcone::constants::earth_mu, sailcone::constants::earth_radius, 0.0, 0.0,
                           std::nullopt};
  const OrbitState s = circular_orbit(o);
  return {4.56e-6, 40.0, 1.0, 0.0, 2.2, s.speed, 3.0, s.orbit_rate};
}

TEST(OrbitEffect, SectionOneForceAndAcceleration) {
  // Facing the sun: F = 2 P A = 3.648e-4 N ("about 3.6e-4 N"), a = F/m = 0.1216 mm/s^2
  // ("0.12 mm/s^2"); tolerance 1e-12 N on the hand value.
  const OrbitEffectInputs in = perfect_sail(1000e3);
  const Eigen::Vector3d o(0, 0, 1);
  const OrbitEffect e = orbit_effect(in, o, o);
  EXPECT_NEAR(e.solar_force_L.norm(), 2.0 * 4.56e-6 * 40.0, 1e-12);
  EXPECT_NEAR(e.solar_force_L.norm() / 3.0, 1.216e-4, 1e-7);
  EXPECT_EQ(e.raises, 0);  // all of it along -o: no along-track part
}

TEST(OrbitEffect, SectionOneBestInPlaneThrustAt1000km) {
  // Sun along o; F_v = 2 P A cos^2(b) sin(b) for phi = pi is largest at tan b = 1/sqrt(2),
  // where cos^2 b sin b = 2/(3 sqrt 3): F_v = 1.4040e-4 N. At 1000 km (a = 7378.137 km,
  // T = 6306.2 s) that is 0.2951 m/s and 0.5929 km per orbit and 8.12 km per day, against
  // the paper's "about 0.3 m/s, 0.6 km per orbit, 8 km per day" (hand values, tolerance 1e-3
  // relative; paper values within their stated rounding).
  const OrbitEffectInputs in = perfect_sail(1000e3);
  const double b = std::atan(1.0 / std::sqrt(2.0));
  const Eigen::Vector3d n_thrust(0.0, -std::sin(b), std::cos(b));  // phi = pi: n_v = -sin b
  const OrbitEffect e = orbit_effect(in, n_thrust, Eigen::Vector3d(0, 0, 1));
  const double f_hand = 2.0 * 4.56e-6 * 40.0 * 2.0 / (3.0 * std::sqrt(3.0));
  EXPECT_NEAR(e.along_track_solar, f_hand, 1e-12);
  EXPECT_EQ(e.raises, 1);
  const double a = sailcone::constants::earth_radius + 1000e3;
  const double T = 2.0 * pi * std::sqrt(a * a * a / sailcone::constants::earth_mu);
  EXPECT_NEAR(e.delta_v_per_orbit, f_hand / 3.0 * T, 1e-9);
  EXPECT_NEAR(e.delta_v_per_orbit, 0.2951, 0.2951e-3);
  EXPECT_NEAR(e.delta_a_per_orbit / 1e3, 0.5929, 0.5929e-3);
  EXPECT_NEAR(e.delta_a_per_day / 1e3, 8.12, 8.12e-3);
  EXPECT_NEAR(e.delta_v_per_orbit, 0.3, 0.05);
  EXPECT_NEAR(e.delta_a_per_orbit / 1e3, 0.6, 0.05);
  EXPECT_NEAR(e.delta_a_per_day / 1e3, 8.0, 0.5);
  // Gauss: delta a per orbit = 4 pi a^3 F_v / (mu m).
  EXPECT_NEAR(e.delta_a_per_orbit, 4.0 * pi * a * a * a * f_hand / (sailcone::constants::earth_mu * 3.0), 1e-6);
}

TEST(OrbitEffect, DragAlwaysLowersAndMirrorsEquation17) {
  OrbitEffectInputs in = perfect_sail(700e3);
  in.specular_fraction = 0.0;  // no in-plane solar part: only drag along v
  in.density = 5e-14;
  const double b = 0.7;
  for (const double phi : {0.0, pi}) {
    const Eigen::Vector3d n(std::sin(b) * std::sin(phi), std::sin(b) * std::cos(phi), std::cos(b));
    const OrbitEffect e = orbit_effect(in, n, Eigen::Vector3d(0, 0, 1));
    const double q = 0.5 * in.density * in.drag_coefficient * in.speed * in.speed * in.sail_area;
    EXPECT_NEAR(e.drag_force_L.y(), -q * std::sin(b), 1e-15);
    EXPECT_EQ(e.raises, -1);
  }
}

TEST(OrbitEffect, RaiseOrLowerFollowsTheForceNotTheLabel) {
  // docs/corrections.md §12: with s = o, phi = 0 and cos b > 0 the specular part pushes along -v.
  OrbitEffectInputs in = perfect_sail(1000e3);
  in.specular_fraction = 0.5;
  const double b = 0.5;
  const Eigen::Vector3d phi0(0.0, std::sin(b), std::cos(b));
  const Eigen::Vector3d phipi(0.0, -std::sin(b), std::cos(b));
  EXPECT_EQ(orbit_effect(in, phi0, Eigen::Vector3d(0, 0, 1)).raises, -1);
  EXPECT_EQ(orbit_effect(in, phipi, Eigen::Vector3d(0, 0, 1)).raises, 1);
}

TEST(OrbitEffect, SemimajorRateAloneIsOrbitEffectsToTheBit) {
  // The design optimization ranks its scan by semimajor_rate and reports orbit_effect: the
  // two must not drift apart by a rounding, or the optimum moves with the refactor.
  OrbitEffectInputs in = perfect_sail(700e3);
  in.specular_fraction = 0.83;
  in.density = 3.1e-14;
  std::uint32_t seed = 12345u;  // a fixed LCG: the same normals every run
  const auto uniform = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / 16777216.0 * 2.0 - 1.0;
  };
  int compared = 0;
  for (int i = 0; i < 2000; ++i) {
    Eigen::Vector3d n(uniform(), uniform(), uniform()), s(uniform(), uniform(), uniform());
    if (i % 10 == 0) n.y() = 0.0;  // edge-on to the flow: no drag
    if (i % 7 == 0) s = Eigen::Vector3d(0.0, 0.0, 1.0);
    if (n.norm() < 1e-3 || s.norm() < 1e-3) continue;
    n.normalize();
    s.normalize();
    EXPECT_EQ(semimajor_rate(in, n, s), orbit_effect(in, n, s).semimajor_rate) << i;
    ++compared;
  }
  EXPECT_GT(compared, 1900);
}

TEST(OrbitEffect, SemimajorRatesOverManyNormalsAreEachNormalsRate) {
  const OrbitEffectInputs in = perfect_sail(1000e3);
  std::vector<Eigen::Vector3d> n;
  for (int i = 0; i < 301; ++i) {
    const double b = 0.01 * i, p = 0.7 * i;
    n.emplace_back(std::sin(b) * std::cos(p), std::sin(b) * std::sin(p), std::cos(b));
  }
  const Eigen::Vector3d s(0.0, 0.0, 1.0);
  std::vector<double> rates(n.size());
  semimajor_rates(in, n, s, rates);
  for (std::size_t i = 0; i < n.size(); ++i) EXPECT_EQ(rates[i], orbit_effect(in, n[i], s).semimajor_rate) << i;
  std::vector<double> short_of_room(n.size() - 1);
  EXPECT_THROW(semimajor_rates(in, n, s, short_of_room), std::invalid_argument);
}

TEST(OrbitEffect, TheRatesSlopeBoundHoldsAlongEveryGreatCircle) {
  // semimajor_rate_lipschitz bounds |d rate / d theta| for n turning at unit rate: the design
  // optimization skips a branch's polish when its best scan point plus this bound times the
  // polish's reach cannot beat another branch, so a bound that fails would move the optimum.
  OrbitEffectInputs in = perfect_sail(400e3);
  in.density = 2.5e-12;  // drag and solar force of one order here
  double worst_ratio = 0.0;
  std::uint32_t seed = 777u;
  const auto uniform = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / 16777216.0 * 2.0 - 1.0;
  };
  for (const double f : {0.0, 0.45, 1.0}) {
    in.specular_fraction = f;
    const double bound = semimajor_rate_lipschitz(in);
    for (int c = 0; c < 200; ++c) {
      Eigen::Vector3d a(uniform(), uniform(), uniform()), b(uniform(), uniform(), uniform()),
          s(uniform(), uniform(), uniform());
      if (c % 5 == 0) s = Eigen::Vector3d(0.0, 0.0, 1.0);  // the optimization's sun
      if (a.norm() < 1e-3 || s.norm() < 1e-3) continue;
      a.normalize();
      s.normalize();
      b = (b - b.dot(a) * a).normalized();  // n(theta) = a cos theta + b sin theta: |dn/dtheta| = 1
      const double h = 1e-4;
      for (int k = 0; k < 64; ++k) {
        const double th = 2.0 * pi * k / 64.0;
        const auto n_at = [&](double t) { return Eigen::Vector3d(std::cos(t) * a + std::sin(t) * b); };
        const double slope = std::abs(semimajor_rate(in, n_at(th + h), s) - semimajor_rate(in, n_at(th), s)) / h;
        EXPECT_LE(slope, bound) << "f_s " << f << " circle " << c << " theta " << th;
        worst_ratio = std::max(worst_ratio, slope / bound);
      }
    }
  }
  // Not vacuous: some circle comes within a factor of 3 of it.
  EXPECT_GT(worst_ratio, 1.0 / 3.0);
  // The hand value for the perfect sail without drag: 2 * 6 P A / (m omega_o).
  const OrbitEffectInputs vac = perfect_sail(1000e3);
  EXPECT_NEAR(semimajor_rate_lipschitz(vac), 12.0 * 4.56e-6 * 40.0 / (3.0 * vac.orbit_rate),
              1e-14 * semimajor_rate_lipschitz(vac));
}

}  // namespace
