#include "sailcone/season/season_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/astro/mission_orbit.hpp"
#include "sailcone/astro/solar_ephemeris.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/robust_gain.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/orbit_effect.hpp"
#include "sailcone/model/orbit_motion.hpp"
#include "sailcone/model/solar_force.hpp"
#include "sailcone/periodic/invariant_torus.hpp"
#include "sailcone/periodic/perturbation_continuation.hpp"
#include "sailcone/periodic/rhs_budget.hpp"
#include "sailcone/sim/simulator.hpp"

namespace sailcone::season {

namespace {

using periodic::ForcedSystem;
using periodic::PeriodicOrbit;
using periodic::ReducedState;

const astro::MissionOrbit& placed(const config::SimulationSpec& spec, std::optional<astro::MissionOrbit>& cache) {
  if (!cache) {
    if (!spec.c.design || !spec.c.design->orbit.placement) {
      throw input_error(fmt::format(
          "{}: orbit: a season needs an orbit placed among the seasons (the physical form with orbit.inclination_deg or "
          "inclination: \"sun_synchronous\", orbit.raan_deg or orbit.ltan_hours, and orbit.epoch)",
          spec.c.origin));
    }
    cache = astro::mission_orbit(spec.c.design->orbit);
  }
  return *cache;
}

/// The multiplier of largest modulus, for naming a stability change.
std::complex<double> leading(const PeriodicOrbit& o) {
  return o.multipliers.empty() ? std::complex<double>(0.0, 0.0) : o.multipliers.front();
}

std::string crossing_type(const PeriodicOrbit& before, const PeriodicOrbit& after) {
  // The multiplier outside the unit circle on the unstable side names the crossing.
  const std::complex<double> mu = after.verdict == equilibria::Verdict::stable ? leading(before) : leading(after);
  if (std::abs(mu.imag()) > 1e-9 * std::max(1.0, std::abs(mu))) return "neimark_sacker";
  return mu.real() < 0.0 ? "period_doubling" : "fold";
}

/// A stability change of a torus, named by the unstable side's normal exponents: a pair at the
/// top (to 1e-3 per orbit) is a complex pair of multipliers leaving the circle.
std::string torus_crossing_type(const periodic::InvariantTorus& before, const periodic::InvariantTorus& after) {
  const std::vector<double>& e = after.stable ? before.normal_exponents : after.normal_exponents;
  return e.size() >= 2 && std::abs(e[0] - e[1]) <= 1e-3 ? "torus_neimark_sacker" : "torus_real_multiplier";
}

double angle_of(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// The mean over one orbit (from a point of the torus) of the raising rate: the orbit's samples
/// after the first (the orbit before's last) stand for the period's uniform samples.
double orbit_raise_rate(const model::Design& design, const sim::Plant& plant, const sim::Trajectory& tr) {
  std::vector<periodic::ResponseSample> samples;
  samples.reserve(tr.samples.size());
  for (std::size_t i = 1; i < tr.samples.size(); ++i) {
    const sim::Sample& x = tr.samples[i];
    samples.push_back({x.t, x.beta, x.phi, x.snapshot.n_L, 0.0});
  }
  return periodic::response_raise_rate(design, plant, samples);
}

double max_angle(const std::vector<ReducedState>& a, const std::vector<ReducedState>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    m = std::max(m, std::atan2(a[i].n_L.cross(b[i].n_L).norm(), a[i].n_L.dot(b[i].n_L)));
  }
  return m;
}

}  // namespace

void SeasonOptions::validate() const {
  if (!(step_days >= 1.0 / 24.0 && step_days <= 366.0)) {
    throw input_error(fmt::format("step_days: must be in [0.0416667, 366] (1 h to a year), got {}", step_days));
  }
  if (from_jd && to_jd && !(*to_jd > *from_jd)) {
    throw input_error(fmt::format("to: must be after `from`, got {} to {}", astro::iso8601_utc(*from_jd),
                                  astro::iso8601_utc(*to_jd)));
  }
  if (from_jd && to_jd && (*to_jd - *from_jd) / step_days > 1e5) {
    throw input_error(fmt::format("step_days: at most 100000 dates, got {:.0f} from {} to {} at {} d",
                                  (*to_jd - *from_jd) / step_days, astro::iso8601_utc(*from_jd),
                                  astro::iso8601_utc(*to_jd), step_days));
  }
  if (settle_orbits < 1 || settle_orbits > 1000) {
    throw input_error(fmt::format("settle_orbits: must be in [1, 1000], got {}", settle_orbits));
  }
  solver.validate();
  torus.validate();
}

namespace {

/// The config's case at date `jd`: nrlmsise00's activity and orbit geometry there.
Case case_at_date(const config::SimulationSpec& spec, double jd) {
  Case c = spec.c;
  if (c.design && c.design->environment.atmosphere &&
      c.design->environment.atmosphere->model == atmosphere::AtmosphereModel::nrlmsise00 &&
      !c.design->environment.density_explicit) {
    model::resolve_density(*c.design, "to", jd);
    c.coefficients = model::coefficients_from_design(*c.design);
  }
  return c;
}

SeasonRobust robust_at_date(const config::SimulationSpec& spec, double jd, const SeasonOptions& options) {
  SeasonRobust o;
  try {
    const Case c = case_at_date(spec, jd);
    const sim::Controls& ctl = spec.plant.controls;
    const control::UncertaintyBox box = options.uncertainty(c, ctl.spin_setpoint);
    control::RobustGainOptions opt;
    opt.pointing_tolerance = options.pointing_tolerance;
    // The lower end of the bisection is no control at all.
    const control::RobustGainResult r = control::robust_min_gain(box, c.sun, ctl.target_L, 0.0, opt);
    o.found = r.found;
    o.confirmed = r.found && r.sampled_max_violation <= 0.0;
    o.gain = r.k_robust;
    o.held = r.found && ctl.potential_gain >= r.k_robust;
    o.worst_pointing_error = r.worst_pointing_error;
    for (std::size_t i = 0; i < r.worst_point.size() && i < box.dimensions(); ++i) {
      o.worst_point.emplace_back(box.names[i], r.worst_point[i]);
    }
  } catch (const std::invalid_argument& e) {
    o.error = e.what();
  } catch (const std::runtime_error& e) {
    // An analysis failure at one point (the optimizer, a root not found) is that point's,
    // recorded as its robust_error; the study goes on.
    o.error = e.what();
  }
  return o;
}

}  // namespace

SeasonOptions resolved_season_dates(const config::SimulationSpec& spec, const SeasonOptions& options) {
  std::optional<astro::MissionOrbit> cache;
  const astro::MissionOrbit& mo = placed(spec, cache);
  SeasonOptions r = options;
  r.from_jd = options.from_jd.value_or(mo.epoch_jd);
  (void)astro::sun_position(*r.from_jd, "from");
  r.to_jd = options.to_jd.value_or(*r.from_jd + 365.0);
  try {
    (void)astro::sun_position(*r.to_jd, "to");
  } catch (const std::invalid_argument& e) {
    if (options.to_jd) throw;
    throw input_error(std::string(e.what()) + " (the default: a year after `from`)");
  }
  if (!(*r.to_jd > *r.from_jd)) {
    throw input_error(fmt::format("to: must be after the first date {}, got {}", astro::iso8601_utc(*r.from_jd),
                                  astro::iso8601_utc(*r.to_jd)));
  }
  r.validate();
  // A profile of solar activity must cover every date (it is one table: its ends suffice).
  if (spec.c.design && spec.c.design->environment.atmosphere && !spec.c.design->environment.density_explicit) {
    const auto& sa = spec.c.design->environment.atmosphere->solar_activity;
    if (spec.c.design->environment.atmosphere->model == atmosphere::AtmosphereModel::nrlmsise00 && sa &&
        sa->needs_date()) {
      // The message leads with the field (`from`, `to`), which the command line names as its
      // flag, and says which table it is checked against.
      const auto covered = [&](double jd, std::string_view field) {
        try {
          (void)sa->at(jd, field);
        } catch (const std::invalid_argument& e) {
          throw input_error(std::string(e.what()) + " (checked against environment.solar_activity.profile)");
        }
      };
      covered(*r.from_jd, "from");
      covered(*r.to_jd, "to");
    }
  }
  return r;
}

sim::Plant plant_at_date(const config::SimulationSpec& spec, double jd, std::string_view key) {
  std::optional<astro::MissionOrbit> cache;
  const astro::MissionOrbit& mo = placed(spec, cache);
  sim::Plant p = spec.plant;
  p.imperfections.sun_offset = model::place_sun(p.orbit, astro::season_geometry(mo, jd, key));
  // nrlmsise00: the density along the orbit at the date, with the activity of the date (a
  // profile is read there); the torque coefficients stay those of the case's reference density.
  if (p.orbit.density_profile && spec.c.design) p.orbit.density_profile = model::density_profile_at(*spec.c.design, jd);
  return p;
}

SeasonAnalysis season_sweep(const config::SimulationSpec& spec, const SeasonOptions& options,
                            const StartFinder& start) {
  const auto t0 = std::chrono::steady_clock::now();
  const SeasonOptions resolved = resolved_season_dates(spec, options);
  std::optional<astro::MissionOrbit> cache;
  const astro::MissionOrbit& mo = placed(spec, cache);
  const double from = *resolved.from_jd;
  const double to = *resolved.to_jd;

  SeasonAnalysis out;
  std::vector<double> dates;
  const auto count = static_cast<std::size_t>(std::floor((to - from) / options.step_days + 1e-9));
  for (std::size_t i = 0; i <= count; ++i) dates.push_back(from + static_cast<double>(i) * options.step_days);
  if (to - dates.back() > 1e-9) dates.push_back(to);

  // The first date's response: a full periodic analysis there.
  config::SimulationSpec first = spec;
  first.plant = plant_at_date(spec, dates.front(), "from");
  first.initial = sim::initial_state(first.plant, spec.initial_beta, spec.initial_phi, spec.initial_omega_BL_L,
                                     spec.initial_spin_ratio * spec.c.coefficients.orbit_rate);
  const SeasonStart s0 = start(first);
  out.period = s0.period;
  std::vector<ReducedState> nodes = s0.nodes;
  out.reference_L = s0.reference_L;
  out.reference_source = s0.reference_source;
  out.start = s0.start;
  out.quasi_periodic = s0.quasi_periodic;
  out.quasi_periodic_reason = s0.quasi_periodic_reason;
  std::optional<periodic::InvariantTorus> last_torus;
  if (s0.quasi_periodic && s0.torus && s0.torus->termination == periodic::TorusTermination::converged) {
    last_torus = s0.torus;
  }

  // The whole sweep is bounded: the estimate from its first dates refuses a span that would need
  // more than the limit, and the work itself stops at 4 times it.
  const double limit = spec.integration.max_rhs_evaluations;
  const periodic::RhsBudget budget(4.0 * limit, "simulation.max_rhs_evaluations", "the season");
  // The tori are integrated by the full rigid body, which the budget does not count: their
  // right-hand sides are added here, and held to the same 4 times the limit.
  std::uint64_t torus_rhs = 0;
  const auto spent = [&] { return budget.used() + torus_rhs; };
  const auto charge = [&](long rhs) {
    torus_rhs += static_cast<std::uint64_t>(rhs);
    if (static_cast<double>(spent()) > budget.limit()) budget.exceeded(spent());
  };
  std::uint64_t used_at_second = 0;
  std::vector<ReducedState> last_good = nodes;
  double last_jd = dates.front();
  for (std::size_t i = 0; i < dates.size(); ++i) {
    if (i == 1) used_at_second = spent();
    if (i == 3) {
      // The cost of a date from the two after the first (which held the full analysis).
      const double per_date = static_cast<double>(spent() - used_at_second) / 2.0;
      const double estimate = static_cast<double>(spent()) + per_date * static_cast<double>(dates.size() - 3);
      if (estimate > limit) {
        throw input_error(fmt::format(
            "simulation.max_rhs_evaluations: this season needs about {:.2g} right-hand-side evaluations ({} dates at "
            "about {:.2g} each, from its first dates), over the limit {:.3g}; shorten the span (`from`, `to`), lengthen "
            "`step_days`, or raise simulation.max_rhs_evaluations",
            estimate, dates.size(), per_date, limit));
      }
    }
    if (options.progress) options.progress(i, dates.size());
    const double jd = dates[i];
    const astro::SeasonGeometry g = astro::season_geometry(mo, jd, i == 0 ? "from" : "to");
    SeasonRecord r;
    r.jd = jd;
    r.date = astro::iso8601_utc(jd);
    r.sun_angle_to_orbit_normal = g.sun_angle_to_orbit_normal;
    r.beta = g.beta;
    r.sun_azimuth = g.sun_azimuth;
    r.raan = g.raan;
    r.eclipse_fraction = g.eclipse_fraction;
    r.eclipse_entry = g.eclipse_entry;
    r.eclipse_exit = g.eclipse_exit;
    const sim::Plant plant = plant_at_date(spec, jd, i == 0 ? "from" : "to");
    if (plant.orbit.density_profile) {
      r.activity = plant.orbit.density_profile->activity;
      r.density = plant.orbit.density_profile->mean;
    }
    if (options.uncertainty) r.robust = robust_at_date(spec, jd, options);
    if (out.quasi_periodic) {
      std::optional<periodic::InvariantTorus> torus;
      if (i == 0) {
        torus = last_torus;  // the StartFinder's, on this date's plant
      } else if (last_torus) {
        // Newton from the previous date's torus, with the step halved while it fails, as for
        // an orbit-periodic response.
        periodic::InvariantTorus at = *last_torus;
        double reached = last_jd;
        double h = jd - last_jd;
        int steps = 0;
        const bool prev_found = out.records.back().found;
        const double h_min = prev_found ? (jd - last_jd) / 32.0 : jd - last_jd;
        while (reached < jd - 1e-12 && h >= h_min * (1.0 - 1e-9)) {
          const double next = std::min(jd, reached + h);
          periodic::InvariantTorus t =
              periodic::invariant_torus_from(plant_at_date(spec, next, "to"), at, out.reference_L, options.torus);
          charge(t.rhs_evaluations);
          ++steps;
          if (t.termination == periodic::TorusTermination::converged) {
            at = t;
            reached = next;
            if (reached >= jd - 1e-12) torus = std::move(t);
          } else {
            h *= 0.5;
          }
        }
        r.substeps = std::max(steps, 1);
        if (!torus) {
          // Lost: where does the attitude go? Simulate from the last torus under today's torques.
          sim::IntegrationOptions io = spec.integration;
          io.duration_orbits = options.settle_orbits;
          io.samples_per_orbit = 1.0;
          const sim::Trajectory tr = sim::simulate(plant, periodic::torus_state(*last_torus, 0.0), io);
          charge(tr.rhs_calls);
          periodic::InvariantTorus t =
              periodic::invariant_torus(plant, tr.samples.back().state, out.reference_L, options.torus);
          charge(t.rhs_evaluations);
          if (t.termination == periodic::TorusTermination::converged) {
            r.jumped = true;
            torus = std::move(t);
          }
        }
      }
      if (torus) {
        r.found = true;
        r.pointing_error_mean = torus->pointing_error_mean;
        r.pointing_error_max = torus->pointing_error_max;
        r.pointing_error_peak_to_peak = torus->pointing_error_peak_to_peak;
        r.cone_mean = torus->cone_mean;
        r.stable = torus->stable;
        const model::Design& design = *spec.c.design;
        const periodic::TorusAverage raise = periodic::torus_time_average(
            plant, *torus, options.torus,
            [&](const sim::Trajectory& tr) { return orbit_raise_rate(design, plant, tr); });
        charge(raise.rhs_evaluations);
        r.raise_rate_km_per_day = raise.value;
        last_torus = torus;
        last_jd = jd;
        r.torus = std::move(torus);
      } else {
        r.raise_rate_km_per_day = std::nan("");
      }
      out.records.push_back(std::move(r));
      continue;
    }
    const ForcedSystem sys(plant);

    std::optional<PeriodicOrbit> orbit;
    if (!last_good.empty()) {
      // Newton from the previous date's nodes, with the step halved while it fails.
      std::vector<ReducedState> at = last_good;
      double reached = last_jd;
      double h = jd - last_jd;
      int steps = 0;
      // After a loss, one attempt a date (the settling below is the better search).
      const bool prev_found = out.records.empty() || out.records.back().found;
      const double h_min = prev_found ? (jd - last_jd) / 32.0 : jd - last_jd;
      while (reached < jd - 1e-12 && h >= h_min * (1.0 - 1e-9)) {
        const double next = std::min(jd, reached + h);
        // Every intermediate date with its own sun and, with NRLMSISE-00, its own density: the
        // response reached at `jd` is then the date's, however it was reached.
        const ForcedSystem sn(plant_at_date(spec, next, "to"));
        PeriodicOrbit o = periodic::refine_periodic_orbit(sn, at, options.solver);
        ++steps;
        if (o.converged()) {
          at = o.nodes;
          reached = next;
          if (reached >= jd - 1e-12) orbit = std::move(o);
        } else {
          h *= 0.5;
        }
      }
      if (i == 0 || jd == last_jd) {
        PeriodicOrbit o = periodic::refine_periodic_orbit(sys, at, options.solver);
        if (o.converged()) orbit = std::move(o);
      }
      r.substeps = std::max(steps, 1);
      if (!orbit && !out.records.empty()) {
        // Lost: where does the attitude go? Propagate from the last response under today's torques.
        ReducedState z = last_good.front();
        z = periodic::propagate(sys, z, 0.0, 2.0 * constants::pi * options.settle_orbits, options.solver);
        PeriodicOrbit o = periodic::find_periodic_orbit(sys, z, options.solver);
        if (o.converged()) {
          r.jumped = true;
          orbit = std::move(o);
        }
      }
    }
    if (orbit) {
      r.found = true;
      r.orbit = *orbit;
      // The samples the response was solved with (by `sn` or `sys`: the same plant of the date,
      // the same options), measured from the reference: no second integration of the period.
      const auto samples = periodic::referenced_samples(r.orbit, out.reference_L);
      const periodic::PointingStatistics st = periodic::pointing_statistics(samples);
      r.pointing_error_mean = st.mean;
      r.pointing_error_max = st.max;
      r.pointing_error_peak_to_peak = st.peak_to_peak;
      r.cone_mean = st.cone_mean;
      r.stable = r.orbit.verdict == equilibria::Verdict::stable;
      r.raise_rate_km_per_day = periodic::response_raise_rate(*spec.c.design, plant, samples);
      last_good = r.orbit.nodes;
      last_jd = jd;
    } else {
      r.raise_rate_km_per_day = std::nan("");
    }
    out.records.push_back(std::move(r));
  }
  if (options.progress) options.progress(dates.size(), dates.size());

  // Events and intervals.
  for (std::size_t i = 1; i < out.records.size(); ++i) {
    const SeasonRecord& a = out.records[i - 1];
    const SeasonRecord& b = out.records[i];
    auto add = [&](std::string type, std::string detail) {
      out.events.push_back({std::move(type), i, a.date, b.date, std::move(detail)});
    };
    if (a.found && !b.found)
      add("lost", "Newton fails from the previous date's response and the attitude settles on none");
    if (b.found && b.jumped) {
      add("jump", fmt::format("the response was lost; the attitude settles on another (mean error {:.3f} deg)",
                              b.pointing_error_mean * constants::deg_per_rad));
    }
    if (!a.found && b.found && !b.jumped) add("found", "a response is found again");
    if (a.found && b.found && !b.jumped && a.stable != b.stable) {
      if (a.torus && b.torus) {
        const std::string t = torus_crossing_type(*a.torus, *b.torus);
        add(b.stable ? "stabilized" : t,
            fmt::format("{} -> {}: largest normal Lyapunov exponent {:.4g} -> {:.4g} per orbit{}",
                        a.stable ? "stable" : "not stable", b.stable ? "stable" : "not stable",
                        a.torus->normal_exponents.front(), b.torus->normal_exponents.front(),
                        b.stable ? fmt::format(" ({} crossing)", t) : ""));
      } else {
        const std::string t = crossing_type(a.orbit, b.orbit);
        add(b.stable ? "stabilized" : t,
            fmt::format("{} -> {}: max |mu| {:.4g} -> {:.4g}{}", a.stable ? "stable" : "not stable",
                        b.stable ? "stable" : "not stable", a.orbit.max_multiplier_modulus,
                        b.orbit.max_multiplier_modulus, b.stable ? fmt::format(" ({} crossing)", t) : ""));
      }
    }
    const double moved = a.torus && b.torus ? angle_of(a.torus->n_L.front(), b.torus->n_L.front())
                                            : max_angle(a.orbit.nodes, b.orbit.nodes);
    if (a.found && b.found && !b.jumped && moved > 10.0 * constants::rad_per_deg) {
      add("jump", "the continued response moved by more than 10 deg between dates");
    }
  }
  auto runs = [&](auto pred) {
    std::vector<SeasonInterval> v;
    for (std::size_t i = 0; i < out.records.size(); ++i) {
      if (!pred(out.records[i])) continue;
      if (!v.empty() && v.back().last + 1 == i) {
        v.back().last = i;
      } else {
        v.push_back({i, i});
      }
    }
    return v;
  };
  out.lost = runs([](const SeasonRecord& r) { return !r.found; });
  out.unstable = runs([](const SeasonRecord& r) { return r.found && !r.stable; });
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

equilibria::Verdict record_verdict(const SeasonRecord& r) {
  if (r.torus) return r.torus->stable ? equilibria::Verdict::stable : equilibria::Verdict::unstable;
  return r.orbit.verdict;
}

double record_max_multiplier_modulus(const SeasonRecord& r) {
  if (r.torus) return r.torus->normal_exponents.empty() ? 0.0 : std::exp(r.torus->normal_exponents.front());
  return r.orbit.max_multiplier_modulus;
}

SeasonWorst season_worst(const SeasonAnalysis& a) {
  SeasonWorst w;
  const auto more = [&](std::optional<std::size_t>& at, std::size_t i, double v, auto value_of) {
    if (!at || v > value_of(a.records[*at])) at = i;
  };
  for (std::size_t i = 0; i < a.records.size(); ++i) {
    const SeasonRecord& r = a.records[i];
    const bool longer_eclipse = w.sun_angle &&
                                r.sun_angle_to_orbit_normal == a.records[*w.sun_angle].sun_angle_to_orbit_normal &&
                                r.eclipse_fraction > a.records[*w.sun_angle].eclipse_fraction;
    if (!w.sun_angle || r.sun_angle_to_orbit_normal > a.records[*w.sun_angle].sun_angle_to_orbit_normal ||
        longer_eclipse)
      w.sun_angle = i;
    if (!r.found) continue;
    ++w.dates_found;
    if (r.stable) ++w.dates_stable;
    more(w.pointing_error_mean, i, r.pointing_error_mean, [](const SeasonRecord& x) { return x.pointing_error_mean; });
    more(w.pointing_error_peak_to_peak, i, r.pointing_error_peak_to_peak,
         [](const SeasonRecord& x) { return x.pointing_error_peak_to_peak; });
    more(w.max_multiplier, i, record_max_multiplier_modulus(r),
         [](const SeasonRecord& x) { return record_max_multiplier_modulus(x); });
    if (std::isfinite(r.raise_rate_km_per_day) &&
        (!w.raise_rate || r.raise_rate_km_per_day < a.records[*w.raise_rate].raise_rate_km_per_day))
      w.raise_rate = i;
  }
  return w;
}

}  // namespace sailcone::season
