// sailcone façade — the closed forms (Eqs. 28-31, 57-64) against the numerical engine over a
// spin grid of one case, or over seeded random parameter sets; where the closed forms do not
// apply, the Hessian and the eigenvalue verdicts against each other.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "sailcone/api/bifurcation_sweep.hpp"

namespace sailcone {

enum class VerifyMode { grid, random };

/// Options of verify(). Defaults: the grid of bifurcation() (±H, 2001 points).
struct VerifyOptions {
  VerifyMode mode = VerifyMode::grid;
  std::optional<double> spin_ratio_min;                 ///< [-] grid mode; default -H
  std::optional<double> spin_ratio_max;                 ///< [-] grid mode; default +H
  std::size_t points = 2001;                            ///< grid mode, at most max_numerical_grid_points
  std::size_t random_sets = 0;                          ///< random mode: parameter sets, 1 to 1e6
  std::uint64_t seed = 1;                               ///< random mode
  std::size_t random_spins = 4;                         ///< random mode: spins per set (the first is 0), 1 to 1000
  double damping_gain = numeric::default_damping_gain;  ///< [N m s/rad]
  std::size_t max_failures = 50;                        ///< disagreements kept with a reproducing case
  void validate(const Case& c) const;                   ///< throws std::invalid_argument naming the field
  [[nodiscard]] bool is_valid(const Case& c, std::string* error = nullptr) const;
};

/// One disagreeing spin and the coefficients that reproduce it.
struct VerificationFailure {
  model::Coefficients coefficients;
  double omega_n;  ///< [rad/s]
  numeric::SpinComparison comparison;
};

struct VerificationResult {
  VerifyMode mode;
  MethodChoice method;  ///< of the case (grid mode)
  double damping_gain;  ///< [N m s/rad]
  numeric::VerificationTotals totals;
  std::vector<VerificationFailure> failures;  ///< at most max_failures
  [[nodiscard]] bool all_agree() const { return totals.all_agree(); }
};

[[nodiscard]] VerificationResult verify(const Case& c, const VerifyOptions& options = {});

}  // namespace sailcone
