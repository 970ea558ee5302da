#include "sailcone/atmosphere/atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone::atmosphere {

namespace {

constexpr double km = 1000.0;

// Vallado, Fundamentals of Astrodynamics and Applications, exponential atmosphere table:
// h_0 [km], rho_0 [kg/m^3], H [km]. Values as printed, in SI below.
constexpr std::array<ValladoRow, 28> vallado_rows{{
    {0 * km, 1.225, 7.249 * km},         {25 * km, 3.899e-2, 6.349 * km},    {30 * km, 1.774e-2, 6.682 * km},
    {40 * km, 3.972e-3, 7.554 * km},     {50 * km, 1.057e-3, 8.382 * km},    {60 * km, 3.206e-4, 7.714 * km},
    {70 * km, 8.770e-5, 6.549 * km},     {80 * km, 1.905e-5, 5.799 * km},    {90 * km, 3.396e-6, 5.382 * km},
    {100 * km, 5.297e-7, 5.877 * km},    {110 * km, 9.661e-8, 7.263 * km},   {120 * km, 2.438e-8, 9.473 * km},
    {130 * km, 8.484e-9, 12.636 * km},   {140 * km, 3.845e-9, 16.149 * km},  {150 * km, 2.070e-9, 22.523 * km},
    {180 * km, 5.464e-10, 29.740 * km},  {200 * km, 2.789e-10, 37.105 * km}, {250 * km, 7.248e-11, 45.546 * km},
    {300 * km, 2.418e-11, 53.628 * km},  {350 * km, 9.518e-12, 53.298 * km}, {400 * km, 3.725e-12, 58.515 * km},
    {450 * km, 1.585e-12, 60.828 * km},  {500 * km, 6.967e-13, 63.822 * km}, {600 * km, 1.454e-13, 71.835 * km},
    {700 * km, 3.614e-14, 88.667 * km},  {800 * km, 1.170e-14, 124.64 * km}, {900 * km, 5.245e-15, 181.05 * km},
    {1000 * km, 3.019e-15, 268.00 * km},
}};

// Montenbruck & Gill, Satellite Orbits, Table 3.8 (Harris-Priester, mean solar activity):
// h [km], rho_min, rho_max [g/km^3] = 1e-12 kg/m^3.
constexpr double g_km3 = 1e-12;
constexpr std::array<HarrisPriesterRow, 50> hp_rows{{
    {100 * km, 497400.0 * g_km3, 497400.0 * g_km3}, {120 * km, 24900.0 * g_km3, 24900.0 * g_km3},
    {130 * km, 8377.0 * g_km3, 8710.0 * g_km3},     {140 * km, 3899.0 * g_km3, 4059.0 * g_km3},
    {150 * km, 2122.0 * g_km3, 2215.0 * g_km3},     {160 * km, 1263.0 * g_km3, 1344.0 * g_km3},
    {170 * km, 800.8 * g_km3, 875.8 * g_km3},       {180 * km, 528.3 * g_km3, 601.0 * g_km3},
    {190 * km, 361.7 * g_km3, 429.7 * g_km3},       {200 * km, 255.7 * g_km3, 316.2 * g_km3},
    {210 * km, 183.9 * g_km3, 239.6 * g_km3},       {220 * km, 134.1 * g_km3, 185.3 * g_km3},
    {230 * km, 99.49 * g_km3, 145.5 * g_km3},       {240 * km, 74.88 * g_km3, 115.7 * g_km3},
    {250 * km, 57.09 * g_km3, 93.08 * g_km3},       {260 * km, 44.03 * g_km3, 75.55 * g_km3},
    {270 * km, 34.30 * g_km3, 61.82 * g_km3},       {280 * km, 26.97 * g_km3, 50.95 * g_km3},
    {290 * km, 21.39 * g_km3, 42.26 * g_km3},       {300 * km, 17.08 * g_km3, 35.26 * g_km3},
    {320 * km, 10.99 * g_km3, 25.11 * g_km3},       {340 * km, 7.214 * g_km3, 18.19 * g_km3},
    {360 * km, 4.824 * g_km3, 13.37 * g_km3},       {380 * km, 3.274 * g_km3, 9.955 * g_km3},
    {400 * km, 2.249 * g_km3, 7.492 * g_km3},       {420 * km, 1.558 * g_km3, 5.684 * g_km3},
    {440 * km, 1.091 * g_km3, 4.355 * g_km3},       {460 * km, 0.7701 * g_km3, 3.362 * g_km3},
    {480 * km, 0.5474 * g_km3, 2.612 * g_km3},      {500 * km, 0.3916 * g_km3, 2.042 * g_km3},
    {520 * km, 0.2819 * g_km3, 1.605 * g_km3},      {540 * km, 0.2042 * g_km3, 1.267 * g_km3},
    {560 * km, 0.1488 * g_km3, 1.005 * g_km3},      {580 * km, 0.1092 * g_km3, 0.7997 * g_km3},
    {600 * km, 0.08070 * g_km3, 0.6390 * g_km3},    {620 * km, 0.06012 * g_km3, 0.5123 * g_km3},
    {640 * km, 0.04519 * g_km3, 0.4121 * g_km3},    {660 * km, 0.03430 * g_km3, 0.3325 * g_km3},
    {680 * km, 0.02632 * g_km3, 0.2691 * g_km3},    {700 * km, 0.02043 * g_km3, 0.2185 * g_km3},
    {720 * km, 0.01607 * g_km3, 0.1779 * g_km3},    {740 * km, 0.01281 * g_km3, 0.1452 * g_km3},
    {760 * km, 0.01036 * g_km3, 0.1190 * g_km3},    {780 * km, 0.008496 * g_km3, 0.09776 * g_km3},
    {800 * km, 0.007069 * g_km3, 0.08059 * g_km3},  {840 * km, 0.004680 * g_km3, 0.05741 * g_km3},
    {880 * km, 0.003200 * g_km3, 0.04210 * g_km3},  {920 * km, 0.002210 * g_km3, 0.03130 * g_km3},
    {960 * km, 0.001560 * g_km3, 0.02360 * g_km3},  {1000 * km, 0.001150 * g_km3, 0.01810 * g_km3},
}};

constexpr std::array<std::string_view, 5> labels{"vallado", "harris_priester_min", "harris_priester_max",
                                                 "harris_priester_orbit_average", "nrlmsise00"};

[[noreturn]] void out_of_range(std::string_view key, AtmosphereModel m, double altitude, std::string_view why) {
  const AltitudeRange r = atmosphere_range(m);
  throw input_error(fmt::format("{}: the {} atmosphere is {} for altitudes in [{}, {}] km, got {} km{}", key,
                                atmosphere_label(m), m == AtmosphereModel::nrlmsise00 ? "defined" : "tabulated",
                                r.lo / km, r.hi / km, altitude / km, why));
}

/// Exponential interpolation of one Harris-Priester column between its rows.
double hp_column(double altitude, bool max_column) {
  const auto col = [&](const HarrisPriesterRow& r) { return max_column ? r.density_max : r.density_min; };
  // The band whose base is the last row at or below the altitude; the top band serves the
  // 1000 km point itself and any extrapolation.
  std::size_t i = 0;
  while (i + 2 < hp_rows.size() && hp_rows[i + 1].altitude <= altitude) ++i;
  const HarrisPriesterRow& a = hp_rows[i];
  const HarrisPriesterRow& b = hp_rows[i + 1];
  const double scale = (b.altitude - a.altitude) / std::log(col(a) / col(b));
  return col(a) * std::exp(-(altitude - a.altitude) / scale);
}

/// The circular orbit's average at `altitude`; the last few per thread are kept (sweeps and
/// robust searches ask for the same point again and again).
double nrlmsise00_orbit_average(const AtmosphereSpec& spec, double altitude) {
  DensityOrbitGeometry g{};
  SolarActivity a{};
  if (spec.nrlmsise) {
    g = spec.nrlmsise->geometry;
    a = spec.nrlmsise->activity;
  } else {
    astro::Orbit o{altitude, constants::earth_mu, constants::earth_radius, 0.0, 0.0, std::nullopt};
    g = density_orbit_geometry(o);
    a = spec.solar_activity && !spec.solar_activity->needs_date() ? spec.solar_activity->at(std::nullopt, "")
                                                                  : solar_activity_of(SolarActivityLevel::mean);
  }
  g.semi_major_axis = g.body_radius + altitude;
  g.eccentricity = 0.0;
  struct Entry {
    double key[10];
    double value;
  };
  thread_local std::array<Entry, 8> cache{};
  thread_local std::size_t next = 0;
  const double key[10] = {g.semi_major_axis,         g.argument_of_perigee, g.inclination, g.raan,  g.jd,
                          g.gravitational_parameter, g.body_radius,         a.f107,        a.f107a, a.ap};
  for (const Entry& e : cache) {
    if (std::equal(std::begin(key), std::end(key), std::begin(e.key)) && e.value > 0.0) return e.value;
  }
  const double v = nrlmsise00_orbit_profile(g, a).mean;
  Entry& slot = cache[next++ % cache.size()];
  std::copy(std::begin(key), std::end(key), std::begin(slot.key));
  slot.value = v;
  return v;
}

}  // namespace

