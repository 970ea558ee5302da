// sailcone — what an attitude equilibrium does to the circular orbit (trade studies).
// Forces at a sail normal n (in L = (r, v, o)):
//   solar: the flat plate of model/solar_force, consistent with Eq. (19);
//   drag:  F_d = -1/2 rho C_D v^2 A |v.n| v, the force whose moment about the c.m. is the
//          aerodynamic torque of Eq. (17) (tau_am = 1/2 r_c rho C_D v^2 A_s).
// Gauss' equation for a circular orbit (e = 0, p = r = a): only the along-track part F_v
// changes the semimajor axis, da/dt = 2 F_v / (m omega_o). Per orbit (T = 2 pi / omega_o):
// delta v = F_v T / m, delta a = 4 pi F_v / (m omega_o^2). Whether the orbit is raised is the
// sign of F_v, never the type label (docs/corrections.md §12). Radial and normal parts change e, i and
// Omega, not a, and are reported but not integrated.
#pragma once

#include <span>

#include <Eigen/Core>

#include "sailcone/model/design.hpp"

namespace sailcone::model {

/// The inputs the forces depend on (from a Design, or given).
struct OrbitEffectInputs {
  double solar_pressure;     ///< [N/m^2] P
  double sail_area;          ///< [m^2] A
  double specular_fraction;  ///< [-] f_s
  double density;            ///< [kg/m^3] rho
  double drag_coefficient;   ///< [-] C_D
  double speed;              ///< [m/s] v relative to the atmosphere
  double mass;               ///< [kg] total
  double orbit_rate;         ///< [rad/s] omega_o
};
[[nodiscard]] OrbitEffectInputs orbit_effect_inputs(const Design& design);

struct OrbitEffect {
  Eigen::Vector3d solar_force_L;  ///< [N]
  Eigen::Vector3d drag_force_L;   ///< [N]
  double along_track_solar;       ///< [N] solar part of F_v
  double along_track_total;       ///< [N] F_v, solar plus drag
  double semimajor_rate;          ///< [m/s] da/dt from F_v (Gauss)
  double delta_v_per_orbit;       ///< [m/s]
  double delta_a_per_orbit;       ///< [m]
  double delta_a_per_day;         ///< [m] over 86 400 s
  int raises;                     ///< sign of F_v: +1 raises, -1 lowers, 0 neither
};

/// Forces and orbit change at normal n_L with the sun along s_L.
[[nodiscard]] OrbitEffect orbit_effect(const OrbitEffectInputs& in, const Eigen::Vector3d& n_L,
                                       const Eigen::Vector3d& s_L);

/// [m/s] orbit_effect(in, n_L, s_L).semimajor_rate alone, by the same operations (the same
/// bits, tested), for scans that rank thousands of normals by it before they need the rest.
[[nodiscard]] double semimajor_rate(const OrbitEffectInputs& in, const Eigen::Vector3d& n_L,
                                    const Eigen::Vector3d& s_L);
/// semimajor_rate at each of `n_L` into `rates` (the same size; std::invalid_argument if not).
void semimajor_rates(const OrbitEffectInputs& in, std::span<const Eigen::Vector3d> n_L, const Eigen::Vector3d& s_L,
                     std::span<double> rates);

/// [m/s per rad] a bound on |d semimajor_rate / d theta| for a normal n_L(theta) turning at unit
/// rate (|dn/dtheta| = 1, as a type III branch in beta) and a unit s_L:
///   2 (P A (1 + 5 f_s) + q) / (m omega_o),   q = 1/2 rho C_D v^2 A,
/// since |d|s.n|/dtheta|, |d(s.n)/dtheta| and |dn_v/dtheta| are at most 1: the absorbed part of
/// the solar force contributes P A (1 - f_s), the specular part 2 P A f_s (1 + 1 + 1), the drag q.
/// What lets a scan tell that a branch cannot win within a few cells of its best point.
[[nodiscard]] double semimajor_rate_lipschitz(const OrbitEffectInputs& in);

/// [s] the seconds in the day of the per-day rate.
inline constexpr double seconds_per_day = 86400.0;

}  // namespace sailcone::model
