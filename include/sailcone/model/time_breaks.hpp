// sailcone — the orbit angles at which the attitude equations stop being smooth in time, so
// that an integrator can end its steps on them instead of stepping across (model/orbit_motion).
// Two kinds, both known before the motion is: the Earth's cylinder shadow switches the solar
// torque (19) off and on, a jump; an NRLMSISE-00 density profile is linear in ln rho between
// its samples, a kink of the drag torque (17) at each sample angle. Between these angles a
// piece can hold the side of the shadow it lies on (`Light`), so that no stage of a step that
// ends on a switch evaluates the other side of the jump. The kinks that depend on the state
// (|n.v|, |n.s|, |n.n_o|: docs/corrections.md §11) are not here: they are seen by the
// integrator (internal/hybrid_integration).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sailcone/model/orbit_motion.hpp"

namespace sailcone::model {

/// Where the solar torque is taken from: the shadow geometry at the instant (the default), or
/// held on one side of a light switch for a piece of an integration that ends on it.
enum class Light { geometry, lit, shadowed };

/// A stretch of orbit angle with nothing inside it that is not smooth in time.
struct TimePiece {
  double u0;    ///< [rad] start
  double u1;    ///< [rad] end
  Light light;  ///< the side of the shadow the piece lies on (geometry when there is no shadow)
};

class TimeBreaks {
 public:
  /// For the orbit `o`, the sun at `sun_A` [-] in the inertial frame, and mean motion
  /// `mean_motion` [rad/s]; the angles are mean anomalies (u = n t).
  TimeBreaks(const OrbitMotion& o, const Eigen::Vector3d& sun_A, double mean_motion);

  /// [rad] the orbit angles in [0, 2 pi) where the shadow begins or ends, ascending (empty
  /// without a shadow): the first angle past the switch (to adjacent doubles, by bisection).
  /// On the circle the arc is bracketed from the anti-sun point, so any shadow is found; on an
  /// ellipse by 720 samples and that point (a shadow shorter than 0.5 deg of orbit that misses
  /// it could be missed: its jump is then stepped across).
  [[nodiscard]] const std::vector<double>& light_switches() const { return light_switches_; }
  /// [rad] the orbit angles in [0, 2 pi), ascending, where the right-hand side is not smooth in
  /// time: the light switches, and the samples of an NRLMSISE-00 density profile.
  [[nodiscard]] const std::vector<double>& breaks() const { return breaks_; }
  /// Between its breaks the right-hand side is smooth in time. False only for an eccentric
  /// orbit through an altitude-tabulated atmosphere (Vallado's, Harris-Priester's), whose kinks
  /// fall at angles that are not worked out here.
  [[nodiscard]] bool smooth_between() const;
  /// In the Earth's shadow at orbit angle u [rad] (the solar torque off).
  [[nodiscard]] bool shadowed(double u) const;
  /// [u0, u1] [rad] cut at the breaks (repeated every 2 pi), each piece with the side of the
  /// shadow it lies on held when there is a shadow; one piece, with the light from the
  /// geometry, when no break falls inside.
  [[nodiscard]] std::vector<TimePiece> pieces(double u0, double u1) const;

 private:
  void find_light_switches();
  /// An NRLMSISE-00 profile sets the density along the orbit (its samples are breaks).
  [[nodiscard]] bool profile_varies() const;
  OrbitMotion orbit_;
  Eigen::Vector3d sun_A_;               ///< [-]
  double mean_motion_;                  ///< [rad/s]
  std::vector<double> light_switches_;  ///< [rad] see light_switches()
  std::vector<double> breaks_;          ///< [rad] see breaks()
};

}  // namespace sailcone::model
