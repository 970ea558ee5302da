// sailcone — the NRLMSISE-00 density where the sail is, over one revolution (not in the paper,
// whose rho is one number). The orbit is sampled uniformly in time (mean anomaly M = 2 pi k / N
// from perigee, N = 120): at each sample the position in the Earth-centred inertial frame from
// the inclination, the node's right ascension and the argument of latitude, then the latitude
// (geocentric, on the spherical Earth of radius R the rest of sailcone uses; it differs from
// the geodetic one by at most 0.19 deg), the longitude under the Greenwich mean sidereal time,
// the local solar time from the sun's right ascension (the apparent solar time the model asks
// for) and the altitude r - R. The model's drag density (with anomalous oxygen) is evaluated
// there with the day of year of the revolution's start and its universal time.
//  * The orbit average is the time mean of the samples: it sets tau_am (Eq. 17) for the closed
//    forms and the coefficients.
//  * The profile, linear in ln(rho) between samples, is the instantaneous density of `simulate`,
//    the periodic engine and `season`: the drag torque scales by rho(M) / rho_average. The
//    profile of the revolution at the date is repeated every revolution, so the Earth turning
//    under the orbit (the model's longitude terms, a few percent) is not followed.
// An orbit that is not placed is the paper's: its normal on the sun, i.e. a polar dawn-dusk
// orbit, taken at the March equinox of 2000 (2000-03-20 07:35 UTC).
#pragma once

#include <optional>
#include <vector>

#include "sailcone/astro/orbit.hpp"
#include "sailcone/atmosphere/solar_activity.hpp"

namespace sailcone::atmosphere {

/// [d] The date of the paper's geometry: the March equinox of 2000, 2000-03-20 07:35 UTC.
inline constexpr double paper_geometry_jd = 2451623.81597;

struct DensityOrbitGeometry {
  double semi_major_axis;          ///< [m] a
  double eccentricity;             ///< [-] e
  double argument_of_perigee;      ///< [rad] from the node
  double inclination;              ///< [rad]
  double raan;                     ///< [rad] right ascension of the node at `jd`
  double jd;                       ///< [d] UTC of the perigee passage that starts the revolution
  double gravitational_parameter;  ///< [m^3/s^2]
  double body_radius;              ///< [m]
  bool paper_geometry;             ///< not placed: polar, normal on the sun, at paper_geometry_jd
};

/// The sampling geometry of an orbit at `jd` (a placed orbit: its node and perigee drifted
/// with J2 to the date; default: its epoch). An orbit that is not placed takes the paper's.
[[nodiscard]] DensityOrbitGeometry density_orbit_geometry(const astro::Orbit& o,
                                                          std::optional<double> jd = std::nullopt);

struct OrbitDensityProfile {
  std::vector<double> log_density;  ///< ln(rho [kg/m^3]) at M_k = 2 pi k / N, k = 0..N-1
  double mean = 0.0;                ///< [kg/m^3] the time average over the revolution
  double min = 0.0;                 ///< [kg/m^3]
  double max = 0.0;                 ///< [kg/m^3]
  SolarActivity activity{};         ///< the inputs it was evaluated with
  /// [kg/m^3] at mean anomaly M [rad] (periodic; linear in ln rho between samples).
  [[nodiscard]] double at(double mean_anomaly) const;
};

inline constexpr std::size_t orbit_density_samples = 120;

[[nodiscard]] OrbitDensityProfile nrlmsise00_orbit_profile(const DensityOrbitGeometry& g, const SolarActivity& a,
                                                           std::size_t samples = orbit_density_samples);

}  // namespace sailcone::atmosphere
