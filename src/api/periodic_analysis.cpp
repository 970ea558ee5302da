#include "sailcone/api/periodic_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/api/simulation_run.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/parallel_for.hpp"
#include "sailcone/numeric/verification.hpp"
#include "sailcone/periodic/perturbation_continuation.hpp"
#include "sailcone/periodic/rhs_budget.hpp"

namespace sailcone {

namespace {

using periodic::ForcedSystem;
using periodic::PeriodicOrbit;
using periodic::ReducedState;

std::string equilibrium_label(const numeric::NumericalEquilibrium& e) {
  if (!e.type) return fmt::format("equilibrium at beta = {:.4f}, phi = {:.4f} rad", e.beta, e.phi);
  return equilibria::signed_type_id(*e.type, e.cos_beta_sign);
}

/// The same response: node 0 within 1e-6 rad and its rates within 1e-6 omega_o.
bool same_response(const PeriodicOrbit& a, const PeriodicOrbit& b, double w_o) {
  if (a.nodes.empty() || b.nodes.empty() || a.subharmonic != b.subharmonic) return false;
  const ReducedState& x = a.nodes.front();
  const ReducedState& y = b.nodes.front();
  return (x.n_L - y.n_L).norm() < 1e-6 && (x.omega_BL_L - y.omega_BL_L).norm() < 1e-6 * w_o &&
         std::abs(x.omega_n - y.omega_n) < 1e-6 * w_o;
}

struct Start {
  ReducedState state;
  std::string id;
  Eigen::Vector3d n_L;
};

/// Each equilibrium of the unperturbed case, as a start of the continuation in lambda.
std::vector<Start> unperturbed_starts(const config::SimulationSpec& spec, const ForcedSystem& full) {
  const model::Coefficients& k = full.coefficients();
  const sim::Plant base = scaled_perturbation(spec.plant, 0.0);
  const sim::Controls& c = base.controls;
  // The unperturbed spin: the set point with the spin control on, else the initial spin.
  const double omega_n = full.spin_controlled() ? c.spin_setpoint : spec.initial_spin_ratio * k.orbit_rate;
  std::vector<model::PotentialTerm> control;
  if (c.potential_gain > 0.0) control.push_back(control::control_term(c.target_L, c.potential_gain));
  const model::SunDirection sun =
      base.imperfections.sun_offset == 0.0 ? model::SunDirection::orbit_normal : model::SunDirection::anti_orbit_normal;
  const double k_d = c.damping_gain > 0.0 ? c.damping_gain : numeric::default_damping_gain;
  std::vector<Start> out;
  for (const numeric::NumericalEquilibrium& e : numeric::numerical_equilibria(k, sun, omega_n, k_d, {}, control)) {
    out.push_back({ReducedState{e.n_L, Eigen::Vector3d::Zero(), omega_n}, equilibrium_label(e), e.n_L});
  }
  return out;
}

/// Orbits of integration a start takes: the right-hand sides a start used over those of one
/// orbit of the pilot were 9.7 (Fig. 8), 6.4 (Fig. 9), 0.8 (Fig. 7), 0.6 (Fig. 6) and 1.6 (Fig. 7
/// at a spin of 100 omega_o), measured once the continuation's points on the way were solved
/// without their monodromy and samples (44, 26, 19, 10 and 14 before). The estimate is for a
/// refusal before the work, not a forecast.
constexpr double orbits_per_start = 10.0;

PeriodicCost cost_of(const config::SimulationSpec& spec, const ForcedSystem& full, const std::vector<Start>& starts,
                     const PeriodicAnalysisOptions& options) {
  PeriodicCost c;
  c.starts = starts.size() + (options.from_simulation ? 1u : 0u);
  const double w_o = full.coefficients().orbit_rate;
  const ReducedState pilot = !starts.empty() ? starts.front().state
                                             : ReducedState{spec.plant.controls.target_L, Eigen::Vector3d::Zero(),
                                                            spec.initial_spin_ratio * w_o};
  c.spin_ratio = pilot.omega_n / w_o;
  // At an equilibrium nothing moves and the step is long; the Newton and variational
  // integrations excite the nutation, whose frequency grows with the spin: so does the pilot,
  // with a small transverse rate.
  ReducedState excited = pilot;
  const Eigen::Vector3d across = excited.n_L.unitOrthogonal();
  excited.omega_BL_L += 1e-3 * w_o * across;
  constexpr double pilot_orbits = 0.01;
  const std::uint64_t before = periodic::rhs_evaluations();
  (void)periodic::propagate(full, excited, 0.0, 2.0 * constants::pi * pilot_orbits, options.solver);
  c.rhs_per_orbit = static_cast<double>(periodic::rhs_evaluations() - before) / pilot_orbits;
  c.rhs_evaluations = c.rhs_per_orbit * orbits_per_start * static_cast<double>(c.starts);
  return c;
}

}  // namespace

void PeriodicAnalysisOptions::validate() const {
  solver.validate();
  if (threads > 1024) throw input_error(fmt::format("threads: must be an integer in [0, 1024], got {}", threads));
}

PeriodicCost periodic_analysis_cost(const config::SimulationSpec& spec, const PeriodicAnalysisOptions& options) {
  options.validate();
  const ForcedSystem full(spec.plant);
  return cost_of(spec, full, options.from_equilibria ? unperturbed_starts(spec, full) : std::vector<Start>{}, options);
}

sim::Plant scaled_perturbation(const sim::Plant& plant, double lambda) {
  return periodic::scaled_perturbation(plant, lambda);
}

PeriodicAnalysis periodic_responses(const config::SimulationSpec& spec, const PeriodicAnalysisOptions& options) {
  options.validate();
  const ForcedSystem full(spec.plant);  // refuses what the engine cannot take, naming the key
  const double w_o = full.coefficients().orbit_rate;
  PeriodicAnalysis out;
  out.period = full.period();
  out.autonomous = full.autonomous();

  struct Candidate {
    PeriodicOrbit orbit;
    std::optional<std::string> continues;
    std::optional<Eigen::Vector3d> n_L;
    std::string found_from;
  };
  std::vector<Candidate> found;

  const std::vector<Start> starts = options.from_equilibria ? unperturbed_starts(spec, full) : std::vector<Start>{};
  const double limit = spec.integration.max_rhs_evaluations;
  const PeriodicCost cost = cost_of(spec, full, starts, options);
  if (cost.rhs_evaluations > limit) {
    throw input_error(fmt::format(
        "simulation.max_rhs_evaluations: this periodic analysis needs about {:.2g} right-hand-side evaluations ({} "
        "start{}, about {:.2g} per orbit: the sail spins at {:.4g} omega_o and the step follows the spin), over the "
        "limit {:.3g}; lower the spin, or raise simulation.max_rhs_evaluations",
        cost.rhs_evaluations, cost.starts, cost.starts == 1 ? "" : "s", cost.rhs_per_orbit, cost.spin_ratio, limit));
  }
  // The estimate can be wrong (a spin that the torques drive away from where it starts): the
  // work itself is bounded too, at 4 times the limit, as simulate bounds its own.
  const periodic::RhsBudget budget(4.0 * limit, "simulation.max_rhs_evaluations", "the periodic analysis");
  // The starts are independent: each is a task (the simulation's end state the last), run on
  // the threads asked for, and gathered in the order of the starts, so the result is the same
  // bits however many threads ran it.
  const bool with_simulation = options.from_simulation;
  if (with_simulation) (void)check_simulation_cost(spec);
  std::vector<std::optional<Candidate>> candidates(starts.size() + (with_simulation ? 1u : 0u));
  std::vector<std::optional<LostResponse>> lost(starts.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  const periodic::RhsBudget::Shared shared;  // charges `budget`, this thread's innermost limit
  internal::parallel_for(candidates.size(), options.threads, [&](std::size_t i) {
    const periodic::RhsBudget::Shared::Task task(shared);
    if (i < starts.size()) {
      const Start& s = starts[i];
      const periodic::ContinuedResponse r = periodic::continue_from_unperturbed(spec.plant, s.state, options.solver);
      if (r.orbit) {
        // An id that is not a type's ("equilibrium at beta = ...") names itself as one already.
        const std::string what = s.id.starts_with("equilibrium ") ? s.id : "equilibrium " + s.id;
        candidates[i] = Candidate{*r.orbit, s.id, s.n_L, what + " of the unperturbed case, continued"};
      } else {
        lost[i] = LostResponse{s.id, s.n_L, r.reached, r.reason};
      }
    } else {
      const SimulationResult sim = simulate(spec);
      const auto& last = sim.trajectory.samples.back();
      ReducedState z{last.snapshot.n_L, last.snapshot.omega_BL_L, last.snapshot.omega_n};
      const double u_end = 2.0 * constants::pi * last.t_orbits;
      const double u_next = 2.0 * constants::pi * std::ceil(last.t_orbits - 1e-9);
      if (u_next > u_end) z = periodic::propagate(full, z, u_end, u_next, options.solver);
      PeriodicOrbit o = periodic::find_periodic_orbit(full, z, options.solver);
      // The simulation cannot settle on an unstable response: where Newton from its end state
      // finds one (or none), the end state may repeat only every k orbits (past a period
      // doubling, analysis/period-doubling-slow-spin.json): the stable response of period k T
      // through it, k = 2 to 4, whose node k' T differs from node 0 for every k' < k.
      // Forced case only: with the sun on the normal the responses are equilibria, and a motion
      // that repeats has its own period, not a multiple of T.
      if (!full.autonomous() && !(o.converged() && o.verdict == equilibria::Verdict::stable) &&
          options.solver.subharmonic == 1) {
        for (int k = 2; k <= 4; ++k) {
          periodic::PeriodicOptions sub = options.solver;
          sub.subharmonic = k;
          PeriodicOrbit ok = periodic::find_periodic_orbit(full, z, sub);
          if (!ok.converged() || ok.verdict != equilibria::Verdict::stable) continue;
          const std::size_t m = ok.nodes.size() / static_cast<std::size_t>(k);
          bool proper = true;
          for (int j = 1; j < k; ++j) {
            const std::size_t at = m * static_cast<std::size_t>(j);
            if ((ok.nodes[at].n_L - ok.nodes.front().n_L).norm() < 1e-6) proper = false;
          }
          if (proper) {
            o = std::move(ok);
            break;
          }
        }
      }
      if (o.converged()) candidates[i] = Candidate{o, std::nullopt, std::nullopt, "simulation end state"};
    }
    if (options.progress) {
      const std::lock_guard<std::mutex> hold(progress_mutex);
      options.progress(++done, cost.starts);
    }
  });
  for (std::optional<LostResponse>& l : lost) {
    if (l) out.lost.push_back(std::move(*l));
  }
  for (std::optional<Candidate>& c : candidates) {
    if (c) found.push_back(std::move(*c));
  }

  for (Candidate& cand : found) {
    auto same = std::find_if(out.responses.begin(), out.responses.end(),
                             [&](const PeriodicResponse& r) { return same_response(r.orbit, cand.orbit, w_o); });
    if (same != out.responses.end()) {
      same->found_from.push_back(cand.found_from);
      if (!same->continues && cand.continues) {
        same->continues = cand.continues;
        same->continues_n_L = cand.n_L;
      }
      continue;
    }
    PeriodicResponse r;
    r.orbit = std::move(cand.orbit);
    r.continues = cand.continues;
    r.continues_n_L = cand.n_L;
    r.found_from.push_back(cand.found_from);
    out.responses.push_back(std::move(r));
  }
  for (PeriodicResponse& r : out.responses) {
    if (spec.reference_given) {
      r.reference_L = spec.metrics.reference_L;
      r.reference_source = "simulation.metrics.reference (or the control target)";
    } else if (r.continues_n_L) {
      r.reference_L = *r.continues_n_L;
      r.reference_source = "the unperturbed equilibrium it continues";
    } else {
      r.reference_L = r.orbit.nodes.front().n_L;
      r.reference_source = "its own state at orbit angle 0 (no reference given)";
    }
    // Every response here was solved on `full` with options.solver (or its subharmonic, which
    // samples the same way): its own samples are sample_response's, measured from the reference.
    r.samples = periodic::referenced_samples(r.orbit, r.reference_L);
    const periodic::PointingStatistics st = periodic::pointing_statistics(r.samples);
    r.pointing_error_mean = st.mean;
    r.pointing_error_max = st.max;
    r.pointing_error_peak_to_peak = st.peak_to_peak;
  }
  return out;
}

std::optional<std::pair<std::size_t, SettledBy>> settled_response(const PeriodicAnalysis& a) {
  const auto& v = a.responses;
  // A response of period k T (the simulation settling past a period doubling) is not a start
  // for what follows responses of period T.
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].orbit.subharmonic != 1) continue;
    if (std::find(v[i].found_from.begin(), v[i].found_from.end(), "simulation end state") != v[i].found_from.end()) {
      return std::pair{i, SettledBy::simulation};
    }
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].orbit.subharmonic == 1 && v[i].orbit.verdict == equilibria::Verdict::stable) {
      return std::pair{i, SettledBy::first_stable};
    }
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].orbit.subharmonic == 1) return std::pair{i, SettledBy::first};
  }
  return std::nullopt;
}

}  // namespace sailcone
