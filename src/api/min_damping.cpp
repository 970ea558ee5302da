#include "sailcone/api/min_damping.hpp"

#include <cmath>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "sailcone/api/quasi_periodic_response.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone {

namespace {

constexpr const char* damping_key = "simulation.controls.damping_gain";
constexpr const char* rotation_key = "simulation.imperfections.misalign_rotation_deg";

/// The torus's loss, for a quasi-periodic config: its continuation from the top gain down.
MinDampingPoint torus_min_damping(const config::SimulationDocument& c, const config::SimulationSpec& s,
                                  const MinDampingResult& out, const MinDampingOptions& options) {
  TorusContinuationOptions to;
  to.parameter = damping_key;
  to.from = out.gain_to;
  to.to = out.gain_from;
  to.points = options.torus_points;
  to.stop_at_first_loss = true;
  to.geometric = true;  // the range spans decades (by default a factor 1000), as the search's own log axis
  MinDampingPoint p;
  p.misalign_rotation = s.plant.imperfections.misalign_rotation;
  p.torus_branch = continue_torus(c, to);
  const TorusContinuationResult& tb = *p.torus_branch;
  p.branch.start = "the invariant torus the simulation settles on at the top gain";
  p.branch.stop_reason = tb.stop_reason;
  p.branch.autonomous = false;
  p.branch.reference_L = tb.reference_L;
  const periodic::InvariantTorus& top = tb.points.front().torus;
  p.max_multiplier_at_top = std::exp(top.normal_exponents.front());
  const TorusStabilityChange* loss = nullptr;
  for (const TorusStabilityChange& ch : tb.changes) {
    if (ch.loses) {
      loss = &ch;
      break;
    }
  }
  if (!top.stable) {
    p.status = MinDampingStatus::unstable_at_top;
  } else if (loss != nullptr) {
    p.status = MinDampingStatus::located;
    p.damping_gain_min = loss->parameter;
    p.loss = loss->exponents_at_zero == 2 ? "torus_neimark_sacker" : "torus_real_multiplier";
  } else if (tb.stop_reason == "reached the end") {
    p.status = MinDampingStatus::stable_over_range;
  } else {
    p.status = MinDampingStatus::branch_ended;
  }
  return p;
}

}  // namespace

void MinDampingOptions::validate() const {
  auto gain = [](const char* name, double v) {
    if (!std::isfinite(v) || v < 0.0) {
      throw input_error(fmt::format("{}: must be a finite damping gain >= 0 N m s/rad, got {}", name, v));
    }
  };
  gain("gain_from", gain_from);
  gain("gain_to", gain_to);
  if (gain_to > 0.0 && gain_from >= gain_to) {
    throw input_error(fmt::format("gain_from: must be below `gain_to` ({}), got {}", gain_to, gain_from));
  }
  for (double r : rotations) {
    if (!std::isfinite(r) || std::abs(r) > constants::pi) {
      throw input_error(
          fmt::format("rotations: each rotation must be in [-180, 180] deg, got {} deg", r * constants::deg_per_rad));
    }
  }
  if (rotations.size() > 1000) {
    throw input_error(fmt::format("points: at most 1000 rotations, got {}", rotations.size()));
  }
  if (max_points < 2 || max_points > 10000) {
    throw input_error(fmt::format("max_points: must be an integer in [2, 10000], got {}", max_points));
  }
  if (torus_points < 2 || torus_points > 2001) {
    throw input_error(fmt::format("torus_points: must be in [2, 2001], got {}", torus_points));
  }
  solver.validate();
}

std::string_view min_damping_status_text(MinDampingStatus s) {
  switch (s) {
    case MinDampingStatus::located:
      return "located";
    case MinDampingStatus::stable_over_range:
      return "stable over the whole range";
    case MinDampingStatus::unstable_at_top:
      return "not stable at the top of the range";
    case MinDampingStatus::branch_ended:
      return "the branch ended before the bottom of the range";
  }
  return "?";
}

std::pair<double, double> damping_gain_range(const config::SimulationSpec& spec, const MinDampingOptions& options) {
  const double to = options.gain_to > 0.0 ? options.gain_to : 10.0 * spec.plant.controls.damping_gain;
  if (!(to > 0.0)) {
    throw input_error(
        fmt::format("gain_to: the config's {} is 0, so give the top of the range (N m s/rad)", damping_key));
  }
  const double from = options.gain_from > 0.0 ? options.gain_from : to / 1000.0;
  if (from >= to) {
    throw input_error(fmt::format("gain_from: must be below the top of the range ({} N m s/rad), got {}", to, from));
  }
  return {from, to};
}

MinDampingResult minimum_damping_gain(const config::SimulationDocument& config, const MinDampingOptions& options) {
  options.validate();
  const config::SimulationSpec spec = config.spec();
  MinDampingResult out;
  std::tie(out.gain_from, out.gain_to) = damping_gain_range(spec, options);
  out.design_damping_gain = spec.plant.controls.damping_gain;
  std::vector<std::optional<double>> rotations;
  if (options.rotations.empty()) rotations.emplace_back();
  for (double r : options.rotations) rotations.emplace_back(r);

  std::vector<periodic::ReducedState> start;  // the previous rotation's target at the top gain
  std::size_t done = 0;
  for (const auto& rot : rotations) {
    if (options.progress) options.progress(done++, rotations.size());
    const config::SimulationDocument c = rot ? config.with(rotation_key, *rot * constants::deg_per_rad) : config;
    const config::SimulationSpec s = c.spec();
    if (!quasi_periodic_reason(s.plant).empty()) {
      out.points.push_back(torus_min_damping(c, s, out, options));
      out.autonomous = false;  // a torus: the sun's and the spin's two frequencies
      continue;
    }
    ContinuationOptions co;
    co.parameter = damping_key;
    co.from = out.gain_to;
    co.to = out.gain_from;
    co.max_points = options.max_points;
    co.solver = options.solver;
    co.start_nodes = start;
    co.start_at_target = true;
    co.stop_at_first_bifurcation = true;
    MinDampingPoint p;
    p.misalign_rotation = s.plant.imperfections.misalign_rotation;
    p.branch = continue_response(c, co);
    out.autonomous = p.branch.autonomous;
    const BranchPoint& top = p.branch.points.front();
    start = top.orbit.nodes;
    p.max_multiplier_at_top = top.orbit.max_multiplier_modulus;
    if (top.orbit.verdict != equilibria::Verdict::stable) {
      p.status = MinDampingStatus::unstable_at_top;
    } else if (!p.branch.bifurcations.empty()) {
      p.status = MinDampingStatus::located;
      p.damping_gain_min = p.branch.bifurcations.front().parameter;
      p.loss = p.branch.bifurcations.front().type;
      p.criticality = p.branch.bifurcations.front().criticality;
    } else if (p.branch.stop_reason == "reached the end") {
      p.status = MinDampingStatus::stable_over_range;
    } else {
      p.status = MinDampingStatus::branch_ended;
    }
    out.points.push_back(std::move(p));
  }
  if (options.progress) options.progress(rotations.size(), rotations.size());
  return out;
}

std::vector<double> rotation_sweep(double from_deg, double to_deg, std::size_t points) {
  if (points < 2 || points > 1000) throw input_error(fmt::format("points: must be in [2, 1000], got {}", points));
  std::vector<double> r;
  for (std::size_t i = 0; i < points; ++i) {
    r.push_back((from_deg + (to_deg - from_deg) * static_cast<double>(i) / static_cast<double>(points - 1)) *
                constants::rad_per_deg);
  }
  return r;
}

}  // namespace sailcone
