// sailcone — a chart of the 4-dimensional state of the autonomous reduced attitude dynamics
// (periodic/forced_system) at a point n0: n by its gnomonic coordinates in the tangent basis
// (e1, e2) at n0, n = (n0 + y1 e1 + y2 e2) normalized, and omega_BL / omega_o =
// P_n (y3 e1 + y4 e2), the orbit angle as time, the inertial spin held. The inverse is
// explicit, so the field in it is exact to rounding and can be differentiated by differences
// (the normal forms of periodic/hopf_criticality, the Hopf curves of periodic/hopf_curve).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "sailcone/periodic/forced_system.hpp"

namespace sailcone::periodic {

class EquilibriumChart {
 public:
  /// `sys` must outlive the chart.
  EquilibriumChart(const ForcedSystem& sys, const Eigen::Vector3d& n0_L, double omega_n);
  /// The state at chart coordinates y.
  [[nodiscard]] ReducedState state(const Eigen::Vector4d& y) const;
  /// dy/du, u the orbit angle [rad].
  [[nodiscard]] Eigen::Vector4d field(const Eigen::Vector4d& y) const;
  /// Dfield(0) by central differences.
  [[nodiscard]] Eigen::Matrix4d jacobian(double step = 1e-7) const;
  [[nodiscard]] const Eigen::Vector3d& center_L() const { return n0_; }
  [[nodiscard]] const Eigen::Vector3d& e1_L() const { return e1_; }  ///< [-] the tangent basis at the centre
  [[nodiscard]] const Eigen::Vector3d& e2_L() const { return e2_; }

 private:
  const ForcedSystem& sys_;
  Eigen::Vector3d n0_, e1_, e2_;
  double omega_n_;
};

/// Newton in the chart (re-centred on each iterate) from `n_L` to the equilibrium nearby at
/// spin omega_n [rad/s]; returns its normal, or nothing when it does not converge.
[[nodiscard]] std::optional<Eigen::Vector3d> equilibrium_near(const ForcedSystem& sys, const Eigen::Vector3d& n_L,
                                                              double omega_n);

}  // namespace sailcone::periodic
