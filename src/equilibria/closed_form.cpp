#include "sailcone/equilibria/closed_form.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/equilibria/stability.hpp"
#include "sailcone/model/torques.hpp"

namespace sailcone::equilibria {

namespace {
constexpr double pi = constants::pi;

void push(EquilibriumSet& set, const MarginTerms& k, EquilibriumType type, int sign, double beta,
          const Eigen::Vector3d& n_L, double omega_n) {
  Equilibrium& e = set.items[set.count++];
  e.type = type;
  e.cos_beta_sign = sign;
  e.beta = beta;
  e.phi = type_clock_angle(type);
  e.n_L = n_L;
  e.omega_n = omega_n;
  e.margins = closed_form_margins(k, type, sign, omega_n);
}

constexpr std::array<EquilibriumType, 4> type_iii{EquilibriumType::iii_a_1, EquilibriumType::iii_a_2,
                                                  EquilibriumType::iii_b_plus, EquilibriumType::iii_b_minus};
}  // namespace

double branch_stiffness(const model::Coefficients& k, EquilibriumType type, int cos_beta_sign) {
  const double st = k.orbit_rate * k.orbit_rate * k.inertia_transverse;
  const double solar = k.tau_sm * (cos_beta_sign >= 0 ? 1.0 : -1.0);
  switch (type) {
    case EquilibriumType::iii_a_1:
      return st + k.tau_am - solar;
    case EquilibriumType::iii_a_2:
      return st - k.tau_am - solar;
    case EquilibriumType::iii_b_plus:
    case EquilibriumType::iii_b_minus:
      return st - 3.0 * k.tau_gm() - solar;
    default:
      return 0.0;
  }
}

double branch_end_spin(const model::Coefficients& k, EquilibriumType type, int cos_beta_sign) {
  const double s = cos_beta_sign >= 0 ? 1.0 : -1.0;
  return s * branch_stiffness(k, type, cos_beta_sign) / (k.inertia_normal * k.orbit_rate);
}

std::string_view branch_end_equation(EquilibriumType type, int cos_beta_sign) {
  const bool plus = cos_beta_sign >= 0;
  switch (type) {
    case EquilibriumType::iii_a_1:
      return plus ? "31a" : "31b";
    case EquilibriumType::iii_a_2:
      return plus ? "31c" : "31d";
    case EquilibriumType::iii_b_plus:
    case EquilibriumType::iii_b_minus:
      return plus ? "31e" : "31f";
    default:
      return "";
  }
}

EquilibriumType type_ii_partner(EquilibriumType type) {
  switch (type) {
    case EquilibriumType::iii_a_1:
      return EquilibriumType::ii_a_1;
    case EquilibriumType::iii_a_2:
      return EquilibriumType::ii_a_2;
    case EquilibriumType::iii_b_plus:
      return EquilibriumType::ii_b_nadir;
    case EquilibriumType::iii_b_minus:
      return EquilibriumType::ii_b_antinadir;
    default:
      return type;
  }
}

EquilibriumSet closed_form_equilibria(const model::Coefficients& k, double omega_n) {
  EquilibriumSet set;
  const MarginTerms terms = margin_terms(k);
  push(set, terms, EquilibriumType::i_a, +1, 0.0, {0.0, 0.0, 1.0}, omega_n);
  push(set, terms, EquilibriumType::i_b, -1, pi, {0.0, 0.0, -1.0}, omega_n);
  if (omega_n == 0.0) {
    push(set, terms, EquilibriumType::ii_a_1, 0, pi / 2, {0.0, 1.0, 0.0}, omega_n);
    push(set, terms, EquilibriumType::ii_a_2, 0, pi / 2, {0.0, -1.0, 0.0}, omega_n);
    push(set, terms, EquilibriumType::ii_b_nadir, 0, pi / 2, {-1.0, 0.0, 0.0}, omega_n);
    push(set, terms, EquilibriumType::ii_b_antinadir, 0, pi / 2, {1.0, 0.0, 0.0}, omega_n);
    return set;
  }
  const double w = omega_n * k.inertia_normal * k.orbit_rate;  // [N m] = cos b K
  for (EquilibriumType t : type_iii) {
    for (int sign : {+1, -1}) {
      const double kk = branch_stiffness(k, t, sign);
      if (kk == 0.0) continue;
      const double c = w / kk;
      // Strict: |cos b| = 1 is type I, cos b = 0 needs omega_n = 0. Within a few ulps of
      // |cos b| = 1 (a spin on a (31) end up to rounding) the branch is the type I point.
      if (!(c * sign > 0.0 && std::abs(c) < 1.0 - 4.0 * std::numeric_limits<double>::epsilon())) continue;
      const double sb = std::sqrt((1.0 - c) * (1.0 + c));
      Eigen::Vector3d n_L;
      switch (t) {
        case EquilibriumType::iii_a_1:
          n_L = {0.0, sb, c};
          break;
        case EquilibriumType::iii_a_2:
          n_L = {0.0, -sb, c};
          break;
        case EquilibriumType::iii_b_plus:
          n_L = {-sb, 0.0, c};
          break;
        default:
          n_L = {sb, 0.0, c};
          break;
      }
      push(set, terms, t, sign, std::atan2(sb, c), n_L, omega_n);
    }
  }
  return set;
}

namespace {

/// sin and cos of each type III clock angle, taken once: the design optimization places 2,000
/// points a design on these branches, and their sincos was a fifth of its time.
struct ClockSinCos {
  double sin_phi, cos_phi;
};
const ClockSinCos& clock_sincos(EquilibriumType type) {
  static const std::array<ClockSinCos, 4> table = [] {
    std::array<ClockSinCos, 4> out{};
    for (std::size_t i = 0; i < type_iii.size(); ++i) {
      const double phi = type_clock_angle(type_iii[i]);
      out[i] = {std::sin(phi), std::cos(phi)};
    }
    return out;
  }();
  for (std::size_t i = 0; i < type_iii.size(); ++i) {
    if (type_iii[i] == type) return table[i];
  }
  throw std::invalid_argument(
      fmt::format("type_iii_equilibrium_at: '{}' is not a type III equilibrium", type_id(type)));
}

}  // namespace

Eigen::Vector3d type_iii_normal_L(EquilibriumType type, double cos_beta, double sin_beta) {
  const ClockSinCos& clock = clock_sincos(type);
  return {-sin_beta * clock.sin_phi, sin_beta * clock.cos_phi, cos_beta};
}

Equilibrium type_iii_equilibrium_at(const model::Coefficients& k, EquilibriumType type, double beta) {
  return type_iii_equilibrium_at(k, type, beta, std::cos(beta), std::sin(beta));
}

Equilibrium type_iii_equilibrium_at(const model::Coefficients& k, EquilibriumType type, double beta, double cos_beta,
                                    double sin_beta) {
  const ClockSinCos& clock = clock_sincos(type);
  const double c = cos_beta;
  const double sb = sin_beta;
  const int s = c > 0 ? 1 : -1;
  // Eqs. (28)-(30): omega_no = cos b K / (I_n omega_o) makes this point an equilibrium.
  const double w = c * branch_stiffness(k, type, s) / (k.inertia_normal * k.orbit_rate);
  Equilibrium e{};
  e.type = type;
  e.cos_beta_sign = s;
  e.beta = beta;
  e.phi = type_clock_angle(type);
  // model::normal_from_angles(beta, phi), with the clock angle's sine and cosine from the table.
  e.n_L = {-sb * clock.sin_phi, sb * clock.cos_phi, c};
  e.omega_n = w;
  e.margins = closed_form_margins(k, type, s, w);
  return e;
}

}  // namespace sailcone::equilibria
