#include "sailcone/model/solar_force.hpp"

#include <cmath>

namespace sailcone::model {

int along_track_thrust_sign(const Eigen::Vector3d& n, const Eigen::Vector3d& s, double f_s) {
  const double fv = solar_force_L(n, s, 1.0, 1.0, f_s).y();
  if (std::abs(fv) < 1e-12) return 0;
  return fv > 0.0 ? 1 : -1;
}

}  // namespace sailcone::model
