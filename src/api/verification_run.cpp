#include "sailcone/api/verification_run.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "sailcone/api/validation.hpp"
#include "sailcone/exceptions.hpp"

#include <fmt/format.h>

namespace sailcone {

namespace {

/// Spins of a random set are drawn within 1.2 times its widest type III range, so that
/// the draws straddle every branch end (and at least 1e-3 omega_o).
constexpr double random_spin_span_factor = 1.2;

}  // namespace

void VerifyOptions::validate(const Case& c) const {
  if (mode == VerifyMode::random) {
    if (random_sets < 1 || random_sets > 1'000'000) {
      throw input_error(fmt::format("random_sets: must be an integer in [1, 1000000], got '{}'", random_sets));
    }
    if (random_spins < 1 || random_spins > 1000) {
      throw input_error(fmt::format("random_spins: must be an integer in [1, 1000], got '{}'", random_spins));
    }
  } else {
    BifurcationOptions b;
    b.spin_ratio_min = spin_ratio_min;
    b.spin_ratio_max = spin_ratio_max;
    b.points = points;
    b.damping_gain = damping_gain;
    b.validate(c);
    if (points > max_numerical_grid_points) {
      throw input_error(
          fmt::format("points: must be an integer in [2, {}], got '{}'", max_numerical_grid_points, points));
    }
  }
  SpinOptions{true, damping_gain}.validate();
}

bool VerifyOptions::is_valid(const Case& c, std::string* error) const {
  return detail::valid_by([&] { validate(c); }, error);
}

VerificationResult verify(const Case& c, const VerifyOptions& options) {
  options.validate(c);
  VerificationResult r;
  r.mode = options.mode;
  r.method = choose_method(c);
  r.damping_gain = options.damping_gain;
  const double k_d = options.damping_gain;
  auto record = [&](const model::Coefficients& k, double w, numeric::SpinComparison cmp) {
    r.totals.add(cmp);
    if (cmp.agrees() || r.failures.size() >= options.max_failures) return;
    r.failures.push_back({k, w, std::move(cmp)});
  };
  if (options.mode == VerifyMode::random) {
    std::mt19937_64 rng(options.seed);
    std::uniform_real_distribution<double> uw(-1.0, 1.0);
    for (std::size_t i = 0; i < options.random_sets; ++i) {
      const model::Coefficients k = numeric::random_coefficients(rng);
      const auto range = equilibria::type_iii_existence_range(k);
      const double span =
          random_spin_span_factor * std::max({std::abs(range.max_spin), std::abs(range.min_spin), 1e-3 * k.orbit_rate});
      for (std::size_t j = 0; j < options.random_spins; ++j) {
        const double w = j == 0 ? 0.0 : uw(rng) * span;
        record(k, w, numeric::compare_at_spin(k, w, k_d));
      }
    }
    return r;
  }
  const double half = default_half_range(c.coefficients);
  const auto grid = equilibria::spin_ratio_grid(options.spin_ratio_min.value_or(-half),
                                                options.spin_ratio_max.value_or(half), options.points);
  for (double ratio : grid) {
    const double w = ratio * c.coefficients.orbit_rate;
    if (r.method.closed_form()) {
      record(c.coefficients, w, numeric::compare_at_spin(c.coefficients, w, k_d));
      continue;
    }
    // No closed form: the Hessian and the eigenvalues must still agree with each other.
    ++r.totals.spins;
    for (const auto& e : numeric::numerical_equilibria(c.coefficients, c.sun, w, k_d)) {
      ++r.totals.numeric_equilibria;
      const bool marginal =
          e.hessian.verdict == equilibria::Verdict::marginal || e.eigen.verdict == equilibria::Verdict::marginal;
      if (marginal) {
        ++r.totals.marginal;
        continue;
      }
      ++r.totals.verdicts_compared;
      if (e.hessian.verdict == e.eigen.verdict)
        ++r.totals.verdicts_agree;
      else
        ++r.totals.disagreements;
    }
  }
  return r;
}

}  // namespace sailcone
