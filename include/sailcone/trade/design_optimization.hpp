// sailcone — design optimization: for one design, the spin and cone angle of the coning
// equilibrium that raise the orbit fastest while the equilibrium can be made stable with a
// control-potential gain k_n <= a bound (Sec. V.C; the paper stops at one design).
// On each type III branch (Eqs. 28-30) the spin is a function of beta, omega_no = cos b K /
// (I_n omega_o), so the search is over beta branch by branch: a 256-point scan of the open
// interval (every point's rate first, model::semimajor_rate; k_min then only for points in
// decreasing rate until one is feasible), then NLopt LN_COBYLA from the best feasible scan
// point with the constraints k_min(beta) - bound <= 0 (closed form, control/
// controlled_margins) and, if given, |omega_no/omega_o| - max <= 0. The rate is da/dt of
// model/orbit_effect, solar plus drag.
// Numerical (an optimizer), on closed-form equilibria and margins.
#pragma once

#include <optional>
#include <string>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/orbit_effect.hpp"
#include "sailcone/trade/design_space.hpp"

namespace sailcone::trade {

struct RaisingOptimum {
  bool found = false;
  std::string reason;                     ///< why none, when !found
  equilibria::Equilibrium equilibrium{};  ///< the optimum (type, beta, phi, n_L, spin)
  double spin_ratio = 0.0;                ///< [-] omega_no / omega_o
  double k_min = 0.0;                     ///< [N m/rad] least stabilizing gain there (0: stable without)
  std::string binding;                    ///< the margin that sets k_min
  model::OrbitEffect effect{};
  std::string active_constraint;  ///< "gain_bound", "max_spin_ratio", "none (interior maximum)"
  int evaluations = 0;            ///< objective and constraint calls, scan included
};

/// Requires the closed forms (sun along the orbit normal).
[[nodiscard]] RaisingOptimum optimize_raising(const model::Coefficients& k, const model::OrbitEffectInputs& in,
                                              const OptimizationSpec& limits);

}  // namespace sailcone::trade
