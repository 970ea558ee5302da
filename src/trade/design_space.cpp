#include "sailcone/trade/design_space.hpp"

#include "sailcone/astro/mission_orbit.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/orbit_precession.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone::trade {

namespace {
constexpr std::array<std::string_view, axis_count> keys{
    "altitude",         "cm_offset",         "sail_area",  "sail_mass",  "bus_mass",
    "drag_coefficient", "specular_fraction", "atmosphere", "spin_ratio", "target_beta",
    "eccentricity",     "inclination",       "ltan_hours", "epoch",      "f107"};
constexpr std::array<std::string_view, axis_count> units{"m", "m",   "m^2", "kg",  "kg", "-", "-",  "",
                                                         "-", "rad", "-",   "rad", "h",  "d", "sfu"};
}  // namespace

std::string_view axis_key(Axis a) {
  return keys[static_cast<std::size_t>(a)];
}
std::string_view axis_unit(Axis a) {
  return units[static_cast<std::size_t>(a)];
}

std::optional<Axis> axis_from_key(std::string_view key) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == key) return static_cast<Axis>(i);
  }
  return std::nullopt;
}

std::size_t point_count(const TradeSpec& spec) {
  std::size_t n = 1;
  for (const AxisValues& a : spec.axes) n *= a.values.size();
  return n;
}

std::array<std::size_t, axis_count> point_coordinates(const TradeSpec& spec, std::size_t index) {
  // Mixed radix, last axis fastest.
  std::array<std::size_t, axis_count> c{};
  for (std::size_t i = spec.axes.size(); i-- > 0;) {
    const AxisValues& a = spec.axes[i];
    c[static_cast<std::size_t>(a.axis)] = index % a.values.size();
    index /= a.values.size();
  }
  return c;
}

