// sailcone façade — the control potential (Eqs. 68-70, gain convention k_n of Eq. 70,
// docs/corrections.md §9-10): the least gain k_min that stabilizes a target equilibrium, by the closed
// form, the Hessian and the eigenvalues; the controlled system's equilibria at a chosen gain;
// the least gain making the target the only stable one; k_min along every branch; and the
// robust gain over a box of uncertain parameters.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "sailcone/control/min_gain.hpp"
#include "sailcone/control/robust_gain.hpp"
#include "sailcone/model/case.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone {

/// Options of min_gain(). Fields are checked by validate().
struct MinGainOptions {
  control::TargetSpec target;                             ///< type with beta, type with spin, or beta and phi
  std::optional<double> gain;                             ///< [N m/rad] k_n of the global picture; default 2 k_min
  std::optional<std::pair<double, double>> unique_range;  ///< [N m/rad] search for a unique-stability gain
  double damping_gain = numeric::default_damping_gain;    ///< [N m s/rad]
  std::optional<std::vector<double>> branch_spin_ratios;  ///< [-] grid for k_min along the branches
  void validate() const;                                  ///< throws std::invalid_argument naming the field
  [[nodiscard]] bool is_valid(std::string* error = nullptr) const;
};

struct MinGainAnalysis {
  control::MinGainResult result;  ///< k_min three ways, the target
  double damping_gain;            ///< [N m s/rad]
  double chosen_gain;             ///< [N m/rad] of the global picture
  control::GlobalPicture picture;
  /// The target's closed-form margins with the control at chosen_gain (Eqs. 62-64 with k_n),
  /// when the target is a closed-form equilibrium.
  std::optional<equilibria::StabilityMargins> chosen_gain_margins;
  std::optional<control::UniqueGainSearch> unique;
  std::optional<control::UncertaintyBox> box;       ///< set by robust_gain()
  std::optional<control::RobustGainResult> robust;  ///< set by robust_gain()
  double pointing_tolerance = 0.0;                  ///< [rad] when robust
  std::vector<control::BranchGainCurve> branches;   ///< when branch_spin_ratios were given
  /// The analysis failed: the methods disagree on k_min, or no robust gain was confirmed.
  [[nodiscard]] bool failed() const;
};

[[nodiscard]] MinGainAnalysis min_gain(const Case& c, const MinGainOptions& options);

/// Options of robust_gain(): the box (control::UncertaintyBox, e.g. from
/// config::parse_uncertainty_box, or control::coefficient_box) and the pointing tolerance.
struct RobustGainOptions {
  control::UncertaintyBox box;
  double pointing_tolerance;  ///< [rad] in (0, pi)
  void validate() const;
  [[nodiscard]] bool is_valid(std::string* error = nullptr) const;
};

/// Adds the robust gain over the box to a min-gain analysis (the commanded spin stays the
/// target's nominal one).
void robust_gain(const Case& c, MinGainAnalysis& analysis, const RobustGainOptions& options);

}  // namespace sailcone
