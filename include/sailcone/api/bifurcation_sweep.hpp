// sailcone façade — the bifurcation diagram of Fig. 4: every equilibrium over a grid of
// spins, the type III branches with their ends (Eqs. 31a-f) and the type I stability
// thresholds (57), (58); from the numerical engine where the closed forms do not apply.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sailcone/api/spin_analysis.hpp"
#include "sailcone/equilibria/bifurcation.hpp"

namespace sailcone {

inline constexpr std::size_t max_grid_points = 10'000'000;         ///< closed form
inline constexpr std::size_t max_numerical_grid_points = 100'001;  ///< numerical engine or verify

/// Options of bifurcation(). Defaults: ±H (default_half_range), 2001 points, closed form.
struct BifurcationOptions {
  std::optional<double> spin_ratio_min;                 ///< [-] default -H
  std::optional<double> spin_ratio_max;                 ///< [-] default +H
  std::size_t points = 2001;                            ///< grid points requested; 0 is added when inside
  bool verify = false;                                  ///< compare with the numerical engine at every spin
  double damping_gain = numeric::default_damping_gain;  ///< [N m s/rad]
  /// Throws std::invalid_argument naming the field (points, spin_ratio_min, damping_gain).
  void validate(const Case& c) const;
  [[nodiscard]] bool is_valid(const Case& c, std::string* error = nullptr) const;
};

/// Symmetric default range showing every branch end with a margin: 1.25 times the largest
/// |end| or type I threshold (at least 1.5), rounded up to a multiple of 0.5 [-].
[[nodiscard]] double default_half_range(const model::Coefficients& k);

struct ClosedFormBranches {
  equilibria::ExistenceRange type_iii_range;      ///< [rad/s] outside it only type I exist
  std::vector<equilibria::Branch> branches;       ///< the 8 type III branches
  equilibria::TypeIThresholds type_i_thresholds;  ///< [rad/s]
};

struct BifurcationResult {
  MethodChoice method;
  double spin_ratio_min;  ///< [-] as used
  double spin_ratio_max;  ///< [-]
  std::size_t points_requested;
  std::vector<double> spin_ratios;  ///< [-] the grid, with 0 added when inside
  bool verified;
  double damping_gain;                                      ///< [N m s/rad]
  std::optional<ClosedFormBranches> closed_form;            ///< when the closed forms apply
  std::optional<numeric::VerificationTotals> verification;  ///< with verify

  /// The analysis at grid point i. Stored when the numerical engine ran (verify, or no
  /// closed form); otherwise evaluated from the closed forms when asked, so that grids of
  /// 10^7 spins need no memory.
  [[nodiscard]] SpinAnalysis spin(std::size_t i) const;

  const Case* source = nullptr;      ///< the case analysed (must outlive the result)
  std::vector<SpinAnalysis> stored;  ///< per grid point when the engine ran
};

[[nodiscard]] BifurcationResult bifurcation(const Case& c, const BifurcationOptions& options = {});

}  // namespace sailcone
