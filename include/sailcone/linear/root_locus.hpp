// sailcone — the root locus of an equilibrium's linear model (linear/state_space) in one
// control gain: the spin gain k_s (Eq. 65), the damping gain k_d (66) or the potential gain
// k_n (70). The gain runs over a logarithmic grid; at each gain the equilibrium is found
// again by Newton from its neighbour's (the control potential moves an equilibrium that is
// not its target; the target itself stays) and the model's eigenvalues are taken. Every
// crossing of the imaginary axis (a change in the number of eigenvalues with Re > 0) is
// located by bisection in log gain to 1e-10 relative: through 0 (a real eigenvalue: the
// Hessian's sign change, k_min of Sec. V.C) or as a complex pair (a Hopf point, with its
// frequency). An equilibrium that Newton loses (a fold) ends the locus there, said in
// `end_reason`.
#pragma once

#include <complex>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "sailcone/linear/state_space.hpp"

namespace sailcone::linear {

enum class Gain { spin_gain, damping_gain, potential_gain };

/// The config key of a gain ("damping_gain", ...), under simulation.controls.
[[nodiscard]] std::string_view gain_key(Gain g);
/// Its unit ("N m s/rad", ...).
[[nodiscard]] std::string_view gain_unit(Gain g);
/// Throws std::invalid_argument naming `field` for an unknown key, with the three keys.
[[nodiscard]] Gain parse_gain(std::string_view key, std::string_view field);

struct RootLocusOptions {
  Gain gain = Gain::damping_gain;
  double from = 0.0;         ///< [gain unit] lowest gain, > 0
  double to = 0.0;           ///< [gain unit] highest gain, > from
  std::size_t points = 200;  ///< [-] log-spaced gains, 3 to 100000
  void validate() const;     ///< throws std::invalid_argument naming the field
};

struct LocusPoint {
  double gain = 0.0;                              ///< [gain unit]
  Eigen::Vector3d n_L = Eigen::Vector3d::Zero();  ///< [-] the equilibrium at this gain
  std::vector<std::complex<double>> eigenvalues;  ///< [1/s] of A, in `damp` order
  double least_damping_ratio = 0.0;               ///< [-] min over the modes of -cos(arg lambda)
  double spectral_abscissa = 0.0;                 ///< [1/s] largest Re(lambda)
};

struct Crossing {
  double gain = 0.0;       ///< [gain unit] located to 1e-10 relative
  double frequency = 0.0;  ///< [rad/s] |Im lambda| of the eigenvalue on the axis
  std::string kind;        ///< "hopf" (a complex pair) or "real" (through 0)
  int unstable_below = 0;  ///< [-] eigenvalues with Re > 0 just below the gain
  int unstable_above = 0;  ///< [-] just above
  [[nodiscard]] bool stabilizing() const { return unstable_above < unstable_below; }
};

struct RootLocus {
  Gain gain = Gain::damping_gain;
  double config_gain = 0.0;         ///< [gain unit] the config's value
  std::vector<LocusPoint> points;   ///< ascending gain
  std::vector<Crossing> crossings;  ///< ascending gain
  std::string end_reason;           ///< empty when the whole range was covered
};

/// The locus of the equilibrium at `start` (an equilibrium of `plant` at the config's gain).
[[nodiscard]] RootLocus root_locus(const sim::Plant& plant, const OperatingPoint& start,
                                   const RootLocusOptions& options);

/// The plant with one gain set to `value` (for the spin gain switched on from 0, the set point
/// is the operating point's spin).
[[nodiscard]] sim::Plant with_gain(const sim::Plant& plant, Gain g, double value, double omega_n);

}  // namespace sailcone::linear
