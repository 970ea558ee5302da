#include "sailcone/api/equilibrium_diagram.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "sailcone/config/equilibrium_id.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/linear/state_space.hpp"
#include "sailcone/numeric/sphere_roots.hpp"
#include "sailcone/numeric/verification.hpp"
#include "sailcone/periodic/forced_system.hpp"

namespace sailcone {

namespace {

constexpr double max_diagram_step = 0.02;  ///< [-] a diagram's resolution: about 1 deg of n
const Eigen::Vector3d o_L{0.0, 0.0, 1.0};  ///< [-] the orbit normal in L (r, v, o)

}  // namespace

numeric::EquilibriumProblem equilibrium_problem(const config::SimulationSpec& spec) {
  const sim::Plant& plant = spec.plant;
  if (!linear::autonomous(plant)) {
    throw input_error(fmt::format(
        "simulation.imperfections.sun_offset_deg: all_branches traces equilibria, which need the sun on (or against) "
        "the orbit normal on a circular orbit of constant density (got {} deg); the forced case has periodic responses "
        "(continue_response follows one of them)",
        plant.imperfections.sun_offset * constants::deg_per_rad));
  }
  if (plant.imperfections.misalign_rotation != 0.0 || plant.imperfections.misalign_tilt != 0.0) {
    throw input_error(fmt::format(
        "simulation.imperfections.misalign_rotation_deg: all_branches needs torques from a potential, so no "
        "misalignment (must be 0, got rotation {} deg, tilt {} deg); continue_response follows one "
        "response of the misaligned case",
        plant.imperfections.misalign_rotation * constants::deg_per_rad,
        plant.imperfections.misalign_tilt * constants::deg_per_rad));
  }
  const periodic::ForcedSystem system(plant);  // refuses an asymmetric body, naming the key
  numeric::EquilibriumProblem p;
  p.coefficients = system.coefficients();
  const sim::Controls& c = plant.controls;
  p.omega_n = system.spin_controlled() ? c.spin_setpoint * (1.0 + plant.imperfections.spin_setpoint_error)
                                       : spec.initial_spin_ratio * p.coefficients.orbit_rate;
  p.torque_source = model::environment_potential(p.coefficients, system.sun_L(0.0));
  p.kink_names[model::aero_term] = "n.v";
  p.kink_names[model::solar_term] = "n.s";
  if (c.potential_gain > 0.0) {
    p.kink_names[p.torque_source.count] = "n.n_o";
    const model::PotentialTerm t = control::control_term(c.target_L, c.potential_gain);
    p.torque_source.add(t.kind, t.axis_L, t.gain);
  }
  p.potential = p.torque_source;
  const double w_o = p.coefficients.orbit_rate;
  p.potential.add(model::TermKind::quadratic, o_L, w_o * w_o * p.coefficients.inertia_transverse);
  p.potential.add(model::TermKind::linear, o_L, -w_o * p.omega_n * p.coefficients.inertia_normal);
  p.damping_gain = c.damping_gain > 0.0 ? c.damping_gain : numeric::default_damping_gain;
  return p;
}

std::string equilibrium_id_of(const Eigen::Vector3d& n_L) {
  const auto type = numeric::classify_normal(n_L, 1e-7);
  if (!type) return "other";
  const int sign = n_L.dot(o_L) > 0.0 ? +1 : -1;
  return equilibria::signed_type_id(*type, sign);
}

EquilibriumDiagramResult continue_all_branches(const config::SimulationDocument& config,
                                               const ContinuationOptions& options) {
  options.validate();
  const config::SimulationFamily family = config.family(options.parameter);
  const numeric::ProblemAt problem = [&family](double value) { return equilibrium_problem(family(value)); };
  const numeric::EquilibriumProblem p0 = problem(options.from);
  (void)problem(options.to);  // both ends through the config's validation

  std::vector<Eigen::Vector3d> starts;
  EquilibriumDiagramResult r;
  r.parameter = options.parameter;
  r.from = options.from;
  r.to = options.to;
  std::vector<std::string> all_ids;
  const auto roots = numeric::find_equilibria(p0.potential, {}, p0.coefficients.torque_scale());
  for (const numeric::SphereRoot& root : roots) all_ids.push_back(equilibrium_id_of(root.n_L));
  std::optional<config::EquilibriumId> want;
  if (!options.start.empty()) want = config::parse_equilibrium_id(options.start, "start");
  for (std::size_t i = 0; i < roots.size(); ++i) {
    if (want) {
      const auto type = numeric::classify_normal(roots[i].n_L, 1e-7);
      const int sign = roots[i].n_L.dot(o_L) > 0.0 ? +1 : -1;
      if (!type || *type != want->type || (want->cos_beta_sign != 0 && want->cos_beta_sign != sign)) continue;
    }
    starts.push_back(roots[i].n_L);
    r.starts.push_back(all_ids[i]);
  }
  if (starts.empty()) {
    throw input_error(fmt::format("start: no equilibrium '{}' at {} = {}; the equilibria there: {}",
                                  options.start.substr(0, 200), options.parameter, options.from,
                                  all_ids.empty() ? std::string("none") : fmt::format("{}", fmt::join(all_ids, ", "))));
  }
  numeric::EquilibriumBranchOptions bo;
  bo.from = options.from;
  bo.to = options.to;
  bo.max_points = options.max_points;
  bo.max_step = std::min(options.max_step, max_diagram_step);
  bo.min_step = 1e-9;
  if (options.progress) {
    bo.progress = [&options](std::size_t done, std::size_t known) {
      options.progress(std::min<std::size_t>(999, 1000 * done / std::max<std::size_t>(known, 1)), 1000);
    };
  }
  r.diagram = numeric::trace_equilibrium_branches(problem, starts, bo);
  if (options.progress) options.progress(1000, 1000);
  for (const numeric::EquilibriumBranch& b : r.diagram.branches) {
    std::vector<std::string> ids;
    std::vector<std::string> seq;
    for (const numeric::EquilibriumBranchPoint& pt : b.points) {
      ids.push_back(equilibrium_id_of(pt.n_L));
      if (!pt.event && (seq.empty() || seq.back() != ids.back())) seq.push_back(ids.back());
    }
    if (seq.empty() && !ids.empty()) seq.push_back(ids.front());
    r.labels.push_back(fmt::format("{}", fmt::join(seq, " / ")));
    r.ids.push_back(std::move(ids));
  }
  return r;
}

}  // namespace sailcone
