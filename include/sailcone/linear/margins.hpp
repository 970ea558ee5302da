// sailcone — stability margins of the attitude loops of a linear model (linear/state_space),
// with the loop broken at the control-torque input (the plant A_open, B; the control law K:
// commanded torque = -K x, negative feedback):
//  * per axis (SISO, every other loop closed): L_i(s) = K_i (s I - A_i)^-1 B_i with
//    A_i = A_open - sum_{j != i} B_j K_j; gain and phase margins as Octave's control package
//    `margin` defines them: the gain margin 1/|L_i| at the phase crossovers (Im L_i = 0) with
//    Re L_i in [-1, 0), the smallest; if none, those with Re L_i < -1, the largest (a margin
//    below 1: the loop tolerates that much gain reduction); if none, infinite. The phase
//    margin 180 + arg L_i [deg] at the gain crossovers (|L_i| = 1), the smallest; 180 with no
//    frequency when |L_i| never crosses 1 (as Octave reports it);
//  * disk margins (balanced, skew 0; Seiler, Packard & Gahinet, "An Introduction to Disk
//    Margins", IEEE Control Systems 2020): per loop alpha_i = 1 / max_w |S_i - 1/2| with
//    S_i = 1 / (1 + L_i), and for the MIMO loop alpha = 1 / max_w sigma_max(S - I/2),
//    S = (I + L)^-1, L = K (s I - A_open)^-1 B: the unstructured bound, a lower bound on the
//    multiloop margin (every loop perturbed at once, independently). A disk margin alpha < 2
//    guarantees every gain in [(1 - alpha/2)/(1 + alpha/2), (1 + alpha/2)/(1 - alpha/2)] and
//    every phase within +-2 atan(alpha/2).
// Crossovers are bracketed on a logarithmic grid (200 points a decade over four decades either
// side of the model's eigenvalues) and refined by bisection to rounding.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/linear/state_space.hpp"

namespace sailcone::linear {

struct DiskMargin {
  double alpha = 0.0;               ///< [-] disk size; >= 2: no finite bound
  double gain_low = 0.0;            ///< [-] guaranteed gain reduction factor
  std::optional<double> gain_high;  ///< [-] guaranteed gain increase factor (none: unbounded)
  double phase_deg = 0.0;           ///< [deg] guaranteed phase variation, +-
  double frequency = 0.0;           ///< [rad/s] where the disk is smallest
};

struct LoopMargin {
  std::string input;                             ///< the broken loop's input ("tau_1", ...)
  bool loop = false;                             ///< the control law feeds this input (K_i != 0)
  std::optional<double> gain_margin;             ///< [-] ratio; none: infinite
  std::optional<double> gain_margin_frequency;   ///< [rad/s]
  double phase_margin_deg = 180.0;               ///< [deg] 180 with no crossover (Octave's convention)
  std::optional<double> phase_margin_frequency;  ///< [rad/s]
  DiskMargin disk;                               ///< this loop alone
  /// [-] L_i(0), the loop's static gain (none when A_i is singular).
  std::optional<double> dc_gain;
  /// [-] -1 / L_i(0) when L_i(0) < 0: the loop gain at which a real eigenvalue crosses 0.
  /// Octave's `margin` looks only at w > 0 and misses it; below 1 it is a lower gain margin
  /// (for the potential loop of a target that needs the control: k_min / k_n of Sec. V.C).
  std::optional<double> dc_gain_margin;
};

struct Margins {
  bool closed_loop_stable = false;  ///< every eigenvalue of A has Re < 0 (margins mean something)
  std::vector<LoopMargin> loops;    ///< one per input
  DiskMargin mimo;                  ///< every loop at once (unstructured bound)
};

/// The margins of s's loops.
[[nodiscard]] Margins loop_margins(const StateSpace& s);

/// L_i(j omega) for input i [-] at omega [rad/s] (every other loop closed).
[[nodiscard]] std::complex<double> loop_response(const StateSpace& s, int input, double omega);

/// [rad/s] the frequency range the margins search: four decades either side of the model's
/// nonzero eigenvalue moduli (open and closed loop).
[[nodiscard]] std::pair<double, double> frequency_range(const StateSpace& s);

/// The loops' responses on `points` log-spaced frequencies of frequency_range (for a Bode plot).
struct FrequencyResponse {
  std::vector<double> omega;                             ///< [rad/s]
  std::vector<std::vector<std::complex<double>>> loops;  ///< [input][frequency] L_i(j omega)
};
[[nodiscard]] FrequencyResponse loop_frequency_response(const StateSpace& s, std::size_t points = 400);

}  // namespace sailcone::linear
