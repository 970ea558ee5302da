#include "sailcone/cli/app.hpp"

#include <charconv>
#include <chrono>
#include <functional>
#include <cstdlib>
#include <memory>
#include <thread>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <limits>
#include <random>

#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/numeric/verification.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/min_gain.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/io/control_json.hpp"
#include "sailcone/io/uncertainty.hpp"
#include "sailcone/plot/min_gain_plot.hpp"
#include "sailcone/io/simulation_config.hpp"
#include "sailcone/io/simulation_output.hpp"
#include "sailcone/plot/simulation_plot.hpp"
#include "sailcone/sim/metrics.hpp"
#include "sailcone/io/atomic_file.hpp"
#include "sailcone/io/config.hpp"
#include "sailcone/io/errors.hpp"
#include "sailcone/io/json_output.hpp"
#include "sailcone/io/text_report.hpp"
#include "sailcone/plot/bifurcation_plot.hpp"
#include "sailcone/version.hpp"
#include "sailcone/io/trade_config.hpp"
#include "sailcone/io/trade_journal.hpp"
#include "sailcone/io/trade_output.hpp"
#include "sailcone/plot/trade_maps.hpp"
#include "sailcone/trade/mpi_transport.hpp"
#include "sailcone/trade/torque_profile.hpp"
#include "sailcone/trade/trade_runner.hpp"

