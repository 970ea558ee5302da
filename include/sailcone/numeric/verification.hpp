// sailcone — the numerical engine as a second, independent answer, and its comparison with
// the closed forms. For one spin: every root on the sphere (numeric/sphere_roots), each
// classified geometrically (no use of Eqs. 28-31) and given a Hessian and an eigenvalue
// verdict (numeric/stability); then matched one-to-one with the closed-form equilibria
// (equilibria/closed_form) where those apply.
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/sun.hpp"
#include "sailcone/numeric/sphere_roots.hpp"
#include "sailcone/numeric/stability.hpp"

namespace sailcone::numeric {

/// The damping gain used for eigenvalue verdicts unless one is given: Figs. 5-7.
inline constexpr double default_damping_gain = 3e-3;  ///< [N m s/rad]

/// Whether the closed forms of Secs. III-IV apply, and why not.
struct Applicability {
  bool applicable;
  std::string reason;  ///< empty when applicable
};
[[nodiscard]] Applicability closed_form_applicability(const model::Coefficients& k, model::SunDirection sun);

struct NumericalEquilibrium {
  Eigen::Vector3d n_L;                              ///< [-]
  double beta;                                      ///< [rad] cone angle (Eq. 14)
  double phi;                                       ///< [rad] clock angle
  std::optional<equilibria::EquilibriumType> type;  ///< by geometry; none for a non-paper shape
  int cos_beta_sign;                                ///< sign of n.o (0 when |n.o| ~ 0)
  double residual;                                  ///< [N m]
  HessianResult hessian;
  EigenResult eigen;
};

/// Every equilibrium at inertial spin omega_n [rad/s] by the numerical engine alone.
/// `control_terms` (e.g. the control potential of Eq. 68) act as torques on the body and
/// enter the potential; the damping (66) with gain k_d [N m s/rad] is always on.
[[nodiscard]] std::vector<NumericalEquilibrium> numerical_equilibria(
    const model::Coefficients& k, model::SunDirection sun, double omega_n, double damping_gain,
    const RootOptions& options = {}, const std::vector<model::PotentialTerm>& control_terms = {});

/// Geometric type of a unit normal, to within `tol` in its components.
[[nodiscard]] std::optional<equilibria::EquilibriumType> classify_normal(const Eigen::Vector3d& n_L, double tol = 1e-7);

struct MatchedEquilibrium {
  equilibria::Equilibrium closed;
  NumericalEquilibrium numeric;
  double location_error;  ///< [rad] angle between the two normals
  bool verdicts_agree;    ///< closed form, Hessian and eigenvalues give one verdict
  bool marginal;          ///< some method is within its tolerance of zero
};

struct SpinComparison {
  double omega_n;  ///< [rad/s]
  std::vector<MatchedEquilibrium> matched;
  std::vector<equilibria::Equilibrium> closed_only;  ///< no numerical root near it
  std::vector<NumericalEquilibrium> numeric_only;    ///< no closed-form equilibrium near it
  /// Closed-form equilibria closer to another one than the root finder resolves (e.g. a
  /// branch a hair from type II at a spin of 1e-12, or a type III branch a hair from its
  /// end on type I, see near_branch_end_unresolved): marginal, not missing.
  std::vector<equilibria::Equilibrium> unresolved;
  /// Numerical roots on a degenerate branch (K of Eqs. 28-30 zero to rounding, at zero spin:
  /// a continuum the paper excludes as non-generic), or roots only to the acceptance
  /// tolerance (at the resolution limit): marginal, not extra.
  std::vector<NumericalEquilibrium> degenerate;
  [[nodiscard]] bool agrees() const;  ///< all matched and agreeing (or marginal)
};

/// [rad] The angle below which the root search cannot tell a type III equilibrium from the
/// type I pole its branch ends on (Eqs. 31a-f): the spacing of the samples along the
/// symmetry and kink circles, 2 pi / kink_samples. Near the end the branch leaves the pole
/// as a pitchfork, so its basin shrinks with the distance to the end and is below one
/// sample spacing there.
[[nodiscard]] double branch_end_resolution(const RootOptions& options);

/// Whether a closed-form type III equilibrium that the numerical engine did not find is
/// within branch_end_resolution of its branch's end (the angle from n to the type I pole,
/// min(beta, pi - beta)): then it counts as marginal (below resolution), not as missing.
[[nodiscard]] bool near_branch_end_unresolved(const equilibria::Equilibrium& e, const RootOptions& options);

/// Compare the closed forms and the numerical engine at one spin; requires applicability.
[[nodiscard]] SpinComparison compare_at_spin(const model::Coefficients& k, double omega_n, double damping_gain,
                                             const RootOptions& options = {});

struct VerificationTotals {
  std::size_t spins = 0;
  std::size_t closed_equilibria = 0;
  std::size_t numeric_equilibria = 0;
  std::size_t matched = 0;
  std::size_t closed_only = 0;
  std::size_t numeric_only = 0;
  double max_location_error = 0.0;  ///< [rad]
  std::size_t verdicts_compared = 0;
  std::size_t verdicts_agree = 0;  ///< all three agree
  std::size_t marginal = 0;        ///< excluded from agreement
  std::size_t disagreements = 0;
  void add(const SpinComparison& c);
  [[nodiscard]] bool all_agree() const { return closed_only == 0 && numeric_only == 0 && disagreements == 0; }
};

/// A random parameter set for the verification sweep: weak and strong aero, strong solar
/// (10 equilibria), high orbits (tau_am = 0), I_T from I_n/2 to near I_n.
[[nodiscard]] model::Coefficients random_coefficients(std::mt19937_64& rng);

}  // namespace sailcone::numeric