std::string_view atmosphere_label(AtmosphereModel m) {
  return labels[static_cast<std::size_t>(m)];
}

std::optional<AtmosphereModel> atmosphere_from_label(std::string_view label) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == label) return static_cast<AtmosphereModel>(i);
  }
  return std::nullopt;
}

std::span<const std::string_view> atmosphere_labels() {
  return labels;
}

AltitudeRange atmosphere_range(AtmosphereModel m) {
  if (m == AtmosphereModel::nrlmsise00) return {0.0, 1000.0 * km};
  if (m == AtmosphereModel::vallado) return {vallado_rows.front().base_altitude, vallado_rows.back().base_altitude};
  return {hp_rows.front().altitude, hp_rows.back().altitude};
}

double harris_priester_orbit_bulge_factor(double exponent) {
  // A sweep asks for the same exponent at every point: keep the last one per thread.
  thread_local double last_exponent = std::numeric_limits<double>::quiet_NaN();
  thread_local double last_value = 0.0;
  if (exponent == last_exponent) return last_value;
  // Periodic trapezoid rule over u: exact for the polynomial in cos u of n = 2, 4, 6 and
  // spectrally accurate for any other n in [2, 6].
  constexpr int samples = 256;
  double sum = 0.0;
  for (int j = 0; j < samples; ++j) {
    const double u = 2.0 * constants::pi * j / samples;
    sum += std::pow(0.5 * (1.0 + 0.5 * std::cos(u)), 0.5 * exponent);
  }
  last_exponent = exponent;
  last_value = sum / samples;
  return last_value;
}

