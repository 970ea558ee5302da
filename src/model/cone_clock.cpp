#include "sailcone/model/cone_clock.hpp"

#include "sailcone/model/torques.hpp"

namespace sailcone::model {

Eigen::Vector3d offset_normal(double beta, double phi, double offset, double direction) {
  const Eigen::Vector3d n0 = normal_from_angles(beta, phi);
  // dn/dbeta, and dn/dphi / sin(beta) = n x dn/dbeta: the tangent plane's two directions.
  Eigen::Vector3d e_beta(std::cos(beta) * -std::sin(phi), std::cos(beta) * std::cos(phi), -std::sin(beta));
  Eigen::Vector3d e_phi = n0.cross(e_beta);
  if (std::sin(beta) < 1e-12) {  // on the pole the clock angle picks the direction
    e_beta = Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0.0) * (std::cos(beta) > 0 ? 1.0 : -1.0);
    e_phi = n0.cross(e_beta);
  }
  const Eigen::Vector3d d = std::cos(direction) * e_beta + std::sin(direction) * e_phi;
  return std::cos(offset) * n0 + std::sin(offset) * d;
}

}  // namespace sailcone::model
