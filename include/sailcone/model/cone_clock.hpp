// sailcone — the cone and clock angles of a sail normal in L (Eq. 14):
// n_L = (-sin b sin phi, sin b cos phi, cos b) in (r, v, o), so beta = atan2(|(n_r, n_v)|, n_o)
// (accurate near the poles, unlike acos) and phi = atan2(-n_r, n_v), in (-pi, pi]; and a normal
// moved from (beta, phi) within its tangent plane (a simulation's initial offset).
#pragma once

#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace sailcone::model {

/// [rad] (beta, phi) of a unit vector given in L components.
[[nodiscard]] inline std::pair<double, double> cone_and_clock(const Eigen::Vector3d& n_L) {
  return {std::atan2(std::hypot(n_L.x(), n_L.y()), n_L.z()), std::atan2(-n_L.x(), n_L.y())};
}

/// [-] The unit normal `offset` [rad] away from the one at (beta, phi) [rad], along the tangent
/// direction `direction` [rad] (0: increasing beta, pi/2: increasing phi); on a pole, where phi
/// names no direction, the clock angle phi picks it.
[[nodiscard]] Eigen::Vector3d offset_normal(double beta, double phi, double offset, double direction);

}  // namespace sailcone::model
