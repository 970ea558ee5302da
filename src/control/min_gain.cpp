#include "sailcone/control/min_gain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/control/controlled_margins.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/equilibria/stability.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/solar_force.hpp"
#include "sailcone/model/torques.hpp"
#include "sailcone/numeric/sphere_roots.hpp"
#include "sailcone/numeric/stability.hpp"

namespace sailcone::control {

using equilibria::EquilibriumType;
using equilibria::Verdict;

namespace {

constexpr double pi = constants::pi;
constexpr double angle_tol = 1e-9;  // [rad] how close (beta, phi) must be to a Fig. 3 line

std::string sign_text(int s) {
  return s > 0 ? "+" : (s < 0 ? "-" : "");
}

std::optional<EquilibriumType> type_iii_for_phi(double phi) {
  const double p = std::remainder(phi, 2.0 * pi);  // in [-pi, pi]
  if (std::abs(p) <= angle_tol) return EquilibriumType::iii_a_1;
  if (std::abs(std::abs(p) - pi) <= angle_tol) return EquilibriumType::iii_a_2;
  if (std::abs(p - pi / 2) <= angle_tol) return EquilibriumType::iii_b_plus;
  if (std::abs(p + pi / 2) <= angle_tol) return EquilibriumType::iii_b_minus;
  return std::nullopt;
}

std::optional<EquilibriumType> type_ii_for_phi(double phi) {
  switch (type_iii_for_phi(phi).value_or(EquilibriumType::i_a)) {
    case EquilibriumType::iii_a_1:
      return EquilibriumType::ii_a_1;
    case EquilibriumType::iii_a_2:
      return EquilibriumType::ii_a_2;
    case EquilibriumType::iii_b_plus:
      return EquilibriumType::ii_b_nadir;
    case EquilibriumType::iii_b_minus:
      return EquilibriumType::ii_b_antinadir;
    default:
      return std::nullopt;
  }
}

Target from_closed(const equilibria::Equilibrium& e, double orbit_rate) {
  Target t;
  t.closed = e;
  t.n_L = e.n_L;
  t.omega_n = e.omega_n;
  t.description = fmt::format("{}{} at beta = {} rad, phi = {} rad, omega_no/omega_o = {}", equilibria::type_id(e.type),
                              sign_text(e.cos_beta_sign), e.beta, e.phi, e.omega_n / orbit_rate);
  return t;
}

/// The closed-form equilibrium of `type` with `sign` at spin w, or an error naming the flag.
equilibria::Equilibrium closed_at(const model::Coefficients& k, EquilibriumType type, int sign, double w) {
  const auto set = equilibria::closed_form_equilibria(k, w);
  std::vector<const equilibria::Equilibrium*> hits;
  for (const auto& e : set) {
    if (e.type == type && (sign == 0 || e.cos_beta_sign == sign)) hits.push_back(&e);
  }
  if (hits.size() == 1) return *hits.front();
  if (hits.size() > 1) {
    throw input_error(
        fmt::format("target: {} exists with both signs of cos beta at omega_no/omega_o = {}; write {}+ or {}-",
                    equilibria::type_id(type), w / k.orbit_rate, equilibria::type_id(type), equilibria::type_id(type)));
  }
  std::string where;
  if (equilibria::is_type_iii(type)) {
    for (const auto& b : equilibria::type_iii_branches(k)) {
      if (b.type != type || (sign != 0 && b.cos_beta_sign != sign)) continue;
      where += fmt::format(" {}{} exists for omega_no/omega_o in ({}, {});", equilibria::type_id(type),
                           sign_text(b.cos_beta_sign), b.spin_lo / k.orbit_rate, b.spin_hi / k.orbit_rate);
    }
  } else if (equilibria::is_type_ii(type)) {
    where = " type II exists only at omega_no/omega_o = 0;";
  }
  throw input_error(fmt::format("spin_ratio: no {}{} equilibrium at omega_no/omega_o = {};{}",
                                equilibria::type_id(type), sign_text(sign), w / k.orbit_rate, where));
}

model::Potential controlled_potential(const model::Coefficients& k, model::SunDirection sun, const Eigen::Vector3d& n_o,
                                      double omega_n, double k_n) {
  model::Potential u = model::effective_potential_terms(k, model::sun_vector_L(sun), omega_n);
  const model::PotentialTerm c = control_term(n_o, k_n);
  u.add(c.kind, c.axis_L, c.gain);
  return u;
}

/// Least k >= 0 with pred(k) true, assuming pred is monotone; bisection to rel 1e-12.
template <class Pred>
double least_gain(Pred pred, double scale) {
  if (pred(0.0)) return 0.0;
  double hi = 1e-6 * scale;
  int guard = 0;
  while (!pred(hi)) {
    hi *= 2.0;
    if (++guard > 200) throw analysis_error("no stabilizing gain found below 1e54 N m/rad");
  }
  double lo = hi / 2.0;
  if (guard == 0) lo = 0.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (pred(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

Target resolve_target(const model::Coefficients& k, model::SunDirection sun, const TargetSpec& spec) {
  const bool closed_applies = numeric::closed_form_applicability(k, sun).applicable;
  for (const auto& [name, v] :
       {std::pair{"beta", spec.beta}, std::pair{"phi", spec.phi}, std::pair{"spin_ratio", spec.spin_ratio}}) {
    if (v && !std::isfinite(*v)) throw input_error(fmt::format("{}: must be finite, got {}", name, *v));
  }
  if (spec.beta && (*spec.beta < 0.0 || *spec.beta > pi)) {
    throw input_error(fmt::format("beta: must be in [0, pi] rad, got {}", *spec.beta));
  }
  if (!closed_applies) {
    // Numerical only: the user gives the point and the spin; it must be a root.
    if (!spec.beta || !spec.phi || !spec.spin_ratio) {
      throw input_error(
          "target: the closed forms do not apply here (sun_direction); give `beta`, "
          "`phi` and `spin_ratio` of an equilibrium");
    }
    Target t;
    t.n_L = model::normal_from_angles(*spec.beta, *spec.phi);
    t.omega_n = *spec.spin_ratio * k.orbit_rate;
    const auto u = model::effective_potential_terms(k, model::sun_vector_L(sun), t.omega_n);
    const double g = u.sphere_gradient(t.n_L).norm();
    if (g > 1e-9 * k.torque_scale()) {
      throw input_error(
          fmt::format("`beta`/`phi`: (beta, phi) = ({}, {}) is not an equilibrium at omega_no/omega_o = {} "
                      "(torque residual {} N m)",
                      *spec.beta, *spec.phi, *spec.spin_ratio, g));
    }
    t.description = fmt::format("beta = {} rad, phi = {} rad at omega_no/omega_o = {} (numerical)", *spec.beta,
                                *spec.phi, *spec.spin_ratio);
    return t;
  }

  std::optional<EquilibriumType> type = spec.type;
  int sign = spec.cos_beta_sign;
  if (!type) {
    if (!spec.beta || !spec.phi) {
      throw input_error("target: give a type (e.g. III.A.2), or `beta` and `phi` of a point of Fig. 3");
    }
    const double b = *spec.beta;
    if (b <= angle_tol || b >= pi - angle_tol) {
      type = b <= angle_tol ? EquilibriumType::i_a : EquilibriumType::i_b;
    } else if (std::abs(b - pi / 2) <= angle_tol) {
      type = type_ii_for_phi(*spec.phi);
      if (!type) {
        throw input_error(fmt::format(
            "phi: at beta = pi/2 an equilibrium needs phi in {{0, pi, +-pi/2}} (type II), got {}", *spec.phi));
      }
    } else {
      type = type_iii_for_phi(*spec.phi);
      if (!type) {
        throw input_error(
            fmt::format("phi: (beta, phi) = ({}, {}) is not an equilibrium at any spin: Fig. 3 needs "
                        "cos phi sin phi = 0 (phi in {{0, pi, +-pi/2}})",
                        b, *spec.phi));
      }
    }
  }
  if (equilibria::is_type_i(*type)) {
    if (!spec.spin_ratio) {
      throw input_error("spin_ratio: type I is an equilibrium at every spin; give the spin");
    }
    return from_closed(closed_at(k, *type, 0, *spec.spin_ratio * k.orbit_rate), k.orbit_rate);
  }
  if (equilibria::is_type_ii(*type)) {
    if (spec.spin_ratio && *spec.spin_ratio != 0.0) {
      throw input_error(
          fmt::format("spin_ratio: type II exists only at omega_no/omega_o = 0, got {}", *spec.spin_ratio));
    }
    return from_closed(closed_at(k, *type, 0, 0.0), k.orbit_rate);
  }
  if (spec.beta && !spec.spin_ratio) {
    const double c = std::cos(*spec.beta);
    const int s = c > 0 ? 1 : -1;
    if (std::abs(c) <= angle_tol || std::abs(std::sin(*spec.beta)) <= angle_tol) {
      throw input_error(
          fmt::format("beta: a type III equilibrium needs sin b cos b != 0, got beta = {} rad ({:.10g} deg)",
                      *spec.beta, *spec.beta * constants::deg_per_rad));
    }
    if (sign != 0 && sign != s) {
      throw input_error(fmt::format("beta: {} rad ({:.10g} deg) has cos beta {} 0, but the target asks for the {} sign",
                                    *spec.beta, *spec.beta * constants::deg_per_rad, s > 0 ? ">" : "<",
                                    sign > 0 ? "+" : "-"));
    }
    const equilibria::Equilibrium e = equilibria::type_iii_equilibrium_at(k, *type, *spec.beta);
    return from_closed(e, k.orbit_rate);
  }
  if (!spec.spin_ratio) throw input_error("beta: give `beta` or `spin_ratio` with the target type");
  const auto e = closed_at(k, *type, sign, *spec.spin_ratio * k.orbit_rate);
  if (spec.beta && std::abs(e.beta - *spec.beta) > 1e-6) {
    throw input_error(fmt::format("beta: {} at omega_no/omega_o = {} has beta = {}, not {}", equilibria::type_id(*type),
                                  *spec.spin_ratio, e.beta, *spec.beta));
  }
  return from_closed(e, k.orbit_rate);
}

double numerical_min_gain_hessian(const model::Coefficients& k, model::SunDirection sun, const Eigen::Vector3d& n_o,
                                  double omega_n) {
  return least_gain(
      [&](double g) {
        return numeric::hessian_stability(controlled_potential(k, sun, n_o, omega_n, g), n_o, k.torque_scale())
                   .min_eigenvalue > 0.0;
      },
      k.torque_scale());
}

double numerical_min_gain_eigen(const model::Coefficients& k, model::SunDirection sun, const Eigen::Vector3d& n_o,
                                double omega_n, double k_d) {
  return least_gain(
      [&](double g) {
        model::Potential src = model::environment_potential(k, model::sun_vector_L(sun));
        const model::PotentialTerm c = control_term(n_o, g);
        src.add(c.kind, c.axis_L, c.gain);
        return numeric::eigen_stability(k, omega_n, src, n_o, k_d).max_real_part < 0.0;
      },
      k.torque_scale());
}

MinGainResult min_gain(const model::Coefficients& k, model::SunDirection sun, const Target& t, double k_d) {
  MinGainResult r;
  r.target = t;
  r.k_min_hessian = numerical_min_gain_hessian(k, sun, t.n_L, t.omega_n);
  r.k_min_eigen = numerical_min_gain_eigen(k, sun, t.n_L, t.omega_n, k_d);
  // Relative 1e-6, but never tighter than the marginal tolerance of every margin (1e-9 of
  // omega_o^2 I_n): a k_min a hair from a branch end (4e-16 N m/rad at beta = 5e-6 rad) is
  // zero to that resolution, and the three methods' 1 % spread there is not a disagreement.
  auto close = [&](double a, double b) {
    return std::abs(a - b) <= std::max(1e-6 * std::max(std::abs(a), std::abs(b)), 1e-9 * k.torque_scale());
  };
  if (t.closed) {
    const auto c = closed_form_min_gain(k, *t.closed);
    r.k_min_closed = c.k_min;
    r.binding = std::string(c.binding);
    r.k_min = c.k_min;
    r.method = "closed_form";
    r.agree = close(c.k_min, r.k_min_hessian) && close(c.k_min, r.k_min_eigen);
  } else {
    r.k_min = r.k_min_eigen;
    r.method = "numerical";
    r.agree = close(r.k_min_hessian, r.k_min_eigen);
  }
  return r;
}

std::vector<BranchGainCurve> min_gain_along_branches(const model::Coefficients& k, const std::vector<double>& grid) {
  std::vector<std::pair<EquilibriumType, int>> keys{{EquilibriumType::i_a, 1}, {EquilibriumType::i_b, -1}};
  for (const auto& b : equilibria::type_iii_branches(k)) keys.emplace_back(b.type, b.cos_beta_sign);
  std::vector<BranchGainCurve> out;
  const Eigen::Vector3d s_L = model::sun_vector_L(model::SunDirection::orbit_normal);
  for (const auto& [type, sign] : keys) {
    BranchGainCurve c{type, sign, false, {}, {}, {}, {}, {}};
    for (double ratio : grid) {
      const double w = ratio * k.orbit_rate;
      const auto set = equilibria::closed_form_equilibria(k, w);
      const equilibria::Equilibrium* e = set.find(type, sign);
      if (!e) continue;
      const auto m = closed_form_min_gain(k, *e);
      // The Hessian check needs no bisection: the control adds k_n to every tangent
      // curvature, so its k_min is minus the smallest curvature (clipped at 0).
      const auto h = numeric::hessian_stability(model::effective_potential_terms(k, s_L, w), e->n_L, k.torque_scale());
      c.spin_ratio.push_back(ratio);
      c.beta.push_back(e->beta);
      c.k_min.push_back(m.k_min);
      c.k_min_hessian.push_back(std::max(0.0, -h.min_eigenvalue));
      c.binding.emplace_back(m.binding);
      c.raises_orbit = model::along_track_thrust_sign(e->n_L, s_L, 0.5) > 0;
    }
    out.push_back(std::move(c));
  }
  return out;
}

GlobalPicture global_picture(const model::Coefficients& k, model::SunDirection sun, const Target& t, double k_n,
                             double k_d) {
  GlobalPicture g{k_n, {}, std::nullopt, false, 0};
  g.equilibria = numeric::numerical_equilibria(k, sun, t.omega_n, k_d, {}, {control_term(t.n_L, k_n)});
  for (std::size_t i = 0; i < g.equilibria.size(); ++i) {
    const auto& e = g.equilibria[i];
    const bool stable = e.eigen.verdict == Verdict::stable;
    g.stable_count += stable ? 1 : 0;
    if ((e.n_L - t.n_L).norm() < 1e-6) {
      g.target_index = i;
      g.target_stable = stable;
    }
  }
  return g;
}

UniqueGainSearch unique_stable_gain(const model::Coefficients& k, model::SunDirection sun, const Target& t, double k_d,
                                    double lo, double hi, std::size_t scan_points) {
  UniqueGainSearch r{lo, hi, std::nullopt};
  auto ok = [&](double g) { return global_picture(k, sun, t, g, k_d).target_only_stable(); };
  const double l0 = std::log(std::max(lo, 1e-300));
  const double l1 = std::log(hi);
  double prev = lo;
  for (std::size_t i = 0; i < scan_points; ++i) {
    const double g = scan_points == 1
                         ? hi
                         : std::exp(l0 + (l1 - l0) * static_cast<double>(i) / static_cast<double>(scan_points - 1));
    if (ok(g)) {
      // Refine between the last failing scan point and this one.
      double a = prev, b = g;
      if (i == 0) {
        r.gain = g;
        return r;
      }
      for (int it = 0; it < 30 && b - a > 1e-6 * b; ++it) {
        const double m = std::sqrt(a * b);
        (ok(m) ? b : a) = m;
      }
      r.gain = b;
      return r;
    }
    prev = g;
  }
  return r;
}

}  // namespace sailcone::control
