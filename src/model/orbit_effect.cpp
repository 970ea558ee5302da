#include "sailcone/model/orbit_effect.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/solar_force.hpp"

namespace sailcone::model {

OrbitEffectInputs orbit_effect_inputs(const Design& d) {
  const OrbitState o = circular_orbit(d.orbit);
  OrbitEffectInputs in{};
  in.solar_pressure = d.environment.solar_pressure;
  in.sail_area = d.sailcraft.sail_area;
  in.specular_fraction = d.sailcraft.specular_fraction;
  in.density = d.environment.density;
  in.drag_coefficient = d.sailcraft.drag_coefficient;
  in.speed = o.speed;
  in.mass = d.sailcraft.sail_mass + d.sailcraft.bus_mass;
  in.orbit_rate = o.orbit_rate;
  return in;
}

namespace {

double drag_pressure_area(const OrbitEffectInputs& in) {  // [N] q of orbit_effect
  return 0.5 * in.density * in.drag_coefficient * in.speed * in.speed * in.sail_area;
}

}  // namespace

OrbitEffect orbit_effect(const OrbitEffectInputs& in, const Eigen::Vector3d& n_L, const Eigen::Vector3d& s_L) {
  const Eigen::Vector3d v_hat_L(0.0, 1.0, 0.0);
  OrbitEffect e{};
  e.solar_force_L = solar_force_L(n_L, s_L, in.solar_pressure, in.sail_area, in.specular_fraction);
  const double q = drag_pressure_area(in);
  const double projected = std::abs(v_hat_L.dot(n_L));
  // No -0.0 in the outputs when the sail is edge-on to the flow.
  e.drag_force_L = projected > 0.0 ? Eigen::Vector3d(-q * projected * v_hat_L) : Eigen::Vector3d::Zero();
  e.along_track_solar = e.solar_force_L.dot(v_hat_L);
  e.along_track_total = e.along_track_solar + e.drag_force_L.dot(v_hat_L);
  const double accel = e.along_track_total / in.mass;
  const double period = 2.0 * constants::pi / in.orbit_rate;
  e.semimajor_rate = 2.0 * accel / in.orbit_rate;
  e.delta_v_per_orbit = accel * period;
  e.delta_a_per_orbit = e.semimajor_rate * period;
  e.delta_a_per_day = e.semimajor_rate * seconds_per_day;
  e.raises = e.along_track_total > 0.0 ? 1 : (e.along_track_total < 0.0 ? -1 : 0);
  return e;
}

namespace {

/// orbit_effect's rate from the forces' along-track (y) components alone, each by the operations
/// and in the order orbit_effect's vectors compute it (model/solar_force's expression, taken at
/// its y component), so the tests' equal bits hold. Their dots with v = (0, 1, 0) add only
/// 0 f_x and 0 f_z, signed zeros: leaving them out can change nothing but the sign of a rate
/// that is zero. (rate_at, with the whole vectors, was 28 % of a design optimization in perf.)
double rate_at(const OrbitEffectInputs& in, double q, const Eigen::Vector3d& n_L, const Eigen::Vector3d& s_L) {
  const double c = s_L.dot(n_L);
  const double f_s = in.specular_fraction;
  const double solar_y =
      -in.solar_pressure * in.sail_area * std::abs(c) * ((1.0 - f_s) * s_L.y() + 2.0 * f_s * c * n_L.y());
  const double projected = std::abs(n_L.y());
  const double drag_y = projected > 0.0 ? -q * projected : 0.0;
  const double accel = (solar_y + drag_y) / in.mass;
  return 2.0 * accel / in.orbit_rate;
}

}  // namespace

double semimajor_rate(const OrbitEffectInputs& in, const Eigen::Vector3d& n_L, const Eigen::Vector3d& s_L) {
  return rate_at(in, drag_pressure_area(in), n_L, s_L);
}

double semimajor_rate_lipschitz(const OrbitEffectInputs& in) {
  const double solar = in.solar_pressure * in.sail_area * (1.0 + 5.0 * in.specular_fraction);
  return 2.0 * (solar + drag_pressure_area(in)) / (in.mass * in.orbit_rate);
}

void semimajor_rates(const OrbitEffectInputs& in, std::span<const Eigen::Vector3d> n_L, const Eigen::Vector3d& s_L,
                     std::span<double> rates) {
  if (rates.size() != n_L.size()) {
    throw std::invalid_argument(
        fmt::format("semimajor_rates: {} normals but room for {} rates", n_L.size(), rates.size()));
  }
  const double q = drag_pressure_area(in);
  for (std::size_t i = 0; i < n_L.size(); ++i) rates[i] = rate_at(in, q, n_L[i], s_L);
}

}  // namespace sailcone::model
