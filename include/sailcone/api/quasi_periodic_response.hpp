// sailcone façade — the steady attitude response of a config whose response is not
// orbit-periodic: a control torque tilted away from n (misalign_tilt: the torque turns with the
// spin angle, a second frequency) or a body that is not axisymmetric. The periodic engine
// (periodic/periodic_orbit) cannot take these. Two answers, each saying what it is:
//  * the invariant torus (periodic/invariant_torus): the invariant circle of the once-per-orbit
//    map as a graph over the spin angle, by collocation, with its rotation number, its normal
//    Lyapunov exponents (stability) and the pointing error's mean, maximum and peak-to-peak over
//    it; started from the long simulation's last state;
//  * a long simulation of the full rigid body (sim/simulator, the equations behind Figs. 5-11),
//    the cross-check and the fallback where the torus does not converge, with
//    - statistics of the pointing error in successive windows after a transient, converged when
//      two successive windows' mean, maximum and peak-to-peak agree to a tolerance;
//    - the largest Lyapunov exponent of the full state by Benettin's method
//      (numeric/lyapunov_exponent), one orbit per interval, the companion's quaternion kept unit:
//      stable when perturbations do not grow exponentially (the exponent within its resolution
//      of zero or below), chaotic when they do.
// Paper: Fig. 10 (rotation and tilt together) is the case.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/numeric/lyapunov_exponent.hpp"
#include "sailcone/periodic/invariant_torus.hpp"

namespace sailcone {

struct QuasiPeriodicOptions {
  double transient_orbits = 40.0;       ///< [orbits] simulated and discarded first
  double window_orbits = 20.0;          ///< [orbits] one window of statistics
  int max_windows = 10;                 ///< [-] windows at most (at least 2 are always run)
  double tolerance = 1e-3;              ///< [rad] successive windows' mean, max and peak-to-peak agree to this
  int lyapunov_orbits = 60;             ///< [-] Benettin intervals of one orbit each
  double lyapunov_separation = 1e-7;    ///< [-] the companion's distance in (q, omega / omega_o)
  double lyapunov_stable_limit = 0.02;  ///< [1/orbit] exponents up to this are "no exponential growth"
  bool torus = true;                    ///< also compute the invariant torus from the long simulation's last state
  periodic::InvariantTorusOptions torus_options;  ///< its collocation, Newton and statistics
  void validate() const;  ///< throws std::invalid_argument naming the field, its range and the value
};

/// One window's pointing-error statistics.
struct PointingWindow {
  double from_orbit;    ///< [orbits] the window's start
  double to_orbit;      ///< [orbits] its end
  double mean;          ///< [rad]
  double max;           ///< [rad]
  double peak_to_peak;  ///< [rad] max - min
};

enum class QuasiPeriodicVerdict { stable, chaotic, not_converged };
[[nodiscard]] const char* to_string(QuasiPeriodicVerdict v);

struct QuasiPeriodicResponse {
  std::string method;                                     ///< says what it is: the torus and the long simulation
  std::string why;                                        ///< why the periodic engine does not apply (the key)
  Eigen::Vector3d reference_L = Eigen::Vector3d::Zero();  ///< [-] what the pointing error is measured from
  std::string reference_source;   ///< "simulation.metrics.reference (or the control target)", ...
  double transient_orbits = 0.0;  ///< [orbits] discarded
  std::vector<PointingWindow> windows;
  bool converged = false;                     ///< the last two windows agree to the tolerance
  double tolerance = 0.0;                     ///< [rad] that tolerance
  double pointing_error_mean = 0.0;           ///< [rad] over the last two windows
  double pointing_error_max = 0.0;            ///< [rad] over the last two windows
  double pointing_error_peak_to_peak = 0.0;   ///< [rad] over the last two windows
  double lyapunov_exponent = 0.0;             ///< [1/orbit] the largest, over all intervals
  double lyapunov_exponent_first_half = 0.0;  ///< [1/orbit] over the first half of them (its convergence)
  double lyapunov_exponent_per_second = 0.0;  ///< [1/s]
  int lyapunov_orbits = 0;                    ///< [-]
  QuasiPeriodicVerdict verdict = QuasiPeriodicVerdict::not_converged;
  std::vector<sim::Sample> last_window;           ///< the samples of the last window (for the table and the plots)
  std::vector<double> last_window_error;          ///< [rad] their pointing errors
  long rhs_evaluations = 0;                       ///< right-hand sides of every run together (the torus's included)
  std::optional<periodic::InvariantTorus> torus;  ///< when options.torus: its own termination says whether it converged
};

/// Why the periodic engine refuses a plant (the key and the reason), or empty when it takes it.
[[nodiscard]] std::string quasi_periodic_reason(const sim::Plant& plant);

/// Throws std::invalid_argument for bad options, or, before any work, when the runs together
/// would pass simulation.max_rhs_evaluations (estimated from a pilot).
[[nodiscard]] QuasiPeriodicResponse quasi_periodic_response(const config::SimulationSpec& spec,
                                                            const QuasiPeriodicOptions& options = {});

}  // namespace sailcone
