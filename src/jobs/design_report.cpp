#include "sailcone/jobs/design_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/api/min_gain_analysis.hpp"
#include "sailcone/api/simulation_run.hpp"
#include "sailcone/config/case_config.hpp"
#include "sailcone/config/json_reader.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/trade_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/jobs/trade_study.hpp"
#include "sailcone/model/cone_clock.hpp"
#include "sailcone/output/html_report.hpp"
#include "sailcone/output/io_error.hpp"
#include "sailcone/output/simulation_output.hpp"
#include "sailcone/output/trade_output.hpp"
#include "sailcone/plot/bifurcation_plot.hpp"
#include "sailcone/plot/min_gain_plot.hpp"
#include "sailcone/plot/simulation_plot.hpp"
#include "sailcone/plot/trade_maps.hpp"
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
};

ReportConfig read_report_config(const std::string& file) {
  const json j = config::read_json_file(file, "FILE");
  if (!j.is_object()) throw input_error(fmt::format("FILE: '{}' must hold a JSON object", file));
  json case_part = j;
  case_part.erase("simulation");
  case_part.erase("trade");
  ReportConfig r{config::parse_case(case_part, file), std::nullopt, std::nullopt};
  if (j.contains("simulation")) {
    json s = j;
    s.erase("trade");
    r.simulation = config::parse_simulation(s, file);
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
                  std::vector<std::string>& files) {
  const Case& c = rc.c;
  h.section("Minimum stabilizing potential gain");
  if (c.sun != model::SunDirection::orbit_normal) {
    h.paragraph("The closed-form k_min (Sec. V.C) assumes the sun along the orbit normal; this case is outside it.");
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

void simulation_section(output::HtmlReport& h, config::SimulationSpec spec, const std::filesystem::path& dir,
                        std::vector<std::string>& files) {
  h.section("Acquisition simulation");
  (void)check_simulation_cost(spec);
  const SimulationResult r = simulate(spec);
  spec.metrics = r.metrics_options;
  plot::write_simulation_plots(r.trajectory, spec.c.description, plot::simulation_plot_options(r.metrics_options), dir);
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
  const std::string text = output::trade_summary_text(tc, *r.summary, *r.profile);
  std::istringstream lines(text);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back({line});
  h.table({"summary (as printed by sailcone trade)"}, rows);
  for (const char* m : {"stability_map", "k_min_map", "km_per_day_map", "target_km_per_day_map", "season_stable_map",
                        "season_raise_rate_map", "torque_ratios"}) {
    if (std::find(maps.begin(), maps.end(), m) == maps.end()) continue;
    h.figure(read_text(o.out_dir / (std::string(m) + ".svg")), std::string(m) + " (trade/" + m + ".svg)");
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
  h.paragraph(
      fmt::format("Config: {}. Generated by sailcone {}; every figure is inlined, nothing is fetched. The "
                  "model and its corrections to the paper: docs/explanation/model.md and docs/corrections.md.",
                  config_file, version()));
  case_section(h, rc.c);
  bifurcation_section(h, rc.c, dir, options.bifurcation_points, out.files);
  gain_section(h, rc, dir, options.bifurcation_points, out.files);
  if (rc.simulation) {
    out.simulation = true;
    simulation_section(h, *rc.simulation, dir, out.files);
  } else {
    h.section("Acquisition simulation");
    h.paragraph("The config has no simulation section: add one (sailcone init simulation shows the keys).");
  }
  if (rc.trade) {
    out.trade = true;
    trade_section(h, *rc.trade, dir, options.threads, options.resume, out.files);
  }
  out.figures = h.figures();
  output::write_file_atomically(dir / "report.html", h.html());
  out.files.push_back("report.html");
  return out;
}

}  // namespace sailcone::jobs
