// sailcone — what changes along the orbit when it is not the paper's circle with the sun on its
// normal (issue "mission geometry"). Keplerian motion in the orbit plane of the inertial frame A
// (x_A toward the orbit's reference direction, the ascending node when the orbit is placed;
// z_A = o): the mean anomaly M = n t (t = 0 at perigee), Kepler's equation M = E - e sin E for
// the eccentric anomaly, the true anomaly nu and the argument of latitude theta = omega + nu.
// The LVLH frame L = (r, o x r, o) turns at theta' = n (1 + e cos nu)^2 / (1 - e^2)^(3/2) with
// theta'' = -2 n^2 e sin nu (1 + e cos nu)^3 / (1 - e^2)^3; the velocity in L is
// sqrt(mu / p) (e sin nu, 1 + e cos nu, 0), so it leaves the along-track axis by the flight-path
// angle. Relative to the circular orbit of the same semi-major axis a, whose coefficients the
// case carries (tau_am at rho(a) and v^2 = mu / a, Eq. 17; tau_gm with omega_o^2 = mu / a^3,
// Eq. 24): the aerodynamic moment scales by rho(r) v^2 / (rho(a) mu / a), the gravity gradient
// by (a / r)^3. The sun is fixed in A at `sun_offset` from o, its projection on the orbit plane
// at `sun_azimuth` from x_A. Shadow: the Earth's cylinder (astro/eclipse), in L: s.r < 0 and
// r |s x r_hat| < R. With e = 0 every quantity is the circular one exactly (nu = M, no
// Kepler iteration, scales of exactly 1).
#pragma once

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "sailcone/astro/mission_orbit.hpp"
#include "sailcone/atmosphere/atmosphere.hpp"
#include "sailcone/model/design.hpp"

namespace sailcone::model {

/// The orbit as the attitude dynamics see it. Defaults: the paper's circle.
struct OrbitMotion {
  double eccentricity = 0.0;         ///< [-] e in [0, 0.5)
  double argument_of_perigee = 0.0;  ///< [rad] omega, from x_A
  double sun_azimuth = 0.0;          ///< [rad] the sun's projection on the orbit plane, from x_A
  bool shadow = false;               ///< the solar torque (and force) off in the Earth's cylinder shadow
  double semi_major_axis = 0.0;      ///< [m] a (needed for the shadow and the density; 0 = unknown)
  double body_radius = 0.0;          ///< [m] R (shadow and altitude)
  /// The density along an eccentric orbit: the model at the instantaneous altitude, against
  /// `reference_density` (the rho the case's tau_am was computed with). Without a model an
  /// eccentric orbit has no drag variation to apply and is refused where it enters (config).
  std::optional<atmosphere::AtmosphereSpec> atmosphere;
  double reference_density = 0.0;  ///< [kg/m^3]
  /// nrlmsise00: the density along the orbit (atmosphere/orbit_density), which replaces the
  /// altitude-only model above and applies to a circle too (rho(M) / reference_density).
  std::shared_ptr<const atmosphere::OrbitDensityProfile> density_profile;
  /// [-] the exponent on that ratio: 1 is the model, 0 a constant density (the periodic
  /// engine's continuation from the unperturbed orbit scales it with the other imperfections).
  double density_variation = 1.0;
  [[nodiscard]] bool eccentric() const { return eccentricity != 0.0; }
  /// The drag torque varies along the orbit (eccentric, or an atmosphere that varies around it).
  [[nodiscard]] bool varying_drag() const { return eccentric() || (density_profile && density_variation != 0.0); }
};

/// The orbit of a physical design: its eccentricity and perigee, the shadow switch, and the
/// atmosphere for the density along it (nrlmsise00: its profile at the design's date; the
/// sun's azimuth is left at 0: see place_sun).
[[nodiscard]] OrbitMotion orbit_motion(const Design& d);

/// The sun and perigee of a placed orbit at one date: sets o's sun azimuth and perigee, and
/// returns the sun's angle to the orbit normal [rad] (the plant's sun_offset).
[[nodiscard]] double place_sun(OrbitMotion& o, const astro::SeasonGeometry& g);

/// nrlmsise00: the density profile of design `d`'s orbit at `jd` (its atmosphere resolved),
/// with the activity at that date; null for the other models.
[[nodiscard]] std::shared_ptr<const atmosphere::OrbitDensityProfile> density_profile_at(const Design& d,
                                                                                        std::optional<double> jd);

/// The orbit at one instant.
struct OrbitPoint {
  double true_anomaly;        ///< [rad] nu
  double latitude_argument;   ///< [rad] theta = omega + nu, the angle of r from x_A
  double frame_rate;          ///< [rad/s] theta', the rate of L about o
  double frame_acceleration;  ///< [rad/s^2] theta''
  double radius_ratio;        ///< [-] r / a
  Eigen::Vector3d v_hat_L;    ///< [-] velocity direction in L
  double aero_scale;          ///< [-] rho(r) v^2 / (rho(a) mu / a)
  double gravity_scale;       ///< [-] (a / r)^3
};

/// The orbit at mean anomaly `mean_anomaly` [rad] for mean motion `mean_motion` [rad/s].
[[nodiscard]] OrbitPoint orbit_point(const OrbitMotion& o, double mean_anomaly, double mean_motion);

/// [-] the sun direction in A.
[[nodiscard]] Eigen::Vector3d sun_A(const OrbitMotion& o, double sun_offset /*[rad]*/);

/// [-] the sun direction in L at argument of latitude theta [rad].
[[nodiscard]] Eigen::Vector3d sun_L(const Eigen::Vector3d& s_A, double latitude_argument);

/// In the cylinder shadow at this point, for the sun at s_L (always false without `shadow`).
[[nodiscard]] bool in_shadow(const OrbitMotion& o, const OrbitPoint& p, const Eigen::Vector3d& s_L);

}  // namespace sailcone::model
