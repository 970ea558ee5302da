#include "sailcone/periodic/period_doubling_branch.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "sailcone/periodic/forced_system.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"

namespace sailcone::periodic {

namespace {

/// The real negative multiplier nearest -1 of a converged response; 0 when there is none.
double flip_multiplier(const PeriodicOrbit& o) {
  double best = 0.0;
  for (const std::complex<double>& m : o.multipliers) {
    if (m.real() < 0.0 && std::abs(m.imag()) <= 1e-9 * (1.0 + std::abs(m)) &&
        (best == 0.0 || std::abs(m.real() + 1.0) < std::abs(best + 1.0)))
      best = m.real();
  }
  return best;
}

/// [rad] the largest angle between a response's node i and node i + M (its two halves).
double half_gap(const PeriodicOrbit& o) {
  const std::size_t m = o.nodes.size() / 2;
  double gap = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector3d& a = o.nodes[i].n_L;
    const Eigen::Vector3d& b = o.nodes[i + m].n_L;
    gap = std::max(gap, std::atan2(a.cross(b).norm(), a.dot(b)));
  }
  return gap;
}

}  // namespace

std::optional<DoubledBranch> follow_doubled_branch(const PlantAt& plant_at, const BranchOptions& options,
                                                   const Bifurcation& pd, const Eigen::Vector3d& reference_L,
                                                   const RhsBudget& budget, std::string& why) {
  if (pd.type != "period_doubling" || !pd.period_doubling_coefficient || pd.nodes.empty() ||
      pd.critical_direction.size() == 0) {
    why = "the period doubling has no normal-form coefficient (its period map could not be differentiated)";
    return std::nullopt;
  }
  const double c = *pd.period_doubling_coefficient;
  const double span = options.to - options.from;
  const double dp = 1e-3 * std::abs(span);
  PeriodicOptions single = options.solver;
  single.subharmonic = 1;
  // The period-T response a little on each side: which side the multiplier is below -1 on,
  // and how far (alpha of the normal form).
  double mu_side[2] = {0.0, 0.0};
  for (int s = 0; s < 2; ++s) {
    const double p = pd.parameter + (s == 0 ? dp : -dp);
    try {
      const ForcedSystem sys(plant_at(p));
      const PeriodicOrbit o = refine_periodic_orbit(sys, pd.nodes, single);
      if (o.converged()) mu_side[s] = flip_multiplier(o);
    } catch (const std::invalid_argument&) {
      // A value outside the key's range: that side has no response.
    }
  }
  // past = the side (0: +dp, 1: -dp) where the multiplier is below -1.
  const int past = mu_side[0] < mu_side[1] ? 0 : 1;
  const int born = c > 0.0 ? past : 1 - past;
  const double alpha = std::abs(mu_side[born] + 1.0);
  if (mu_side[born] == 0.0 || !(alpha > 0.0)) {
    why = fmt::format("no response of period T beside the period doubling at {} = {}", options.parameter, pd.parameter);
    return std::nullopt;
  }
  const double p1 = pd.parameter + (born == 0 ? dp : -dp);
  const double eta = std::sqrt(alpha / std::max(std::abs(c), 1e-12));
  const ForcedSystem sys1(plant_at(p1));
  PeriodicOptions doubled = options.solver;
  doubled.subharmonic = 2;
  std::optional<PeriodicOrbit> start;
  double used = eta;
  // The normal form's size first; a factor either way when the cubic term is not yet dominant.
  for (const double f : {1.0, 0.5, 2.0, 0.25, 4.0}) {
    for (const double sign : {1.0, -1.0}) {
      const Eigen::VectorXd delta = sign * f * eta * pd.critical_direction;
      const std::vector<ReducedState> guess = displace_nodes(sys1, {pd.nodes.front()}, delta);
      PeriodicOrbit o = find_periodic_orbit(sys1, guess.front(), doubled);
      // Two halves apart by a tenth of the guess at least: not the period-T response again.
      if (o.converged() && half_gap(o) > 0.1 * f * eta) {
        start = std::move(o);
        used = f * eta;
        break;
      }
    }
    if (start) break;
  }
  if (!start) {
    why = fmt::format("Newton found no response of period 2 T beside the period doubling at {} = {} (at {} = {})",
                      options.parameter, pd.parameter, options.parameter, p1);
    return std::nullopt;
  }
  DoubledBranch out;
  out.start_parameter = p1;
  out.amplitude_guess = used;
  // Legs: from the start toward the end of the range on its side; where a fold turns the branch
  // back past a leg's start, on toward the range's other end.
  const double lo = std::min(options.from, options.to), hi = std::max(options.from, options.to);
  double from = p1;
  double to = born == 0 ? hi : lo;
  std::vector<ReducedState> nodes = start->nodes;
  for (int leg = 0; leg < 3; ++leg) {
    BranchOptions bo = options;
    bo.solver = doubled;
    bo.from = from;
    bo.to = to;
    bo.stop_at_first_bifurcation = false;
    bo.max_points = options.max_points > out.branch.points.size() ? options.max_points - out.branch.points.size() : 2;
    bo.progress = nullptr;
    if (std::abs(bo.to - bo.from) < 1e-9 * std::abs(span)) break;
    BranchContinuation c(plant_at, bo);
    if (!c.start(nodes)) {
      out.branch.stop_reason = fmt::format("Newton failed at the start of a leg at {} = {}", options.parameter, from);
      break;
    }
    Branch b = c.follow(reference_L, budget);
    const std::size_t offset = out.branch.points.size();
    // A later leg's first point is the previous leg's last: not twice.
    const std::size_t skip = leg > 0 && !b.points.empty() ? 1 : 0;
    for (Bifurcation& x : b.bifurcations) {
      x.point = x.point + offset - skip;
      out.branch.bifurcations.push_back(std::move(x));
    }
    out.branch.points.insert(out.branch.points.end(),
                             std::make_move_iterator(b.points.begin() + static_cast<std::ptrdiff_t>(skip)),
                             std::make_move_iterator(b.points.end()));
    out.branch.stop_reason = b.stop_reason;
    if (b.stop_reason.rfind("the branch leaves the range", 0) != 0 || out.branch.points.empty()) break;
    // Turned back past this leg's start: on toward the other end, from its last point.
    from = out.branch.points.back().parameter;
    to = to == hi ? lo : hi;
    nodes = out.branch.points.back().orbit.nodes;
  }
  return out;
}

}  // namespace sailcone::periodic
