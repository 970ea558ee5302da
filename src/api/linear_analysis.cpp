#include "sailcone/api/linear_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "sailcone/config/equilibrium_id.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/model/cone_clock.hpp"
#include "sailcone/numeric/stability.hpp"
#include "sailcone/numeric/verification.hpp"
#include "sailcone/periodic/forced_system.hpp"

namespace sailcone {

namespace {

struct Candidate {
  std::string id;
  std::optional<equilibria::EquilibriumType> type;
  int cos_beta_sign = 0;
  linear::OperatingPoint op;
  std::string branch;
};

struct Equilibria {
  sim::Plant plant;  ///< with the spin set point moved when a spin was asked
  double omega_n = 0.0;
  std::vector<Candidate> candidates;
};

std::string branch_label(const model::Branch& b) {
  std::string s;
  for (std::size_t i : {model::aero_term, model::solar_term}) {
    if (b.sign[i] == 0) continue;
    if (!s.empty()) s += ", ";
    s += fmt::format("{} {} 0 side", i == model::aero_term ? "n.v" : "n.s", b.sign[i] > 0 ? ">" : "<");
  }
  return s;
}

void check_spin_ratio(const std::optional<double>& spin_ratio) {
  if (spin_ratio && !(std::isfinite(*spin_ratio) && std::abs(*spin_ratio) <= 1e6)) {
    throw input_error(fmt::format("spin_ratio: must be a finite omega_n/omega_o in [-1e6, 1e6], got {}", *spin_ratio));
  }
}

/// Every equilibrium of the controlled plant at the spin, refined with the misalignment.
Equilibria find_equilibria(const config::SimulationSpec& spec, const std::optional<double>& spin_ratio) {
  const periodic::ForcedSystem system(spec.plant);  // refuses a tilt or an asymmetric body, naming the key
  if (!linear::autonomous(spec.plant)) {
    throw input_error(fmt::format(
        "simulation.imperfections.sun_offset_deg: equilibria and their linear models need the sun on (or against) the "
        "orbit normal on a circular orbit of constant density (got {} deg); the forced case has periodic responses",
        spec.plant.imperfections.sun_offset * constants::deg_per_rad));
  }
  Equilibria out;
  out.plant = spec.plant;
  const model::Coefficients& k = system.coefficients();
  const double w_o = k.orbit_rate;
  sim::Controls& c = out.plant.controls;
  const double err = out.plant.imperfections.spin_setpoint_error;
  if (system.spin_controlled()) {
    if (spin_ratio) c.spin_setpoint = *spin_ratio * w_o / (1.0 + err);
    out.omega_n = c.spin_setpoint * (1.0 + err);
  } else {
    out.omega_n = spin_ratio.value_or(spec.initial_spin_ratio) * w_o;
  }
  std::vector<model::PotentialTerm> control;
  if (c.potential_gain > 0.0) control.push_back(control::control_term(c.target_L, c.potential_gain));
  const model::SunDirection sun = out.plant.imperfections.sun_offset == 0.0 ? model::SunDirection::orbit_normal
                                                                            : model::SunDirection::anti_orbit_normal;
  const double k_d = c.damping_gain > 0.0 ? c.damping_gain : numeric::default_damping_gain;
  const model::Potential env = model::environment_potential(k, system.sun_L(0.0));
  for (const numeric::NumericalEquilibrium& e : numeric::numerical_equilibria(k, sun, out.omega_n, k_d, {}, control)) {
    linear::OperatingPoint op{e.n_L, out.omega_n, {}};
    // The engine's equilibria have no misalignment; the rotated control torque moves them.
    if (!linear::refine_operating_point(out.plant, op)) continue;
    const std::string id = e.type ? equilibria::signed_type_id(*e.type, e.cos_beta_sign)
                                  : fmt::format("equilibrium at beta = {:.4f}, phi = {:.4f} rad", e.beta, e.phi);
    const std::vector<model::Branch> branches = numeric::kink_branches(env, op.n_L);
    for (const model::Branch& b : branches) {
      Candidate cand{id, e.type, e.cos_beta_sign, op, branches.size() > 1 ? branch_label(b) : ""};
      cand.op.branch = b;
      out.candidates.push_back(std::move(cand));
    }
  }
  return out;
}

/// The candidates matching an id; throws naming `target` with the ids that exist.
std::vector<std::size_t> select(const std::vector<Candidate>& cands, const std::string& text) {
  const config::EquilibriumId want = config::parse_equilibrium_id(text, "target");
  std::vector<std::size_t> hit;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (cands[i].type == want.type && (want.cos_beta_sign == 0 || want.cos_beta_sign == cands[i].cos_beta_sign)) {
      hit.push_back(i);
    }
  }
  std::vector<std::string> ids;
  for (const Candidate& c : cands) {
    if (std::find(ids.begin(), ids.end(), c.id) == ids.end()) ids.push_back(c.id);
  }
  const std::string list = ids.empty() ? "none" : fmt::format("{}", fmt::join(ids, ", "));
  if (hit.empty()) {
    throw input_error(
        fmt::format("target: no equilibrium '{}' at this spin; the equilibria are: {}", text.substr(0, 200), list));
  }
  // Two different normals for one id (a type without its sign): ask for the sign.
  for (std::size_t i : hit) {
    if ((cands[i].op.n_L - cands[hit.front()].op.n_L).norm() > 1e-9) {
      throw input_error(
          fmt::format("target: '{}' names more than one equilibrium; add the sign of cos beta "
                      "(the equilibria are: {})",
                      text.substr(0, 200), list));
    }
  }
  return hit;
}

equilibria::Verdict verdict_of(const linear::StateSpace& s) {
  const double a = linear::spectral_abscissa(s.A);
  const double tol = std::max(numeric::eigen_marginal_tolerance * s.orbit_rate,
                              256.0 * std::numeric_limits<double>::epsilon() * s.A.norm());
  return a < -tol ? equilibria::Verdict::stable
                  : (a > tol ? equilibria::Verdict::unstable : equilibria::Verdict::marginal);
}

}  // namespace

