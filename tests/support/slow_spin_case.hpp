// The shipped case with a period doubling (analysis/period-doubling-slow-spin.json) and what the
// period-doubling tests measure on it, shared by the branch and curve tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/periodic/forced_system.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"
#include "support/shipped_config.hpp"

namespace sailcone::test {

inline constexpr const char* damping_gain_key = "simulation.controls.damping_gain";

/// The case, with the sun `sun_deg` off the normal (40 in the file).
inline nlohmann::json slow_spin(double sun_deg = 40.0) {
  nlohmann::json j = shipped_config("period-doubling-slow-spin.json");
  j["simulation"]["imperfections"]["sun_offset_deg"] = sun_deg;
  return j;
}

/// Its forced system at k_d [N m s/rad].
inline periodic::ForcedSystem slow_spin_system(double k_d, double sun_deg = 40.0) {
  return periodic::ForcedSystem(
      config::parse_simulation(config::with_parameter(slow_spin(sun_deg), damping_gain_key, k_d), "pd").plant);
}

/// The real negative multiplier nearest -1; 0 when there is none.
inline double flip_multiplier(const periodic::PeriodicOrbit& o) {
  double best = 0.0;
  for (const auto& m : o.multipliers) {
    if (m.real() < 0.0 && std::abs(m.imag()) < 1e-9 && (best == 0.0 || std::abs(m.real() + 1.0) < std::abs(best + 1.0)))
      best = m.real();
  }
  return best;
}

/// [rad]
inline double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// [rad] the largest angle between node i and node i + M of a response of period 2 T.
inline double half_gap(const periodic::PeriodicOrbit& o) {
  const std::size_t m = o.nodes.size() / 2;
  double g = 0.0;
  for (std::size_t i = 0; i < m; ++i) g = std::max(g, angle_between(o.nodes[i].n_L, o.nodes[i + m].n_L));
  return g;
}

}  // namespace sailcone::test
