// sailcone — figures of merit of a simulated run (Sec. V.D): when n settles within given
// tolerances of a reference orientation, the final attitude, the equilibrium it reached
// (matched against the numerical analysis engine), steady pointing error and ripple over
// the last orbits, the dominant frequency of the control torque, peak and mean control
// torque, and the drift of V (Eq. 53).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/sim/simulator.hpp"

namespace sailcone::sim {

struct MetricsOptions {
  Eigen::Vector3d reference_L{0.0, 0.0, 1.0};          ///< orientation the errors are measured from
  std::vector<double> tolerances{0.01, 0.035, 0.087};  ///< [rad] settle tolerances
  double last_orbits = 2.0;                            ///< steady-state window [orbits]
};

struct SettleTime {
  double tolerance;             ///< [rad]
  std::optional<double> orbit;  ///< after this time the error stays within; none if never
};

struct RunMetrics {
  std::vector<SettleTime> settle;
  double final_beta;             ///< [rad]
  double final_phi;              ///< [rad]
  bool equilibria_exist = true;  ///< false with the sun off the orbit normal (the motion is forced)
  std::string reached;           ///< id of the matched equilibrium ("III.A.1", ...), "none"
  std::string nearest;           ///< id of the nearest equilibrium even when none is reached; "" without equilibria
  bool reached_is_stable;        ///< the analysis engine's verdict of that equilibrium
  double reached_distance;       ///< [rad] from the final attitude to the nearest equilibrium (pi without any)
  double final_error;            ///< [rad] from the reference at the end
  double steady_mean_error;      ///< [rad] over the last orbits
  double steady_ripple;          ///< [rad] peak-to-peak over the last orbits
  double control_dominant_frequency;  ///< [cycles/orbit] of |tau_control| over the last orbits
  /// The pointing error still oscillates over the last orbits (peak-to-peak >= 0.01 deg): only
  /// then does the dominant frequency mean anything.
  bool steady_oscillation = false;
  /// V of Eq. (53) is a constant of the motion: no damping, spin or potential control, no
  /// misalignment and the sun on the orbit normal. Elsewhere its drift measures nothing.
  bool energy_conserved = false;
  double peak_control_torque;      ///< [N m]
  double mean_control_torque;      ///< [N m]
  double peak_environment_torque;  ///< [N m]
  double mean_environment_torque;  ///< [N m] |aero + solar + gravity| over the run
  /// [N m] Means of |control| and |environment| over the steady window: the like-with-like
  /// comparison of which torques dominate once the motion has settled (Figs. 8, 9, 11).
  double steady_control_torque;
  double steady_environment_torque;
  double energy_drift;  ///< [-] max |V - V0| / (omega_o^2 I_n)
  long rhs_calls;
};

/// [rad] The angle between n and `reference_L` at every sample: the pointing error the
/// settle times, the steady window and the pointing-error plot are all measured in.
[[nodiscard]] std::vector<double> pointing_errors(const Trajectory& tr, const Eigen::Vector3d& reference_L);

[[nodiscard]] RunMetrics run_metrics(const Plant& plant, const Trajectory& tr, const MetricsOptions& options);

}  // namespace sailcone::sim
