#include "sailcone/api/continuation.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "sailcone/exceptions.hpp"
#include "sailcone/periodic/rhs_budget.hpp"

namespace sailcone {

void ContinuationOptions::validate() const {
  if (parameter.empty())
    throw input_error("parameter: give the config key to continue in, e.g. simulation.imperfections.sun_offset_deg");
  if (!std::isfinite(from)) throw input_error(fmt::format("from: must be a finite number, got {}", from));
  if (!std::isfinite(to)) throw input_error(fmt::format("to: must be a finite number, got {}", to));
  if (from == to) throw input_error(fmt::format("to: must differ from `from`, got {} for both", from));
  if (max_points < 2 || max_points > 10000) {
    throw input_error(fmt::format("max_points: must be an integer in [2, 10000], got {}", max_points));
  }
  if (!start.empty() && (start_at_target || !start_nodes.empty())) {
    throw input_error(
        "start: give one way to choose the start (a response id or index), not with start_nodes or start_at_target");
  }
  if (!(max_step >= 1e-4 && max_step <= 1.0)) {
    throw input_error(fmt::format("max_step: must be in [0.0001, 1] (a fraction of |to - from|), got {}", max_step));
  }
  solver.validate();
}

namespace {

/// The response `start` names: an index into the list, or the id of the equilibrium it
/// continues. Not found: input_error naming `start` with the list there is.
std::size_t pick_start(const PeriodicAnalysis& a, const std::string& start, const std::string& parameter, double from) {
  const bool is_index = std::all_of(start.begin(), start.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  std::vector<std::size_t> named;
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    const PeriodicResponse& x = a.responses[i];
    if (is_index ? start == std::to_string(i) : (x.continues && *x.continues == start)) named.push_back(i);
  }
  if (named.size() == 1) {
    const periodic::PeriodicOrbit& o = a.responses[named.front()].orbit;
    if (o.subharmonic != 1) {
      throw input_error(fmt::format(
          "start: response {} at {} = {} has period {} T; continue follows responses of period T (a branch of period "
          "2 T is followed from its period doubling with switch_at_period_doubling)",
          named.front(), parameter, from, o.subharmonic));
    }
    return named.front();
  }
  if (named.size() > 1) {
    // The perturbation can split one equilibrium into several responses: the index decides.
    std::string which;
    for (const std::size_t i : named) which += fmt::format("{}{}", which.empty() ? "" : ", ", i);
    throw input_error(fmt::format("start: '{}' names {} responses at {} = {} (indices {}); give the index", start,
                                  named.size(), parameter, from, which));
  }
  std::string list;
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    const PeriodicResponse& x = a.responses[i];
    list += fmt::format("{}{} ({})", i ? ", " : "", i, x.continues ? *x.continues : x.found_from.front());
  }
  throw input_error(fmt::format("start: no response '{}' at {} = {}; the responses there (index and id): {}", start,
                                parameter, from, list.empty() ? "none" : list));
}

}  // namespace