namespace sailcone::cli {

namespace {

constexpr long long max_points = 10'000'000;

io::Case load(const std::string& config_path) {
  return config_path.empty() ? io::default_case() : io::load_case_file(config_path);
}

long long parse_points(const std::string& text) {
  long long v = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || v < 2 || v > max_points) {
    throw std::invalid_argument(
        fmt::format("--points: must be an integer in [2, {}], got '{}'", max_points, text));
  }
  return v;
}

/// Symmetric default range that shows every branch end with a margin: 1.25 times the
/// largest |end| (at least 1.5), rounded up to a multiple of 0.5.
double default_half_range(const model::Coefficients& k) {
  const auto r = equilibria::type_iii_existence_range(k);
  const auto th = equilibria::type_i_thresholds(k);
  double m = 1.5;
  for (double w : {r.max_spin, r.min_spin, th.i_a_stable_above, th.i_b_stable_below}) {
    if (std::isfinite(w)) m = std::max(m, 1.25 * std::abs(w / k.orbit_rate));
  }
  return std::ceil(m * 2.0) / 2.0;
}

/// How a command runs: validate only (for the fuzz target and dry runs), and whether
/// existing outputs may be replaced.
struct RunContext {
  bool validate_only = false;
  bool force = false;
};

/// Refuses to overwrite an existing output unless --force (bad input, exit 2).
void check_outputs(const std::filesystem::path& dir, std::initializer_list<const char*> names, bool force,
                   std::string_view alternative = "choose a new --out directory") {
  if (force) return;
  for (const char* n : names) {
    std::error_code ec;
    if (std::filesystem::exists(dir / n, ec)) {
      throw std::invalid_argument(
          fmt::format("--out: '{}' exists; pass --force to replace it, or {}", (dir / n).string(), alternative));
    }
  }
}

struct BifurcationArgs {
  std::string config;
  std::string spin_min;
  std::string spin_max;
  std::string points = "2001";
  std::string out_dir = "out";
  std::string y_axis = "cos_beta";
  bool verify = false;
  std::string damping_gain;
};

constexpr long long max_verify_points = 100'001;

double parse_damping_gain(const std::string& text) {
  if (text.empty()) return numeric::default_damping_gain;
  const double v = parse_finite_value("--damping-gain", text, "N m s/rad");
  if (!(v > 0.0)) {
    throw std::invalid_argument(fmt::format("--damping-gain: must be > 0 [N m s/rad], got {}", v));
  }
  return v;
}

/// The spin grid from the grid flags (shared by bifurcation and verify).
struct GridArgs {
  double lo;
  double hi;
  long long points;
};
GridArgs parse_grid(const model::Coefficients& k, const std::string& spin_min,
                    const std::string& spin_max, const std::string& points) {
  GridArgs g{};
  g.points = parse_points(points);
  const double half = default_half_range(k);
  g.lo = spin_min.empty() ? -half : parse_finite("--spin-min", spin_min);
  g.hi = spin_max.empty() ? half : parse_finite("--spin-max", spin_max);
  if (!(g.lo < g.hi)) {
    throw std::invalid_argument(fmt::format(
        "--spin-min: must be < --spin-max, got --spin-min {} and --spin-max {}", g.lo, g.hi));
  }
  return g;
}

int run_bifurcation(const BifurcationArgs& a, const RunContext& ctx, std::ostream& out) {
  // Every input is validated before anything is created or written.
  const io::Case c = load(a.config);
  const GridArgs g = parse_grid(c.coefficients, a.spin_min, a.spin_max, a.points);
  const double k_d = parse_damping_gain(a.damping_gain);
  plot::BifurcationPlotOptions opt;
  if (a.y_axis == "beta") opt.y_axis = plot::YAxis::beta;
  else if (a.y_axis != "cos_beta")
    throw std::invalid_argument(fmt::format("--y: must be one of cos_beta, beta, got '{}'", a.y_axis));
  if (a.verify && g.points > max_verify_points) {
    throw std::invalid_argument(fmt::format("--points: with --verify must be an integer in [2, {}], got '{}'",
                                            max_verify_points, a.points));
  }
  const auto app = numeric::closed_form_applicability(c.coefficients, c.sun);
  if (!app.applicable && g.points > max_verify_points) {
    throw std::invalid_argument(fmt::format(
        "--points: without closed forms (sun_direction) the diagram is numerical: must be an integer in [2, {}], got '{}'",
        max_verify_points, a.points));
  }
  const std::filesystem::path dir(a.out_dir);
  check_outputs(dir, {"bifurcation.json", "bifurcation.png", "bifurcation.svg"}, ctx.force);
  if (ctx.validate_only) return io::exit_success;
  io::prepare_output_directory(dir, "--out");
  if (!app.applicable) {
    // The numerical engine gives the diagram: every root at every grid spin.
    const std::vector<double> grid = equilibria::spin_ratio_grid(g.lo, g.hi, static_cast<std::size_t>(g.points));
    std::vector<std::vector<numeric::NumericalEquilibrium>> per_spin;
    per_spin.reserve(grid.size());
    for (double w : grid) per_spin.push_back(numeric::numerical_equilibria(c.coefficients, c.sun, w * c.coefficients.orbit_rate, k_d));
    {
      io::AtomicFile json(dir / "bifurcation.json");
      io::write_bifurcation_document(json.stream(), c, grid, g.lo, g.hi, static_cast<std::size_t>(g.points), nullptr, k_d);
      json.commit();
    }
    plot::write_numerical_bifurcation_plot(c, grid, per_spin, opt.y_axis, dir / "bifurcation.png", dir / "bifurcation.svg");
    out << fmt::format("closed forms not applicable ({}); numerical engine: {} spins\n", app.reason, grid.size());
    out << fmt::format("wrote {}, {}, {}\n", (dir / "bifurcation.json").string(),
                       (dir / "bifurcation.png").string(), (dir / "bifurcation.svg").string());
    return io::exit_success;
  }

  const std::vector<double> grid =
      equilibria::spin_ratio_grid(g.lo, g.hi, static_cast<std::size_t>(g.points));
  std::vector<numeric::SpinComparison> comparisons;
  if (a.verify) {
    comparisons.reserve(grid.size());
    for (double w : grid) comparisons.push_back(numeric::compare_at_spin(c.coefficients, w * c.coefficients.orbit_rate, k_d));
  }
  const auto* cmp = a.verify ? &comparisons : nullptr;
  {
    io::AtomicFile json(dir / "bifurcation.json");
    io::write_bifurcation_document(json.stream(), c, grid, g.lo, g.hi, static_cast<std::size_t>(g.points), cmp, k_d);
    json.commit();
  }
  if (a.verify) opt.disagreements = plot::disagreement_points(c, comparisons, opt.y_axis);
  plot::write_bifurcation_plot(c, grid, opt, dir / "bifurcation.png", dir / "bifurcation.svg");
  out << io::bifurcation_summary_text(c, grid);
  if (a.verify) {
    numeric::VerificationTotals t;
    for (const auto& x : comparisons) t.add(x);
    out << io::verification_text(t);
  }
  out << fmt::format("wrote {}, {}, {}\n", (dir / "bifurcation.json").string(),
                     (dir / "bifurcation.png").string(), (dir / "bifurcation.svg").string());
  return io::exit_success;
}

struct VerifyArgs {
  std::string config;
  std::string spin_min;
  std::string spin_max;
  std::string points = "2001";
  std::string random;
  std::string seed = "1";
  std::string random_spins = "4";
  std::string damping_gain;
  bool json = false;
};

long long parse_count(std::string_view flag, const std::string& text, long long lo, long long hi) {
  long long v = 0;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), last, v);
  if (ec != std::errc() || ptr != last || v < lo || v > hi) {
    throw std::invalid_argument(fmt::format("{}: must be an integer in [{}, {}], got '{}'", flag, lo, hi, text));
  }
  return v;
}

