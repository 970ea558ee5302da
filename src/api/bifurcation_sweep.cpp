#include "sailcone/api/bifurcation_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sailcone/api/validation.hpp"
#include "sailcone/exceptions.hpp"

#include <fmt/format.h>

namespace sailcone {

double default_half_range(const model::Coefficients& k) {
  const auto r = equilibria::type_iii_existence_range(k);
  const auto th = equilibria::type_i_thresholds(k);
  double m = 1.5;
  for (double w : {r.max_spin, r.min_spin, th.i_a_stable_above, th.i_b_stable_below}) {
    if (std::isfinite(w)) m = std::max(m, 1.25 * std::abs(w / k.orbit_rate));
  }
  return std::ceil(m * 2.0) / 2.0;
}

void BifurcationOptions::validate(const Case& c) const {
  for (const auto& [name, v] :
       {std::pair{"spin_ratio_min", spin_ratio_min}, std::pair{"spin_ratio_max", spin_ratio_max}}) {
    if (v && !std::isfinite(*v))
      throw input_error(fmt::format("{}: must be a finite number (omega_no/omega_o), got {}", name, *v));
  }
  const double half = default_half_range(c.coefficients);
  const double lo = spin_ratio_min.value_or(-half);
  const double hi = spin_ratio_max.value_or(half);
  if (!(lo < hi)) {
    throw input_error(fmt::format(
        "spin_ratio_min: must be < `spin_ratio_max`, got `spin_ratio_min` {} and `spin_ratio_max` {}", lo, hi));
  }
  // Spins are spin_ratio * omega_o and the grid steps (hi - lo) / (points - 1): both must stay
  // finite, or the spins written become null.
  if (!std::isfinite(hi - lo) || !std::isfinite(lo * c.coefficients.orbit_rate) ||
      !std::isfinite(hi * c.coefficients.orbit_rate)) {
    throw input_error(fmt::format(
        "spin_ratio_min: the range [{}, {}] is too wide: its width or its spins [rad/s] overflow; give a range of "
        "finite width",
        lo, hi));
  }
  if (points < 2 || points > max_grid_points) {
    throw input_error(fmt::format("points: must be an integer in [2, {}], got '{}'", max_grid_points, points));
  }
  if (verify && points > max_numerical_grid_points) {
    throw input_error(fmt::format("points: with `verify` must be an integer in [2, {}], got '{}'",
                                  max_numerical_grid_points, points));
  }
  if (!choose_method(c).closed_form() && points > max_numerical_grid_points) {
    throw input_error(fmt::format(
        "points: without closed forms (sun_direction) the diagram is numerical: must be an integer in [2, {}], got '{}'",
        max_numerical_grid_points, points));
  }
  SpinOptions{verify, damping_gain}.validate();
}

bool BifurcationOptions::is_valid(const Case& c, std::string* error) const {
  return detail::valid_by([&] { validate(c); }, error);
}

SpinAnalysis BifurcationResult::spin(std::size_t i) const {
  if (!stored.empty()) return stored.at(i);
  return analyze_spin(*source, spin_ratios.at(i), SpinOptions{false, damping_gain});
}

BifurcationResult bifurcation(const Case& c, const BifurcationOptions& options) {
  options.validate(c);
  const model::Coefficients& k = c.coefficients;
  BifurcationResult r;
  r.source = &c;
  r.method = choose_method(c);
  const double half = default_half_range(k);
  r.spin_ratio_min = options.spin_ratio_min.value_or(-half);
  r.spin_ratio_max = options.spin_ratio_max.value_or(half);
  r.points_requested = options.points;
  r.spin_ratios = equilibria::spin_ratio_grid(r.spin_ratio_min, r.spin_ratio_max, options.points);
  r.verified = options.verify && r.method.closed_form();
  r.damping_gain = options.damping_gain;
  if (r.method.closed_form()) {
    r.closed_form = ClosedFormBranches{equilibria::type_iii_existence_range(k), equilibria::type_iii_branches(k),
                                       equilibria::type_i_thresholds(k)};
  }
  if (r.verified || !r.method.closed_form()) {
    // The numerical engine ran: keep every spin (grids are bounded by max_numerical_grid_points).
    r.stored.reserve(r.spin_ratios.size());
    const SpinOptions so{options.verify, options.damping_gain};
    for (double w : r.spin_ratios) r.stored.push_back(analyze_spin(c, w, so));
  }
  if (r.verified) {
    numeric::VerificationTotals t;
    for (const auto& s : r.stored) t.add(*s.comparison);
    r.verification = t;
  }
  return r;
}

}  // namespace sailcone
