// sailcone façade — every equilibrium at one spin, with its stability: the closed forms
// (Eqs. 28-31 for the equilibria, 57-64 for the margins; verdicts for the damped system,
// Eq. 66) where they apply, else the numerical engine; optionally both, compared.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/api/method.hpp"
#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone {

/// Options of analyze_spin. Defaults: closed form only, k_d of Figs. 5-7.
struct SpinOptions {
  bool verify = false;                                  ///< also run the numerical engine and compare
  double damping_gain = numeric::default_damping_gain;  ///< [N m s/rad] k_d for the eigenvalue verdicts
  /// Throws std::invalid_argument naming the field ("damping_gain: must be > 0 ...").
  void validate() const;
  [[nodiscard]] bool is_valid(std::string* error = nullptr) const;
};

/// The numerical engine's check of one closed-form equilibrium (with `verify`).
struct NumericalCheck {
  bool found;                                              ///< a numerical root matched it
  std::optional<numeric::NumericalEquilibrium> numerical;  ///< that root, when found
  double location_error = 0.0;                             ///< [rad] angle between the two normals
  bool agree = false;                                      ///< closed form, Hessian and eigenvalues give one verdict
  bool marginal = false;                                   ///< some method within its tolerance of zero
};

/// One equilibrium, whichever engine found it.
struct Equilibrium {
  std::optional<equilibria::EquilibriumType> type;      ///< nullopt: a numerical root of no paper type
  int cos_beta_sign;                                    ///< +1, -1, or 0 (type II)
  double beta;                                          ///< [rad] cone angle (Eq. 14)
  double phi;                                           ///< [rad] clock angle (Eq. 14)
  Eigen::Vector3d n_L;                                  ///< [-] sail normal in LVLH components (r, v, o)
  double omega_n;                                       ///< [rad/s] inertial spin
  std::optional<equilibria::StabilityMargins> margins;  ///< [N m] closed form only
  equilibria::Verdict verdict;                          ///< damped system: closed-form margins, or the eigenvalues
  Method method;
  std::optional<numeric::NumericalEquilibrium> numerical;  ///< method numerical: the root itself
  std::optional<NumericalCheck> check;                     ///< closed form with `verify`

  /// "III.A.1", "II.B.nadir", ... unsigned as in the JSON `type`/`id`; "unclassified" for a
  /// numerical root of no paper type.
  [[nodiscard]] std::string type_id() const;
  [[nodiscard]] bool stable() const { return verdict == equilibria::Verdict::stable; }
};

struct SpinAnalysis {
  double spin_ratio;  ///< [-] omega_no/omega_o
  double omega_n;     ///< [rad/s]
  MethodChoice method;
  double damping_gain;                  ///< [N m s/rad] used by the numerical engine
  bool verified;                        ///< the closed form was compared with the numerical engine
  std::vector<Equilibrium> equilibria;  ///< with `verify`: matched first, then closed-form-only
  /// The closed-form set in the order of Eqs. (28)-(31), when the closed forms apply.
  std::vector<equilibria::Equilibrium> closed_form;
  /// With `verify`: roots the closed form does not have, and the comparison as a whole.
  std::vector<numeric::NumericalEquilibrium> numerical_only;
  std::optional<numeric::SpinComparison> comparison;
  [[nodiscard]] bool agrees() const { return !comparison || comparison->agrees(); }
};

[[nodiscard]] SpinAnalysis analyze_spin(const Case& c, double spin_ratio, const SpinOptions& options = {});

}  // namespace sailcone
