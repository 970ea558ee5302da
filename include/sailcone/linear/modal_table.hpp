// sailcone — the modal table of a linear model (linear/state_space) and of a periodic
// response's monodromy matrix (periodic/periodic_orbit), in one form, so that the forced case
// reads like the autonomous one:
//   eigenvalue lambda [1/s]; natural frequency |lambda| [rad/s] and |lambda| / omega_o [-]
//   (radians of the mode per radian of orbit angle: cycles per orbit for an oscillation);
//   damping ratio zeta = -cos(arg lambda) (Octave's `damp`: -Re/|lambda|, and -1 at 0); time to half
//   amplitude ln 2 / -Re(lambda) [orbits] (or to double, when Re(lambda) > 0).
// Floquet: a multiplier mu of a response of period T has the exponent lambda = log(mu) / T
// (principal logarithm: Im(lambda) is defined modulo 2 pi / T, stated in the table), whose
// "equivalent" frequency and damping ratio follow as above.
// Names where they are clear, from the eigenvector (angles in rad, rates in omega_o): "spin"
// for the mode that lives in dw_n; of two oscillatory transverse pairs whose frequencies
// differ by more than a factor 2, the faster "nutation" and the slower "coning (precession)";
// otherwise "transverse".
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/linear/state_space.hpp"

namespace sailcone::linear {

struct Mode {
  std::complex<double> eigenvalue;                 ///< [1/s] (a Floquet exponent for a response)
  double natural_frequency = 0.0;                  ///< [rad/s] |lambda|
  double natural_frequency_per_orbit = 0.0;        ///< [-] |lambda| / omega_o (rad per rad of orbit angle)
  double damping_ratio = 0.0;                      ///< [-] -cos(arg lambda)
  std::optional<double> time_to_half_orbits;       ///< [orbits] ln 2 / -Re(lambda), when Re < 0
  std::optional<double> time_to_double_orbits;     ///< [orbits] ln 2 / Re(lambda), when Re > 0
  std::string name;                                ///< "nutation", "coning (precession)", "spin", "transverse"
  std::optional<std::complex<double>> multiplier;  ///< [-] mu, for a periodic response
};

/// Every eigenvalue of s.A, sorted as `damp` sorts (by natural frequency; a conjugate pair
/// with the negative imaginary part first), each with its row of the table.
[[nodiscard]] std::vector<Mode> modal_table(const StateSpace& s);

/// The Floquet table of a monodromy matrix's multipliers for period [s] and omega_o [rad/s].
[[nodiscard]] std::vector<Mode> floquet_table(const std::vector<std::complex<double>>& multipliers, double period,
                                              double orbit_rate);

/// The row of one eigenvalue (no name).
[[nodiscard]] Mode mode_of(std::complex<double> lambda, double orbit_rate);

/// Largest real part [1/s] of s.A's eigenvalues.
[[nodiscard]] double spectral_abscissa(const Eigen::MatrixXd& a);

}  // namespace sailcone::linear
