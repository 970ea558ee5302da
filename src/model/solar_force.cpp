#include "sailcone/model/solar_force.hpp"

#include <cmath>

namespace sailcone::model {

Eigen::Vector3d solar_force_L(const Eigen::Vector3d& n, const Eigen::Vector3d& s, double pressure, double area,
                              double f_s) {
  const double c = s.dot(n);
  return -pressure * area * std::abs(c) * ((1.0 - f_s) * s + 2.0 * f_s * c * n);
}

int along_track_thrust_sign(const Eigen::Vector3d& n, const Eigen::Vector3d& s, double f_s) {
  const double fv = solar_force_L(n, s, 1.0, 1.0, f_s).y();
  if (std::abs(fv) < 1e-12) return 0;
  return fv > 0.0 ? 1 : -1;
}

}  // namespace sailcone::model
