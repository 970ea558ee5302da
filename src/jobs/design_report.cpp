#include "sailcone/jobs/design_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/api/min_damping.hpp"
#include "sailcone/api/min_gain_analysis.hpp"
#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/api/season_analysis.hpp"
#include "sailcone/api/simulation_run.hpp"
#include "sailcone/config/case_config.hpp"
#include "sailcone/config/json_reader.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/config/trade_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/internal/sha256.hpp"
#include "sailcone/jobs/trade_study.hpp"
#include "sailcone/model/cone_clock.hpp"
#include "sailcone/output/html_report.hpp"
#include "sailcone/output/io_error.hpp"
#include "sailcone/output/min_damping_output.hpp"
#include "sailcone/output/periodic_output.hpp"
#include "sailcone/output/season_output.hpp"
#include "sailcone/output/simulation_output.hpp"
#include "sailcone/output/trade_output.hpp"
#include "sailcone/plot/bifurcation_plot.hpp"
#include "sailcone/plot/min_damping_plot.hpp"
#include "sailcone/plot/min_gain_plot.hpp"
#include "sailcone/plot/monte_carlo_plot.hpp"
#include "sailcone/plot/periodic_plot.hpp"
#include "sailcone/plot/season_plot.hpp"
#include "sailcone/plot/simulation_plot.hpp"
#include "sailcone/plot/trade_maps.hpp"
#include "sailcone/sim/metrics.hpp"
#include "sailcone/trade/design_point.hpp"
#include "sailcone/version.hpp"

