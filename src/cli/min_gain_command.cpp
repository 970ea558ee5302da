// sailcone min-gain: the least stabilizing potential gain for a target (sailcone::min_gain),
// the global picture, the unique-stability search, the robust gain (sailcone::robust_gain)
// and, with --out, k_min along every branch with its plots.
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "sailcone/api/min_gain_analysis.hpp"
#include "sailcone/cli/command.hpp"
#include "sailcone/cli/exit_status.hpp"
#include "sailcone/cli/output_set.hpp"
#include "sailcone/cli/parse.hpp"
#include "sailcone/config/equilibrium_id.hpp"
#include "sailcone/config/json_reader.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/output/control_json.hpp"
#include "sailcone/plot/min_gain_plot.hpp"

namespace sailcone::cli {

namespace {

struct MinGainArgs {
  std::string config;
  std::string target;
  std::string beta;
  std::string phi;
  std::string beta_deg;
  std::string phi_deg;
  std::string spin;
  std::string gain;
  std::string gain_kp;
  std::string unique_min;
  std::string unique_max;
  std::string damping_gain;
  std::string uncertainty;
  std::string pointing_tol;
  std::string spin_min;
  std::string spin_max;
  std::string points = "2001";
  std::string out_dir;
  bool json = false;
};

control::TargetSpec parse_target(const MinGainArgs& a) {
  control::TargetSpec spec;
  if (!a.target.empty()) {
    const config::EquilibriumId id = config::parse_equilibrium_id(a.target, "--target");
    spec.type = id.type;
    spec.cos_beta_sign = id.cos_beta_sign;
  }
  if (!a.beta.empty() && !a.beta_deg.empty()) throw input_error("--beta-deg: give --beta or --beta-deg, not both");
  if (!a.phi.empty() && !a.phi_deg.empty()) throw input_error("--phi-deg: give --phi or --phi-deg, not both");
  if (!a.beta.empty()) spec.beta = parse_angle("--beta", a.beta);
  if (!a.phi.empty()) spec.phi = parse_angle("--phi", a.phi);
  if (!a.beta_deg.empty()) spec.beta = parse_angle_deg("--beta-deg", a.beta_deg);
  if (!a.phi_deg.empty()) spec.phi = parse_angle_deg("--phi-deg", a.phi_deg);
  if (!a.spin.empty()) spec.spin_ratio = parse_finite("--spin", a.spin);
  return spec;
}

const std::vector<const char*> min_gain_outputs{"min_gain.json",     "min_gain_branches.json", "min_gain_spin.png",
                                                "min_gain_spin.svg", "min_gain_cone.png",      "min_gain_cone.svg"};

/// The command itself; add_min_gain_command's run renames the field of a --beta-deg message.
int run_min_gain(const MinGainArgs& a, const RunContext& ctx, std::ostream& out, std::ostream& err) {
  const Case k = load_config(a.config);
  warn_outside_closed_form_scope(k, err);
  MinGainOptions options;
  options.damping_gain = parse_damping_gain(a.damping_gain);
  if (!a.gain.empty() && !a.gain_kp.empty()) {
    throw input_error("--gain: give the gain once, as --gain (k_n [N m/rad]) or --gain-kp (k_p [N m]), not both");
  }
  if (!a.gain.empty()) options.gain = parse_positive("--gain", a.gain, "N m/rad", true);
  if (!a.gain_kp.empty()) options.gain = control::kn_from_kp(parse_positive("--gain-kp", a.gain_kp, "N m", true));
  if (a.unique_min.empty() != a.unique_max.empty()) {
    throw input_error("--unique-min: give both --unique-min and --unique-max (k_n [N m/rad])");
  }
  if (!a.unique_min.empty()) {
    options.unique_range = {parse_positive("--unique-min", a.unique_min, "N m/rad", false),
                            parse_positive("--unique-max", a.unique_max, "N m/rad", false)};
  }
  if (a.uncertainty.empty() != a.pointing_tol.empty()) {
    throw input_error("--uncertainty: give both --uncertainty FILE and --pointing-tol DEG");
  }
  double tol = 0.0;
  if (!a.pointing_tol.empty()) {
    const double deg = parse_positive("--pointing-tol", a.pointing_tol, "deg", false);
    if (deg >= 180.0) throw input_error(fmt::format("--pointing-tol: must be in (0, 180) deg, got {}", deg));
    tol = deg * constants::pi / 180.0;
  }
  options.target = parse_target(a);
  options.validate();
  // The target is resolved here too, so that a bad one is refused before anything is written.
  const control::Target target = control::resolve_target(k.coefficients, k.sun, options.target);
  std::optional<RobustGainOptions> robust;
  if (!a.uncertainty.empty()) {
    robust = RobustGainOptions{config::load_uncertainty_box(a.uncertainty, k, target.omega_n), tol};
    robust->validate();
  }
  if (!a.out_dir.empty()) {
    const BifurcationOptions g = grid_options(a.spin_min, a.spin_max, a.points);
    g.validate(k);
    const double half = default_half_range(k.coefficients);
    options.branch_spin_ratios =
        equilibria::spin_ratio_grid(g.spin_ratio_min.value_or(-half), g.spin_ratio_max.value_or(half), g.points);
  }
  OutputSet set(a.out_dir, min_gain_outputs, ctx);
  if (ctx.validate_only) return exit_success;
  set.open();

  MinGainAnalysis r = min_gain(k, options);
  if (robust) robust_gain(k, r, *robust);
  const output::ojson doc = output::min_gain_document(k, r);
  if (!a.out_dir.empty()) {
    const std::filesystem::path dir(a.out_dir);
    output::write_file_atomically(dir / "min_gain.json", output::document_text(doc, "min_gain.json"));
    output::write_file_atomically(
        dir / "min_gain_branches.json",
        output::document_text(output::branch_gain_document(k, r.branches), "min_gain_branches.json"));
    plot::MinGainPlotOptions po;
    po.title = k.description;
    po.target = plot::min_gain_plot_target(r.result, k.coefficients.orbit_rate);
    plot::write_min_gain_plot(r.branches, plot::GainAbscissa::spin_ratio, po, dir / "min_gain_spin.png",
                              dir / "min_gain_spin.svg");
    plot::write_min_gain_plot(r.branches, plot::GainAbscissa::cone_angle, po, dir / "min_gain_cone.png",
                              dir / "min_gain_cone.svg");
    set.close();
  }
  if (a.json)
    out << output::document_text(doc, "min_gain");
  else
    out << output::min_gain_text(k, r);
  if (!a.out_dir.empty() && !a.json) {
    out << fmt::format(
        "wrote {}/min_gain.json, min_gain_branches.json, min_gain_spin.png/.svg, min_gain_cone.png/.svg\n", a.out_dir);
  }
  // Numerical and closed form disagreeing on k_min is an analysis failure, said in words.
  return r.failed() ? exit_analysis_failure : exit_success;
}

}  // namespace

Command add_min_gain_command(CLI::App& app, RunContext& ctx) {
  auto a = std::make_shared<MinGainArgs>();
  auto* sub = app.add_subcommand(
      "min-gain", "Minimum stabilizing potential gain k_n (Eq. 70) for a target; robust gain with --uncertainty");
  sub->add_option(
      "--config", a->config,
      "JSON config of the case (docs/reference/config.md#case-config); default: the embedded paper example");
  sub->add_option("--target", a->target, "Equilibrium type, e.g. III.A.2, III.A.2+ (sign of cos beta), I.A, II.A.1");
  sub->add_option("--beta", a->beta,
                  "Cone angle of the target [rad] (the spin then follows from Eqs. 28-30); pi/6, ... exact");
  sub->add_option("--phi", a->phi, "Clock angle [rad] (with --beta: any point of Fig. 3); pi, pi/2, ... exact");
  sub->add_option("--beta-deg", a->beta_deg, "Cone angle of the target [deg] (instead of --beta)");
  sub->add_option("--phi-deg", a->phi_deg, "Clock angle [deg] (instead of --phi)");
  sub->add_option("--spin", a->spin, "Spin omega_no/omega_o (with --target: the type at that spin)");
  sub->add_option("--gain", a->gain, "Gain k_n [N m/rad] for the global picture (default 2 k_min)");
  sub->add_option("--gain-kp", a->gain_kp, "The same gain as k_p of Eq. (68) [N m]; converted, k_n = 2 k_p");
  sub->add_option("--unique-min", a->unique_min,
                  "Search [min, max] k_n for a gain making the target the only stable equilibrium");
  sub->add_option("--unique-max", a->unique_max, "Upper end of that search [N m/rad]");
  sub->add_option("--damping-gain", a->damping_gain,
                  "k_d of Eq. (66) for the eigenvalues [N m s/rad] (default 3e-3, Figs. 5-7)");
  sub->add_option("--uncertainty", a->uncertainty,
                  "JSON box of parameter uncertainty (docs/reference/config.md#uncertainty-box) for the robust gain");
  sub->add_option("--pointing-tol", a->pointing_tol, "Pointing tolerance of the robust gain [deg]");
  sub->add_option("--spin-min", a->spin_min, "Branch plots: lowest omega_no/omega_o");
  sub->add_option("--spin-max", a->spin_max, "Branch plots: highest omega_no/omega_o");
  sub->add_option("--points", a->points, "Branch plots: grid points")->capture_default_str();
  sub->add_option("--out", a->out_dir, "Write min_gain.json, k_min along the branches (JSON, PNG, SVG) here");
  sub->add_flag("--json", a->json, "Print the sailcone.min_gain JSON document");
  sub->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  Command c;
  c.app = sub;
  c.flags = {{"config", "--config"},
             {"target", "--target"},
             {"beta", "--beta"},
             {"phi", "--phi"},
             {"beta_deg", "--beta-deg"},
             {"phi_deg", "--phi-deg"},
             {"spin_ratio", "--spin"},
             {"gain", "--gain"},
             {"unique_min", "--unique-min"},
             {"unique_max", "--unique-max"},
             {"damping_gain", "--damping-gain"},
             {"uncertainty", "--uncertainty"},
             {"pointing_tolerance", "--pointing-tol"},
             {"spin_ratio_min", "--spin-min"},
             {"spin_ratio_max", "--spin-max"},
             {"points", "--points"},
             {"out", "--out"},
             {"force", "--force"}};
  c.run = [a](const RunContext& ctx, std::ostream& out, std::ostream& err) {
    // The library names its field `beta` (radians); given as --beta-deg, the message names that
    // flag instead (its text gives the degrees too).
    try {
      return run_min_gain(*a, ctx, out, err);
    } catch (const input_error& e) {
      const std::string_view what = e.what();
      if (!a->beta_deg.empty() && what.rfind("beta: ", 0) == 0)
        throw input_error(fmt::format("beta_deg: {}", what.substr(6)));
      throw;
    }
  };
  return c;
}

}  // namespace sailcone::cli
