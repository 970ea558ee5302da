// sailcone — the minimum stabilizing potential gain (Sec. V.C: "the stability conditions
// can also be used to find the minimum potential gain to stabilize a given equilibrium").
// Closed form from control/controlled_margins; the numerical engine as the check (the gain
// at which the Hessian of V_2 + Psi_c and the damped-linearization eigenvalues change sign)
// and as the answer where the closed forms do not apply. Also the global picture at a
// chosen gain: every equilibrium of the controlled system, since the control potential is
// local and can create other stable equilibria (docs/corrections.md §13).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/sun.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone::control {

/// What the user asks to stabilize. Give a type with beta, a type with a spin, or beta and
/// phi (a point of Fig. 3; with a spin for type I).
struct TargetSpec {
  std::optional<equilibria::EquilibriumType> type;
  int cos_beta_sign = 0;             ///< +1 / -1 when given with the type, 0 if not
  std::optional<double> beta;        ///< [rad]
  std::optional<double> phi;         ///< [rad]
  std::optional<double> spin_ratio;  ///< [-] omega_no / omega_o
};

/// A resolved target: where it points and at which spin it is an equilibrium.
struct Target {
  std::optional<equilibria::Equilibrium> closed;  ///< when the closed forms apply
  Eigen::Vector3d n_L;                            ///< [-] n_o
  double omega_n;                                 ///< [rad/s] the spin that makes n_o an equilibrium (Eqs. 28-30)
  std::string description;                        ///< e.g. "III.A.2+ at beta = 0.524 rad"
};

/// Throws std::invalid_argument naming the field of TargetSpec (type as `target`, beta, phi,
/// spin_ratio) when the
/// request is not an equilibrium or is ambiguous.
[[nodiscard]] Target resolve_target(const model::Coefficients& k, model::SunDirection sun, const TargetSpec& spec);

struct MinGainResult {
  Target target;
  std::optional<double> k_min_closed;  ///< [N m/rad] closed form
  std::string binding;                 ///< condition that binds in closed form ("" if 0)
  double k_min_hessian;                ///< [N m/rad] where the Hessian becomes positive definite
  double k_min_eigen;                  ///< [N m/rad] where every eigenvalue gets Re < 0
  bool agree;                          ///< all available values within 1e-6 relative
  double k_min;                        ///< [N m/rad] the answer: closed form, else numerical
  std::string method;                  ///< "closed_form" or "numerical"
};

/// k_min for one target; damping gain k_d [N m s/rad] for the eigenvalue check.
[[nodiscard]] MinGainResult min_gain(const model::Coefficients& k, model::SunDirection sun, const Target& target,
                                     double damping_gain);

/// Numerical k_min by bisection of the Hessian's smallest eigenvalue (with the control term)
/// at n_o, and of the largest real part of the damped linearization.
[[nodiscard]] double numerical_min_gain_hessian(const model::Coefficients& k, model::SunDirection sun,
                                                const Eigen::Vector3d& n_o, double omega_n);
[[nodiscard]] double numerical_min_gain_eigen(const model::Coefficients& k, model::SunDirection sun,
                                              const Eigen::Vector3d& n_o, double omega_n, double damping_gain);

/// k_min along one branch of equilibria over a spin grid.
struct BranchGainCurve {
  equilibria::EquilibriumType type;
  int cos_beta_sign;
  bool raises_orbit;                  ///< in-plane solar thrust along +v (model/solar_force)
  std::vector<double> spin_ratio;     ///< [-]
  std::vector<double> beta;           ///< [rad]
  std::vector<double> k_min;          ///< [N m/rad] closed form
  std::vector<double> k_min_hessian;  ///< [N m/rad] numerical check
  std::vector<std::string> binding;
};

/// Every branch (type I and the eight type III) over the grid [spin ratios].
[[nodiscard]] std::vector<BranchGainCurve> min_gain_along_branches(const model::Coefficients& k,
                                                                   const std::vector<double>& grid);

/// Every equilibrium of the controlled system at gain k_n, and the target's place in it.
struct GlobalPicture {
  double gain;                                            ///< [N m/rad] k_n
  std::vector<numeric::NumericalEquilibrium> equilibria;  ///< with control (numerical)
  std::optional<std::size_t> target_index;                ///< the root at n_o
  bool target_stable;
  std::size_t stable_count;
  [[nodiscard]] bool target_only_stable() const { return target_stable && stable_count == 1; }
};
[[nodiscard]] GlobalPicture global_picture(const model::Coefficients& k, model::SunDirection sun, const Target& target,
                                           double k_n, double damping_gain);

/// The least gain in [lo, hi] at which the target is the only stable equilibrium (log scan
/// of `scan_points`, then bisection), if any.
struct UniqueGainSearch {
  double lo;
  double hi;
  std::optional<double> gain;
};
[[nodiscard]] UniqueGainSearch unique_stable_gain(const model::Coefficients& k, model::SunDirection sun,
                                                  const Target& target, double damping_gain, double lo, double hi,
                                                  std::size_t scan_points = 33);

}  // namespace sailcone::control
