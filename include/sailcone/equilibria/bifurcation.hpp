// sailcone — the bifurcation picture of Fig. 4: every branch of equilibria against the
// inertial spin, with closed-form existence intervals (31a)-(31f) and the spins at which
// the type I equilibria change stability (57), (58).
#pragma once

#include <string_view>
#include <vector>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"

namespace sailcone::equilibria {

/// A spin grid in omega_no / omega_o. N evenly spaced points from min to max; when 0 lies
/// strictly inside and is not a grid point to within 1e-9 of the step, 0 is inserted,
/// so the type II equilibria are always on the grid (the grid then has N + 1 points).
[[nodiscard]] std::vector<double> spin_ratio_grid(double spin_ratio_min, double spin_ratio_max, std::size_t points);

/// A type III branch: one type and one sign of cos beta.
struct Branch {
  EquilibriumType type;
  int cos_beta_sign;                ///< +1 or -1
  std::string_view end_equation;    ///< "31a" ... "31f"
  double stiffness;                 ///< [N m] K of Eqs. (28)-(30)
  double end_spin;                  ///< [rad/s] where |cos b| = 1: meets I.A (+) or I.B (-)
  double spin_lo;                   ///< [rad/s] lower end of the open existence interval
  double spin_hi;                   ///< [rad/s] upper end
  bool degenerate;                  ///< K == 0: a continuum at zero spin only
  EquilibriumType type_ii_partner;  ///< reached as the spin goes to 0
  StabilityMargins margins;         ///< constant along the branch (62)-(64)
};

/// Spin thresholds of the type I equilibria: I.A stable above, I.B stable below.
struct TypeIThresholds {
  double i_a_stable_above;       ///< [rad/s] max of the 57a and 57b roots
  std::string_view i_a_binding;  ///< "57a" or "57b"
  double i_b_stable_below;       ///< [rad/s] min of the 58a and 58b roots
  std::string_view i_b_binding;  ///< "58a" or "58b"
};

[[nodiscard]] std::vector<Branch> type_iii_branches(const model::Coefficients& k);
[[nodiscard]] TypeIThresholds type_i_thresholds(const model::Coefficients& k);

/// The largest spin [rad/s] at which anything but the two type I equilibria exists
/// (the largest upper end of Eqs. 31), and the smallest.
struct ExistenceRange {
  double max_spin;
  double min_spin;
};
[[nodiscard]] ExistenceRange type_iii_existence_range(const model::Coefficients& k);

}  // namespace sailcone::equilibria