ContinuationResult continue_response(const config::SimulationDocument& config, const ContinuationOptions& options) {
  options.validate();
  const std::string& origin = config.origin();
  const config::SimulationFamily family = config.family(options.parameter);
  // Both ends are checked by the config's own validation (range, type, known key).
  const config::SimulationSpec start_spec = family(options.from);
  (void)family(options.to);
  periodic::BranchOptions bo;
  bo.parameter = options.parameter;
  bo.from = options.from;
  bo.to = options.to;
  bo.max_points = options.max_points;
  bo.max_step = options.max_step;
  bo.solver = options.solver;
  bo.stop_at_first_bifurcation = options.stop_at_first_bifurcation;
  bo.max_rhs_evaluations = start_spec.integration.max_rhs_evaluations;
  bo.progress = options.progress;
  const periodic::PlantAt plant_at = [family](double v) { return family(v).plant; };
  periodic::BranchContinuation c(plant_at, bo);
  ContinuationResult r;
  r.autonomous = c.autonomous();
  // The whole branch is bounded: the estimate after its first steps refuses a branch that would
  // need more than the limit, and the work itself stops at 4 times it.
  const double limit = start_spec.integration.max_rhs_evaluations;
  const periodic::RhsBudget budget(4.0 * limit, "simulation.max_rhs_evaluations", "the continuation");
  bool started = false;
  if (!options.start_nodes.empty()) {
    started = c.start(options.start_nodes);
    if (started) {
      r.start = "the given response";
      // As the analysis measures it: the metrics' reference, else the given node 0.
      r.reference_L = start_spec.reference_given ? start_spec.metrics.reference_L : options.start_nodes.front().n_L;
    }
  }
  if (!started && !options.start.empty()) {
    // The user's choice, among the responses `sailcone periodic` lists for this config.
    PeriodicAnalysisOptions po;
    po.solver = options.solver;
    const PeriodicAnalysis a = periodic_responses(start_spec, po);
    const std::size_t pick = pick_start(a, options.start, options.parameter, options.from);
    const PeriodicResponse& chosen = a.responses[pick];
    // found_from names the equilibrium the response continues where the λ continuation found it:
    // then "continued from" would say it twice.
    const std::string& found = chosen.found_from.front();
    const bool named = !chosen.continues || found.find(*chosen.continues) != std::string::npos;
    r.start = fmt::format("response {} of the periodic analysis ({}{})", pick,
                          named ? std::string() : "continued from " + *chosen.continues + ", ", found);
    r.reference_L = chosen.reference_L;
    started = c.start(chosen.orbit.nodes);
  }
  if (!started) {
    // The response to follow: the one the config's simulation settles on (or the target's),
    // else the first stable.
    PeriodicAnalysisOptions po;
    po.solver = options.solver;
    po.from_simulation = !options.start_at_target;
    const PeriodicAnalysis a = periodic_responses(start_spec, po);
    if (a.responses.empty()) {
      // An analysis result, not bad input: the config is valid, the engine finds no response.
      throw analysis_error(
          fmt::format("{}: no periodic response to continue at {} = {}", origin, options.parameter, options.from));
    }
    auto pick = a.responses.end();
    if (options.start_at_target) {
      const Eigen::Vector3d& target = start_spec.plant.controls.target_L;
      double best = -2.0;
      for (auto it = a.responses.begin(); it != a.responses.end(); ++it) {
        if (it->continues_n_L && it->continues_n_L->dot(target) > best) {
          best = it->continues_n_L->dot(target);
          pick = it;
        }
      }
    }
    if (pick == a.responses.end()) {
      const auto settled = settled_response(a);
      if (!settled) {
        throw analysis_error(fmt::format("{}: no periodic response of period T to continue at {} = {}", origin,
                                         options.parameter, options.from));
      }
      pick = a.responses.begin() + static_cast<std::ptrdiff_t>(settled->first);
    }
    const std::string& found = pick->found_from.front();
    if (pick->continues && found.find(*pick->continues) != std::string::npos) {
      r.start = fmt::format("the response ({})", found);  // found_from names what it continues
    } else {
      r.start = fmt::format("the response {} ({})",
                            pick->continues ? "continued from " + *pick->continues : "of the simulation", found);
    }
    r.reference_L = pick->reference_L;
    started = c.start(pick->orbit.nodes);
  }
  if (!started) throw analysis_error("continue: Newton failed at the start of the branch");
  periodic::Branch b = c.follow(r.reference_L, budget);
  r.points = std::move(b.points);
  r.bifurcations = std::move(b.bifurcations);
  r.stop_reason = std::move(b.stop_reason);
  if (options.switch_at_period_doubling) {
    for (std::size_t i = 0; i < r.bifurcations.size(); ++i) {
      if (r.bifurcations[i].type != "period_doubling") continue;
      DoubledBranchResult d;
      d.bifurcation = i;
      d.branch = periodic::follow_doubled_branch(plant_at, bo, r.bifurcations[i], r.reference_L, budget, d.failure);
      r.doubled_branches.push_back(std::move(d));
    }
  }
  return r;
}

}  // namespace sailcone