int run_verify(const VerifyArgs& a, const RunContext& ctx, std::ostream& out) {
  const io::Case c = load(a.config);
  const double k_d = parse_damping_gain(a.damping_gain);
  // Validate every flag before any work.
  long long n_random = 0, seed = 0, spins = 0;
  std::optional<GridArgs> grid_args;
  if (!a.random.empty()) {
    n_random = parse_count("--random", a.random, 1, 1'000'000);
    seed = parse_count("--seed", a.seed, 0, std::numeric_limits<long long>::max());
    spins = parse_count("--random-spins", a.random_spins, 1, 1000);
  } else {
    grid_args = parse_grid(c.coefficients, a.spin_min, a.spin_max, a.points);
    if (grid_args->points > max_verify_points) {
      throw std::invalid_argument(fmt::format("--points: must be an integer in [2, {}], got '{}'",
                                              max_verify_points, a.points));
    }
  }
  if (ctx.validate_only) return io::exit_success;
  numeric::VerificationTotals totals;
  io::ojson failures = io::ojson::array();
  std::size_t hessian_eigen_disagree = 0;
  auto record = [&](const model::Coefficients& k, double w, const numeric::SpinComparison& cmp) {
    totals.add(cmp);
    if (cmp.agrees() || failures.size() >= 50) return;
    failures.push_back(io::verification_failure_json(k, w, cmp));
  };
  if (!a.random.empty()) {
    const long long n = n_random;
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    std::uniform_real_distribution<double> uw(-1.0, 1.0);
    for (long long i = 0; i < n; ++i) {
      const model::Coefficients k = numeric::random_coefficients(rng);
      const auto r = equilibria::type_iii_existence_range(k);
      const double span = 1.2 * std::max({std::abs(r.max_spin), std::abs(r.min_spin), 1e-3 * k.orbit_rate});
      for (long long j = 0; j < spins; ++j) {
        const double w = j == 0 ? 0.0 : uw(rng) * span;
        record(k, w, numeric::compare_at_spin(k, w, k_d));
      }
    }
  } else {
    const GridArgs g = *grid_args;
    const auto app = numeric::closed_form_applicability(c.coefficients, c.sun);
    for (double ratio : equilibria::spin_ratio_grid(g.lo, g.hi, static_cast<std::size_t>(g.points))) {
      const double w = ratio * c.coefficients.orbit_rate;
      if (!app.applicable) {
        // No closed form: the Hessian and the eigenvalues must still agree with each other.
        ++totals.spins;
        for (const auto& e : numeric::numerical_equilibria(c.coefficients, c.sun, w, k_d)) {
          ++totals.numeric_equilibria;
          const bool marginal = e.hessian.verdict == equilibria::Verdict::marginal ||
                                e.eigen.verdict == equilibria::Verdict::marginal;
          if (marginal) { ++totals.marginal; continue; }
          ++totals.verdicts_compared;
          if (e.hessian.verdict == e.eigen.verdict) ++totals.verdicts_agree;
          else { ++totals.disagreements; ++hessian_eigen_disagree; }
        }
        continue;
      }
      record(c.coefficients, w, numeric::compare_at_spin(c.coefficients, w, k_d));
    }
  }
  const bool ok = totals.all_agree();
  if (a.json) {
    io::ojson j = io::verification_document(c, totals, failures, !a.random.empty(), k_d);
    out << j.dump(2) << '\n';
  } else {
    out << io::verification_text(totals);
    for (const auto& f : failures) out << "disagreement: " << f.dump() << '\n';
    out << (ok ? "verification: all agree\n" : "verification: DISAGREEMENT (exit status 1)\n");
  }
  return ok ? io::exit_success : io::exit_analysis_failure;
}

