// sailcone façade — every equilibrium at every spin of a grid as one table of columns: the
// closed forms (Eqs. 28-31, margins 57-64, damped verdicts) where they apply, else the
// numerical engine per spin. One row per equilibrium; the same rows as analyze_spin() at each
// spin, in the same order, without one object per equilibrium (10^6 spins in ~0.1 s).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sailcone/api/spin_analysis.hpp"

namespace sailcone {

struct EquilibriumTable {
  MethodChoice method;                     ///< of the case: closed form or numerical engine
  std::size_t spins = 0;                   ///< grid points analysed
  std::vector<std::uint32_t> spin_index;   ///< row -> index into the grid
  std::vector<double> spin_ratio;          ///< [-] omega_no/omega_o of the row
  std::vector<std::int8_t> type;           ///< static_cast<int>(equilibria::EquilibriumType), -1 unclassified
  std::vector<std::int8_t> cos_beta_sign;  ///< +1, -1, 0 (type II)
  std::vector<double> beta;                ///< [rad]
  std::vector<double> phi;                 ///< [rad]
  std::vector<double> n_L;                 ///< [-] three per row (r, v, o), row-major
  std::vector<double> margins;       ///< [N m] two per row, in the order of the type's conditions; NaN when numerical
  std::vector<std::uint8_t> stable;  ///< 1: stable (damped system), 0: unstable or marginal
  [[nodiscard]] std::size_t rows() const { return spin_ratio.size(); }
};

/// Throws std::invalid_argument naming `spin_ratios` (with the index) for a non-finite spin,
/// and `damping_gain` for a bad gain; `verify` is not used here (use analyze_spin).
[[nodiscard]] EquilibriumTable equilibrium_table(const Case& c, std::span<const double> spin_ratios,
                                                 const SpinOptions& options = {});

}  // namespace sailcone
