// sailcone — where a periodic response touches a kink of the torques (docs/corrections.md §11):
// the aerodynamic torque's |n.v|, the solar torque's |n.s| (Eqs. 17-24) and the control
// potential's |n.n_o| (Eq. 70) are not smooth where their argument is zero. A response that
// crosses such a surface lives in a piecewise-smooth flow; where, as a parameter moves, the
// response first touches it (a grazing: the kink function's extreme over the period passes
// through zero), the shooting equations lose their smoothness, and a curve traced with smooth
// derivatives (a fold curve's minimally augmented system) meets a codimension-two point of the
// piecewise-smooth kind (di Bernardo, Budd, Champneys & Kowalczyk, Piecewise-smooth Dynamical
// Systems, Springer 2008, Ch. 7-8: grazing of a periodic orbit with a discontinuity surface).
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sailcone/periodic/forced_system.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"

namespace sailcone::periodic {

/// Each kink function's least and largest value over one period of a response: (n.v, n.s, n.n_o),
/// n.s over the sunlit samples only, n.n_o with the control potential only (NaN otherwise).
struct KinkExtremes {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< [-]
  Eigen::Vector3d max = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< [-]
};

/// From a response's samples (uniform over its period, as sample_response gives them): the
/// extremes, each refined by the parabola through the extreme sample and its two neighbours (the
/// samples are periodic), so that a grazing is located to the curvature's O(h^3) rather than the
/// sampling's O(h^2).
[[nodiscard]] KinkExtremes kink_extremes(const ForcedSystem& system, const std::vector<ResponseSample>& samples);

/// "aerodynamic" (n.v), "solar" (n.s) or "potential" (n.n_o), for k = 0, 1, 2.
[[nodiscard]] const char* kink_name(int k);
/// "n.v", "n.s" or "n.n_o", for k = 0, 1, 2.
[[nodiscard]] const char* kink_function_name(int k);

/// The kink the response comes nearest to touching: the extreme (over the period) nearest zero of
/// any kink function, when within `tolerance` [-] of it.
struct NearestKink {
  int kink = 0;         ///< 0, 1, 2: kink_name
  bool at_min = false;  ///< the least value (else the largest)
  double value = 0.0;   ///< [-] that extreme
};
[[nodiscard]] std::optional<NearestKink> nearest_kink(const KinkExtremes& e, double tolerance);

}  // namespace sailcone::periodic