struct MinGainArgs {
  std::string config;
  std::string target;
  std::string beta;
  std::string phi;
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

double parse_positive(std::string_view flag, const std::string& text, std::string_view unit, bool allow_zero) {
  const double v = parse_finite_value(flag, text, unit);
  if (allow_zero ? v < 0.0 : v <= 0.0) {
    throw std::invalid_argument(fmt::format("{}: must be {} 0 [{}], got {}", flag, allow_zero ? ">=" : ">", unit, v));
  }
  return v;
}

control::TargetSpec parse_target(const MinGainArgs& a) {
  control::TargetSpec spec;
  if (!a.target.empty()) {
    std::string id = a.target;
    if (!id.empty() && (id.back() == '+' || id.back() == '-')) {
      spec.cos_beta_sign = id.back() == '+' ? 1 : -1;
      id.pop_back();
    }
    spec.type = equilibria::type_from_id(id);
    if (!spec.type) {
      std::vector<std::string_view> ids;
      for (auto t : equilibria::all_equilibrium_types) ids.push_back(equilibria::type_id(t));
      throw std::invalid_argument(fmt::format("--target: unknown type '{}'; did you mean '{}'? (types: I.A, I.B, "
                                              "II.A.1, II.A.2, II.B.nadir, II.B.antinadir, III.A.1, III.A.2, "
                                              "III.B(+pi/2), III.B(-pi/2), with an optional + or - for the sign of cos beta)",
                                              a.target, io::nearest_key(id, ids)));
    }
  }
  if (!a.beta.empty()) spec.beta = parse_finite_value("--beta", a.beta, "rad");
  if (!a.phi.empty()) spec.phi = parse_finite_value("--phi", a.phi, "rad");
  if (!a.spin.empty()) spec.spin_ratio = parse_finite("--spin", a.spin);
  return spec;
}

int run_min_gain(const MinGainArgs& a, const RunContext& ctx, std::ostream& out) {
  const io::Case c = load(a.config);
  const auto& k = c.coefficients;
  const double k_d = parse_damping_gain(a.damping_gain);
  if (!a.gain.empty() && !a.gain_kp.empty()) {
    throw std::invalid_argument("--gain: give the gain once, as --gain (k_n [N m/rad]) or --gain-kp (k_p [N m]), not both");
  }
  double chosen_gain = -1.0;  // < 0: not given
  if (!a.gain.empty()) chosen_gain = parse_positive("--gain", a.gain, "N m/rad", true);
  if (!a.gain_kp.empty()) chosen_gain = control::kn_from_kp(parse_positive("--gain-kp", a.gain_kp, "N m", true));
  if (a.unique_min.empty() != a.unique_max.empty()) {
    throw std::invalid_argument("--unique-min: give both --unique-min and --unique-max (k_n [N m/rad])");
  }
  std::optional<std::pair<double, double>> unique_range;
  if (!a.unique_min.empty()) {
    unique_range = {parse_positive("--unique-min", a.unique_min, "N m/rad", false),
                    parse_positive("--unique-max", a.unique_max, "N m/rad", false)};
    if (!(unique_range->first < unique_range->second)) {
      throw std::invalid_argument(fmt::format("--unique-min: must be < --unique-max, got {} and {}",
                                              unique_range->first, unique_range->second));
    }
  }
  if (a.uncertainty.empty() != a.pointing_tol.empty()) {
    throw std::invalid_argument("--uncertainty: give both --uncertainty FILE and --pointing-tol DEG");
  }
  double tol = 0.0;
  if (!a.pointing_tol.empty()) {
    const double deg = parse_positive("--pointing-tol", a.pointing_tol, "deg", false);
    if (deg >= 180.0) throw std::invalid_argument(fmt::format("--pointing-tol: must be in (0, 180) deg, got {}", deg));
    tol = deg * constants::pi / 180.0;
  }
  const control::Target target = control::resolve_target(k, c.sun, parse_target(a));
  std::optional<control::ParameterBox> box;
  if (!a.uncertainty.empty()) {
    box = io::load_uncertainty_file(a.uncertainty, {k.tau_am, k.tau_sm, k.inertia_normal, k.inertia_transverse,
                                                    k.orbit_rate, target.omega_n});
  }
  std::optional<GridArgs> grid_args;
  if (!a.out_dir.empty()) {
    grid_args = parse_grid(k, a.spin_min, a.spin_max, a.points);
    check_outputs(a.out_dir, {"min_gain.json", "min_gain_branches.json", "min_gain_spin.png", "min_gain_spin.svg",
                              "min_gain_cone.png", "min_gain_cone.svg"}, ctx.force);
  }
  if (ctx.validate_only) return io::exit_success;
  if (grid_args) io::prepare_output_directory(a.out_dir, "--out");

  io::MinGainReport r{};
  r.result = control::min_gain(k, c.sun, target, k_d);
  r.damping_gain = k_d;
  // Without a chosen gain the picture is drawn at twice k_min (0 when already stable).
  r.chosen_gain = chosen_gain >= 0.0 ? chosen_gain : 2.0 * r.result.k_min;
  r.picture = control::global_picture(k, c.sun, target, r.chosen_gain, k_d);
  if (unique_range) {
    r.unique = control::unique_stable_gain(k, c.sun, target, k_d, unique_range->first, unique_range->second);
  }
  if (box) {
    control::RobustGainOptions opt;
    opt.pointing_tolerance = tol;
    r.box = box;
    r.robust = control::robust_min_gain(*box, c.sun, target.n_L, r.result.k_min, opt);
    r.pointing_tolerance = tol;
  }
  const io::ojson doc = io::min_gain_document(c, r);
  if (grid_args) {
    const std::filesystem::path dir(a.out_dir);
    const auto grid = equilibria::spin_ratio_grid(grid_args->lo, grid_args->hi, static_cast<std::size_t>(grid_args->points));
    const auto curves = control::min_gain_along_branches(k, grid);
    io::write_file_atomically(dir / "min_gain.json", doc.dump(2) + "\n");
    io::write_file_atomically(dir / "min_gain_branches.json", io::branch_gain_document(c, curves).dump(2) + "\n");
    plot::write_min_gain_plot(curves, plot::GainAbscissa::spin_ratio, dir / "min_gain_spin.png", dir / "min_gain_spin.svg");
    plot::write_min_gain_plot(curves, plot::GainAbscissa::cone_angle, dir / "min_gain_cone.png", dir / "min_gain_cone.svg");
  }
  if (a.json) out << doc.dump(2) << '\n';
  else out << io::min_gain_text(c, r);
  if (grid_args && !a.json) out << fmt::format("wrote {}/min_gain.json, min_gain_branches.json, min_gain_spin.png/.svg, min_gain_cone.png/.svg\n", a.out_dir);
  // Numerical and closed form disagreeing on k_min is an analysis failure, said in words.
  if (!r.result.agree) return io::exit_analysis_failure;
  if (r.robust && (!r.robust->found || r.robust->sampled_max_violation > 0.0)) return io::exit_analysis_failure;
  return io::exit_success;
}

struct SimulateArgs {
  std::string file;
  std::string out_dir = "out";
  bool monte_carlo = false;
  std::string runs;
  std::string seed;
  std::string threads;
};

/// A one-line progress bar with the time left, redrawn in place (terminals only).
std::function<void(std::size_t, std::size_t)> progress_bar(std::ostream& err) {
  if (!::isatty(STDERR_FILENO)) return {};
  const auto start = std::chrono::steady_clock::now();
  return [&err, start](std::size_t done, std::size_t total) {
    const double f = static_cast<double>(done) / static_cast<double>(total);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int width = 30;
    const int filled = static_cast<int>(f * width);
    err << fmt::format("\r[{}{}] {:5.1f} % {}/{}  {:.1f} s left ", std::string(static_cast<std::size_t>(filled), '#'),
                       std::string(static_cast<std::size_t>(width - filled), ' '), 100.0 * f, done, total,
                       f > 0.0 ? elapsed * (1.0 - f) / f : 0.0)
        << (done == total ? "\n" : "") << std::flush;
  };
}

int run_monte_carlo(const SimulateArgs& a, const RunContext& ctx, std::ostream& out, std::ostream& err) {
  io::SimulationSpec spec = io::load_simulation_file(a.file);
  if (!spec.monte_carlo) throw std::invalid_argument("--monte-carlo: the config has no simulation.monte_carlo object");
  if (!spec.reference_given) {
    throw std::invalid_argument("simulation.metrics.reference: a Monte Carlo run needs a reference (or a control target)");
  }
  sim::MonteCarloSpec mc = *spec.monte_carlo;
  if (!a.runs.empty()) mc.runs = static_cast<std::size_t>(parse_count("--runs", a.runs, 1, 1'000'000));
  if (!a.seed.empty()) mc.seed = static_cast<std::uint64_t>(parse_count("--seed", a.seed, 0, std::numeric_limits<long long>::max()));
  const unsigned threads = a.threads.empty() ? 0u : static_cast<unsigned>(parse_count("--threads", a.threads, 1, 1024));
  const std::filesystem::path dir(a.out_dir);
  check_outputs(dir, {"monte_carlo.json"}, ctx.force);
  if (ctx.validate_only) return io::exit_success;
  io::prepare_output_directory(dir, "--out");
  const auto r = sim::run_monte_carlo(spec.plant, spec.initial_beta, spec.initial_phi, spec.initial_omega_BL_L,
                                      spec.initial_spin_ratio * spec.c.coefficients.orbit_rate, spec.integration,
                                      spec.metrics, mc, threads, progress_bar(err));
  io::write_file_atomically(dir / "monte_carlo.json", io::monte_carlo_document(spec, mc, r).dump(2) + "\n");
  out << io::monte_carlo_text(r, mc);
  out << fmt::format("wrote {}/monte_carlo.json\n", a.out_dir);
  return io::exit_success;
}

int run_simulate(const SimulateArgs& a, const RunContext& ctx, std::ostream& out) {
  io::SimulationSpec spec = io::load_simulation_file(a.file);
  const std::filesystem::path dir(a.out_dir);
  check_outputs(dir, {"trajectory.csv", "trajectory.json", "metrics.json", "path.png", "path.svg", "torques.png",
                      "torques.svg"}, ctx.force);
  if (ctx.validate_only) return io::exit_success;
  io::prepare_output_directory(dir, "--out");
  const sim::Trajectory tr = sim::simulate(spec.plant, spec.initial, spec.integration);
  if (!spec.reference_given) spec.metrics.reference_L = tr.samples.back().snapshot.n_L;
  const sim::RunMetrics m = sim::run_metrics(spec.plant, tr, spec.metrics);
  {
    io::AtomicFile csv(dir / "trajectory.csv");
    io::write_trajectory_csv(csv.stream(), tr);
    csv.commit();
  }
  {
    io::AtomicFile js(dir / "trajectory.json");
    io::write_trajectory_json(js.stream(), spec, tr);
    js.commit();
  }
  io::write_file_atomically(dir / "metrics.json", io::metrics_document(spec, m).dump(2) + "\n");
  plot::write_simulation_plots(tr, spec.c.description.empty() ? a.file : spec.c.description.substr(0, 80), dir);
  out << io::metrics_text(m);
  out << fmt::format("wrote {}/trajectory.csv, trajectory.json, metrics.json, path.png/.svg, torques.png/.svg\n", a.out_dir);
  return io::exit_success;
}

struct TradeArgs {
  std::string file;
  std::string out_dir = "out";
  std::string threads;
  bool resume = false;
};


int run_trade_study(const TradeArgs& a, const RunContext& ctx, std::ostream& out, std::ostream& err) {
  const io::TradeConfig tc = io::load_trade_file(a.file);
  const unsigned threads = a.threads.empty() ? 0u : static_cast<unsigned>(parse_count("--threads", a.threads, 1, 1024));
  if (a.resume && ctx.force) throw std::invalid_argument("--resume: cannot be combined with --force (which starts over)");
  const char* world = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!trade::mpi_built() && world && std::string(world) != "1") {
    throw std::invalid_argument("mpirun: this sailcone was built without MPI (configure with -DSAILCONE_MPI=ON); every "
                                "rank would run the whole study");
  }
  const std::filesystem::path dir(a.out_dir);
  if (ctx.validate_only) return io::exit_success;
  std::unique_ptr<trade::MpiSession> mpi = trade::mpi_session_if_launched();
  const bool root = !mpi || mpi->rank() == 0;
  const std::size_t total = trade::point_count(tc.spec);
  // The root prepares the output; every rank learns whether it could, and where to start.
  std::optional<io::TradeJournal> journal;
  std::exception_ptr setup_error;
  if (root) {
    try {
      if (!a.resume) {
        check_outputs(dir, {"summary.json", "stability_map.png", "stability_map.svg", "km_per_day_map.png",
                            "km_per_day_map.svg", "k_min_map.png", "k_min_map.svg", "target_km_per_day_map.png",
                            "target_km_per_day_map.svg", "torque_ratios.png", "torque_ratios.svg"},
                      ctx.force, "--resume to continue the study");
      }
      io::prepare_output_directory(dir, "--out");
      journal.emplace(dir, tc.config_hash, total, a.resume, ctx.force);
    } catch (...) {
      setup_error = std::current_exception();
    }
  }
  std::size_t first = journal ? journal->done() : 0;
  if (mpi) {
    const std::size_t code = mpi->broadcast(setup_error ? total + 1 : first);
    if (code > total) {
      if (setup_error) std::rethrow_exception(setup_error);
      return io::exit_bad_input;
    }
    first = code;
  } else if (setup_error) {
    std::rethrow_exception(setup_error);
  }
  if (root && first > 0) out << fmt::format("resuming: {} of {} points already recorded\n", first, total);
  const auto start = std::chrono::steady_clock::now();
  trade::RunOptions options;
  options.threads = threads;
  options.first_index = first;
  // Points computed here are digested as they are formatted (each index by one worker);
  // points from another rank arrive as text and are digested from it.
  std::vector<io::PointDigest> digests(root ? total : 0);
  std::vector<unsigned char> digested(root ? total : 0, 0);
  const trade::Formatter format = [&](const trade::DesignPointResult& r) {
    if (root) {
      digests[r.point.index] = io::digest_of(r);
      digested[r.point.index] = 1;
    }
    return io::trade_record(r);
  };
  const trade::Sink sink = [&](std::size_t lo, std::size_t hi, const std::string& text) {
    journal->append(text);
    std::size_t pos = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t end = text.find('\n', pos);
      if (!digested[i]) digests[i] = io::digest_of_line(text.substr(pos, end - pos));
      pos = end + 1;
    }
  };
  std::size_t evaluated = 0;
  try {
    evaluated = trade::run_trade(tc.spec, options, format, sink, mpi.get(),
                                 root ? progress_bar(err) : std::function<void(std::size_t, std::size_t)>{});
  } catch (...) {
    if (mpi && mpi->ranks() > 1) {
      try {
        throw;
      } catch (const std::exception& e) {
        err << "sailcone: rank " << mpi->rank() << ": " << e.what() << '\n';
      }
      mpi->abort(io::exit_analysis_failure);
    }
    throw;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!root) return io::exit_success;
  const std::filesystem::path records = journal->finish();
  if (first > 0) {
    std::vector<io::PointDigest> earlier = io::digests_from_file(records, first, threads);
    std::move(earlier.begin(), earlier.end(), digests.begin());
  }
  const auto [lo, hi] = trade::default_profile_range(tc.spec.base);
  const trade::TorqueProfile profile = trade::torque_profile(tc.spec.base, lo, hi, 171);
  const io::TradeSummary summary = io::trade_summary(tc, digests, profile);
  io::write_file_atomically(dir / "summary.json", summary.document.dump(2) + "\n");
  const std::vector<std::string> plots = plot::write_trade_plots(tc, summary, profile, dir);
  out << io::trade_summary_text(summary);
  out << fmt::format("evaluated {} points in {:.3f} s ({} process{}, {} threads each)\n", evaluated, seconds,
                     mpi ? mpi->ranks() : 1, mpi && mpi->ranks() > 1 ? "es" : "",
                     threads ? threads : std::max(1u, std::thread::hardware_concurrency()));
  std::string names;
  for (const auto& n : plots) names += ", " + n + ".png/.svg";
  out << fmt::format("wrote {}/points.jsonl, summary.json{}\n", a.out_dir, names);
  return io::exit_success;
}

}  // namespace

