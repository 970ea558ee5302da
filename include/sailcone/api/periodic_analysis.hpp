// sailcone façade — every orbit-periodic attitude response of a `simulate` config
// (periodic/periodic_orbit), where it comes from and whether it is stable. Two kinds of start:
//  * each equilibrium of the unperturbed case (the config with its imperfections set to
//    zero: sun on the normal, no misalignment, exact spin set point, the circle of the same
//    semi-major axis), found by the numerical
//    engine with the config's controls (numeric/verification, Eqs. 28-31 and 70), then
//    continued in the size of the perturbation lambda from 0 to 1 (all imperfections scaled
//    together); a start whose Newton fails on every step below 1/1024 is reported as lost at
//    that lambda (a fold, or the loss of convergence at one);
//  * the end state of the config's own simulation (the response it settles on).
// Responses that coincide are reported once. Pointing errors are measured from the metrics'
// reference (or the control target); with neither, from the equilibrium a response continues.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"
#include "sailcone/periodic/perturbation_continuation.hpp"

namespace sailcone {

struct PeriodicAnalysisOptions {
  periodic::PeriodicOptions solver;  ///< the shooting and Floquet settings
  bool from_equilibria = true;       ///< continue each unperturbed equilibrium
  bool from_simulation = true;       ///< start from the config's simulated end state
  /// [-] threads the starts run on (0: every core); the result is the same for any count.
  unsigned threads = 0;
  /// Called with (starts done, starts) after each start; optional (the CLI's progress bar).
  std::function<void(std::size_t, std::size_t)> progress;
  void validate() const;  ///< throws std::invalid_argument naming the field
};

struct PeriodicResponse {
  periodic::PeriodicOrbit orbit;
  std::optional<std::string> continues;           ///< id of the unperturbed equilibrium, if any
  std::optional<Eigen::Vector3d> continues_n_L;   ///< [-] that equilibrium's normal
  std::vector<std::string> found_from;            ///< "equilibrium III.A.2", "simulation end state"
  Eigen::Vector3d reference_L;                    ///< [-] what the pointing error is measured from
  std::string reference_source;                   ///< "metrics.reference or control target", ...
  std::vector<periodic::ResponseSample> samples;  ///< one period, uniform
  double pointing_error_mean;                     ///< [rad]
  double pointing_error_max;                      ///< [rad]
  double pointing_error_peak_to_peak;             ///< [rad]
};

struct LostResponse {
  std::string continues;  ///< id of the unperturbed equilibrium
  Eigen::Vector3d n_L;    ///< [-] its normal
  double lost_at;         ///< [-] the last perturbation size lambda reached (0..1)
  std::string reason;
};

struct PeriodicAnalysis {
  std::vector<PeriodicResponse> responses;
  std::vector<LostResponse> lost;
  double period;    ///< [s] the orbit period T
  bool autonomous;  ///< the sun on the normal: responses are equilibria
};

/// Throws std::invalid_argument for a config the engine cannot take (a torque tilt, a
/// non-axisymmetric inertia), naming the key, and, before the work begins, when a pilot
/// (periodic_analysis_cost) estimates more right-hand sides than simulation.max_rhs_evaluations;
/// periodic::budget_exceeded (a std::runtime_error) when the work itself passes that limit.
[[nodiscard]] PeriodicAnalysis periodic_responses(const config::SimulationSpec& spec,
                                                  const PeriodicAnalysisOptions& options = {});

/// The estimated work of periodic_responses, from a pilot integration of 1/100 orbit at the first
/// start: the right-hand sides of one orbit there, times the orbits a start takes (calibrated on
/// Figs. 7-9: the continuation in lambda, Newton's iterations and the variational equations).
struct PeriodicCost {
  double rhs_per_orbit = 0.0;    ///< [-] of the plain integration at the pilot's state
  std::size_t starts = 0;        ///< [-] equilibria (and the simulation's end state)
  double rhs_evaluations = 0.0;  ///< [-] the estimate for the whole analysis
  double spin_ratio = 0.0;       ///< [-] omega_n / omega_o at the pilot's state
};
[[nodiscard]] PeriodicCost periodic_analysis_cost(const config::SimulationSpec& spec,
                                                  const PeriodicAnalysisOptions& options = {});

// One start continued in the perturbation size: periodic::continue_from_unperturbed
// (periodic/perturbation_continuation), which scaled_perturbation below forwards to.

/// The config's plant with every imperfection scaled by lambda in [0, 1].
[[nodiscard]] sim::Plant scaled_perturbation(const sim::Plant& plant, double lambda);

/// How settled_response chose.
enum class SettledBy { simulation, first_stable, first };
/// The response of period T a config "settles on", as continue and season start from it: the one
/// its simulation ends on, else the first stable one, else the first. Nothing when there is none.
/// A response of period k T (the simulation's end state past a period doubling) is never it.
[[nodiscard]] std::optional<std::pair<std::size_t, SettledBy>> settled_response(const PeriodicAnalysis& a);

}  // namespace sailcone
