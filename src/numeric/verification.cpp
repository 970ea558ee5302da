#include "sailcone/numeric/verification.hpp"

#include <algorithm>
#include <cmath>

#include "sailcone/constants.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/model/potential.hpp"

namespace sailcone::numeric {

using equilibria::EquilibriumType;
using equilibria::Verdict;

namespace {
constexpr double match_chord = 1e-6;  // [rad] a numerical root this close is the same equilibrium
}

Applicability closed_form_applicability(const model::Coefficients& /*k*/, model::SunDirection sun) {
  if (sun != model::SunDirection::orbit_normal) {
    return {false,
            "the closed forms (Eqs. 20, 28-31, 57-64) assume the sun along the orbit normal "
            "(s = o); with s = -o only the numerical engine applies"};
  }
  // Prolate or spherical inertia (tau_gm <= 0) is covered: the margins were re-derived
  // without I_n > I_T and are checked against the numerical engine (docs/explanation/model.md).
  return {true, ""};
}

std::optional<EquilibriumType> classify_normal(const Eigen::Vector3d& n, double tol) {
  const double x = n.x(), y = n.y(), z = n.z();
  if (std::abs(1.0 - std::abs(z)) <= tol) return z > 0 ? EquilibriumType::i_a : EquilibriumType::i_b;
  if (std::abs(z) <= tol) {
    if (std::abs(x) <= tol) return y > 0 ? EquilibriumType::ii_a_1 : EquilibriumType::ii_a_2;
    if (std::abs(y) <= tol) return x < 0 ? EquilibriumType::ii_b_nadir : EquilibriumType::ii_b_antinadir;
    return std::nullopt;
  }
  if (std::abs(x) <= tol) return y > 0 ? EquilibriumType::iii_a_1 : EquilibriumType::iii_a_2;
  if (std::abs(y) <= tol) return x < 0 ? EquilibriumType::iii_b_plus : EquilibriumType::iii_b_minus;
  return std::nullopt;
}

std::vector<NumericalEquilibrium> numerical_equilibria(const model::Coefficients& k, model::SunDirection sun,
                                                       double omega_n, double damping_gain, const RootOptions& opt,
                                                       const std::vector<model::PotentialTerm>& control) {
  const Eigen::Vector3d s_L = model::sun_vector_L(sun);
  model::Potential u = model::effective_potential_terms(k, s_L, omega_n);
  model::Potential env = model::environment_potential(k, s_L);
  for (const model::PotentialTerm& t : control) {
    u.add(t.kind, t.axis_L, t.gain);
    env.add(t.kind, t.axis_L, t.gain);
  }
  const double scale = k.torque_scale();
  std::vector<NumericalEquilibrium> out;
  for (const SphereRoot& r : find_equilibria(u, {}, scale, opt)) {
    NumericalEquilibrium e{};
    e.n_L = r.n_L;
    e.beta = std::acos(std::clamp(r.n_L.z(), -1.0, 1.0));
    e.phi = std::atan2(-r.n_L.x(), r.n_L.y()) + 0.0;             // + 0.0 turns -0 into 0
    if (e.phi <= -constants::pi + 1e-12) e.phi = constants::pi;  // report phi in (-pi, pi]
    e.type = classify_normal(r.n_L);
    if (e.type && equilibria::is_type_i(*e.type)) e.phi = 0.0;  // undefined on the axis
    e.cos_beta_sign = std::abs(r.n_L.z()) <= 1e-7 ? 0 : (r.n_L.z() > 0 ? 1 : -1);
    e.residual = r.residual;
    e.hessian = hessian_stability(u, r.n_L, scale);
    e.eigen = eigen_stability(k, omega_n, env, r.n_L, damping_gain);
    out.push_back(e);
  }
  // Deterministic order: by type as in the paper, then by n.o descending.
  std::sort(out.begin(), out.end(), [](const NumericalEquilibrium& a, const NumericalEquilibrium& b) {
    const int ta = a.type ? static_cast<int>(*a.type) : 99;
    const int tb = b.type ? static_cast<int>(*b.type) : 99;
    if (ta != tb) return ta < tb;
    return a.n_L.z() > b.n_L.z();
  });
  return out;
}

double branch_end_resolution(const RootOptions& opt) {
  return 2.0 * constants::pi / static_cast<double>(std::max<std::size_t>(opt.kink_samples, 1));
}

bool near_branch_end_unresolved(const equilibria::Equilibrium& e, const RootOptions& opt) {
  if (!equilibria::is_type_iii(e.type)) return false;
  const double to_pole = std::min(e.beta, constants::pi - e.beta);  // [rad] to I.A or I.B
  return to_pole < branch_end_resolution(opt);
}

bool SpinComparison::agrees() const {
  if (!closed_only.empty() || !numeric_only.empty()) return false;
  return std::all_of(matched.begin(), matched.end(),
                     [](const MatchedEquilibrium& m) { return m.verdicts_agree || m.marginal; });
}

SpinComparison compare_at_spin(const model::Coefficients& k, double omega_n, double damping_gain,
                               const RootOptions& opt) {
  SpinComparison c;
  c.omega_n = omega_n;
  std::vector<NumericalEquilibrium> numeric =
      numerical_equilibria(k, model::SunDirection::orbit_normal, omega_n, damping_gain, opt);
  std::vector<bool> used(numeric.size(), false);
  // A true root polishes far below the acceptance tolerance; a point that does not is a
  // near-root at the resolution limit (e.g. type II at a spin of 1e-12): marginal.
  const model::Potential u =
      model::effective_potential_terms(k, model::sun_vector_L(model::SunDirection::orbit_normal), omega_n);
  RootOptions tight = opt;
  tight.tolerance = 1e-3 * opt.tolerance;
  auto polishes_to = [&](const Eigen::Vector3d& n_L, const RootOptions& o) {
    const auto r = newton_root(u, {}, n_L, k.torque_scale(), o);
    return r && (r->n_L - n_L).norm() < 1e-6;
  };
  // A closed-form point is confirmed when the independent torque balance holds there to the
  // engine's own tolerance (near a branch end the root is too flat to polish further).
  auto confirmed_root = [&](const Eigen::Vector3d& n_L) { return polishes_to(n_L, opt); };
  const auto closed = equilibria::closed_form_equilibria(k, omega_n);
  for (const auto& e : closed) {
    std::size_t best = numeric.size();
    double best_d = match_chord;
    for (std::size_t i = 0; i < numeric.size(); ++i) {
      const double d = (numeric[i].n_L - e.n_L).norm();
      if (!used[i] && d < best_d) {
        best = i;
        best_d = d;
      }
    }
    if (best == numeric.size()) {
      // Below resolution either beside another closed-form equilibrium or next to the pole
      // its branch ends on; the latter only when the numerical field confirms the point is
      // a root (Newton from it stays there), so a wrong closed-form location still fails.
      const bool crowded =
          std::any_of(closed.begin(), closed.end(),
                      [&](const auto& o) { return &o != &e && (o.n_L - e.n_L).norm() < match_chord; }) ||
          (near_branch_end_unresolved(e, opt) && confirmed_root(e.n_L));
      (crowded ? c.unresolved : c.closed_only).push_back(e);
      continue;
    }
    used[best] = true;
    const NumericalEquilibrium& n = numeric[best];
    MatchedEquilibrium m{e, n, 2.0 * std::asin(std::min(1.0, best_d / 2.0)), false, false};
    const Verdict cv = e.margins.verdict;
    // A type the geometry cannot tell apart (e.g. III.A a hair from the orbit plane at a
    // spin of 1e-12) is marginal as to its label.
    const bool ambiguous_type = classify_normal(e.n_L) != e.type;
    m.marginal = cv == Verdict::marginal || n.hessian.verdict == Verdict::marginal ||
                 n.eigen.verdict == Verdict::marginal || ambiguous_type;
    m.verdicts_agree = cv == n.hessian.verdict && cv == n.eigen.verdict && n.type == e.type;
    c.matched.push_back(m);
  }
  // Degenerate branches at zero spin: every point of the branch's half great circle is an
  // equilibrium (K = 0), so roots found there are that continuum.
  std::vector<std::pair<EquilibriumType, int>> degenerate;
  if (omega_n == 0.0) {
    const double tol = 1e-12 * (k.torque_scale() + k.tau_am + k.tau_sm);
    for (EquilibriumType t : {EquilibriumType::iii_a_1, EquilibriumType::iii_a_2, EquilibriumType::iii_b_plus,
                              EquilibriumType::iii_b_minus}) {
      for (int sg : {+1, -1}) {
        if (std::abs(equilibria::branch_stiffness(k, t, sg)) <= tol) degenerate.emplace_back(t, sg);
      }
    }
  }
  auto on_degenerate = [&](const NumericalEquilibrium& e) {
    const Eigen::Vector3d& n = e.n_L;
    for (const auto& [t, sg] : degenerate) {
      if (n.z() * sg < -1e-7) continue;
      const bool a = t == EquilibriumType::iii_a_1 || t == EquilibriumType::iii_a_2;
      const double across = a ? n.x() : n.y();  // zero on the branch's plane
      const double side = a ? n.y() : -n.x();   // +v for III.A.1, -r for III.B(+pi/2)
      const bool first = t == EquilibriumType::iii_a_1 || t == EquilibriumType::iii_b_plus;
      if (std::abs(across) <= 1e-7 && (first ? side > -1e-7 : side < 1e-7)) return true;
    }
    return false;
  };
  auto polishes = [&](const NumericalEquilibrium& e) { return polishes_to(e.n_L, tight); };
  for (std::size_t i = 0; i < numeric.size(); ++i) {
    if (used[i]) continue;
    const bool marginal_root = on_degenerate(numeric[i]) || !polishes(numeric[i]);
    (marginal_root ? c.degenerate : c.numeric_only).push_back(numeric[i]);
  }
  return c;
}

void VerificationTotals::add(const SpinComparison& c) {
  ++spins;
  closed_equilibria += c.matched.size() + c.closed_only.size();
  numeric_equilibria += c.matched.size() + c.numeric_only.size();
  matched += c.matched.size();
  closed_only += c.closed_only.size();
  closed_equilibria += c.unresolved.size();
  marginal += c.unresolved.size() + c.degenerate.size();
  numeric_equilibria += c.degenerate.size();
  numeric_only += c.numeric_only.size();
  for (const MatchedEquilibrium& m : c.matched) {
    max_location_error = std::max(max_location_error, m.location_error);
    if (m.marginal) {
      ++marginal;
      continue;
    }
    ++verdicts_compared;
    if (m.verdicts_agree)
      ++verdicts_agree;
    else
      ++disagreements;
  }
}

model::Coefficients random_coefficients(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  model::Coefficients k{};
  k.orbit_rate = std::pow(10.0, -4.0 + 1.5 * u(rng));  // [rad/s] high to low orbits
  k.inertia_normal = std::pow(10.0, -1.0 + 3.0 * u(rng));
  // Oblate I_T from the flat plate (I_n/2) to near I_n.
  const double f = u(rng);
  k.inertia_transverse = k.inertia_normal * (f < 0.2 ? 0.99 + 0.009 * u(rng) : 0.5 + 0.5 * u(rng));
  const double scale = k.orbit_rate * k.orbit_rate * k.inertia_normal;
  switch (static_cast<int>(u(rng) * 4.0)) {
    case 0:
      k.tau_am = 0.0;
      k.tau_sm = scale * 2.0 * u(rng);
      break;  // high orbit
    case 1:
      k.tau_am = scale * 10.0 * u(rng);
      k.tau_sm = scale * 0.5 * u(rng);
      break;  // strong aero
    case 2:
      k.tau_am = scale * 0.3 * u(rng);
      k.tau_sm = scale * (2.5 + 3.0 * u(rng));
      break;  // strong solar
    default:
      k.tau_am = scale * 2.0 * u(rng);
      k.tau_sm = scale * 2.0 * u(rng);
      break;  // weak/mixed
  }
  return k;
}

}  // namespace sailcone::numeric
