// sailcone — the physical description of a case: sailcraft, circular orbit, environment.
// Paper Sec. II.B (square flat sail, bus on the normal axis) and Sec. III.A (the
// parameters that enter the moment coefficients of Eqs. 17-24).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "sailcone/astro/orbit.hpp"
#include "sailcone/atmosphere/atmosphere.hpp"

namespace sailcone::model {

/// Square flat sail plus a point-mass bus on the sail normal axis.
struct Sailcraft {
  double sail_area;                          ///< [m^2] A_s, area of the square sail
  double sail_mass;                          ///< [kg] mass of the sail membrane and booms (uniform plate)
  double bus_mass;                           ///< [kg] point mass on the normal axis
  double cm_offset;                          ///< [m] r_c, c.p.-c.m. offset along n (c.p. at the sail centroid)
  double drag_coefficient;                   ///< [-] C_D
  double specular_fraction;                  ///< [-] f_s in [0, 1]
  std::optional<double> inertia_normal;      ///< [kg m^2] I_n override (else plate + bus)
  std::optional<double> inertia_transverse;  ///< [kg m^2] I_T override (else plate + bus)
};

struct Environment {
  double density;         ///< [kg/m^3] rho at the orbit altitude
  double solar_pressure;  ///< [N/m^2] P on an absorbing surface
  /// The atmosphere model named in the config; the density came from it unless
  /// `density_explicit` (an explicit density overrides the model).
  std::optional<atmosphere::AtmosphereSpec> atmosphere;
  bool density_explicit = true;
  /// The Earth's cylinder shadow switches the solar torque off (`environment.shadow`):
  /// by default on when the orbit is placed among the seasons (its sun can set), off otherwise.
  bool shadow = false;
};

struct Design {
  Sailcraft sailcraft;
  astro::Orbit orbit;
  Environment environment;
};

/// [m] distance of the bus from the sail plane that gives the c.m. offset r_c:
/// m_bus d = (m_sail + m_bus) r_c.
[[nodiscard]] double bus_position_for_cm_offset(double cm_offset, double sail_mass, double bus_mass);
/// [m] the c.m. offset r_c of a bus at distance d from the sail plane (the inverse).
[[nodiscard]] double cm_offset_for_bus_position(double bus_position, double sail_mass, double bus_mass);

/// The one rule for the density: an explicit density stands; otherwise the atmosphere model
/// gives it at `altitude` [m] (an altitude outside the model's table throws
/// std::invalid_argument naming `key`). Without either the density is left as it is.
void resolve_density(Environment& env, double altitude, std::string_view key);

/// The same for a whole design, and the one that resolves nrlmsise00: its activity at the
/// design's date (a placed orbit's epoch, or `jd`: a season date) and the sampling geometry
/// of its orbit there, then the orbit-average density. A profile of activity for an orbit
/// without a date throws std::invalid_argument naming environment.solar_activity.profile.
void resolve_density(Design& d, std::string_view key, std::optional<double> jd = std::nullopt);

/// An eccentric orbit's perigee above the body and, with an atmosphere model, inside its table
/// (the apogee below its top unless extrapolating); an eccentric orbit with one explicit nonzero
/// density is refused (the density is needed at every altitude). Throws std::invalid_argument
/// naming `key`, the range and the value. Nothing to check at e = 0.
void check_orbit_shape(const Design& d, std::string_view key);

}  // namespace sailcone::model