double atmosphere_density(const AtmosphereSpec& spec, double altitude, std::string_view key) {
  if (!std::isfinite(altitude)) {
    throw input_error(fmt::format("{}: must be finite [m], got {}", key, altitude));
  }
  const AltitudeRange range = atmosphere_range(spec.model);
  if (altitude < range.lo) out_of_range(key, spec.model, altitude, "");
  if (altitude > range.hi && !spec.extrapolate_above) {
    out_of_range(key, spec.model, altitude, " (set environment.extrapolate_above_table to continue the top band)");
  }
  if (spec.model == AtmosphereModel::nrlmsise00) return nrlmsise00_orbit_average(spec, altitude);
  if (spec.model == AtmosphereModel::vallado) {
    const auto it = std::upper_bound(vallado_rows.begin(), vallado_rows.end(), altitude,
                                     [](double h, const ValladoRow& r) { return h < r.base_altitude; });
    const ValladoRow& r = *(it - 1);
    return r.density * std::exp(-(altitude - r.base_altitude) / r.scale_height);
  }
  const double lo = hp_column(altitude, false);
  const double hi = hp_column(altitude, true);
  switch (spec.model) {
    case AtmosphereModel::harris_priester_min:
      return lo;
    case AtmosphereModel::harris_priester_max:
      return hi;
    default:
      return lo + (hi - lo) * harris_priester_orbit_bulge_factor(spec.bulge_exponent);
  }
}

std::span<const ValladoRow> vallado_table() {
  return vallado_rows;
}
std::span<const HarrisPriesterRow> harris_priester_table() {
  return hp_rows;
}

}  // namespace sailcone::atmosphere
