// sailcone — potentials on the unit sphere and the torques they produce, tau = dPsi/dn x n
// (Eqs. 41-43). The environment and the effective potential of the equilibrium problem are
// sums of three kinds of term about a fixed axis a (L components):
//   signed quadratic  Psi = 1/2 k (1 - sgn(n.a) (n.a)^2)  -> tau = -k |n.a| a x n
//                     (aerodynamic Eq. 35 with a = v, k = tau_am; solar Eq. 36 with a = s,
//                      k = tau_sm; the control potential Eq. 68 with a = n_o, k = k_n)
//   quadratic         Psi = 1/2 k (n.a)^2                 -> tau = k (n.a) a x n
//                     (gravity gradient Eq. 37 with docs/corrections.md §7: a = r, k = 3 tau_gm; the
//                      inertia term 1/2 omega_o^2 I_T (o.n)^2 of V_2)
//   linear            Psi = k (n.a)                       -> tau = k a x n
//                     (the spin term -omega_o omega_n I_n (o.n) of V_2)
// A signed quadratic term has a kink where n.a = 0: there its sign(.) is evaluated on a
// chosen one-sided branch (docs/corrections.md §11).
#pragma once

#include <array>
#include <cstddef>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sailcone/model/coefficients.hpp"

namespace sailcone::model {

enum class TermKind { signed_quadratic, quadratic, linear };

struct PotentialTerm {
  TermKind kind;
  Eigen::Vector3d axis_L;  ///< [-] unit axis in L
  double gain;             ///< [N m] k
};

inline constexpr std::size_t max_potential_terms = 8;

/// Forced sign of each signed-quadratic term's sign(n.a); 0 = the actual sign.
struct Branch {
  std::array<int, max_potential_terms> sign{};
};

/// A sum of terms; fixed capacity so that evaluation never allocates.
struct Potential {
  std::array<PotentialTerm, max_potential_terms> terms{};
  std::size_t count = 0;

  void add(TermKind kind, const Eigen::Vector3d& axis_L, double gain);
  [[nodiscard]] double value(const Eigen::Vector3d& n_L, const Branch& b = {}) const;            ///< [N m]
  [[nodiscard]] Eigen::Vector3d torque(const Eigen::Vector3d& n_L, const Branch& b = {}) const;  ///< [N m]
  /// [N m] d(torque)/d(n_L) in R^3 (n not constrained to the sphere), on the branch b.
  [[nodiscard]] Eigen::Matrix3d torque_jacobian(const Eigen::Vector3d& n_L, const Branch& b = {}) const;
  /// Euclidean gradient and Hessian in R^3 (the sphere formulas use their projections).
  [[nodiscard]] Eigen::Vector3d gradient(const Eigen::Vector3d& n_L, const Branch& b = {}) const;
  [[nodiscard]] Eigen::Matrix3d hessian(const Eigen::Vector3d& n_L, const Branch& b = {}) const;
  /// Riemannian gradient P grad and Hessian P G P - (n.grad) P on the sphere.
  [[nodiscard]] Eigen::Vector3d sphere_gradient(const Eigen::Vector3d& n_L, const Branch& b = {}) const;
  [[nodiscard]] Eigen::Matrix3d sphere_hessian(const Eigen::Vector3d& n_L, const Branch& b = {}) const;
};

/// The torque of a single term.
[[nodiscard]] Eigen::Vector3d term_torque(const PotentialTerm& t, const Eigen::Vector3d& n_L, int forced_sign = 0);
/// [N m] d(term_torque)/d(n_L) in R^3: with tau = f(a.n) a x n, it is f [a]x + f'(a.n) (a x n) a^T.
/// A signed-quadratic term uses the one-sided slope of the branch sign(a.n) (or forced_sign).
[[nodiscard]] Eigen::Matrix3d term_torque_jacobian(const PotentialTerm& t, const Eigen::Vector3d& n_L,
                                                   int forced_sign = 0);

/// Index of the terms in environment_potential(): aerodynamic, solar, gravity gradient.
inline constexpr std::size_t aero_term = 0;
inline constexpr std::size_t solar_term = 1;
inline constexpr std::size_t gravity_term = 2;

/// Psi_a + Psi_s + Psi_g (Eqs. 35-37, docs/corrections.md §7), constants dropped.
[[nodiscard]] Potential environment_potential(const Coefficients& k, const Eigen::Vector3d& s_L);
/// Adds environment_potential's three terms, in its order, to `u` (empty on entry for the same
/// term indices): the periodic engine's right-hand side builds them in place. Building a second
/// Potential and copying it over cost 5-10 % of the engine's time (Fig. 8's response, the season,
/// the Neimark-Sacker curve).
void add_environment_terms(Potential& u, const Coefficients& k, const Eigen::Vector3d& s_L);
/// U = Psi_a + Psi_s + Psi_g + 1/2 omega_o^2 I_T (o.n)^2 - omega_o omega_n I_n (o.n): V_2 of
/// Eq. (34) at fixed omega_n [rad/s] (docs/corrections.md §7-8), up to a constant. Its critical points on
/// the sphere are the equilibria in L; its torque is the residual of Eq. (16).
[[nodiscard]] Potential effective_potential_terms(const Coefficients& k, const Eigen::Vector3d& s_L, double omega_n);

}  // namespace sailcone::model