namespace sailcone::jobs {

namespace {

using nlohmann::json;

/// The config's parts: the case alone, and with each optional section.
struct ReportConfig {
  Case c;
  std::optional<config::SimulationSpec> simulation;
  std::optional<config::TradeConfig> trade;
  json simulation_json;  ///< the config without its trade section (the minimum damping reads it)
};

ReportConfig read_report_config(const std::string& file) {
  const json j = config::read_json_file(file, "FILE");
  if (!j.is_object()) throw input_error(fmt::format("FILE: '{}' must hold a JSON object", file));
  json case_part = j;
  case_part.erase("simulation");
  case_part.erase("trade");
  ReportConfig r{config::parse_case(case_part, file), std::nullopt, std::nullopt, json()};
  if (j.contains("simulation")) {
    json s = j;
    s.erase("trade");
    r.simulation = config::parse_simulation(s, file);
    r.simulation_json = std::move(s);
  }
  if (j.contains("trade")) {
    json t = j;
    t.erase("simulation");
    r.trade = config::parse_trade(t, file);
  }
  return r;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw output::io_error(fmt::format("cannot read '{}'", p.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string num(double v, int digits = 6) {
  return fmt::format("{:.{}g}", v, digits);
}

std::string signed_id(const Equilibrium& e) {
  return e.type ? equilibria::signed_type_id(*e.type, e.cos_beta_sign) : std::string("unclassified");
}

/// What the verdict line says, gathered from the sections as they run: each later engine that
/// answers for the design (the simulation, then the periodic responses, then the season)
/// refines the one before.
struct Verdict {
  std::string target;                 ///< the target in words, empty without one
  std::optional<double> k_n;          ///< [N m/rad] the design's potential gain
  std::optional<double> k_min;        ///< [N m/rad] the target's minimum stabilizing gain
  std::optional<bool> stable;         ///< the design at its target
  std::string stable_source;          ///< which engine said so
  std::optional<double> worst_error;  ///< [rad] the worst pointing error found
  std::string worst_source;
};

std::string verdict_text(const Verdict& v) {
  std::string out = "Verdict: ";
  if (v.target.empty()) {
    out +=
        "the config sets no control target (a simulation with potential control, or a trade target), so no "
        "stabilizing margin is judged";
  } else {
    out += fmt::format("target {}: {}", v.target,
                       !v.stable ? std::string("not judged")
                                 : (*v.stable ? "STABLE" : "NOT STABLE") + std::string(" (") + v.stable_source + ")");
    if (v.k_min) {
      if (v.k_n && *v.k_n > 0.0) {
        out += fmt::format("; k_n = {} N m/rad against k_min = {} N m/rad", num(*v.k_n, 4), num(*v.k_min, 4));
        out += *v.k_min > 0.0 ? fmt::format(" (margin k_n / k_min = {})", num(*v.k_n / *v.k_min, 3))
                              : std::string(" (stable without control: k_min = 0)");
      } else {
        out += fmt::format("; k_min = {} N m/rad (the config sets no potential gain)", num(*v.k_min, 4));
      }
    }
  }
  if (v.worst_error)
    out += fmt::format("; worst pointing error {} deg ({})", num(*v.worst_error * constants::deg_per_rad, 4),
                       v.worst_source);
  return out + ".";
}

/// The date the report is made, "YYYY-MM-DD HH:MM UTC": now, or SOURCE_DATE_EPOCH's when that
/// is set (the reproducible-builds convention: a report made twice is then the same bytes).
std::string report_date() {
  std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  if (const char* e = std::getenv("SOURCE_DATE_EPOCH"); e && *e) {
    char* stop = nullptr;
    const long long v = std::strtoll(e, &stop, 10);
    if (stop && *stop == '\0' && v >= 0) t = static_cast<std::time_t>(v);
  }
  std::tm utc{};
  gmtime_r(&t, &utc);
  return fmt::format("{:04}-{:02}-{:02} {:02}:{:02} UTC", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday, utc.tm_hour,
                     utc.tm_min);
}

/// A command's printed summary as a one-column table, a line a row: the report shows what the
/// command would print, in the same words.
void printed_table(output::HtmlReport& h, const std::string& heading, const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) rows.push_back({line});
  h.table({heading}, rows);
}

void case_section(output::HtmlReport& h, const Case& c) {
  const model::Coefficients& k = c.coefficients;
  h.section("The case and its coefficients");
  if (!c.description.empty()) h.paragraph(c.description);
  h.paragraph(fmt::format("Coefficients from the {} form of the config ({}); sun direction: {}.",
                          model::source_label(c.source), c.origin, model::sun_direction_label(c.sun)));
  // The diagram and k_min below are the closed forms': say what they answer for a real orbit.
  if (const auto note = model::closed_form_scope_note(c)) h.paragraph("Scope: " + *note + ".");
  std::vector<std::vector<std::string>> rows;
  if (c.design) {
    const model::Design& d = *c.design;
    rows.push_back({"sail area", "A_s", num(d.sailcraft.sail_area), "m^2", "input"});
    rows.push_back({"sail mass", "m_sail", num(d.sailcraft.sail_mass), "kg", "input"});
    rows.push_back({"bus mass", "m_bus", num(d.sailcraft.bus_mass), "kg", "input"});
    rows.push_back({"c.p.-c.m. offset", "r_c", num(d.sailcraft.cm_offset), "m", "input"});
    rows.push_back({"drag coefficient", "C_D", num(d.sailcraft.drag_coefficient), "-", "input"});
    rows.push_back({"specular fraction", "f_s", num(d.sailcraft.specular_fraction), "-", "input"});
    rows.push_back({"altitude", "h", num(d.orbit.altitude / 1e3), "km", "input (circular orbit)"});
    rows.push_back({"density", "rho", num(d.environment.density), "kg/m^3",
                    d.environment.density_explicit ? "input" : "atmosphere model at the altitude"});
  }
  rows.push_back({"aerodynamic moment coefficient", "tau_am", num(k.tau_am), "N m", "Eq. (17)"});
  rows.push_back({"solar moment coefficient", "tau_sm", num(k.tau_sm), "N m", "Eq. (19)"});
  rows.push_back({"gravity-gradient coefficient", "tau_gm", num(k.tau_gm()), "N m", "Eq. (24)"});
  rows.push_back({"moment of inertia, normal", "I_n", num(k.inertia_normal), "kg m^2", "plate + bus, or input"});
  rows.push_back(
      {"moment of inertia, transverse", "I_T", num(k.inertia_transverse), "kg m^2", "plate + bus, or input"});
  rows.push_back({"orbit rate", "omega_o", num(k.orbit_rate), "rad/s", "sqrt(mu / a^3)"});
  rows.push_back({"tau_am / (omega_o^2 I_n)", "", num(k.tau_am / k.torque_scale(), 4), "-", "ratio"});
  rows.push_back({"tau_sm / (omega_o^2 I_n)", "", num(k.tau_sm / k.torque_scale(), 4), "-", "ratio"});
  rows.push_back({"3 tau_gm / (omega_o^2 I_n)", "", num(3.0 * k.tau_gm() / k.torque_scale(), 4), "-", "ratio"});
  h.table({"quantity", "symbol", "value", "unit", "source"}, rows);
}

void bifurcation_section(output::HtmlReport& h, const Case& c, const std::filesystem::path& dir, std::size_t points,
                         std::vector<std::string>& files) {
  BifurcationOptions o;
  o.points = points;
  const BifurcationResult r = bifurcation(c, o);
  plot::write_bifurcation_plot(c, r, {}, dir / "bifurcation.png", dir / "bifurcation.svg");
  files.insert(files.end(), {"bifurcation.png", "bifurcation.svg"});
  h.section("Equilibria against spin");
  const bool closed = r.closed_form.has_value();
  h.paragraph(
      fmt::format("Every equilibrium of the sail normal for inertial spins omega_no/omega_o from {} to {} "
                  "({} grid points), {}; the verdicts are for the damped system (k_d = {} N m s/rad).",
                  num(r.spin_ratio_min, 4), num(r.spin_ratio_max, 4), r.spin_ratios.size(),
                  closed ? "from the closed forms (Eqs. 28-31; stability Eqs. 57-64)"
                         : "from the numerical engine (roots on the sphere, eigenvalues of the damped linearization)",
                  num(r.damping_gain, 3)));
  h.figure(read_text(dir / "bifurcation.svg"),
           "Fig. 4 of the paper for this case: stable branches black, unstable gray.");
  // The stable set per spin interval: consecutive grid spins with the same stable equilibria.
  std::vector<std::vector<std::string>> rows;
  std::string current;
  double from = r.spin_ratios.front(), last = from;
  const auto flush = [&](double to) { rows.push_back({num(from, 4), num(to, 4), current.empty() ? "none" : current}); };
  for (std::size_t i = 0; i < r.spin_ratios.size(); ++i) {
    const SpinAnalysis s = r.spin(i);
    std::set<std::string> ids;
    for (const Equilibrium& e : s.equilibria) {
      if (e.stable()) ids.insert(signed_id(e));
    }
    std::string set;
    for (const std::string& id : ids) set += (set.empty() ? "" : ", ") + id;
    if (i == 0) current = set;
    if (set != current) {
      flush(last);
      from = r.spin_ratios[i];
      current = set;
    }
    last = r.spin_ratios[i];
  }
  flush(last);
  h.paragraph(
      fmt::format("Stable equilibria per spin interval (the ends are grid spins, {} apart; the exact "
                  "births, deaths and stability changes are in bifurcation.json):",
                  num((r.spin_ratio_max - r.spin_ratio_min) / static_cast<double>(points - 1), 3)));
  h.table({"omega_no/omega_o from [-]", "to [-]", "stable (damped)"}, rows);
}

std::optional<control::TargetSpec> report_target(const ReportConfig& rc) {
  if (rc.simulation && rc.simulation->plant.controls.potential_gain > 0.0) {
    const auto [beta, phi] = model::cone_and_clock(rc.simulation->plant.controls.target_L);
    control::TargetSpec t;
    t.beta = beta;
    t.phi = phi;
    return t;
  }
  if (rc.trade && rc.trade->spec.target_type) {
    control::TargetSpec t;
    t.type = *rc.trade->spec.target_type;
    const trade::DesignPoint p = trade::design_point(rc.trade->spec, 0);
    if (p.target_beta) t.beta = *p.target_beta;
    return t;
  }
  return std::nullopt;
}

void gain_section(output::HtmlReport& h, const ReportConfig& rc, const std::filesystem::path& dir, std::size_t points,
                  std::vector<std::string>& files, Verdict& verdict) {
  const Case& c = rc.c;
  h.section("Minimum stabilizing potential gain");
  if (c.sun != model::SunDirection::orbit_normal) {
    h.paragraph("The closed-form k_min (Sec. V.C) assumes the sun along the orbit normal; this case is outside it.");
    if (const auto t = report_target(rc)) {
      if (t->beta && t->phi)
        verdict.target = fmt::format("beta = {} deg, phi = {} deg", num(*t->beta * constants::deg_per_rad, 4),
                                     num(*t->phi * constants::deg_per_rad, 4));
      if (rc.simulation) verdict.k_n = rc.simulation->plant.controls.potential_gain;
    }
    return;
  }
  const double half = default_half_range(c.coefficients);
  const std::vector<double> grid = equilibria::spin_ratio_grid(-half, half, points);
  const std::optional<control::TargetSpec> target = report_target(rc);
  std::vector<control::BranchGainCurve> branches;
  plot::MinGainPlotOptions po;
  po.title = c.description;
  if (target) {
    MinGainOptions o;
    o.target = *target;
    o.branch_spin_ratios = grid;
    const MinGainAnalysis a = min_gain(c, o);
    branches = a.branches;
    const control::MinGainResult& m = a.result;
    const control::Target& t = m.target;
    verdict.target = t.description;
    verdict.k_min = m.k_min;
    if (rc.simulation) {
      verdict.k_n = rc.simulation->plant.controls.potential_gain;
      verdict.stable = *verdict.k_n > m.k_min;
      verdict.stable_source = "closed form: k_n above k_min";
    }
    po.target = plot::min_gain_plot_target(m, c.coefficients.orbit_rate);
    h.paragraph(fmt::format(
        "The chosen target ({}): {}.",
        rc.simulation ? "the simulation's potential-control target" : "the trade study's target at its first point",
        t.description));
    std::vector<std::vector<std::string>> rows;
    rows.push_back({"k_min (the answer)", num(m.k_min), "N m/rad",
                    m.method == "closed_form" ? "closed form, Eqs. (57)-(64) with Eq. (70)" : "numerical"});
    if (m.k_min_closed)
      rows.push_back({"k_min, closed form", num(*m.k_min_closed), "N m/rad",
                      "binding condition " + (m.binding.empty() ? std::string("none") : m.binding)});
    rows.push_back({"k_min, Hessian of V", num(m.k_min_hessian), "N m/rad", "numerical: Hessian positive definite"});
    rows.push_back({"k_min, damped eigenvalues", num(m.k_min_eigen), "N m/rad",
                    fmt::format("numerical: every Re < 0, k_d = {} N m s/rad", num(a.damping_gain, 3))});
    rows.push_back({"target spin omega_no/omega_o", num(t.omega_n / c.coefficients.orbit_rate), "-", "Eqs. (28)-(30)"});
    h.table({"quantity", "value", "unit", "method"}, rows);
    h.paragraph(m.agree ? "The three determinations agree to 1e-6 relative."
                        : "The determinations disagree: see sailcone min-gain --json.");
  } else {
    branches = control::min_gain_along_branches(c.coefficients, grid);
    h.paragraph(
        "The config chooses no target (a simulation with potential control, or a trade target): k_min is "
        "shown along every branch only.");
  }
  plot::write_min_gain_plot(branches, plot::GainAbscissa::spin_ratio, po, dir / "min_gain_spin.png",
                            dir / "min_gain_spin.svg");
  files.insert(files.end(), {"min_gain_spin.png", "min_gain_spin.svg"});
  h.figure(read_text(dir / "min_gain_spin.svg"),
           "k_min (Eq. 70's k_n) along every branch, closed form; branches stable without control in the strip below.");
}

/// Runs the acquisition simulation; returns whether its equilibria exist (false: the motion is
/// forced, its responses orbit-periodic).
bool simulation_section(output::HtmlReport& h, config::SimulationSpec spec, const std::filesystem::path& dir,
                        std::vector<std::string>& files, Verdict& verdict) {
  h.section("Acquisition simulation");
  (void)check_simulation_cost(spec);
  const SimulationResult r = simulate(spec);
  spec.metrics = r.metrics_options;
  const plot::SimulationPlotOptions plot_options = plot::simulation_plot_options(r.metrics_options);
  plot::write_simulation_plots(r.trajectory, spec.c.description, plot_options, dir);
  files.insert(files.end(),
               {"path.png", "path.svg", "pointing_error.png", "pointing_error.svg", "torques.png", "torques.svg"});
  const sim::RunMetrics& m = r.metrics;
  h.paragraph(
      fmt::format("The full nonlinear attitude (Eq. 1) with the torques of Eqs. (17), (19), (21) and the "
                  "controls of Eqs. (65), (66), (70), integrated over {} orbits (relative tolerance {}). "
                  "Pointing error: the angle between the sail normal and the metrics' reference.",
                  num(spec.integration.duration_orbits, 4), num(spec.integration.relative_tolerance, 2)));
  std::vector<std::vector<std::string>> rows;
  for (const sim::SettleTime& st : m.settle) {
    rows.push_back({fmt::format("settles within {} deg", num(st.tolerance * constants::deg_per_rad, 3)),
                    st.orbit ? num(*st.orbit, 4) : std::string("never"), "orbits",
                    "from then on the error stays within"});
  }
  rows.push_back({"final pointing error", num(m.final_error * constants::deg_per_rad, 5), "deg", "at the end"});
  rows.push_back({"steady mean error", num(m.steady_mean_error * constants::deg_per_rad, 5), "deg",
                  fmt::format("over the last {} orbits", num(spec.metrics.last_orbits, 3))});
  rows.push_back(
      {"steady ripple", num(m.steady_ripple * constants::deg_per_rad, 5), "deg", "peak to peak, same window"});
  rows.push_back({"peak control torque", num(m.peak_control_torque, 4), "N m", "|Eqs. 65 + 66 + 70|"});
  rows.push_back({"steady control torque", num(m.steady_control_torque, 4), "N m", "mean over the window"});
  rows.push_back({"steady environmental torque", num(m.steady_environment_torque, 4), "N m",
                  "mean |Eqs. 17 + 19 + 21|, same window"});
  rows.push_back({"equilibrium reached",
                  m.equilibria_exist ? m.reached : std::string("none exists (sun off the normal)"), "",
                  m.equilibria_exist ? "numerical engine at the final spin" : "the response is orbit-periodic"});
  h.table({"quantity", "value", "unit", "method"}, rows);
  h.figure(read_text(dir / "pointing_error.svg"),
           "Pointing error against time, with the settle tolerances and the steady window.");
  h.figure(read_text(dir / "path.svg"), "Path of the sail normal in L (azimuthal view from the orbit normal).");
  h.figure(read_text(dir / "torques.svg"), "Environmental and control torques against time.");
  // The worst error once settled: the largest over the steady window.
  const std::vector<double> err = sim::pointing_errors(r.trajectory, plot_options.reference_L);
  const double t_end = r.trajectory.samples.back().t_orbits;
  double worst = 0.0;
  for (std::size_t i = 0; i < err.size(); ++i) {
    if (r.trajectory.samples[i].t_orbits >= t_end - spec.metrics.last_orbits && std::isfinite(err[i]))
      worst = std::max(worst, err[i]);
  }
  verdict.worst_error = worst;
  verdict.worst_source =
      fmt::format("simulation, the largest over its last {} orbits", num(spec.metrics.last_orbits, 3));
  if (m.equilibria_exist && verdict.stable.has_value() && !verdict.target.empty()) {
    // The closed form judged the target; the simulation confirms or not that it settles there.
    verdict.stable_source += m.reached_is_stable ? ", and the simulation settles on a stable equilibrium"
                                                 : ", but the simulation does not settle on a stable equilibrium";
  }
  return m.equilibria_exist;
}

void periodic_section(output::HtmlReport& h, const config::SimulationSpec& spec, const std::filesystem::path& dir,
                      std::vector<std::string>& files, Verdict& verdict) {
  h.section("Periodic responses (the sun off the normal)");
  h.paragraph(
      "With the sun off the orbit normal no equilibrium exists: the attitude settles on orbit-periodic responses. "
      "Each is found by multiple shooting from the unperturbed equilibria continued in the perturbation (and from "
      "the simulation's end state), and judged by its Floquet multipliers (stable: every |mu| < 1).");
  try {
    (void)periodic::ForcedSystem(spec.plant);
  } catch (const std::invalid_argument& e) {
    h.paragraph(std::string("Not computed: ") + e.what());
    return;
  }
  const PeriodicAnalysis a = periodic_responses(spec, {});
  printed_table(h, "periodic responses (as printed by sailcone periodic)", output::periodic_text(a));
  if (a.responses.empty()) return;
  plot::write_periodic_plots(a, spec.c.description, dir);
  files.insert(files.end(), {"periodic_path.png", "periodic_path.svg", "periodic_error.png", "periodic_error.svg"});
  h.figure(read_text(dir / "periodic_path.svg"),
           "The periodic responses' paths of the sail normal over one orbit, zoomed on the one the simulation "
           "settles on, with the reference the pointing error is measured from.");
  h.figure(read_text(dir / "periodic_error.svg"), "Pointing error over one period of that response.");
  for (const PeriodicResponse& r : a.responses) {
    if (std::find(r.found_from.begin(), r.found_from.end(), "simulation end state") == r.found_from.end()) continue;
    verdict.stable = r.orbit.verdict == equilibria::Verdict::stable;
    verdict.stable_source = fmt::format("Floquet: the response the simulation settles on, largest |mu| = {}",
                                        num(r.orbit.max_multiplier_modulus, 4));
    verdict.worst_error = r.pointing_error_max;
    verdict.worst_source = "its largest over one period";
  }
}

void season_section(output::HtmlReport& h, const config::SimulationSpec& spec, const std::filesystem::path& dir,
                    std::vector<std::string>& files, Verdict& verdict) {
  h.section("The season");
  SeasonOptions o;
  o.step_days = 30.0;  // a review's overview; `sailcone season` gives every day
  o = resolved_season_dates(spec, o);
  const SeasonAnalysis a = season_sweep(spec, o);
  h.paragraph(
      "The orbit is placed among the seasons: the response the simulation settles on, continued from date to date "
      "over a year (a date every 30 days; `sailcone season --step-days 1` for every day), with the sun, the node "
      "(J2) and the eclipse of each date.");
  printed_table(h, "season (as printed by sailcone season)", output::season_text(a));
  plot::write_season_plot(a, spec.c.description, dir);
  files.insert(files.end(), {"season.png", "season.svg"});
  h.figure(read_text(dir / "season.svg"),
           "Over the year: the sun's angle to the orbit normal and the eclipse, the pointing error of the response, "
           "and the orbit-averaged raising rate.");
  const season::SeasonWorst w = season::season_worst(a);
  if (w.dates_found > 0) {
    double worst = 0.0;
    for (const season::SeasonRecord& r : a.records) {
      if (r.found) worst = std::max(worst, r.pointing_error_max);
    }
    verdict.worst_error = worst;
    verdict.worst_source = fmt::format("the season's worst date, {} dates", a.records.size());
    if (verdict.stable.has_value() || !verdict.target.empty()) {
      verdict.stable = w.dates_stable == w.dates_found && w.dates_found == a.records.size();
      verdict.stable_source = fmt::format("{}, stable at {} of {} dates",
                                          a.quasi_periodic ? "the tori's normal Lyapunov exponents" : "Floquet",
                                          w.dates_stable, a.records.size());
    }
  }
}

void monte_carlo_section(output::HtmlReport& h, const config::SimulationSpec& spec, const std::filesystem::path& dir,
                         unsigned threads, std::vector<std::string>& files) {
  h.section("Monte Carlo");
  MonteCarloOptions o;
  o.threads = threads;
  const MonteCarloRun r = monte_carlo(spec, o);
  h.paragraph(
      "The simulation run again from the config's distributions of the initial state and the "
      "imperfections (simulation.monte_carlo): the spread of the settle times and of the steady error.");
  printed_table(h, "Monte Carlo (as printed by sailcone simulate --monte-carlo)", output::monte_carlo_text(r));
  plot::write_monte_carlo_plot(r, spec.c.description, dir / "monte_carlo.png", dir / "monte_carlo.svg");
  files.insert(files.end(), {"monte_carlo.png", "monte_carlo.svg"});
  h.figure(read_text(dir / "monte_carlo.svg"),
           "The runs' empirical distributions: the share settled against time, the steady error, the peak control "
           "torque.");
}

void min_damping_section(output::HtmlReport& h, const ReportConfig& rc, const std::string& file,
                         const std::filesystem::path& dir, std::vector<std::string>& files) {
  h.section("Minimum damping gain");
  h.paragraph(
      "The least damping gain k_d at which the target's response stays stable with the config's misalignment: the "
      "response continued in k_d from ten times the design's value down, to where it loses stability (a Hopf, "
      "Neimark-Sacker, period-doubling or fold point).");
  const config::SimulationDocument doc(rc.simulation_json, file);
  MinDampingResult r;
  try {
    (void)periodic::ForcedSystem(rc.simulation->plant);
    r = minimum_damping_gain(doc, {});
  } catch (const std::invalid_argument& e) {
    h.paragraph(std::string("Not computed: ") + e.what());
    return;
  }
  printed_table(h, "minimum damping (as printed by sailcone min-damping)", output::min_damping_text(r));
  plot::write_min_damping_plot(r, rc.simulation->c.description, dir);
  files.insert(files.end(), {"min_damping.png", "min_damping.svg"});
  h.figure(read_text(dir / "min_damping.svg"),
           "The target's largest Floquet multiplier modulus against k_d, with k_d,min and the design's k_d.");
}

void assumptions_section(output::HtmlReport& h, const ReportConfig& rc) {
  const Case& c = rc.c;
  h.section("Assumptions");
  h.paragraph(fmt::format(
      "The closed forms (the equilibria, Eqs. 28-31; their stability, Eqs. 57-64; k_min, Eq. 70) take a flat, "
      "axisymmetric sail spinning about its normal at a constant inertial spin, in a circular orbit, with the "
      "sun along the orbit normal, the aerodynamic (Eq. 17), solar (Eq. 19) and gravity-gradient (Eq. 24) "
      "moments with the coefficients of the table above, and the damped system's linearization. {}",
      c.sun == model::SunDirection::orbit_normal
          ? "This case's sun is along the orbit normal: they apply."
          : "This case's sun is not along the orbit normal: they answer only the idealization, and the numerical "
            "engine's answers stand."));
  h.paragraph(
      "The numerical engine solves the same torque balance without the closed forms' algebra: equilibria as roots on "
      "the sphere, stability from the eigenvalues of the damped linearization, with one-sided Jacobians where the "
      "torques have kinks (n.v = 0 and n.s = 0, where a face of the plate turns away from the flow or the sun).");
  if (rc.simulation) {
    const config::SimulationSpec& s = *rc.simulation;
    h.paragraph(fmt::format(
        "The simulation integrates the full rigid-body attitude (Eq. 1) with the same torques and the controls "
        "of Eqs. (65), (66) and (70), relative tolerance {}; {}. Periodic responses, the season and the minimum "
        "damping use the same model, judged by Floquet multipliers.",
        num(s.integration.relative_tolerance, 2),
        c.design && !c.design->environment.density_explicit ? "the density comes from the atmosphere model"
                                                            : "the density is held at its given value"));
  }
}

/// What each trade figure shows, for its caption.
std::string map_caption(std::string_view m) {
  if (m == "stability_map")
    return "Stability regions over the map's two axes: each design's best stable orbit-raising equilibrium "
           "without control, lighter where it lowers the orbit.";
  if (m == "k_min_map") return "The target's minimum stabilizing gain k_min over the map (log scale), with contours.";
  if (m == "km_per_day_map") return "The best uncontrolled raising rate over the map, white at 0 km/day.";
  if (m == "target_km_per_day_map")
    return "The target's raising rate over the map, blue where it raises the orbit, vermillion where it lowers it.";
  if (m == "season_stable_map") return "The target's verdict at each design's worst date of the season.";
  if (m == "season_raise_rate_map") return "The target's raising rate at each design's worst date of the season.";
  return "The three environmental moment coefficients against altitude, with their crossovers.";
}

void trade_section(output::HtmlReport& h, const config::TradeConfig& tc, const std::filesystem::path& dir,
                   unsigned threads, bool resume, std::vector<std::string>& files) {
  h.section("Trade study");
  TradeStudyOptions o;
  o.out_dir = dir / "trade";
  o.threads = threads;
  // The report's own subdirectory: the report's refusal covered it. A resumed report goes on
  // from the points its killed run journalled (trade/points.jsonl.partial).
  o.resume = resume;
  o.force = !resume;
  const TradeStudyResult r = trade_study(tc, o);
  const std::vector<std::string> maps = plot::write_trade_plots(tc, *r.summary, *r.profile, o.out_dir);
  std::vector<std::string> written{"points.jsonl", "points.csv", "summary.json"};
  for (const std::string& m : maps) written.insert(written.end(), {m + ".png", m + ".svg"});
  for (const std::string& f : written) files.push_back("trade/" + f);
  h.paragraph(
      fmt::format("{} design points (closed forms where they apply); the maps are the slice where every "
                  "other swept axis is at its first value. Every point is in trade/points.csv.",
                  r.total));
  printed_table(h, "summary (as printed by sailcone trade)", output::trade_summary_text(tc, *r.summary, *r.profile));
  for (const char* m : {"stability_map", "k_min_map", "km_per_day_map", "target_km_per_day_map", "season_stable_map",
                        "season_raise_rate_map", "torque_ratios"}) {
    if (std::find(maps.begin(), maps.end(), m) == maps.end()) continue;
    h.figure(read_text(o.out_dir / (std::string(m) + ".svg")), map_caption(m));
  }
}

}  // namespace

void DesignReportOptions::validate() const {
  if (bifurcation_points < 2 || bifurcation_points > 100'000) {
    throw input_error(fmt::format("points: must be in [2, 100000], got {}", bifurcation_points));
  }
  if (threads > 1024) throw input_error(fmt::format("threads: must be in [1, 1024], got {}", threads));
}

const std::vector<const char*>& design_report_outputs() {
  static const std::vector<const char*> names{"report.html", "bifurcation.png", "bifurcation.svg", "min_gain_spin.png",
                                              "min_gain_spin.svg"};
  return names;
}

void check_design_report_config(const std::string& config_file) {
  (void)read_report_config(config_file);
}

DesignReportResult write_design_report(const std::string& config_file, const std::filesystem::path& dir,
                                       const DesignReportOptions& options) {
  options.validate();
  const ReportConfig rc = read_report_config(config_file);
  DesignReportResult out;
  output::HtmlReport h(rc.c.description.empty()
                           ? "sailcone design report"
                           : "sailcone design report: " + rc.c.description.substr(0, rc.c.description.find(':')));
  h.paragraph(fmt::format(
      "Config: {} (SHA-256 {}). Made {} by sailcone {}; every figure is inlined, nothing is fetched. Lawrence and "
      "Whorton, Solar Sail Dynamics and Coning Control in Circular Orbits (J. Guidance, Control, and Dynamics): the "
      "equation numbers below are the paper's.",
      config_file, output::sha256_file_hex(config_file), report_date(), version()));
  // The sections that run, for the progress callback.
  const config::SimulationSpec* sim = rc.simulation ? &*rc.simulation : nullptr;
  const bool placed = sim && sim->c.design && sim->c.design->orbit.placement;
  const bool damping = sim && sim->plant.controls.damping_gain > 0.0 && sim->plant.controls.potential_gain > 0.0;
  const std::size_t total =
      3 + (sim ? 2 : 0) + (placed ? 1 : 0) + (sim && sim->monte_carlo ? 1 : 0) + (damping ? 1 : 0) + (rc.trade ? 1 : 0);
  std::size_t done = 0;
  const auto step = [&] {
    if (options.progress) options.progress(done, total);
    ++done;
  };
  Verdict verdict;
  step();
  case_section(h, rc.c);
  assumptions_section(h, rc);
  bifurcation_section(h, rc.c, dir, options.bifurcation_points, out.files);
  step();
  gain_section(h, rc, dir, options.bifurcation_points, out.files, verdict);
  step();
  if (sim) {
    out.simulation = true;
    const bool equilibria = simulation_section(h, *sim, dir, out.files, verdict);
    step();
    if (!equilibria) periodic_section(h, *sim, dir, out.files, verdict);
    step();
    if (placed) {
      season_section(h, *sim, dir, out.files, verdict);
      step();
    }
    if (sim->monte_carlo) {
      monte_carlo_section(h, *sim, dir, options.threads, out.files);
      step();
    }
    if (damping) {
      min_damping_section(h, rc, config_file, dir, out.files);
      step();
    }
  } else {
    h.section("Acquisition simulation");
    h.paragraph("The config has no simulation section: add one (sailcone init simulation shows the keys).");
  }
  if (rc.trade) {
    out.trade = true;
    trade_section(h, *rc.trade, dir, options.threads, options.resume, out.files);
    step();
  }
  if (options.progress) options.progress(total, total);
  h.verdict(verdict_text(verdict));
  h.section("Documentation");
  h.paragraph("The pages behind this report, installed with sailcone (" SAILCONE_DOC_DIR "):");
  const std::string docs = "file://" SAILCONE_DOC_DIR "/";
  h.links({{"The model and its torques", docs + "explanation/model.md"},
           {"The corrections to the paper's text", docs + "corrections.md"},
           {"Closed form and numerical engine", docs + "explanation/closed-form-and-numerical.md"},
           {"Periodic responses and Floquet stability", docs + "explanation/periodic.md"},
           {"The mission geometry and the seasons", docs + "explanation/mission-geometry.md"},
           {"Validation against the paper", docs + "explanation/validation.md"},
           {"Every output file and field", docs + "reference/outputs.md"}});
  out.figures = h.figures();
  output::write_file_atomically(dir / "report.html", h.html());
  out.files.push_back("report.html");
  return out;
}

}  // namespace sailcone::jobs