void LinearizeOptions::validate() const {
  check_spin_ratio(spin_ratio);
  if (target) (void)config::parse_equilibrium_id(*target, "target");
  periodic.validate();
}

LinearAnalysis linearize(const config::SimulationSpec& spec, const LinearizeOptions& options) {
  options.validate();
  LinearAnalysis out;
  const periodic::ForcedSystem system(spec.plant);
  out.orbit_rate = system.coefficients().orbit_rate;
  out.autonomous = linear::autonomous(spec.plant);
  if (!out.autonomous) {
    if (options.target) {
      throw input_error(
          "target: the sun is off the orbit normal (or the orbit eccentric), so there are no equilibria to name; the "
          "periodic responses are reported by index");
    }
    if (options.spin_ratio && !system.spin_controlled()) {
      throw input_error(
          "spin_ratio: the forced case's responses start from the config's spin; set "
          "simulation.initial.spin_ratio instead");
    }
    const PeriodicAnalysis p = periodic_responses(spec, options.periodic);
    for (std::size_t i = 0; i < p.responses.size(); ++i) {
      LinearResponse r;
      r.index = i;
      r.continues = p.responses[i].continues;
      r.orbit = p.responses[i].orbit;
      r.modes = linear::floquet_table(r.orbit.multipliers, r.orbit.period, out.orbit_rate);
      out.responses.push_back(std::move(r));
    }
    out.lost = p.lost;
    out.omega_n = spec.plant.controls.spin_gain > 0.0
                      ? spec.plant.controls.spin_setpoint * (1.0 + spec.plant.imperfections.spin_setpoint_error)
                      : spec.initial_spin_ratio * out.orbit_rate;
    return out;
  }
  const Equilibria eq = find_equilibria(spec, options.spin_ratio);
  out.omega_n = eq.omega_n;
  std::vector<std::size_t> chosen;
  if (options.target) {
    chosen = select(eq.candidates, *options.target);
  } else {
    for (std::size_t i = 0; i < eq.candidates.size(); ++i) chosen.push_back(i);
  }
  const sim::Controls& c = eq.plant.controls;
  for (std::size_t i : chosen) {
    const Candidate& cand = eq.candidates[i];
    LinearEquilibrium e;
    e.id = cand.id;
    e.branch = cand.branch;
    std::tie(e.beta, e.phi) = model::cone_and_clock(cand.op.n_L);
    e.model = linear::linearize_plant(eq.plant, cand.op);
    e.modes = linear::modal_table(e.model);
    e.verdict = verdict_of(e.model);
    if (options.margins && e.verdict == equilibria::Verdict::stable) e.margins = linear::loop_margins(e.model);
    e.control_target = c.potential_gain > 0.0 && (cand.op.n_L - c.target_L).norm() < 1e-3;
    out.equilibria.push_back(std::move(e));
  }
  if (!out.equilibria.empty()) {
    out.primary = 0;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < out.equilibria.size(); ++i) {
      const double d = (out.equilibria[i].model.n_L - c.target_L).norm();
      if (out.equilibria[i].control_target && d < nearest) {
        nearest = d;
        out.primary = i;
      }
    }
  }
  return out;
}

RootLocusAnalysis root_locus(const config::SimulationSpec& spec, const RootLocusRequest& request) {
  request.validate();
  check_spin_ratio(request.spin_ratio);
  if (request.target) (void)config::parse_equilibrium_id(*request.target, "target");
  const Equilibria eq = find_equilibria(spec, request.spin_ratio);
  std::optional<std::size_t> pick;
  if (request.target) {
    pick = select(eq.candidates, *request.target).front();
  } else {
    const sim::Controls& c = eq.plant.controls;
    if (c.potential_gain > 0.0) {
      for (std::size_t i = 0; i < eq.candidates.size(); ++i) {
        if ((eq.candidates[i].op.n_L - c.target_L).norm() < 1e-3) pick = i;
      }
    }
    if (!pick) {
      std::vector<std::string> ids;
      for (const Candidate& cand : eq.candidates) ids.push_back(cand.id);
      throw input_error(fmt::format(
          "target: name the equilibrium to follow (no control potential target is an equilibrium here); the "
          "equilibria are: {}",
          ids.empty() ? std::string("none") : fmt::format("{}", fmt::join(ids, ", "))));
    }
  }
  RootLocusAnalysis out;
  out.target = eq.candidates[*pick].id;
  if (!eq.candidates[*pick].branch.empty()) out.target += " (" + eq.candidates[*pick].branch + ")";
  out.omega_n = eq.omega_n;
  out.orbit_rate = periodic::ForcedSystem(eq.plant).coefficients().orbit_rate;
  out.locus = linear::root_locus(eq.plant, eq.candidates[*pick].op, request.locus);
  return out;
}

}  // namespace sailcone