double parse_finite(std::string_view flag, const std::string& text) {
  return parse_finite_value(flag, text, "omega_no/omega_o");
}

double parse_finite_value(std::string_view flag, const std::string& text, std::string_view unit) {
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;  // from_chars takes no explicit plus sign
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || !std::isfinite(v)) {
    throw std::invalid_argument(
        fmt::format("{}: must be a finite number ({}), got '{}'", flag, unit, text));
  }
  return v;
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool validate_only) {
  RunContext ctx;
  ctx.validate_only = validate_only;
  CLI::App app{"sailcone: equilibria, stability and bifurcations of spinning solar sails in "
               "circular orbits (Lawrence & Whorton). Exit status: 0 success, 1 analysis "
               "failure, 2 bad input or usage, 3 I/O failure.",
               "sailcone"};
  app.set_version_flag("--version", std::string(version()));
  app.require_subcommand(1);

  const std::string config_help =
      "JSON config of the case (README: Config schema); default: the embedded paper example";

  std::string params_config;
  bool params_json = false;
  auto* params = app.add_subcommand("params", "Print every derived quantity with its unit");
  params->add_option("--config", params_config, config_help);
  params->add_flag("--json", params_json, "Print a sailcone.params JSON document");

  std::string eq_config, eq_spin;
  bool eq_json = false;
  auto* eqs = app.add_subcommand("equilibria", "Every equilibrium at one spin, with margins");
  eqs->add_option("--config", eq_config, config_help);
  eqs->add_option("--spin", eq_spin, "Inertial spin omega_no/omega_o")->required();
  eqs->add_flag("--json", eq_json, "Print a sailcone.equilibria JSON document");

  BifurcationArgs bif;
  auto* bifc = app.add_subcommand(
      "bifurcation", "All equilibria over a spin grid: DIR/bifurcation.json, .png, .svg (Fig. 4)");
  bifc->add_option("--config", bif.config, config_help);
  bifc->add_option("--spin-min", bif.spin_min,
                   "Lowest omega_no/omega_o (default: -H, with H covering every branch end)");
  bifc->add_option("--spin-max", bif.spin_max, "Highest omega_no/omega_o (default: +H)");
  bifc->add_option("--points", bif.points, "Grid points, 2 to 1e7 (0 is added when inside)")
      ->capture_default_str();
  bifc->add_option("--out", bif.out_dir, "Output directory")->capture_default_str();
  bifc->add_option("--y", bif.y_axis, "Diagram y axis: cos_beta or beta")->capture_default_str();

  bifc->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  bifc->add_flag("--verify", bif.verify,
                 "Add the numerical engine's verdicts (roots, Hessian, eigenvalues) and mark disagreements");
  bifc->add_option("--damping-gain", bif.damping_gain,
                   "k_d of Eq. (66) for the eigenvalues [N m s/rad] (default 3e-3, Figs. 5-7)");

  bool eq_verify = false;
  std::string eq_damping;
  eqs->add_flag("--verify", eq_verify, "Add the numerical engine's verdicts");
  eqs->add_option("--damping-gain", eq_damping, "k_d of Eq. (66) for the eigenvalues [N m s/rad]");

  VerifyArgs ver;
  auto* verc = app.add_subcommand(
      "verify", "Closed form against the numerical engine (roots, Hessian, eigenvalues); exit 1 on disagreement");
  verc->add_option("--config", ver.config, config_help);
  verc->add_option("--spin-min", ver.spin_min, "Lowest omega_no/omega_o of the grid");
  verc->add_option("--spin-max", ver.spin_max, "Highest omega_no/omega_o of the grid");
  verc->add_option("--points", ver.points, "Grid points, 2 to 100001")->capture_default_str();
  verc->add_option("--random", ver.random, "Instead of the grid: N random parameter sets");
  verc->add_option("--seed", ver.seed, "Seed of the random parameter sets")->capture_default_str();
  verc->add_option("--random-spins", ver.random_spins, "Spins per random set (the first is 0)")
      ->capture_default_str();
  verc->add_option("--damping-gain", ver.damping_gain, "k_d of Eq. (66) [N m s/rad]");
  verc->add_flag("--json", ver.json, "Print a sailcone.verification JSON document");

  MinGainArgs mg;
  auto* mgc = app.add_subcommand("min-gain",
                                 "Minimum stabilizing potential gain k_n (Eq. 70) for a target; robust gain with --uncertainty");
  mgc->add_option("--config", mg.config, config_help);
  mgc->add_option("--target", mg.target, "Equilibrium type, e.g. III.A.2, III.A.2+ (sign of cos beta), I.A, II.A.1");
  mgc->add_option("--beta", mg.beta, "Cone angle of the target [rad] (the spin then follows from Eqs. 28-30)");
  mgc->add_option("--phi", mg.phi, "Clock angle [rad] (with --beta: any point of Fig. 3)");
  mgc->add_option("--spin", mg.spin, "Spin omega_no/omega_o (with --target: the type at that spin)");
  mgc->add_option("--gain", mg.gain, "Gain k_n [N m/rad] for the global picture (default 2 k_min)");
  mgc->add_option("--gain-kp", mg.gain_kp, "The same gain as k_p of Eq. (68) [N m]; converted, k_n = 2 k_p");
  mgc->add_option("--unique-min", mg.unique_min, "Search [min, max] k_n for a gain making the target the only stable equilibrium");
  mgc->add_option("--unique-max", mg.unique_max, "Upper end of that search [N m/rad]");
  mgc->add_option("--damping-gain", mg.damping_gain, "k_d of Eq. (66) [N m s/rad] (default 3e-3)");
  mgc->add_option("--uncertainty", mg.uncertainty, "JSON box of parameter uncertainty (README) for the robust gain");
  mgc->add_option("--pointing-tol", mg.pointing_tol, "Pointing tolerance of the robust gain [deg]");
  mgc->add_option("--spin-min", mg.spin_min, "Branch plots: lowest omega_no/omega_o");
  mgc->add_option("--spin-max", mg.spin_max, "Branch plots: highest omega_no/omega_o");
  mgc->add_option("--points", mg.points, "Branch plots: grid points")->capture_default_str();
  mgc->add_option("--out", mg.out_dir, "Write min_gain.json, k_min along the branches (JSON, PNG, SVG) here");
  mgc->add_flag("--json", mg.json, "Print the sailcone.min_gain JSON document");
  mgc->add_flag("--force", ctx.force, "Replace existing outputs in --out");

  SimulateArgs simargs;
  auto* simc = app.add_subcommand("simulate", "Simulate the attitude (Eq. 1) with its controls; time series, metrics and plots");
  simc->add_option("FILE", simargs.file, "Simulation config (README: Simulation config)")->required();
  simc->add_option("--out", simargs.out_dir, "Output directory")->capture_default_str();
  simc->add_flag("--force", ctx.force, "Replace existing outputs in --out");
  simc->add_flag("--monte-carlo", simargs.monte_carlo, "Run the config's simulation.monte_carlo instead: DIR/monte_carlo.json");
  simc->add_option("--runs", simargs.runs, "Monte Carlo: number of runs (overrides the config)");
  simc->add_option("--seed", simargs.seed, "Monte Carlo: seed (overrides the config)");
  simc->add_option("--threads", simargs.threads, "Monte Carlo: worker threads (default: all cores)");

  TradeArgs tradeargs;
  auto* tradec = app.add_subcommand("trade", "Trade study over a design space: DIR/points.jsonl (one record per design "
                                             "point), summary.json, maps (README: Trade studies)");
  tradec->add_option("FILE", tradeargs.file, "Trade config (README: Trade studies)")->required();
  tradec->add_option("--out", tradeargs.out_dir, "Output directory")->capture_default_str();
  tradec->add_option("--threads", tradeargs.threads, "Worker threads (default: all cores)");
  tradec->add_flag("--resume", tradeargs.resume, "Continue a killed study in --out (the config must be unchanged)");
  tradec->add_flag("--force", ctx.force, "Replace existing outputs in --out (start over)");

  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? io::exit_success : io::exit_bad_input;
  }

  try {
    if (*params) {
      const io::Case c = load(params_config);
      if (ctx.validate_only) return io::exit_success;
      if (params_json) out << io::params_document(c).dump(2) << '\n';
      else out << io::params_text(c);
      return io::exit_success;
    }
    if (*eqs) {
      const io::Case c = load(eq_config);
      const double spin = parse_finite("--spin", eq_spin);
      const double k_d = parse_damping_gain(eq_damping);
      if (ctx.validate_only) return io::exit_success;
      if (eq_json) out << io::equilibria_document(c, spin, eq_verify, k_d).dump(2) << '\n';
      else out << io::equilibria_text(c, spin, eq_verify, k_d);
      return io::exit_success;
    }
    if (*bifc) return run_bifurcation(bif, ctx, out);
    if (*verc) return run_verify(ver, ctx, out);
    if (*mgc) return run_min_gain(mg, ctx, out);
    if (*tradec) return run_trade_study(tradeargs, ctx, out, err);
    if (*simc) return simargs.monte_carlo ? run_monte_carlo(simargs, ctx, out, err) : run_simulate(simargs, ctx, out);
  } catch (const std::invalid_argument& e) {
    err << "sailcone: error: " << e.what() << '\n';
    return io::exit_bad_input;
  } catch (const io::io_error& e) {
    err << "sailcone: I/O error: " << e.what() << '\n';
    return io::exit_io_failure;
  } catch (const std::exception& e) {
    err << "sailcone: analysis failure: " << e.what() << '\n';
    return io::exit_analysis_failure;
  }
  return io::exit_bad_input;
}

}  // namespace sailcone::cli
