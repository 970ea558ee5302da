// sailcone — the attitude equilibria of the sail normal in L and their type labels.
// Classification of Sec. III.B (Fig. 3): type I (sin b = 0), type II (cos b = 0, only at
// omega_n = 0), type III (cos b sin b != 0, with cos phi sin phi = 0).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace sailcone::equilibria {

enum class EquilibriumType {
  i_a,             ///< n = +o (beta = 0)
  i_b,             ///< n = -o (beta = pi)
  ii_a_1,          ///< n = +v (velocity)
  ii_a_2,          ///< n = -v (antivelocity)
  ii_b_nadir,      ///< n = -r (phi = +pi/2, beta = pi/2)
  ii_b_antinadir,  ///< n = +r (phi = -pi/2, beta = pi/2)
  iii_a_1,         ///< phi = 0
  iii_a_2,         ///< phi = pi
  iii_b_plus,      ///< phi = +pi/2
  iii_b_minus,     ///< phi = -pi/2
};

inline constexpr std::array<EquilibriumType, 10> all_equilibrium_types{
    EquilibriumType::i_a,        EquilibriumType::i_b,        EquilibriumType::ii_a_1,
    EquilibriumType::ii_a_2,     EquilibriumType::ii_b_nadir, EquilibriumType::ii_b_antinadir,
    EquilibriumType::iii_a_1,    EquilibriumType::iii_a_2,    EquilibriumType::iii_b_plus,
    EquilibriumType::iii_b_minus};

/// The paper's label: "I.A", "II.B", "III.B", ...
[[nodiscard]] std::string_view type_label(EquilibriumType t);
/// What distinguishes types that share a label: "nadir", "antinadir", "phi=+pi/2",
/// "phi=-pi/2"; empty otherwise.
[[nodiscard]] std::string_view type_variant(EquilibriumType t);
/// A unique identifier: "I.A", "II.B.nadir", "III.B(+pi/2)", ...
[[nodiscard]] std::string_view type_id(EquilibriumType t);
/// type_id with the sign of cos beta for type III ("III.A.1-"), the plain id otherwise.
[[nodiscard]] std::string signed_type_id(EquilibriumType t, int cos_beta_sign);
/// Inverse of type_id; nullopt for an unknown text.
[[nodiscard]] std::optional<EquilibriumType> type_from_id(std::string_view id);
/// [rad] the clock angle phi of the type (0 for type I, where it is undefined).
[[nodiscard]] double type_clock_angle(EquilibriumType t);
[[nodiscard]] bool is_type_i(EquilibriumType t);
[[nodiscard]] bool is_type_ii(EquilibriumType t);
[[nodiscard]] bool is_type_iii(EquilibriumType t);

enum class Verdict { stable, unstable, marginal };
[[nodiscard]] std::string_view verdict_label(Verdict v);

/// One stability condition of Eqs. (57)-(64) evaluated as a signed margin.
struct Margin {
  std::string_view id;  ///< e.g. "57a": equation number, a = first condition, b = second
  double value;         ///< [N m] left-hand side of the condition; > 0 means satisfied
};

/// Every type has exactly two conditions (Eqs. 57-64; 58b is derived, see stability.hpp).
struct StabilityMargins {
  std::array<Margin, 2> conditions;
  Verdict verdict;
};

struct Equilibrium {
  EquilibriumType type;
  int cos_beta_sign;         ///< sign of cos beta: +1, -1, or 0 (type II)
  double beta;               ///< [rad] cone angle in [0, pi] (Eq. 14)
  double phi;                ///< [rad] clock angle (Eq. 14)
  Eigen::Vector3d n_L;       ///< [-] sail normal in LVLH components (r, v, o)
  double omega_n;            ///< [rad/s] inertial spin omega_no
  StabilityMargins margins;  ///< closed form, for the damped system (Sec. V.B)
};

/// At most ten equilibria exist at any spin (Sec. III.B); a fixed-capacity set keeps the
/// per-spin analysis free of allocation.
inline constexpr std::size_t max_equilibria = 10;

struct EquilibriumSet {
  // Not value-initialized: only the first `count` are read, and zeroing all ten was a sixth of
  // the closed-form sweep's time.
  std::array<Equilibrium, max_equilibria> items;
  std::size_t count = 0;

  [[nodiscard]] const Equilibrium* begin() const { return items.data(); }
  [[nodiscard]] const Equilibrium* end() const { return items.data() + count; }
  [[nodiscard]] std::size_t size() const { return count; }
  [[nodiscard]] const Equilibrium& operator[](std::size_t i) const { return items[i]; }
  /// The equilibrium of type t with the given sign of cos beta, if present.
  [[nodiscard]] const Equilibrium* find(EquilibriumType t, int cos_beta_sign) const;
};

}  // namespace sailcone::equilibria
