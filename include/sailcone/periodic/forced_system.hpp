// sailcone — the reduced attitude dynamics as a T-periodic system, for the periodic-response
// engine (periodic/periodic_orbit). State: the sail normal n_L on S^2, the tip/tilt rate
// omega_BL_L transverse to n, and the inertial spin omega_n. Equations (1)-(10) reduced as in
// model/reduced_dynamics, plus I_n d(omega_n)/dt = tau.n (exact for an axisymmetric body).
// Torques: aerodynamic (17), solar (19) with the sun fixed in inertial space at
// `sun_offset` from the orbit normal (so that in L it turns once per orbit: the system is
// T-periodic, T = 2 pi / omega_o), gravity gradient (23), spin control (65), damping (66)
// and the control potential (70), all from model/ and control/.
//
// Control-torque misalignment: the paper states it in the spinning body frame C. A rotation
// of the control torque by `misalign_rotation` about n commutes with the spin about n, so the
// spin angle stays cyclic and this state suffices. Sign: the right-hand rule about n (a
// positive angle turns each control torque counter-clockwise seen from the tip of n), the
// rotation R_z(rho) in C that sim::AttitudeDynamics applies. Any rho != 0 gives the restoring
// torque of Eq. (70) a component along the precession direction, so the controlled system is
// no longer conservative and +rho and -rho are not mirror images (the spin picks a sense).
// A tilt of the torque away from n (`misalign_tilt`) makes the torque depend on the spin
// angle, which then turns at the spin rate: the response is quasi-periodic (two
// frequencies), not T-periodic, and this system refuses it (use `simulate`).
// The Earth's shadow switches the solar torque off and on: a jump of the right-hand side at
// orbit angles known in advance (`light_switches`). An integrator that steps across a jump
// loses its order there (and an embedded error estimate that reads few stages may not see
// it), so the shooting integrates up to each switch and on from it, with the side of the
// shadow held for each piece (`Light`).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/time_breaks.hpp"
#include "sailcone/sim/attitude_dynamics.hpp"

namespace sailcone::periodic {

/// One point of the reduced state space.
struct ReducedState {
  Eigen::Vector3d n_L;         ///< [-] unit sail normal in L
  Eigen::Vector3d omega_BL_L;  ///< [rad/s] ^L omega_B, transverse to n
  double omega_n;              ///< [rad/s] inertial spin about n
};

/// The integrator's state: (n_L, omega_BL_L / omega_o, omega_n / omega_o), in orbit angle
/// u = omega_o t [rad] as the independent variable, so every component is O(1).
using Vector7 = Eigen::Matrix<double, 7, 1>;
using Matrix7 = Eigen::Matrix<double, 7, 7>;
/// Directions in the state space: the variational equations' columns (at most 5: the chart's
/// dimension with spin control).
inline constexpr int max_tangents = 5;
using Tangents = Eigen::Matrix<double, 7, max_tangents>;

class ForcedSystem {
 public:
  /// Throws std::invalid_argument for a torque tilt (quasi-periodic, see above) or an
  /// inertia tensor that is not axisymmetric about n (the spin angle would matter).
  explicit ForcedSystem(const sim::Plant& plant);

  /// Where the solar torque is taken from: the shadow geometry at u (the default), or held on
  /// one side of a light switch for a piece of an integration that ends on it (the stepper's
  /// last stages at the switch itself then stay on the piece's side of the jump).
  using Light = model::Light;

