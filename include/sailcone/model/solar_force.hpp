// sailcone — solar radiation force on the flat sail, consistent with Eq. (19): an absorbed
// part (1 - f_s) along the light, and a specular part f_s along the normal,
//   F = -P A |s.n| [ (1 - f_s) s + 2 f_s (s.n) n ]     (s: sailcraft-to-sun unit vector)
// The absorbed part alone gives the torque of Eq. (19) (the specular force acts along n,
// through the c.m. offset axis); a perfect sail facing the sun feels 2 P A (Sec. I).
// Whether an attitude raises the orbit follows from this force, not from the type label
// (docs/corrections.md §12): with s = o the along-track part is -2 P A f_s |cos b| cos b sin b cos phi.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace sailcone::model {

/// [N] force in L for pressure P [N/m^2], area A [m^2], specular fraction f_s. Inline: the
/// design optimization's scan (model::semimajor_rates) evaluates it for 2048 normals a point.
[[nodiscard]] inline Eigen::Vector3d solar_force_L(const Eigen::Vector3d& n_L, const Eigen::Vector3d& s_L,
                                                   double pressure, double area, double specular_fraction) {
  const double c = s_L.dot(n_L);
  return -pressure * area * std::abs(c) * ((1.0 - specular_fraction) * s_L + 2.0 * specular_fraction * c * n_L);
}

/// Sign of the along-track (v) solar thrust: +1 raises the orbit, -1 lowers it, 0 none (to
/// rounding). With s = o it is the sign of -cos b cos phi for any f_s > 0.
[[nodiscard]] int along_track_thrust_sign(const Eigen::Vector3d& n_L, const Eigen::Vector3d& s_L,
                                          double specular_fraction);

}  // namespace sailcone::model
