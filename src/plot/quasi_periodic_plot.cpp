#include "sailcone/plot/quasi_periodic_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

namespace {

/// "orbits 140-160": the last window's span.
std::string window_text(const QuasiPeriodicResponse& q) {
  if (q.windows.empty()) return "no window";
  return fmt::format("orbits {:.0f}-{:.0f}", q.windows.back().from_orbit, q.windows.back().to_orbit);
}

/// The verdict as the key says it: what the Lyapunov exponent found.
std::string verdict_text(const QuasiPeriodicResponse& q) {
  return fmt::format("{}: largest Lyapunov exponent {:.3g} per orbit over {} orbits", to_string(q.verdict),
                     q.lyapunov_exponent, q.lyapunov_orbits);
}

}  // namespace

std::string quasi_periodic_path_script(const QuasiPeriodicResponse& q, const std::string& title,
                                       const std::filesystem::path& png, const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
  auto extend = [&](double x, double y) {
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  };
  s << "$path << EOD\n";
  for (const sim::Sample& p : q.last_window) {
    const double x = p.beta * std::cos(p.phi), y = p.beta * std::sin(p.phi);
    extend(x, y);
    s << fmt::format("{} {}\n", x, y);
  }
  s << "EOD\n";
  const Eigen::Vector3d& n = q.reference_L;
  const double beta = std::atan2(std::hypot(n.x(), n.y()), n.z()), phi = std::atan2(-n.x(), n.y());
  const double rx = beta * std::cos(phi), ry = beta * std::sin(phi);
  extend(rx, ry);  // the error is measured from it: the zoom shows it beside the path
  s << fmt::format("$ref << EOD\n{} {}\nEOD\n", rx, ry);
  // The torus's invariant circle at whole orbits (its nodes): the path passes through it once an orbit.
  const bool circle = q.torus && !q.torus->n_L.empty();
  if (circle) {
    s << "$circle << EOD\n";
    // Closed: the first node again at the end.
    for (std::size_t i = 0; i <= q.torus->n_L.size(); ++i) {
      const Eigen::Vector3d& c = q.torus->n_L[i % q.torus->n_L.size()];
      const double b = std::atan2(std::hypot(c.x(), c.y()), c.z()), f = std::atan2(-c.x(), c.y());
      extend(b * std::cos(f), b * std::sin(f));
      s << fmt::format("{} {}\n", b * std::cos(f), b * std::sin(f));
    }
    s << "EOD\n";
  }
  if (q.last_window.empty()) lo_x = lo_y = -3.0, hi_x = hi_y = 3.0;
  // A square window with a 15 % margin (at least 0.05 rad), as the periodic path plot.
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
  const double half = std::max({0.5 * (hi_x - lo_x), 0.5 * (hi_y - lo_y), 0.05}) * 1.15;
  s << fmt::format(
      "set title \"Quasi-periodic response of n in L ({} of the long simulation{}): {}\" "
      "noenhanced font ',13'\n",
      window_text(q), circle ? "; the torus's circle at whole orbits" : ", no torus", enhanced_safe_text(title));
  s << fmt::format("set size square\nset xrange [{}:{}]\nset yrange [{}:{}]\n", cx - half, cx + half, cy - half,
                   cy + half);
  s << azimuthal_view_with_side_key();
  std::string cmd = fmt::format(
      "plot $path using 1:2 with lines lw 1.2 lc rgb '{}' title \"n over {} ({})\", \\\n"
      "     $ref using 1:2 with points pt 2 ps 1.4 lw 2 lc rgb '{}' title '{}'",
      okabe_ito::blue, window_text(q), enhanced_safe_text(to_string(q.verdict)), okabe_ito::black, "reference");
  if (circle) {
    cmd += fmt::format(
        ", \\\n     $circle using 1:2 with linespoints pt 7 ps 0.5 lw 1.2 lc rgb '{}' title \"invariant torus at whole "
        "orbits ({} nodes, {})\"",
        okabe_ito::vermillion, q.torus->n_L.size(), q.torus->stable ? "stable" : "unstable");
  }
  cmd += "\n";
  s << png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
  return s.str();
}

std::string quasi_periodic_error_script(const QuasiPeriodicResponse& q, const std::string& title,
                                        const std::filesystem::path& png, const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  constexpr double deg = constants::deg_per_rad;
  // The window's samples count orbits from the window's start: on the axis, from the run's.
  const double from = q.windows.empty() ? 0.0 : q.windows.back().from_orbit;
  s << "$error << EOD\n";
  const std::size_t n = std::min(q.last_window.size(), q.last_window_error.size());
  for (std::size_t i = 0; i < n; ++i) {
    s << fmt::format("{} {}\n", from + q.last_window[i].t_orbits, q.last_window_error[i] * deg);
  }
  s << "EOD\n";
  // The last two windows' statistics, the figures periodic.json states, as horizontal lines.
  const double t0 = from + (n ? q.last_window.front().t_orbits : 0.0);
  const double t1 = from + (n ? q.last_window[n - 1].t_orbits : 1.0);
  s << fmt::format("$mean << EOD\n{} {}\n{} {}\nEOD\n", t0, q.pointing_error_mean * deg, t1,
                   q.pointing_error_mean * deg);
  s << fmt::format("$max << EOD\n{} {}\n{} {}\nEOD\n", t0, q.pointing_error_max * deg, t1, q.pointing_error_max * deg);
  s << fmt::format("set title \"Pointing error over the last window ({}): {}\\n{{/*0.8 {}}}\" font ',13'\n",
                   window_text(q), enhanced_safe_text(title), enhanced_safe_text(verdict_text(q)));
  s << "set xlabel \"t [orbits from the start of the run]\" font ',12'\nset ylabel \"pointing error [deg]\" font ',12'\n"
       "set key outside right top font ',10'\n";
  const std::string cmd = fmt::format(
      "plot $error using 1:2 with lines lw 1.4 lc rgb '{}' title 'pointing error', \\\n"
      "     $mean using 1:2 with lines lw 1.6 dt 2 lc rgb '{}' title \"mean {:.4g} deg (last two windows)\", \\\n"
      "     $max using 1:2 with lines lw 1.6 dt 4 lc rgb '{}' title \"max {:.4g} deg\"\n",
      okabe_ito::blue, okabe_ito::vermillion, q.pointing_error_mean * deg, okabe_ito::bluish_green,
      q.pointing_error_max * deg);
  s << png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
  return s.str();
}

void write_quasi_periodic_plots(const QuasiPeriodicResponse& q, const std::string& title,
                                const std::filesystem::path& dir) {
  run_gnuplot_figures(
      {{"periodic_path", [&](const auto& p, const auto& v) { return quasi_periodic_path_script(q, title, p, v); }},
       {"periodic_error", [&](const auto& p, const auto& v) { return quasi_periodic_error_script(q, title, p, v); }}},
      dir);
}

}  // namespace sailcone::plot