DesignPoint design_point(const TradeSpec& spec, std::size_t index) {
  DesignPoint p{};
  p.index = index;
  p.design = spec.base;
  p.spin_ratio = 0.0;
  p.coordinate = point_coordinates(spec, index);
  std::array<double, axis_count> value{};
  std::array<bool, axis_count> given{};
  for (const AxisValues& a : spec.axes) {
    const auto slot = static_cast<std::size_t>(a.axis);
    value[slot] = a.values[p.coordinate[slot]];
    given[slot] = true;
  }
  auto has = [&](Axis a) { return given[static_cast<std::size_t>(a)]; };
  auto get = [&](Axis a) { return value[static_cast<std::size_t>(a)]; };
  model::Sailcraft& c = p.design.sailcraft;
  if (has(Axis::altitude)) p.design.orbit.altitude = get(Axis::altitude);
  if (has(Axis::cm_offset)) c.cm_offset = get(Axis::cm_offset);
  if (has(Axis::sail_area)) c.sail_area = get(Axis::sail_area);
  if (has(Axis::sail_mass)) c.sail_mass = get(Axis::sail_mass);
  if (has(Axis::bus_mass)) c.bus_mass = get(Axis::bus_mass);
  if (has(Axis::drag_coefficient)) c.drag_coefficient = get(Axis::drag_coefficient);
  if (has(Axis::specular_fraction)) c.specular_fraction = get(Axis::specular_fraction);
  model::Environment& env = p.design.environment;
  if (has(Axis::atmosphere)) {
    atmosphere::AtmosphereSpec a = env.atmosphere.value_or(atmosphere::AtmosphereSpec{});
    a.model = static_cast<atmosphere::AtmosphereModel>(static_cast<int>(get(Axis::atmosphere)));
    env.atmosphere = a;
    env.density_explicit = false;
  }
  p.mission = spec.season.has_value();
  astro::Orbit& o = p.design.orbit;
  if (has(Axis::eccentricity)) o.eccentricity = get(Axis::eccentricity);
  model::check_orbit_shape(p.design, "trade.sweep.eccentricity");
  if (has(Axis::inclination) || has(Axis::ltan_hours) || has(Axis::epoch)) {
    // The config checked that base and axes together place the orbit.
    if (!o.placement) {
      o.placement = astro::OrbitPlacement{};
      env.shadow = true;
    }
    astro::OrbitPlacement& pl = *o.placement;
    if (has(Axis::inclination)) {
      pl.inclination = get(Axis::inclination);
      pl.sun_synchronous = false;
    }
    if (has(Axis::ltan_hours)) {
      pl.ltan_hours = get(Axis::ltan_hours);
      pl.raan.reset();
    }
    if (has(Axis::epoch)) {
      pl.epoch_jd = get(Axis::epoch);
      pl.epoch = astro::iso8601_utc(pl.epoch_jd);
    }
  }
  if (o.placement && o.placement->sun_synchronous) {
    // A sun-synchronous orbit's inclination follows its altitude and eccentricity.
    const astro::OrbitShape shape{o.body_radius + o.altitude, o.eccentricity, o.gravitational_parameter, o.body_radius,
                                  constants::earth_j2};
    try {
      o.placement->inclination = astro::sun_synchronous_inclination(shape);
    } catch (const std::invalid_argument& e) {
      throw input_error(fmt::format("trade.sweep.altitude: orbit.{}", e.what()));
    }
  }
  // The node's right ascension as the dynamics use it (a local time of the node is resolved at
  // the epoch): the records name the plane with it either way.
  if (o.placement) p.raan = o.placement->raan ? *o.placement->raan : astro::mission_orbit(o).raan_at_epoch;
  // The density once the point's orbit (plane, date) is set: NRLMSISE-00 needs them, and its
  // activity from the f107 axis.
  if (has(Axis::f107) && env.atmosphere && !env.density_explicit) {
    atmosphere::SolarActivitySpec a;
    a.kind = atmosphere::SolarActivitySpec::Kind::values;
    const atmosphere::SolarActivitySpec base =
        env.atmosphere->solar_activity ? *env.atmosphere->solar_activity : atmosphere::SolarActivitySpec{};
    const double ap = base.needs_date() ? atmosphere::solar_activity_of(atmosphere::SolarActivityLevel::mean).ap
                                        : base.at(std::nullopt, "environment.solar_activity").ap;
    a.values = {get(Axis::f107), get(Axis::f107), ap};
    env.atmosphere->solar_activity = std::make_shared<const atmosphere::SolarActivitySpec>(a);
  }
  model::resolve_density(p.design, "trade.sweep.altitude");
  p.spin_ratio = has(Axis::spin_ratio) ? get(Axis::spin_ratio) : 0.0;
  if (has(Axis::target_beta)) p.target_beta = get(Axis::target_beta);
  return p;
}

double axis_value(const DesignPoint& p, Axis axis) {
  const model::Sailcraft& c = p.design.sailcraft;
  switch (axis) {
    case Axis::altitude:
      return p.design.orbit.altitude;
    case Axis::cm_offset:
      return c.cm_offset;
    case Axis::sail_area:
      return c.sail_area;
    case Axis::sail_mass:
      return c.sail_mass;
    case Axis::bus_mass:
      return c.bus_mass;
    case Axis::drag_coefficient:
      return c.drag_coefficient;
    case Axis::specular_fraction:
      return c.specular_fraction;
    case Axis::atmosphere:
      return p.design.environment.atmosphere ? static_cast<double>(p.design.environment.atmosphere->model) : -1.0;
    case Axis::spin_ratio:
      return p.spin_ratio;
    case Axis::target_beta:
      return p.target_beta.value_or(0.0);
    case Axis::eccentricity:
      return p.design.orbit.eccentricity;
    case Axis::inclination:
      return p.design.orbit.placement ? p.design.orbit.placement->inclination : 0.0;
    case Axis::ltan_hours:
      return p.design.orbit.placement && p.design.orbit.placement->ltan_hours ? *p.design.orbit.placement->ltan_hours
                                                                              : 0.0;
    case Axis::epoch:
      return p.design.orbit.placement ? p.design.orbit.placement->epoch_jd : 0.0;
    case Axis::f107: {
      const auto& a = p.design.environment.atmosphere;
      return a && a->nrlmsise ? a->nrlmsise->activity.f107 : 0.0;
    }
  }
  throw input_error("axis_value: unknown axis");
}

}  // namespace sailcone::trade
