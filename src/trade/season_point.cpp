#include "sailcone/trade/season_point.hpp"

#include <cmath>

#include <fmt/format.h>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/mission_orbit.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/model/orbit_motion.hpp"
#include "sailcone/model/torques.hpp"
#include "sailcone/periodic/perturbation_continuation.hpp"
#include "sailcone/sim/attitude_dynamics.hpp"
#include "sailcone/trade/design_point.hpp"

namespace sailcone::trade {

SeasonOutcome worst_season(const TradeSpec& spec, const DesignPoint& point, const model::Coefficients& k,
                           const TargetOutcome& target) {
  SeasonOutcome out;
  if (!target.error.empty()) {
    out.error = "no target to hold: " + target.error;
    return out;
  }
  const SeasonSweepSpec& ss = *spec.season;
  sim::Plant plant{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  plant.controls.spin_gain = ss.spin_gain;
  plant.controls.spin_setpoint = target.spin_ratio * k.orbit_rate;
  plant.controls.damping_gain = spec.damping_gain;
  plant.controls.potential_gain = ss.gain_factor * target.k_min;
  plant.controls.target_L = model::normal_from_angles(target.beta, target.phi);
  plant.orbit = model::orbit_motion(point.design);
  plant.imperfections.sun_offset = spec.sun == model::SunDirection::orbit_normal ? 0.0 : constants::pi;
  out.potential_gain = plant.controls.potential_gain;
  const astro::Orbit& orbit = point.design.orbit;
  if (orbit.placement) {
    const astro::MissionOrbit mo = astro::mission_orbit(orbit);
    const double from = ss.from_jd.value_or(mo.epoch_jd);
    const double to = ss.to_jd.value_or(from + 365.0);
    if (!(to > from)) {
      out.error = fmt::format("trade.season.to: must be after the first date {}", astro::iso8601_utc(from));
      return out;
    }
    astro::SeasonGeometry worst{};
    double worst_jd = from;
    bool first = true;
    const auto steps = static_cast<long>(std::floor((to - from) / ss.step_days + 1e-9));
    for (long i = 0; i <= steps + 1; ++i) {
      const double jd = i <= steps ? from + static_cast<double>(i) * ss.step_days : to;
      if (i == steps + 1 && to - (from + static_cast<double>(steps) * ss.step_days) <= 1e-9) break;
      astro::SeasonGeometry g;
      try {
        g = astro::season_geometry(mo, jd, "trade.season");
      } catch (const std::invalid_argument& e) {
        out.error = e.what();
        return out;
      }
      const bool worse = first || g.sun_angle_to_orbit_normal > worst.sun_angle_to_orbit_normal + 1e-12 ||
                         (std::abs(g.sun_angle_to_orbit_normal - worst.sun_angle_to_orbit_normal) <= 1e-12 &&
                          g.eclipse_fraction > worst.eclipse_fraction);
      if (worse) {
        worst = g;
        worst_jd = jd;
        first = false;
      }
    }
    out.worst_date = astro::iso8601_utc(worst_jd);
    out.sun_angle_to_orbit_normal = worst.sun_angle_to_orbit_normal;
    out.eclipse_fraction = worst.eclipse_fraction;
    plant.imperfections.sun_offset = model::place_sun(plant.orbit, worst);
  } else {
    out.sun_angle_to_orbit_normal = plant.imperfections.sun_offset;
  }
  const periodic::ReducedState start{plant.controls.target_L, Eigen::Vector3d::Zero(), plant.controls.spin_setpoint};
  const periodic::ContinuedResponse c = periodic::continue_from_unperturbed(plant, start);
  if (!c.orbit) {
    out.reason =
        fmt::format("the target's response is lost at {:.4f} of the way to the worst date: {}", c.reached, c.reason);
    return out;
  }
  // The response was solved on this plant with the default options: its own samples are
  // sample_response's, without integrating the period again.
  const auto samples = periodic::referenced_samples(*c.orbit, plant.controls.target_L);
  const periodic::PointingStatistics st = periodic::pointing_statistics(samples);
  out.found = true;
  out.pointing_error_mean = st.mean;
  out.pointing_error_peak_to_peak = st.peak_to_peak;
  out.stable = c.orbit->verdict == equilibria::Verdict::stable;
  out.verdict = std::string(equilibria::verdict_label(c.orbit->verdict));
  out.max_multiplier_modulus = c.orbit->max_multiplier_modulus;
  out.raise_rate_km_per_day = periodic::response_raise_rate(point.design, plant, samples);
  return out;
}

}  // namespace sailcone::trade
