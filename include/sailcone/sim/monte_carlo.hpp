// sailcone — Monte Carlo of the attitude simulation (Sec. V.D robustness): N runs with the
// initial attitude and the imperfections drawn from given distributions. All draws are made
// up front from one seeded generator, so the results do not depend on the thread count; the
// runs go to a pool of std::threads (all cores by default) that pull run indices from an
// atomic counter. A progress callback reports completed runs.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sailcone/sim/metrics.hpp"
#include "sailcone/sim/sample_statistics.hpp"
#include "sailcone/sim/simulator.hpp"

namespace sailcone::sim {

enum class DistributionKind { fixed, uniform, normal };

struct Distribution {
  DistributionKind kind = DistributionKind::fixed;
  double a = 0.0;  ///< fixed value, uniform lower bound, or normal mean
  double b = 0.0;  ///< uniform upper bound, or normal standard deviation
  /// Normal only: draws outside [lower, upper] are redrawn (a truncated normal); infinite
  /// bounds leave it untruncated.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

/// Quantities that may vary from run to run (angles in rad).
struct MonteCarloSpec {
  std::size_t runs = 100;
  std::uint64_t seed = 1;
  std::optional<Distribution> initial_beta;
  std::optional<Distribution> initial_phi;
  std::optional<Distribution> spin_setpoint_error;
  std::optional<Distribution> misalign_rotation;
  std::optional<Distribution> misalign_tilt;
  std::optional<Distribution> sun_offset;
  double target_tolerance = 0.0873;  ///< [rad] a run "reached the target" when its final error is below
};

struct MonteCarloRun {
  double initial_beta, initial_phi;  ///< [rad]
  Imperfections imperfections;
  RunMetrics metrics;
  double final_error;  ///< [rad] from the metrics' reference
  bool reached_target;
};

struct MonteCarloResult {
  std::vector<MonteCarloRun> runs;
  double share_reached;  ///< [-]
  long rhs_calls;
  unsigned threads;
};

/// The distribution of every metric over the runs.
struct MonteCarloStatistics {
  std::optional<SampleStatistics> final_error;          ///< [rad] from the reference
  std::optional<SampleStatistics> final_beta;           ///< [rad]
  std::optional<SampleStatistics> steady_mean_error;    ///< [rad]
  std::optional<SampleStatistics> steady_ripple;        ///< [rad] peak-to-peak
  std::optional<SampleStatistics> peak_control_torque;  ///< [N m]
  std::optional<SampleStatistics> mean_control_torque;  ///< [N m]
  struct Settle {
    double tolerance;                       ///< [rad]
    std::optional<SampleStatistics> orbit;  ///< [orbits] over the runs that settle
    std::size_t never;                      ///< runs that never stay within it
  };
  std::vector<Settle> settle;  ///< one per metrics tolerance
};

/// `tolerances` [rad]: the metrics' settle tolerances, in the order of RunMetrics::settle.
[[nodiscard]] MonteCarloStatistics monte_carlo_statistics(const MonteCarloResult& r,
                                                          const std::vector<double>& tolerances);

/// A Monte Carlo run stopped on request (the `cancel` hook) before every run was made.
class monte_carlo_cancelled : public std::runtime_error {
 public:
  monte_carlo_cancelled() : std::runtime_error("monte carlo: cancelled") {}
};

/// `base_*`: the nominal plant and start. threads = 0 means all cores. `cancel`, when given,
/// is asked on the calling thread after each of its runs; when it answers true no new run is
/// started anywhere, the runs under way finish, and monte_carlo_cancelled is thrown.
[[nodiscard]] MonteCarloResult run_monte_carlo(
    const Plant& base_plant, double base_beta, double base_phi, const Eigen::Vector3d& omega_BL_L, double omega_n,
    const IntegrationOptions& integration, const MetricsOptions& metrics, const MonteCarloSpec& spec, unsigned threads,
    const std::function<void(std::size_t done, std::size_t total)>& progress = {},
    const std::function<bool()>& cancel = {});

}  // namespace sailcone::sim
