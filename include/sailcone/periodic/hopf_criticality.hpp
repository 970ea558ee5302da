// sailcone — whether a Hopf point of the autonomous reduced attitude dynamics (the sun on the
// normal, the control torque misaligned: equilibria that are not minima of a potential) is
// soft or hard: the first Lyapunov coefficient (numeric/lyapunov_coefficient) of the field of
// periodic/forced_system written in a chart of the 4-dimensional state at the equilibrium:
// n by its gnomonic coordinates in the tangent basis (e1, e2) there, n = (n0 + y1 e1 + y2 e2)
// normalized, and omega_BL / omega_o = P_n (y3 e1 + y4 e2), with the orbit angle as time. The
// chart's inverse is explicit, so the field in it is exact to rounding and its second and
// third derivatives can be taken by differences. The inertial spin is held (conserved without
// spin control; with it, it relaxes on its own and the centre manifold lies at its set point).
#pragma once

#include <optional>
#include <string>

#include "sailcone/periodic/forced_system.hpp"

namespace sailcone::periodic {

struct HopfCriticality {
  double frequency;             ///< [rad/s] of the crossing pair
  double real_part;             ///< [1/s] its real part where evaluated (zero at the exact point)
  double lyapunov_coefficient;  ///< [-] l1 in the chart above (time in orbit angle)
  /// supercritical (l1 < 0: a small stable oscillation grows like the square root of the
  /// distance to the point), subcritical (l1 > 0: the state jumps away), or degenerate
  /// (|l1| < 1e-6: a generalized Hopf point, the next coefficient decides).
  std::string criticality;
};

/// At the equilibrium of `plant` near `near` (refined by Newton in the chart); nullopt when
/// the plant is not autonomous, Newton fails, or the linearization has no complex pair.
[[nodiscard]] std::optional<HopfCriticality> hopf_criticality(const sim::Plant& plant, const ReducedState& near);

}  // namespace sailcone::periodic
