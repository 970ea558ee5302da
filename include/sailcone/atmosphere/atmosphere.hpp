// sailcone — embedded atmosphere models for the density rho of Eq. (17) (trade studies).
//  * vallado: the piecewise-exponential model of Vallado, Fundamentals of Astrodynamics and
//    Applications (table of base altitude h_0, nominal density rho_0 and scale height H,
//    0-1000 km): rho = rho_0 exp(-(h - h_0) / H) in the band [h_0, next h_0). The 350 km row
//    is the self-consistent 9.518e-12 kg/m^3 (a common misprint is 9.158e-12).
//  * Harris-Priester (Montenbruck & Gill, Satellite Orbits, Table 3.8; mean solar activity),
//    100-1000 km, exponential between tabulated points:
//      harris_priester_min: the minimum (antapex, night-side) column, the low bound;
//      harris_priester_max: the maximum (apex, bulge) column, the high bound;
//      harris_priester_orbit_average: rho_min + (rho_max - rho_min) <cos^n(psi/2)>, the
//        diurnal bulge averaged over a circular orbit whose normal points at the sun (the
//        paper's dawn-dusk case, s = o): with the bulge apex 30 deg east of the sun in the
//        equator, cos psi = (1/2) cos u along the orbit, so <((1 + cos u / 2) / 2)^(n/2)>
//        over the argument of latitude u; n = 6 (polar orbits, M&G) by default.
//  * nrlmsise00: the NRLMSISE-00 empirical model (atmosphere/nrlmsise00), driven by the solar and
//    geomagnetic activity (atmosphere/solar_activity); its density is the time average over the
//    circular orbit at the altitude, sampled where the sail is (atmosphere/orbit_density), and the
//    instantaneous one along the orbit in the dynamics. 0-1000 km.
// Above 1000 km the tables end: a density there is an error unless `extrapolate_above` is
// set, when the last band's scale height is continued (documented, never silent).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "sailcone/atmosphere/orbit_density.hpp"
#include "sailcone/atmosphere/solar_activity.hpp"

namespace sailcone::atmosphere {

enum class AtmosphereModel {
  vallado,
  harris_priester_min,
  harris_priester_max,
  harris_priester_orbit_average,
  nrlmsise00
};

[[nodiscard]] std::string_view atmosphere_label(AtmosphereModel m);
[[nodiscard]] std::optional<AtmosphereModel> atmosphere_from_label(std::string_view label);
/// Every model's label, in enum order (for messages and enum<->string tables).
[[nodiscard]] std::span<const std::string_view> atmosphere_labels();

struct AtmosphereSpec {
  AtmosphereModel model = AtmosphereModel::vallado;
  double bulge_exponent = 6.0;     ///< [-] n of cos^n(psi/2), in [2, 6] (orbit average only)
  bool extrapolate_above = false;  ///< continue the top band above 1000 km instead of refusing
  /// nrlmsise00: the activity as the config gives it (`environment.solar_activity`; absent:
  /// the mean level).
  std::shared_ptr<const SolarActivitySpec> solar_activity;
  /// nrlmsise00, once resolved for a design (resolve_density): the activity at its date and
  /// the sampling geometry of its orbit.
  struct Resolved {
    SolarActivity activity;
    DensityOrbitGeometry geometry;
  };
  std::optional<Resolved> nrlmsise;
};

/// [m] the altitude range a model is tabulated over.
struct AltitudeRange {
  double lo;  ///< [m]
  double hi;  ///< [m]
};
[[nodiscard]] AltitudeRange atmosphere_range(AtmosphereModel m);

/// [kg/m^3] density at altitude [m] (nrlmsise00: the orbit average of the circular orbit there,
/// with the resolved activity and geometry, or the paper's geometry and the spec's activity
/// when unresolved). Outside the table (below its first row; above 1000 km
/// unless extrapolating) throws std::invalid_argument naming `key`, the range and the value.
[[nodiscard]] double atmosphere_density(const AtmosphereSpec& spec, double altitude,
                                        std::string_view key = "orbit.altitude");

/// [-] <cos^n(psi/2)> over a dawn-dusk orbit (see above); 11/64 for n = 6, 1/2 for n = 2.
[[nodiscard]] double harris_priester_orbit_bulge_factor(double exponent);

/// One tabulated row, for tests and the README: base altitude [m], density(ies) [kg/m^3].
struct ValladoRow {
  double base_altitude;  ///< [m] h_0
  double density;        ///< [kg/m^3] rho_0
  double scale_height;   ///< [m] H
};
struct HarrisPriesterRow {
  double altitude;     ///< [m]
  double density_min;  ///< [kg/m^3] antapex
  double density_max;  ///< [kg/m^3] apex
};
[[nodiscard]] std::span<const ValladoRow> vallado_table();
[[nodiscard]] std::span<const HarrisPriesterRow> harris_priester_table();

}  // namespace sailcone::atmosphere
