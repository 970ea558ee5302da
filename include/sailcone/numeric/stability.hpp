// sailcone — numerical stability of an equilibrium, by two methods that share nothing with
// the closed forms (57)-(64):
//  * Hessian: the Riemannian Hessian of the effective potential U (V_2 of Eq. 34 with
//    docs/corrections.md §7-8) in the tangent plane; stable iff positive definite.
//  * Eigenvalues: the linearization of the reduced rigid-body dynamics (model/
//    reduced_dynamics) with the damping control tau_c1 = -k_d omega_BL (Eq. 66), state
//    (n, omega_BL) on the 4-dimensional tangent space, omega_n conserved; stable iff every
//    eigenvalue has a negative real part. Reported normalized by omega_o.
// On a kink (n.a = 0 for a signed-quadratic term, docs/corrections.md §11) every one-sided branch is
// evaluated with that term's sign fixed to +1 and to -1; stable only if every branch is.
#pragma once

#include <array>
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/potential.hpp"

namespace sailcone::numeric {

/// Relative thresholds below which a numerical verdict is marginal.
inline constexpr double hessian_marginal_tolerance = 1e-9;  ///< of omega_o^2 I_n
inline constexpr double eigen_marginal_tolerance = 1e-9;    ///< of omega_o

struct HessianResult {
  equilibria::Verdict verdict;
  double min_eigenvalue;  ///< [N m] smallest tangent-Hessian eigenvalue over all branches
  std::size_t branches;   ///< one-sided branches examined
};

struct EigenResult {
  equilibria::Verdict verdict;
  double max_real_part;  ///< [-] largest Re(lambda)/omega_o over all branches
  std::size_t branches;
  std::array<std::complex<double>, 4> eigenvalues;  ///< [-] of the worst branch, / omega_o
};

/// Every one-sided branch at n: signed terms with |n.a| <= kink_tolerance take +-1.
[[nodiscard]] std::vector<model::Branch> kink_branches(const model::Potential& u, const Eigen::Vector3d& n_L,
                                                       double kink_tolerance = 1e-9);

/// Hessian verdict of the potential u (the effective potential, possibly plus control).
[[nodiscard]] HessianResult hessian_stability(const model::Potential& u, const Eigen::Vector3d& n_L,
                                              double torque_scale);

/// The 4x4 damped linearization for one branch. `torque_source` is the potential whose
/// torque acts on the body (environment, possibly plus control); the spin terms of U come
/// from the dynamics. State order: (tangent n in e1, e2; omega_BL in e1, e2).
[[nodiscard]] Eigen::Matrix4d damped_linearization(const model::Coefficients& k, double omega_n,
                                                   const model::Potential& torque_source, const model::Branch& branch,
                                                   const Eigen::Vector3d& n_L, double damping_gain);

/// Eigenvalue verdict over every branch; damping_gain k_d [N m s/rad] > 0.
[[nodiscard]] EigenResult eigen_stability(const model::Coefficients& k, double omega_n,
                                          const model::Potential& torque_source, const Eigen::Vector3d& n_L,
                                          double damping_gain);

}  // namespace sailcone::numeric
