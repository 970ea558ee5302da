#include "sailcone/output/simulation_output.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"

namespace sailcone::output {

namespace {
const char* torque_names[] = {"aero", "solar", "gravity", "spin", "damping", "potential"};
std::array<Eigen::Vector3d, 6> torques(const sim::Snapshot& s) {
  return {s.tau_aero_L, s.tau_solar_L, s.tau_gravity_L, s.tau_spin_L, s.tau_damping_L, s.tau_potential_L};
}
}  // namespace

void write_trajectory_csv(std::ostream& out, const sim::Trajectory& tr) {
  out << "t_orbits,beta_rad,phi_rad,n_r,n_v,n_o,omega_n_rad_s";
  for (const char* n : torque_names) out << fmt::format(",tau_{0}_r_Nm,tau_{0}_v_Nm,tau_{0}_o_Nm", n);
  out << '\n';
  for (const auto& s : tr.samples) {
    const auto& sn = s.snapshot;
    out << fmt::format("{},{},{},{},{},{},{}", s.t_orbits, s.beta, s.phi, sn.n_L.x(), sn.n_L.y(), sn.n_L.z(),
                       sn.omega_n);
    for (const auto& t : torques(sn)) out << fmt::format(",{},{},{}", t.x(), t.y(), t.z());
    out << '\n';
  }
}

void write_trajectory_json(std::ostream& out, const config::SimulationSpec& spec, const sim::Trajectory& tr) {
  ojson j = document_header("sailcone.trajectory");
  j["case"] = case_json(spec.c);
  j["gain_convention"] = control::gain_convention;
  j["units"] = {{"t_orbits", "orbits"}, {"beta", "rad"},
                {"phi", "rad"},         {"n_L", "unit vector in L (r, v, o)"},
                {"omega_n", "rad/s"},   {"torques", "N m in L (r, v, o)"}};
  j["rhs_calls"] = tr.rhs_calls;
  check_finite(j, "trajectory.json");
  std::string head = j.dump(2);
  head.resize(head.size() - 2);
  out << head << ",\n  \"samples\": [\n";
  for (std::size_t i = 0; i < tr.samples.size(); ++i) {
    const auto& s = tr.samples[i];
    ojson r;
    r["t_orbits"] = s.t_orbits;
    r["beta"] = s.beta;
    r["phi"] = s.phi;
    r["n_L"] = {s.snapshot.n_L.x(), s.snapshot.n_L.y(), s.snapshot.n_L.z()};
    r["omega_n"] = s.snapshot.omega_n;
    const auto ts = torques(s.snapshot);
    for (std::size_t t = 0; t < ts.size(); ++t)
      r[std::string("tau_") + torque_names[t]] = {ts[t].x(), ts[t].y(), ts[t].z()};
    check_finite(r, "trajectory.json samples");
    out << "    " << r.dump() << (i + 1 < tr.samples.size() ? ",\n" : "\n");
  }
  out << "  ]\n}\n";
}

ojson metrics_document(const config::SimulationSpec& spec, const sim::RunMetrics& m) {
  ojson j = document_header("sailcone.simulation_metrics");
  j["gain_convention"] = control::gain_convention;
  j["units"] = {{"angles", "rad"}, {"orbit", "orbits"}, {"torque", "N m"}, {"frequency", "cycles per orbit"}};
  j["reference_L"] = {spec.metrics.reference_L.x(), spec.metrics.reference_L.y(), spec.metrics.reference_L.z()};
  j["reference_given"] = spec.reference_given;
  ojson settle = ojson::array();
  for (const auto& s : m.settle)
    settle.push_back({{"tolerance", s.tolerance}, {"orbit", s.orbit ? ojson(*s.orbit) : ojson(nullptr)}});
  j["settle"] = settle;
  j["final_beta"] = m.final_beta;
  j["final_phi"] = m.final_phi;
  j["final_pointing_error"] = m.final_error;
  j["reached"] = {
      {"equilibrium", m.reached},
      {"stable", m.reached_is_stable},
      {"equilibria_exist", m.equilibria_exist},
      {"nearest", m.nearest.empty() ? ojson(nullptr) : ojson(m.nearest)},
      {"distance", m.equilibria_exist ? ojson(m.reached_distance) : ojson(nullptr)},
      {"method", m.equilibria_exist ? "numerical engine at the final spin (with the control potential when on); "
                                      "reached when within 0.05 rad"
                                    : "none: with the sun off the orbit normal no equilibrium exists (the "
                                      "response is orbit-periodic: sailcone periodic)"}};
  j["steady"] = {{"window_orbits", spec.metrics.last_orbits},
                 {"mean_pointing_error", m.steady_mean_error},
                 {"ripple_peak_to_peak", m.steady_ripple}};
  j["control_torque"] = {
      {"peak", m.peak_control_torque},
      {"mean", m.mean_control_torque},
      {"dominant_frequency", m.steady_oscillation ? ojson(m.control_dominant_frequency) : ojson(nullptr)}};
  j["steady_oscillation"] = m.steady_oscillation;
  j["environment_torque_peak"] = m.peak_environment_torque;
  j["environment_torque_mean"] = m.mean_environment_torque;
  // Like with like: the two means over the same steady window.
  j["steady_torques"] = {{"window_orbits", spec.metrics.last_orbits},
                         {"control_mean", m.steady_control_torque},
                         {"environment_mean", m.steady_environment_torque},
                         {"control_to_environment", m.steady_environment_torque > 0.0
                                                        ? ojson(m.steady_control_torque / m.steady_environment_torque)
                                                        : ojson(nullptr)}};
  j["energy_drift"] = {
      {"value", m.energy_drift},
      {"relative_to", "omega_o^2 I_n"},
      {"conserved", m.energy_conserved},
      {"note",
       "V of Eq. (53) is conserved only without damping, spin or potential control and with the sun on the orbit normal"}};
  j["rhs_calls"] = m.rhs_calls;
  return j;
}

std::string metrics_text(const sim::RunMetrics& m) {
  constexpr double d = constants::deg_per_rad;
  std::string s = fmt::format("final beta = {:.6f} rad, phi = {:.6f} rad; ", m.final_beta, m.final_phi);
  if (!m.equilibria_exist) {
    s += fmt::format(
        "no equilibrium exists (the sun is off the orbit normal; the response is orbit-periodic: "
        "sailcone periodic); {:.4f} deg from the reference at the end\n",
        m.final_error * d);
  } else if (m.reached != "none") {
    s += fmt::format("reached {} ({}, {:.2e} rad away)\n", m.reached, m.reached_is_stable ? "stable" : "not stable",
                     m.reached_distance);
  } else if (!m.nearest.empty()) {
    s += fmt::format("reached no equilibrium (the nearest, {}, is {:.4f} deg away)\n", m.nearest,
                     m.reached_distance * d);
  } else {
    s += "reached no equilibrium (none found at the final spin)\n";
  }
  for (const auto& st : m.settle) {
    s += st.orbit ? fmt::format("  within {:.3f} deg from orbit {:.3f} on\n", st.tolerance * d, *st.orbit)
                  : fmt::format("  never stays within {:.3f} deg\n", st.tolerance * d);
  }
  s += fmt::format(
      "steady error {:.4f} deg mean, {:.4f} deg peak-to-peak; control torque peak {:.3e} N m, mean {:.3e} N m",
      m.steady_mean_error * d, m.steady_ripple * d, m.peak_control_torque, m.mean_control_torque);
  if (m.steady_oscillation) s += fmt::format(", dominant {:.2f} cycles/orbit", m.control_dominant_frequency);
  if (m.energy_conserved)
    s += fmt::format("; V (Eq. 53, conserved here) drifts by {:.2e} omega_o^2 I_n", m.energy_drift);
  s += fmt::format("; {} rhs calls\n", m.rhs_calls);
  s +=
      fmt::format("steady torques (means over the window): control {:.3e} N m, environment {:.3e} N m (ratio {:.2f})\n",
                  m.steady_control_torque, m.steady_environment_torque,
                  m.steady_environment_torque > 0.0 ? m.steady_control_torque / m.steady_environment_torque : 0.0);
  return s;
}

namespace {
ojson statistics_json(const std::optional<sim::SampleStatistics>& s) {
  if (!s) return nullptr;
  return {{"mean", s->mean}, {"sd", s->sd},   {"min", s->min}, {"p05", s->p05},
          {"p50", s->p50},   {"p95", s->p95}, {"max", s->max}, {"count", s->count}};
}
}  // namespace

ojson monte_carlo_document(const config::SimulationSpec& spec, const MonteCarloRun& run) {
  const sim::MonteCarloSpec& mc = run.spec;
  const sim::MonteCarloResult& r = run.result;
  const sim::MonteCarloStatistics& st = run.statistics;
  ojson j = document_header("sailcone.monte_carlo");
  j["case"] = case_json(spec.c);
  j["gain_convention"] = control::gain_convention;
  j["runs"] = mc.runs;
  j["seed"] = mc.seed;
  j["threads"] = r.threads;
  j["target_tolerance"] = mc.target_tolerance;
  j["share_reached_target"] = r.share_reached;
  j["rhs_calls"] = r.rhs_calls;
  j["units"] = {{"angles", "rad"}, {"orbit", "orbits"}, {"torque", "N m"}};
  // Normal draws are truncated to the range the simulation key accepts; say where.
  ojson truncated = ojson::object();
  const std::pair<const char*, const std::optional<sim::Distribution>*> drawn[] = {
      {"initial_beta", &mc.initial_beta},
      {"initial_phi", &mc.initial_phi},
      {"spin_setpoint_error", &mc.spin_setpoint_error},
      {"misalign_rotation", &mc.misalign_rotation},
      {"misalign_tilt", &mc.misalign_tilt},
      {"sun_offset", &mc.sun_offset}};
  for (const auto& [name, dist] : drawn) {
    if (*dist && (*dist)->kind == sim::DistributionKind::normal) {
      truncated[name] = {{"mean", (*dist)->a}, {"sd", (*dist)->b}, {"truncated_to", {(*dist)->lower, (*dist)->upper}}};
    }
  }
  if (!truncated.empty()) j["normal_draws_truncated"] = truncated;
  ojson d;
  d["final_error"] = statistics_json(st.final_error);
  d["final_beta"] = statistics_json(st.final_beta);
  d["steady_mean_error"] = statistics_json(st.steady_mean_error);
  d["steady_ripple"] = statistics_json(st.steady_ripple);
  d["peak_control_torque"] = statistics_json(st.peak_control_torque);
  d["mean_control_torque"] = statistics_json(st.mean_control_torque);
  for (const auto& s : st.settle) {
    d[fmt::format("settle_orbit_{:.3g}_deg", s.tolerance * 180.0 / constants::pi)] = {
        {"distribution", statistics_json(s.orbit)}, {"never", s.never}};
  }
  j["distributions"] = std::move(d);
  ojson runs = ojson::array();
  for (const auto& x : r.runs) {
    runs.push_back({{"initial_beta", x.initial_beta},
                    {"initial_phi", x.initial_phi},
                    {"spin_setpoint_error", x.imperfections.spin_setpoint_error},
                    {"misalign_rotation", x.imperfections.misalign_rotation},
                    {"misalign_tilt", x.imperfections.misalign_tilt},
                    {"sun_offset", x.imperfections.sun_offset},
                    {"final_error", x.final_error},
                    {"reached_target", x.reached_target},
                    {"reached", x.metrics.reached}});
  }
  j["run_records"] = std::move(runs);
  return j;
}

std::string monte_carlo_text(const sim::MonteCarloResult& r, const sim::MonteCarloSpec& mc) {
  return fmt::format(
      "monte carlo: {} runs on {} threads, {:.1f} % within {:.3f} deg of the reference at the end; {} rhs calls\n",
      r.runs.size(), r.threads, 100.0 * r.share_reached, mc.target_tolerance * 180.0 / constants::pi, r.rhs_calls);
}

std::string monte_carlo_text(const MonteCarloRun& run) {
  constexpr double d = constants::deg_per_rad;
  std::string s = monte_carlo_text(run.result, run.spec);
  const sim::MonteCarloStatistics& st = run.statistics;
  auto line = [&](const char* name, const std::optional<sim::SampleStatistics>& x, double scale, const char* unit,
                  const char* format) {
    if (!x) return;
    s += fmt::format(
        "  {:<22} p05 {} p50 {} p95 {} max {} {}\n", name, fmt::format(fmt::runtime(format), x->p05 * scale),
        fmt::format(fmt::runtime(format), x->p50 * scale), fmt::format(fmt::runtime(format), x->p95 * scale),
        fmt::format(fmt::runtime(format), x->max * scale), unit);
  };
  line("final pointing error", st.final_error, d, "deg", "{:.4f}");
  line("steady ripple (p-p)", st.steady_ripple, d, "deg", "{:.4f}");
  line("peak control torque", st.peak_control_torque, 1.0, "N m", "{:.3e}");
  for (const auto& x : st.settle) {
    const std::string name = fmt::format("settle within {:.3g} deg", x.tolerance * d);
    if (x.orbit) {
      line(name.c_str(), x.orbit, 1.0, fmt::format("orbits (never: {} of {})", x.never, run.result.runs.size()).c_str(),
           "{:.2f}");
    } else {
      s += fmt::format("  {:<22} no run stays within it\n", name);
    }
  }
  return s;
}

void write_monte_carlo_csv(std::ostream& out, const MonteCarloRun& run) {
  out << "run,initial_beta_rad,initial_phi_rad,sun_offset_rad,misalign_rotation_rad,misalign_tilt_rad,spin_setpoint_error,"
         "final_error_rad,reached_target,steady_mean_error_rad,steady_ripple_rad,peak_control_torque_N_m,"
         "mean_control_torque_N_m";
  const auto& runs = run.result.runs;
  if (!runs.empty()) {
    for (const auto& st : runs.front().metrics.settle)
      out << fmt::format(",settle_orbit_{:g}deg", st.tolerance * constants::deg_per_rad);
  }
  out << "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const sim::MonteCarloRun& r = runs[i];
    const sim::Imperfections& im = r.imperfections;
    out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}", i, r.initial_beta, r.initial_phi, im.sun_offset,
                       im.misalign_rotation, im.misalign_tilt, im.spin_setpoint_error, r.final_error,
                       r.reached_target ? 1 : 0, r.metrics.steady_mean_error, r.metrics.steady_ripple,
                       r.metrics.peak_control_torque, r.metrics.mean_control_torque);
    for (const auto& st : r.metrics.settle) out << (st.orbit ? fmt::format(",{}", *st.orbit) : std::string(","));
    out << "\n";
  }
}

}  // namespace sailcone::output
