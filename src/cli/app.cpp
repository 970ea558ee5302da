#include "sailcone/cli/app.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/io/atomic_file.hpp"
#include "sailcone/io/config.hpp"
#include "sailcone/io/errors.hpp"
#include "sailcone/io/json_output.hpp"
#include "sailcone/io/text_report.hpp"
#include "sailcone/plot/bifurcation_plot.hpp"
#include "sailcone/version.hpp"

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

struct BifurcationArgs {
  std::string config;
  std::string spin_min;
  std::string spin_max;
  std::string points = "2001";
  std::string out_dir = "out";
  std::string y_axis = "cos_beta";
};

int run_bifurcation(const BifurcationArgs& a, std::ostream& out) {
  // Every input is validated before anything is created or written.
  const io::Case c = load(a.config);
  const long long points = parse_points(a.points);
  const double half = default_half_range(c.coefficients);
  const double lo = a.spin_min.empty() ? -half : parse_finite("--spin-min", a.spin_min);
  const double hi = a.spin_max.empty() ? half : parse_finite("--spin-max", a.spin_max);
  if (!(lo < hi)) {
    throw std::invalid_argument(fmt::format(
        "--spin-min: must be < --spin-max, got --spin-min {} and --spin-max {}", lo, hi));
  }
  plot::BifurcationPlotOptions opt;
  if (a.y_axis == "beta") opt.y_axis = plot::YAxis::beta;
  else if (a.y_axis != "cos_beta")
    throw std::invalid_argument(fmt::format("--y: must be one of cos_beta, beta, got '{}'", a.y_axis));
  const std::filesystem::path dir(a.out_dir);
  io::prepare_output_directory(dir, "--out");

  const std::vector<double> grid =
      equilibria::spin_ratio_grid(lo, hi, static_cast<std::size_t>(points));
  {
    io::AtomicFile json(dir / "bifurcation.json");
    io::write_bifurcation_document(json.stream(), c, grid, lo, hi, static_cast<std::size_t>(points));
    json.commit();
  }
  plot::write_bifurcation_plot(c, grid, opt, dir / "bifurcation.png", dir / "bifurcation.svg");
  out << io::bifurcation_summary_text(c, grid);
  out << fmt::format("wrote {}, {}, {}\n", (dir / "bifurcation.json").string(),
                     (dir / "bifurcation.png").string(), (dir / "bifurcation.svg").string());
  return io::exit_success;
}

}  // namespace

double parse_finite(std::string_view flag, const std::string& text) {
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;  // from_chars takes no explicit plus sign
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || !std::isfinite(v)) {
    throw std::invalid_argument(
        fmt::format("{}: must be a finite number (omega_no/omega_o), got '{}'", flag, text));
  }
  return v;
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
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
      if (params_json) out << io::params_document(c).dump(2) << '\n';
      else out << io::params_text(c);
      return io::exit_success;
    }
    if (*eqs) {
      const io::Case c = load(eq_config);
      const double spin = parse_finite("--spin", eq_spin);
      if (eq_json) out << io::equilibria_document(c, spin).dump(2) << '\n';
      else out << io::equilibria_text(c, spin);
      return io::exit_success;
    }
    if (*bifc) return run_bifurcation(bif, out);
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
