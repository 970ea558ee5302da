// sailcone — the cone and clock angles of a sail normal in L (Eq. 14):
// n_L = (-sin b sin phi, sin b cos phi, cos b) in (r, v, o), so beta = atan2(|(n_r, n_v)|, n_o)
// (accurate near the poles, unlike acos) and phi = atan2(-n_r, n_v), in (-pi, pi].
#pragma once

#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace sailcone::model {

/// [rad] (beta, phi) of a unit vector given in L components.
[[nodiscard]] inline std::pair<double, double> cone_and_clock(const Eigen::Vector3d& n_L) {
  return {std::atan2(std::hypot(n_L.x(), n_L.y()), n_L.z()), std::atan2(-n_L.x(), n_L.y())};
}

}  // namespace sailcone::model
