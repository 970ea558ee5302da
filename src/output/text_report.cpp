#include "sailcone/output/text_report.hpp"

#include "sailcone/output/json_output.hpp"

#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/model/derived.hpp"

namespace sailcone::output {

namespace {
std::string case_header(const Case& c) {
  std::string s = fmt::format("case: {}\n", c.origin);
  s += fmt::format("coefficients from: {}{}\n", model::source_label(c.source),
                   c.source == model::CoefficientSource::coefficients && c.design
                       ? " (the coefficients object wins over the physical keys)"
                       : "");
  return s;
}
}  // namespace

std::string params_text(const Case& c) {
  const auto d = model::derive_quantities(c.design, c.coefficients);
  std::string s = case_header(c);
  auto row = [&](std::string_view name, double v, std::string_view unit) {
    s += fmt::format("  {:<28} {:>24.10g}  {}\n", name, v, unit);
  };
  row("omega_o (orbit rate)", d.orbit_rate, "rad/s");
  row("orbit period", d.orbit_period, "s");
  if (d.orbit) {
    row("a (orbit radius)", d.orbit->radius, "m");
    row("v (orbit speed)", d.orbit->speed, "m/s");
  }
  if (c.design) {
    const model::Environment& env = c.design->environment;
    row("rho (density)", env.density, "kg/m^3");
    if (env.atmosphere) {
      s += fmt::format("  {:<28} {:>24}  {}\n", "atmosphere model", atmosphere::atmosphere_label(env.atmosphere->model),
                       env.density_explicit ? "(overridden by the explicit density)" : "(gives rho at the altitude)");
      if (env.atmosphere->nrlmsise && !env.density_explicit) {
        const auto& r = *env.atmosphere->nrlmsise;
        s += fmt::format(
            "  {:<28} {:>24}  {}\n", "solar activity",
            env.atmosphere->solar_activity ? env.atmosphere->solar_activity->describe() : "level mean",
            r.geometry.paper_geometry ? "(the paper's dawn-dusk geometry, March equinox)" : "(at the orbit's epoch)");
        row("F10.7 (previous day)", r.activity.f107, "sfu");
        row("F10.7A (81-day mean)", r.activity.f107a, "sfu");
        row("Ap (daily)", r.activity.ap, "-");
      }
    }
  }
  if (d.mass) {
    row("total mass", d.mass->total_mass, "kg");
    row("bus position from sail", d.mass->bus_position, "m");
  }
  row("I_n", d.inertia_normal, "kg m^2");
  row("I_T", d.inertia_transverse, "kg m^2");
  row("tau_am (Eq. 17)", d.tau_am, "N m");
  row("tau_sm (Eq. 19)", d.tau_sm, "N m");
  row("tau_gm (Eq. 24)", d.tau_gm, "N m");
  row("omega_o^2 I_n", d.torque_scale, "N m");
  row("tau_am / (omega_o^2 I_n)", d.tau_am_ratio, "-");
  row("tau_sm / (omega_o^2 I_n)", d.tau_sm_ratio, "-");
  row("tau_gm / (omega_o^2 I_n)", d.tau_gm_ratio, "-");
  row("3 tau_gm / (omega_o^2 I_n)", 3.0 * d.tau_gm_ratio, "-");
  row("I_T / I_n", d.inertia_ratio, "-");
  return s;
}

std::string equilibria_text(const Case& c, const SpinAnalysis& a) {
  const double spin_ratio = a.spin_ratio;
  const double w = a.omega_n;
  const double damping_gain = a.damping_gain;
  std::string s = case_header(c);
  auto n_text = [](const Eigen::Vector3d& n) {
    return fmt::format("({:+.5f}, {:+.5f}, {:+.5f})", n.x(), n.y(), n.z());
  };
  if (!a.method.closed_form()) {
    s += fmt::format("spin omega_no/omega_o = {} (omega_no = {:.10g} rad/s): {} equilibria\n", spin_ratio, w,
                     a.equilibria.size());
    s += fmt::format("closed form not applicable: {}\n", a.method.reason);
    s += fmt::format(
        "stability: numerical (eigenvalues of the damped linearization, k_d = {} N m s/rad; Hessian of V_2 as a check)\n",
        damping_gain);
    s += fmt::format("  {:<16} {:>4} {:>11} {:>11}  {:<34} {:>14} {:>14}  {}\n", "type", "cosb", "beta[rad]",
                     "phi[rad]", "n_L (r, v, o)", "minHess[N m]", "maxRe/w_o", "verdict");
    for (const auto& entry : a.equilibria) {
      const numeric::NumericalEquilibrium& e = *entry.numerical;
      s += fmt::format("  {:<16} {:>4} {:>11.6f} {:>11.6f}  {:<34} {:>+14.4e} {:>+14.4e}  {}{}\n",
                       e.type ? equilibria::type_id(*e.type) : "unclassified",
                       e.cos_beta_sign > 0 ? "+" : (e.cos_beta_sign < 0 ? "-" : "0"), e.beta, e.phi, n_text(e.n_L),
                       e.hessian.min_eigenvalue, e.eigen.max_real_part, equilibria::verdict_label(e.eigen.verdict),
                       e.hessian.verdict == e.eigen.verdict ? "" : " (Hessian disagrees)");
    }
    return s;
  }
  const bool verify = a.verified;
  // The table lists the closed-form equilibria in their own order (Eqs. 28-31).
  const auto& set = a.closed_form;
  const std::optional<numeric::SpinComparison>& cmp = a.comparison;
  s += fmt::format("spin omega_no/omega_o = {} (omega_no = {:.10g} rad/s): {} equilibria\n", spin_ratio, w, set.size());
  s += "stability: closed form, Eqs. (57)-(64), for the damped system (Eq. 66)\n";
  if (verify)
    s += fmt::format("numerical check: Hessian of V_2 and eigenvalues with k_d = {} N m s/rad\n", damping_gain);
  s += fmt::format("  {:<16} {:>4} {:>11} {:>11}  {:<34} {:<26} {}\n", "type", "cosb", "beta[rad]", "phi[rad]",
                   "n_L (r, v, o)", "margins [N m]", "verdict");
  for (const auto& e : set) {
    const std::string sign = e.cos_beta_sign > 0 ? "+" : (e.cos_beta_sign < 0 ? "-" : "0");
    const std::string m =
        fmt::format("{} {:+.3e}, {} {:+.3e}", e.margins.conditions[0].id, e.margins.conditions[0].value,
                    e.margins.conditions[1].id, e.margins.conditions[1].value);
    std::string check;
    if (cmp) {
      const auto it = std::find_if(cmp->matched.begin(), cmp->matched.end(), [&](const auto& x) {
        return x.closed.type == e.type && x.closed.cos_beta_sign == e.cos_beta_sign;
      });
      check =
          it == cmp->matched.end()
              ? "  | numerical: NOT FOUND"
              : fmt::format("  | Hessian {} ({:+.3e}), eigen {} ({:+.3e}){}",
                            equilibria::verdict_label(it->numeric.hessian.verdict), it->numeric.hessian.min_eigenvalue,
                            equilibria::verdict_label(it->numeric.eigen.verdict), it->numeric.eigen.max_real_part,
                            it->verdicts_agree ? "" : (it->marginal ? " marginal" : " DISAGREE"));
    }
    s += fmt::format("  {:<16} {:>4} {:>11.6f} {:>11.6f}  {:<34} {:<26} {}{}\n", equilibria::type_id(e.type), sign,
                     e.beta, e.phi, n_text(e.n_L), m, equilibria::verdict_label(e.margins.verdict), check);
  }
  if (cmp) {
    for (const auto& e : cmp->numeric_only) {
      s += fmt::format("  numerical only: n_L = {} (no closed-form equilibrium there)\n", n_text(e.n_L));
    }
  }
  return s;
}

std::string verification_text(const numeric::VerificationTotals& t) {
  std::string s = "verification (closed form vs numerical roots, Hessian, eigenvalues):\n";
  s += fmt::format("  spins {}, closed-form equilibria {}, numerical {}, matched {}\n", t.spins, t.closed_equilibria,
                   t.numeric_equilibria, t.matched);
  s += fmt::format("  closed-form only {}, numerical only {}, max location error {:.3e} rad\n", t.closed_only,
                   t.numeric_only, t.max_location_error);
  s += fmt::format("  verdicts compared {}, all three agree {}, marginal (excluded) {}, disagreements {}\n",
                   t.verdicts_compared, t.verdicts_agree, t.marginal, t.disagreements);
  return s;
}

std::string verification_summary_text(const VerificationResult& r) {
  std::string s = verification_text(r.totals);
  for (const auto& f : r.failures) s += "disagreement: " + verification_failure_json(f).dump() + '\n';
  s += r.all_agree() ? "verification: all agree\n" : "verification: DISAGREEMENT (exit status 1)\n";
  return s;
}

std::string bifurcation_summary_text(const Case& c, const BifurcationResult& result) {
  if (!result.closed_form) {
    return fmt::format("closed forms not applicable ({}); numerical engine: {} spins\n", result.method.reason,
                       result.spin_ratios.size());
  }
  const auto& k = c.coefficients;
  const std::vector<double>& grid = result.spin_ratios;
  const ClosedFormBranches& cf = *result.closed_form;
  const double w_o = k.orbit_rate;
  std::string s = case_header(c);
  s += fmt::format("grid: {} spins, omega_no/omega_o from {} to {}\n", grid.size(), grid.front(), grid.back());
  s += "type III branches (closed form, Eqs. 28-31; stability Eqs. 62-64, damped):\n";
  s += fmt::format("  {:<14} {:>4} {:>6} {:>24}  {}\n", "type", "cosb", "eq.", "exists for spin ratio in", "verdict");
  for (const auto& b : cf.branches) {
    const std::string interval = b.degenerate || !(b.spin_lo < b.spin_hi)
                                     ? std::string("(never)")
                                     : fmt::format("({:.6f}, {:.6f})", b.spin_lo / w_o, b.spin_hi / w_o);
    s += fmt::format("  {:<14} {:>4} {:>6} {:>24}  {}\n", equilibria::type_id(b.type), b.cos_beta_sign > 0 ? "+" : "-",
                     b.end_equation, interval, equilibria::verdict_label(b.margins.verdict));
  }
  const auto& th = cf.type_i_thresholds;
  s += fmt::format("I.A stable for omega_no/omega_o > {:.6f} ({}); I.B stable for < {:.6f} ({})\n",
                   th.i_a_stable_above / w_o, th.i_a_binding, th.i_b_stable_below / w_o, th.i_b_binding);
  const auto& r = cf.type_iii_range;
  s += fmt::format("only the two type I equilibria exist above {:.6f} and below {:.6f}\n", r.max_spin / w_o,
                   r.min_spin / w_o);
  return s;
}

}  // namespace sailcone::output