  /// d x / du at orbit angle u [rad].
  [[nodiscard]] Vector7 rate(double u, const Vector7& x, Light light = Light::geometry) const;
  /// d x / du and, in `jacobian`, its exact derivative d(rate)/dx [-]: the matrix of the
  /// variational equations (one evaluation instead of a difference quotient per direction).
  /// On a kink of |n.v|, |n.s| or |n.n_o| it is the one-sided derivative of the sign rate uses.
  [[nodiscard]] Vector7 rate(double u, const Vector7& x, Matrix7& jacobian, Light light = Light::geometry) const;
  /// d x / du and, in `jv`, J v for the columns of v: the variational equations' rates
  /// without forming J (the directional derivatives, exactly).
  [[nodiscard]] Vector7 rate(double u, const Vector7& x, const Tangents& v, Tangents& jv,
                             Light light = Light::geometry) const;
  /// [rad] the orbit angles in [0, 2 pi) where the shadow begins or ends (model::TimeBreaks).
  [[nodiscard]] const std::vector<double>& light_switches() const { return breaks_.light_switches(); }
  /// In the Earth's shadow at orbit angle u [rad] (the solar torque off).
  [[nodiscard]] bool shadowed(double u) const;
  /// The sides of the torques' kinks at (u, x) (docs/corrections.md §11), one bit each: n.v > 0,
  /// n.s > 0, and, with the control potential on, n.n_o > 0. Where these bits stay the same
  /// the right-hand side is smooth in x.
  [[nodiscard]] unsigned kink_sides(double u, const Vector7& x) const;
  /// [-] The kink functions whose signs are kink_sides' bits, at orbit angle u [rad] and normal
  /// n_L: (n.v, n.s, n.n_o); n.s is NaN in the shadow (the solar torque is off there) and n.n_o
  /// NaN without the control potential.
  [[nodiscard]] Eigen::Vector3d kink_functions(double u, const Eigen::Vector3d& n_L) const;
  /// [rad] the orbit angles in [0, 2 pi), ascending, where the right-hand side is not smooth
  /// in u: the light switches and a density profile's samples (model::TimeBreaks::breaks).
  [[nodiscard]] const std::vector<double>& time_breaks() const { return breaks_.breaks(); }
  /// Between its time_breaks the right-hand side is smooth in u (model::TimeBreaks::smooth_between).
  [[nodiscard]] bool smooth_in_time() const { return breaks_.smooth_between(); }
  /// [u0, u1] [rad] cut at the time breaks, each piece with its side of the shadow held.
  [[nodiscard]] std::vector<model::TimePiece> smooth_pieces(double u0, double u1) const {
    return breaks_.pieces(u0, u1);
  }
  /// [-] the sun direction in L at orbit angle u [rad].
  [[nodiscard]] Eigen::Vector3d sun_L(double u) const;

  [[nodiscard]] Vector7 to_vector(const ReducedState& z) const;
  [[nodiscard]] ReducedState from_vector(const Vector7& x) const;  ///< normalized, projected

  /// [s] the orbit period T.
  [[nodiscard]] double period() const;
  /// Spin control (65) on: omega_n relaxes to the set point and is part of the state.
  /// Off: omega_n is conserved (no torque along n) and is a parameter.
  [[nodiscard]] bool spin_controlled() const { return plant_.controls.spin_gain > 0.0; }
  /// The sun on (or against) the orbit normal: nothing depends on time.
  [[nodiscard]] bool autonomous() const;
  [[nodiscard]] const model::Coefficients& coefficients() const { return k_; }
  [[nodiscard]] const sim::Plant& plant() const { return plant_; }

 private:
  template <int N>
  [[nodiscard]] Vector7 evaluate(double u, const Vector7& x, const Eigen::Matrix<double, 7, N>* v,
                                 Eigen::Matrix<double, 7, N>* jv, Light light) const;

  sim::Plant plant_;
  model::Coefficients k_;     ///< with I_n, I_T from the plant's tensor
  Eigen::Vector3d sun_A_;     ///< [-] the sun in the inertial frame A
  double cos_rho_ = 1.0;      ///< [-] cos of the misalignment rotation (evaluated once: it is per call otherwise)
  double sin_rho_ = 0.0;      ///< [-] its sine
  model::TimeBreaks breaks_;  ///< the shadow's ends and a density profile's samples
};

}  // namespace sailcone::periodic
