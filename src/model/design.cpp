#include "sailcone/model/design.hpp"
#include "sailcone/exceptions.hpp"

#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace sailcone::model {

double bus_position_for_cm_offset(double cm_offset, double sail_mass, double bus_mass) {
  return (sail_mass + bus_mass) * cm_offset / bus_mass;
}

double cm_offset_for_bus_position(double bus_position, double sail_mass, double bus_mass) {
  return bus_position * bus_mass / (sail_mass + bus_mass);
}

void resolve_density(Environment& env, double altitude, std::string_view key) {
  if (env.atmosphere && !env.density_explicit)
    env.density = atmosphere::atmosphere_density(*env.atmosphere, altitude, key);
}

void resolve_density(Design& d, std::string_view key, std::optional<double> jd) {
  Environment& env = d.environment;
  if (!env.atmosphere || env.density_explicit) return;
  if (env.atmosphere->model == atmosphere::AtmosphereModel::nrlmsise00) {
    atmosphere::AtmosphereSpec::Resolved r{};
    r.geometry = atmosphere::density_orbit_geometry(d.orbit, jd);
    const std::optional<double> date = d.orbit.placement ? std::optional<double>(r.geometry.jd) : std::nullopt;
    const atmosphere::SolarActivitySpec given =
        env.atmosphere->solar_activity ? *env.atmosphere->solar_activity : atmosphere::SolarActivitySpec{};
    r.activity = given.at(date, "environment.solar_activity.profile");
    env.atmosphere->nrlmsise = r;
  }
  env.density = atmosphere::atmosphere_density(*env.atmosphere, d.orbit.altitude, key);
}

void check_orbit_shape(const Design& d, std::string_view key) {
  const double e = d.orbit.eccentricity;
  if (e == 0.0) return;
  const auto fail = [](std::string_view k, const std::string& what) {
    throw input_error(fmt::format("{}: {}", k, what));
  };
  const auto format_number = [](double v) { return fmt::format("{}", v); };
  const auto atmosphere_choices = [] {
    std::string out;
    for (const std::string_view l : atmosphere::atmosphere_labels())
      out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", l);
    return out;
  };
  const double a = d.orbit.body_radius + d.orbit.altitude;
  const double perigee = a * (1.0 - e) - d.orbit.body_radius;
  const double apogee = a * (1.0 + e) - d.orbit.body_radius;
  if (perigee <= 0.0) {
    fail(key, fmt::format("puts the perigee inside the body (altitude {:.1f} km at a - R = {:.1f} km); "
                          "must be < {:.6g} here, got {}",
                          perigee / 1e3, d.orbit.altitude / 1e3, d.orbit.altitude / a, format_number(e)));
  }
  const Environment& env = d.environment;
  if (env.atmosphere && !env.density_explicit) {
    const atmosphere::AltitudeRange r = atmosphere::atmosphere_range(env.atmosphere->model);
    if (perigee < r.lo) {
      fail(key, fmt::format("puts the perigee at {:.1f} km, below the floor of the \"{}\" atmosphere table "
                            "({:.0f} km); must be <= {:.6g} here, got {}",
                            perigee / 1e3, atmosphere::atmosphere_label(env.atmosphere->model), r.lo / 1e3,
                            (a - d.orbit.body_radius - r.lo) / a, format_number(e)));
    }
    if (apogee > r.hi && !env.atmosphere->extrapolate_above) {
      fail(key, fmt::format("puts the apogee at {:.1f} km, above the top of the \"{}\" atmosphere table "
                            "({:.0f} km; set environment.extrapolate_above_table to continue it); must be "
                            "<= {:.6g} here, got {}",
                            apogee / 1e3, atmosphere::atmosphere_label(env.atmosphere->model), r.hi / 1e3,
                            (r.hi + d.orbit.body_radius - a) / a, format_number(e)));
    }
  } else if (env.density != 0.0) {
    fail(key, fmt::format("an eccentric orbit (got {}) needs the density at every altitude along it: "
                          "name a model in environment.atmosphere ({}) instead of one environment.density",
                          format_number(e), atmosphere_choices()));
  }
}

}  // namespace sailcone::model
