// Seeded random parameter sets for property tests, covering weak and strong aero, strong
// solar (which reaches 10 equilibria), high orbits (tau_am = 0) and I_T near I_n / 2 or I_n.
#pragma once

#include <random>

#include "sailcone/model/coefficients.hpp"

namespace sailcone::test {

inline model::Coefficients random_coefficients(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  model::Coefficients k{};
  k.orbit_rate = std::pow(10.0, -4.0 + 1.5 * u(rng));  // [rad/s] high to low orbits
  k.inertia_normal = std::pow(10.0, -1.0 + 3.0 * u(rng));
  // Oblate I_T in [I_n/2, I_n] (a flat plate is I_n/2).
  k.inertia_transverse = k.inertia_normal * (0.5 + 0.5 * u(rng));
  const double scale = k.orbit_rate * k.orbit_rate * k.inertia_normal;
  const int regime = static_cast<int>(u(rng) * 4.0);
  switch (regime) {
    case 0:
      k.tau_am = 0.0;
      k.tau_sm = scale * 2.0 * u(rng);
      break;  // high orbit
    case 1:
      k.tau_am = scale * 10.0 * u(rng);
      k.tau_sm = scale * 0.5 * u(rng);
      break;  // strong aero
    case 2:
      k.tau_am = scale * 0.3 * u(rng);
      k.tau_sm = scale * (2.5 + 3.0 * u(rng));
      break;  // strong solar
    default:
      k.tau_am = scale * 2.0 * u(rng);
      k.tau_sm = scale * 2.0 * u(rng);
      break;
  }
  return k;
}

}  // namespace sailcone::test
