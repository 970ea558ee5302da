#include "sailcone/plot/monte_carlo_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

namespace {

/// The empirical distribution function as a step curve: (value, fraction of all `total` runs
/// at or below it). Values that are missing (a run that never settles) count in the total
/// only, so the curve ends below 1 by their share.
std::string ecdf_block(const std::string& name, std::vector<double> v, std::size_t total) {
  std::sort(v.begin(), v.end());
  std::string s = "$" + name + " << EOD\n";
  if (v.empty() || total == 0) return s + "NaN NaN\nEOD\n";
  const double n = static_cast<double>(total);
  s += fmt::format("{} 0\n", v.front());
  for (std::size_t i = 0; i < v.size(); ++i) {
    s += fmt::format("{} {}\n{} {}\n", v[i], static_cast<double>(i) / n, v[i], static_cast<double>(i + 1) / n);
  }
  return s + "EOD\n";
}

/// The median and 95th percentile of the study's statistics (the numbers monte_carlo.json and
/// the terminal give), in the plotted unit (`scale` per SI unit), as dotted lines.
std::string percentile_marks(const std::optional<sim::SampleStatistics>& st, double scale, int first_arrow) {
  if (!st) return {};
  std::string s;
  int k = first_arrow;
  for (const auto& [value, name] : {std::pair{st->p50, "median"}, std::pair{st->p95, "95 %"}}) {
    const double x = value * scale;
    s += fmt::format("set arrow {} from {},graph 0 to {},graph 1 nohead dt 3 lw 1 lc rgb '#555555'\n", k, x, x);
    s += fmt::format("set label {} \"{} {:.3g}\" at {},graph 0.04 left offset 0.4,0 font ',9' tc rgb '#555555'\n", k,
                     name, x, x);
    ++k;
  }
  return s;
}

}  // namespace

std::string monte_carlo_plot_script(const MonteCarloRun& r, const std::string& title, const std::filesystem::path& png,
                                    const std::filesystem::path& svg) {
  const auto& runs = r.result.runs;
  const std::size_t n = runs.size();
  std::vector<double> final_err, steady, peak;
  for (const auto& x : runs) {
    final_err.push_back(x.final_error * constants::deg_per_rad);
    steady.push_back(x.metrics.steady_mean_error * constants::deg_per_rad);
    peak.push_back(x.metrics.peak_control_torque);
  }
  std::ostringstream s;
  s << embedded_plot_style();
  s << ecdf_block("final", final_err, n) << ecdf_block("steady", steady, n) << ecdf_block("peak", peak, n);
  const std::size_t tolerances = runs.empty() ? 0 : runs.front().metrics.settle.size();
  for (std::size_t k = 0; k < tolerances; ++k) {
    std::vector<double> orbit;
    for (const auto& x : runs) {
      if (k < x.metrics.settle.size() && x.metrics.settle[k].orbit) orbit.push_back(*x.metrics.settle[k].orbit);
    }
    s << ecdf_block(fmt::format("settle{}", k), orbit, n);
  }
  static constexpr std::array<std::string_view, 5> colours{okabe_ito::bluish_green, okabe_ito::orange,
                                                           okabe_ito::vermillion, okabe_ito::reddish_purple,
                                                           okabe_ito::sky_blue};
  const std::string head = fmt::format("Monte Carlo: {} runs, seed {}", n, r.spec.seed);
  std::string cmd = fmt::format("set multiplot layout 2,2 title \"{}\" font ',13'\n", titled(head, title, 130));
  cmd +=
      "set key inside left top font ',9' box opaque\nset yrange [0:1.02]\nset ytics 0,0.25,1\n"
      "set ylabel \"fraction of runs ≤ x\" font ',11'\n";
  const auto panel = [&](const std::string& xlabel, const std::string& extra, const std::string& plot) {
    cmd += "unset arrow\nunset label\nunset logscale x\nset format x '% h'\n";
    cmd += fmt::format("set xlabel \"{}\" font ',11'\n", xlabel) + extra + plot + "\n";
  };
  panel(
      "final pointing error from the target [deg]",
      percentile_marks(r.statistics.final_error, constants::deg_per_rad, 1) +
          fmt::format(
              "set arrow 5 from {0},graph 0 to {0},graph 1 nohead dt 2 lw 1.5 lc rgb '{1}'\n"
              "set label 5 \"target tolerance {0:.3g}°: {2:.1f} % within\" at {0},graph 0.45 right offset -0.5,0 "
              "font ',9' tc rgb '{1}'\n",
              r.spec.target_tolerance * constants::deg_per_rad, okabe_ito::vermillion, 100.0 * r.result.share_reached),
      fmt::format("plot $final using 1:2 with lines lw 2 lc rgb '{}' title 'final error'", okabe_ito::blue));
  {
    std::string plot = "plot ";
    for (std::size_t k = 0; k < tolerances; ++k) {
      const double tol = runs.front().metrics.settle[k].tolerance * constants::deg_per_rad;
      std::size_t never = 0;
      for (const auto& x : runs) never += !(k < x.metrics.settle.size() && x.metrics.settle[k].orbit);
      plot +=
          fmt::format("{}$settle{} using 1:2 with lines lw 2 dt {} lc rgb '{}' title 'within {:g}° ({} never)'",
                      k ? ", \\\n     " : "", k, 1 + static_cast<int>(k % 4), colours[k % colours.size()], tol, never);
    }
    if (tolerances == 0) plot += "NaN notitle";
    panel("orbit after which the error stays within the tolerance [orbits]", "set key inside right bottom\n",
          plot + "\nset key inside left top");
  }
  panel("peak control torque [N m]",
        percentile_marks(r.statistics.peak_control_torque, 1.0, 1) + "set format x '%.1e'\n",
        fmt::format("plot $peak using 1:2 with lines lw 2 lc rgb '{}' title 'peak |τ_c|'", okabe_ito::vermillion));
  panel("steady pointing error (mean over the last orbits) [deg]",
        percentile_marks(r.statistics.steady_mean_error, constants::deg_per_rad, 1),
        fmt::format("plot $steady using 1:2 with lines lw 2 lc rgb '{}' title 'steady mean error'",
                    okabe_ito::bluish_green));
  cmd += "unset multiplot\n";
  s << png_and_svg_passes(cmd, png, svg, 1500, 1000, 1200, 800);
  return s.str();
}

void write_monte_carlo_plot(const MonteCarloRun& r, const std::string& title, const std::filesystem::path& png,
                            const std::filesystem::path& svg) {
  run_gnuplot_two_outputs([&](const auto& p, const auto& v) { return monte_carlo_plot_script(r, title, p, v); }, png,
                          svg);
}

}  // namespace sailcone::plot
