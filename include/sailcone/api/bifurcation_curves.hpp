// sailcone façade — the branches of a closed-form bifurcation sweep as curves ready to draw
// (Fig. 4): each branch of Eqs. (28)-(31) sampled on the sweep's grid (decimated), with the
// exact branch ends (31a-f) and type I thresholds (57), (58) added as samples, and cut into
// pieces of one verdict (damped margins of Eqs. 55-64 at each piece's midpoint, so a
// stability change falls on the exact threshold sample). Plots draw these and compute nothing.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/equilibria/equilibrium.hpp"

namespace sailcone {

/// A run of samples with one verdict.
struct CurvePiece {
  bool stable;                     ///< damped closed-form verdict over the piece
  std::vector<double> spin_ratio;  ///< [-] omega_no/omega_o, increasing
  std::vector<double> cos_beta;    ///< [-] same length
};

/// One branch of equilibria over the sweep's range: I.A (cos b = +1), I.B (-1) or a type III
/// branch (cos b = omega_no omega_o I_n / K, Eqs. 28-30).
struct BranchCurve {
  equilibria::EquilibriumType type;
  int cos_beta_sign;               ///< +1 or -1, the paper's +/- designation
  std::vector<CurvePiece> pieces;  ///< in increasing spin
  double spin_ratio_lo;            ///< [-] where the branch exists within the range (lo)
  double spin_ratio_hi;            ///< [-] (hi)
  double end_spin_ratio;           ///< [-] type III: where |cos b| = 1, meets type I (31a-f); NaN for type I
  bool end_inside;                 ///< end_spin_ratio lies within the sweep's range
  std::optional<double> threshold_spin_ratio;  ///< [-] type I: stability change (57)/(58), when inside
  /// cos b on the branch at a spin ratio (clamped to [-1, 1] by whoever draws it).
  [[nodiscard]] double cos_beta_at(double spin_ratio) const;

  double orbit_rate = 0.0;      ///< [rad/s] of the case (for cos_beta_at)
  double inertia_normal = 0.0;  ///< [kg m^2]
  double stiffness = 0.0;       ///< [N m] K of the type III branch; 0 for type I
};

struct BifurcationCurves {
  double spin_ratio_min;              ///< [-] the sweep's range
  double spin_ratio_max;              ///< [-]
  std::vector<BranchCurve> branches;  ///< I.A, I.B, then the non-degenerate type III branches
  bool zero_spin_inside;              ///< type II exist at zero spin only
  bool ii_a_1_stable;                 ///< II.A.1 (velocity) at zero spin, damped verdict
  bool ii_a_2_stable;                 ///< II.A.2 (antivelocity)
  bool ii_b_stable;                   ///< II.B (nadir/antinadir)
};

/// The curves of a closed-form sweep, sampled on at most `max_samples` of its grid points
/// (the exact ends and thresholds always added). Throws std::invalid_argument when the
/// sweep has no closed form (`closed_form`) or max_samples < 2 (`max_samples`).
[[nodiscard]] BifurcationCurves bifurcation_curves(const BifurcationResult& result, std::size_t max_samples = 4001);

}  // namespace sailcone
