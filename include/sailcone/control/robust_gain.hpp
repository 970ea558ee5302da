// sailcone — the least potential gain that holds the target under parameter uncertainty.
// The commanded spin stays at its nominal value; the true tau_am, tau_sm, I_n, I_T, omega_o
// and spin lie anywhere in a box. For a parameter vector p the controlled system's
// equilibrium near n_o (Newton continuation from n_o) moves by the pointing error e(p). The
// gain k is robust when, for every p in the box, that equilibrium exists, is stable (Hessian
// of V_2 + Psi_c positive definite; equivalent to the damped eigenvalues, Sec. V.B) and
// e(p) <= tolerance. The worst case over the box is a global maximization of the
// violation (NLopt: a global algorithm, then local polishing), run inside a bisection on k
// and confirmed by sampling the box (corners plus random points).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/sun.hpp"

namespace sailcone::control {

/// Order of the uncertain parameters.
inline constexpr std::array<const char*, 6> uncertain_parameter_names{
    "tau_am", "tau_sm", "inertia_normal", "inertia_transverse", "orbit_rate", "spin"};
inline constexpr std::array<const char*, 6> uncertain_parameter_units{"N m",    "N m",   "kg m^2",
                                                                      "kg m^2", "rad/s", "rad/s"};

struct ParameterBox {
  std::array<double, 6> nominal;  ///< SI, order as above (spin = omega_n [rad/s])
  std::array<double, 6> lower;
  std::array<double, 6> upper;
};

/// The box the search runs over: d dimensions, each an interval in its own unit, and the map
/// from a point of it to the six uncertain parameters above. The coefficient form
/// (coefficient_box) is the identity on the six; the physical form (config/uncertainty_config)
/// maps sailcraft and environment inputs through the one design model. A point the map
/// refuses (nullopt: I_n > 2 I_T, no rigid body) is outside the physical region: the search
/// and the sampling run over the box's intersection with that region.
struct UncertaintyBox {
  std::vector<std::string> names;  ///< per dimension ("tau_am", "sailcraft.cm_offset", ...)
  std::vector<std::string> units;
  std::vector<double> nominal;
  std::vector<double> lower;
  std::vector<double> upper;
  std::function<std::optional<std::array<double, 6>>(const std::vector<double>&)> to_parameters;
  /// Quantities derived at a point, for reports (the density of a solar-activity point, ...).
  std::function<std::vector<std::pair<std::string, double>>(const std::vector<double>&)> derived;
  /// Set when the box reaches outside the physical region (what was left out, in words).
  std::string region_note;
  [[nodiscard]] std::size_t dimensions() const { return names.size(); }
  /// The six parameters at the nominal point.
  [[nodiscard]] std::array<double, 6> nominal_parameters() const;
};

/// The coefficient form: the six parameters themselves, intersected with I_n <= 2 I_T.
[[nodiscard]] UncertaintyBox coefficient_box(const ParameterBox& box);

struct RobustGainOptions {
  double pointing_tolerance;      ///< [rad]
  int global_evaluations = 1200;  ///< NLopt GN_DIRECT_L budget per gain
  int local_evaluations = 200;    ///< NLopt LN_BOBYQA polish budget per gain
  std::size_t confirm_samples = 4000;
  std::uint64_t seed = 1;
  double relative_tolerance = 1e-3;  ///< on the gain
};

struct RobustGainResult {
  bool found;                              ///< a robust gain exists below the search limit
  double k_robust;                         ///< [N m/rad]
  double k_nominal;                        ///< [N m/rad] k_min at the nominal parameters
  std::array<double, 6> worst;             ///< worst-case parameters at k_robust
  std::vector<double> worst_point;         ///< the worst case as a point of the box (its dimensions)
  double worst_pointing_error;             ///< [rad] there
  double worst_hessian_min;                ///< [N m] smallest Hessian eigenvalue there
  double worst_violation;                  ///< <= 0 when robust
  std::size_t samples_checked;             ///< confirmation sampling
  double sampled_max_violation;            ///< <= 0 confirms
  double sampled_max_pointing_error;       ///< [rad]
  std::size_t samples_outside_region = 0;  ///< of the last sampling round, outside the physical region
  std::string global_algorithm;
  std::string local_algorithm;
  std::string last_global_code;  ///< NLopt result texts of the final run
  std::string last_local_code;
  long evaluations;  ///< objective calls in all
};

/// The violation at parameters p and gain k_n: max(e/tol - 1, -lambda_min/(1e-3 omega_o^2 I_n));
/// 1e3 when no equilibrium near n_o is found. Feasible iff <= 0.
struct PointEvaluation {
  double violation;
  double pointing_error;  ///< [rad], infinity when not found
  double hessian_min;     ///< [N m]
};
[[nodiscard]] PointEvaluation evaluate_point(const std::array<double, 6>& p, model::SunDirection sun,
                                             const Eigen::Vector3d& n_o, double k_n, double pointing_tolerance,
                                             double torque_scale);

[[nodiscard]] RobustGainResult robust_min_gain(const UncertaintyBox& box, model::SunDirection sun,
                                               const Eigen::Vector3d& n_o, double k_nominal,
                                               const RobustGainOptions& options);
/// The coefficient form (coefficient_box).
[[nodiscard]] RobustGainResult robust_min_gain(const ParameterBox& box, model::SunDirection sun,
                                               const Eigen::Vector3d& n_o, double k_nominal,
                                               const RobustGainOptions& options);

}  // namespace sailcone::control
