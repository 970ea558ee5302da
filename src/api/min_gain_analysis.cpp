#include "sailcone/api/min_gain_analysis.hpp"

#include <cmath>
#include <stdexcept>

#include "sailcone/api/validation.hpp"

#include <fmt/format.h>

#include "sailcone/api/spin_analysis.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/controlled_margins.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone {

namespace {

/// The global picture is drawn at twice k_min unless a gain is chosen (0 when already stable).
constexpr double default_gain_factor = 2.0;

}  // namespace

void MinGainOptions::validate() const {
  if (gain && !(std::isfinite(*gain) && *gain >= 0.0)) {
    throw input_error(fmt::format("gain: must be >= 0 [N m/rad], got {}", *gain));
  }
  if (unique_range) {
    const auto [lo, hi] = *unique_range;
    if (!(std::isfinite(lo) && lo > 0.0))
      throw input_error(fmt::format("unique_min: must be > 0 [N m/rad], got {}", lo));
    if (!(std::isfinite(hi) && hi > 0.0))
      throw input_error(fmt::format("unique_max: must be > 0 [N m/rad], got {}", hi));
    if (!(lo < hi)) throw input_error(fmt::format("unique_min: must be < `unique_max`, got {} and {}", lo, hi));
  }
  SpinOptions{false, damping_gain}.validate();
}

bool MinGainOptions::is_valid(std::string* error) const {
  return detail::valid_by([&] { validate(); }, error);
}

void RobustGainOptions::validate() const {
  if (!(std::isfinite(pointing_tolerance) && pointing_tolerance > 0.0 && pointing_tolerance < constants::pi)) {
    throw input_error(fmt::format("pointing_tolerance: must be in (0, pi) rad, got {}", pointing_tolerance));
  }
}

bool RobustGainOptions::is_valid(std::string* error) const {
  return detail::valid_by([&] { validate(); }, error);
}

bool MinGainAnalysis::failed() const {
  if (!result.agree) return true;
  return robust && (!robust->found || robust->sampled_max_violation > 0.0);
}

MinGainAnalysis min_gain(const Case& c, const MinGainOptions& options) {
  options.validate();
  const model::Coefficients& k = c.coefficients;
  const control::Target target = control::resolve_target(k, c.sun, options.target);
  MinGainAnalysis a{};
  a.result = control::min_gain(k, c.sun, target, options.damping_gain);
  a.damping_gain = options.damping_gain;
  a.chosen_gain = options.gain ? *options.gain : default_gain_factor * a.result.k_min;
  a.picture = control::global_picture(k, c.sun, target, a.chosen_gain, options.damping_gain);
  if (a.result.target.closed)
    a.chosen_gain_margins = control::controlled_margins(k, *a.result.target.closed, a.chosen_gain);
  if (options.unique_range) {
    a.unique = control::unique_stable_gain(k, c.sun, target, options.damping_gain, options.unique_range->first,
                                           options.unique_range->second);
  }
  if (options.branch_spin_ratios) a.branches = control::min_gain_along_branches(k, *options.branch_spin_ratios);
  return a;
}

void robust_gain(const Case& c, MinGainAnalysis& a, const RobustGainOptions& options) {
  options.validate();
  control::RobustGainOptions opt;
  opt.pointing_tolerance = options.pointing_tolerance;
  a.box = options.box;
  a.robust = control::robust_min_gain(options.box, c.sun, a.result.target.n_L, a.result.k_min, opt);
  a.pointing_tolerance = options.pointing_tolerance;
}

}  // namespace sailcone
