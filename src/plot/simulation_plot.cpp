#include "sailcone/plot/simulation_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/model/cone_clock.hpp"
#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

namespace {

std::string simulation_terminals(const std::string& cmd, const std::filesystem::path& png,
                                 const std::filesystem::path& svg) {
  return png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
}

std::string rgb(std::string_view colour) {
  return fmt::format("rgb '{}'", colour);
}

/// The azimuthal view: radius beta, angle phi (phi = 0 along +v), scaled by `unit`.
std::pair<double, double> planar(double beta, double phi, double unit) {
  return {unit * beta * std::cos(phi), unit * beta * std::sin(phi)};
}

/// The full-sphere panel's fixed frame: rings at beta = pi/4 ... pi, labelled as fractions of pi.
std::string full_sphere_frame(bool small) {
  std::string s =
      "unset object\nunset label\nset size ratio -1\nset xrange [-3.3:3.3]\nset yrange [-3.3:3.3]\nunset grid\n";
  static constexpr const char* ring_label[] = {"π/4", "π/2", "3π/4", "π"};
  // An object's fill colour is given too: gnuplot's SVG terminal strokes an "fs empty" object
  // with its fill colour (white by default), so without it the rings vanished from the SVG.
  for (int i = 1; i <= 4; ++i) {
    s += fmt::format(
        "set object {} circle at 0,0 size {}*pi/4 fc rgb '#bbbbbb' fs empty border lc rgb '#bbbbbb' lw 1\n", i, i);
    if (!small) {
      s += fmt::format("set label {} \"β = {}\" at {}*pi/4*0.71,{}*pi/4*0.71 font ',9' tc rgb '#777777'\n", 10 + i,
                       ring_label[i - 1], i, i);
    }
  }
  if (small) {
    s += "unset xlabel\nunset ylabel\nset xtics ('' -pi, '' 0, '' pi)\nset ytics ('' -pi, '' 0, '' pi)\n"
         "set label 20 \"full sphere (β = π at the rim)\" at graph 0.5, graph 1.06 center font ',9'\n";
  } else {
    s += "set xlabel \"β cos φ [rad]   (φ = 0: toward +v)\" font ',11'\n"
         "set ylabel \"β sin φ [rad]   (φ = π/2: toward -r)\" font ',11'\n"
         "set xtics ('-π' -pi, '-π/2' -pi/2, '0' 0, 'π/2' pi/2, 'π' pi)\n"
         "set ytics ('-π' -pi, '-π/2' -pi/2, '0' 0, 'π/2' pi/2, 'π' pi)\n";
  }
  return s;
}

std::string path_plot_command(const std::string& data_suffix, bool with_titles, double marker_scale) {
  const auto t = [&](const char* name) {
    return with_titles ? fmt::format("title '{}'", name) : std::string("notitle");
  };
  return fmt::format(
      "plot $path{0} using 1:2 with lines lw 1.8 lc {1} {2}, \\\n"
      "     $target{0} using 1:2 with points pt 3 ps {7} lw 2.5 lc {3} {4}, \\\n"
      "     $start{0} using 1:2 with points pt 6 ps {7} lw 2 lc {5} {6}, \\\n"
      "     $end{0} using 1:2 with points pt 4 ps {7} lw 2 lc {8} {9}\n",
      data_suffix, rgb(okabe_ito::blue), t("n(t)"), rgb(okabe_ito::vermillion), t("target (metrics reference)"),
      rgb(okabe_ito::black), t("start"), 1.5 * marker_scale, rgb(okabe_ito::orange), t("end"));
}

}  // namespace

SimulationPlotOptions simulation_plot_options(const sim::MetricsOptions& m) {
  SimulationPlotOptions o;
  o.reference_L = m.reference_L;
  o.tolerances = m.tolerances;
  o.steady_window_orbits = m.last_orbits;
  return o;
}

std::string path_plot_script(const sim::Trajectory& tr, const std::string& title, const SimulationPlotOptions& o,
                             const std::filesystem::path& png, const std::filesystem::path& svg) {
  // Azimuthal equidistant view from o: radius beta, angle phi. Continuous through phi = +-pi
  // and over both hemispheres (beta = pi is the outer circle); phi = 0 points along +v.
  const auto& a = tr.samples.front();
  const auto& b = tr.samples.back();
  const auto [beta_t, phi_t] = model::cone_and_clock(o.reference_L.normalized());
  std::ostringstream s;
  s << embedded_plot_style();
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  for (const auto& [unit, suffix] : {std::pair{1.0, ""}, std::pair{constants::deg_per_rad, "_deg"}}) {
    s << "$path" << suffix << " << EOD\n";
    for (const auto& p : tr.samples) {
      const auto [x, y] = planar(p.beta, p.phi, unit);
      s << fmt::format("{} {}\n", x, y);
      if (unit == constants::deg_per_rad) {
        lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
      }
    }
    s << "EOD\n";
    const auto [sx, sy] = planar(a.beta, a.phi, unit);
    const auto [ex, ey] = planar(b.beta, b.phi, unit);
    const auto [tx, ty] = planar(beta_t, phi_t, unit);
    s << fmt::format("$start{0} << EOD\n{1} {2}\nEOD\n$end{0} << EOD\n{3} {4}\nEOD\n$target{0} << EOD\n{5} {6}\nEOD\n",
                     suffix, sx, sy, ex, ey, tx, ty);
    if (unit == constants::deg_per_rad) {
      lo_x = std::min(lo_x, tx), hi_x = std::max(hi_x, tx), lo_y = std::min(lo_y, ty), hi_y = std::max(hi_y, ty);
    }
  }
  // The zoomed frame: the motion and the target with a margin, square, at least 0.5 deg wide.
  // Motion over most of the sphere gains nothing from a zoom: the full view is drawn then.
  const double span = std::max({hi_x - lo_x, hi_y - lo_y, 0.5}) * 1.15;
  const bool zoom = o.path_view == PathView::zoom && span < 150.0;
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
  const std::string head = "Path of the sail normal in L";
  std::string cmd;
  if (!zoom) {
    cmd = full_sphere_frame(false) + fmt::format("set title \"{}\" font ',13'\n", titled(head, title, 120));
    cmd += path_plot_command("", true, 1.0);
  } else {
    cmd = "set multiplot\nset origin 0,0\nset size 0.74,1\nunset object\nunset label\nset size ratio -1\n";
    cmd += fmt::format("set title \"{}\" font ',13'\n", titled(head, title, 90));
    cmd += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", cx - span / 2, cx + span / 2, cy - span / 2,
                       cy + span / 2);
    cmd +=
        "set grid xtics ytics lc rgb '#e6e6e6'\nset xtics autofreq\nset ytics autofreq\n"
        "set xlabel \"β cos φ [deg]   (φ = 0: toward +v)\" font ',11'\n"
        "set ylabel \"β sin φ [deg]   (φ = 90°: toward -r)\" font ',11'\n"
        "set key outside right top\n";
    cmd += path_plot_command("_deg", true, 1.0);
    cmd += "set origin 0.70,0.08\nset size 0.29,0.42\nunset title\nunset key\n" + full_sphere_frame(true);
    // The zoomed region, outlined on the sphere.
    cmd += fmt::format("set object 9 rect from {},{} to {},{} fc rgb '#555555' fs empty border lc rgb '#555555' lw 1\n",
                       (cx - span / 2) / constants::deg_per_rad, (cy - span / 2) / constants::deg_per_rad,
                       (cx + span / 2) / constants::deg_per_rad, (cy + span / 2) / constants::deg_per_rad);
    cmd += path_plot_command("", false, 0.5);
    cmd += "unset multiplot\n";
  }
  s << simulation_terminals(cmd, png, svg);
  return s.str();
}

std::string pointing_error_plot_script(const sim::Trajectory& tr, const std::string& title,
                                       const SimulationPlotOptions& o, const std::filesystem::path& png,
                                       const std::filesystem::path& svg) {
  const std::vector<double> err = sim::pointing_errors(tr, o.reference_L);
  // A log axis needs a floor: a thousandth of the smallest tolerance (or 1e-4 deg).
  const double min_tol = o.tolerances.empty() ? 1e-3 : *std::min_element(o.tolerances.begin(), o.tolerances.end());
  const double floor_deg = std::max(1e-6, min_tol * constants::deg_per_rad * 1e-3);
  std::ostringstream s;
  s << embedded_plot_style();
  s << "$err << EOD\n";
  const bool log_error = o.log_scale || !o.linear_error;
  for (std::size_t i = 0; i < err.size(); ++i) {
    const double e = err[i] * constants::deg_per_rad;
    s << fmt::format("{} {}\n", tr.samples[i].t_orbits, log_error ? std::max(e, floor_deg) : e);
  }
  s << "EOD\n";
  const double t0 = tr.samples.front().t_orbits;
  const double t1 = tr.samples.back().t_orbits;
  const double w0 = std::max(t0, t1 - o.steady_window_orbits);
  std::string cmd = fmt::format("set title \"{}\" font ',13'\n", titled("Pointing error from the target", title, 130));
  cmd += "set xlabel \"t [orbits]\" font ',12'\nset ylabel \"angle between n and the target [deg]\" font ',12'\n";
  cmd += fmt::format("set xrange [{}:{}]\n", t0, t1);
  cmd += fmt::format("set object 1 rect from {},graph 0 to {},graph 1 fc rgb '#ececec' fs solid 1.0 noborder behind\n",
                     w0, t1);
  cmd += fmt::format("set label 1 \"steady window ({:g} orbits)\" at {},graph 0.97 right font ',10' tc rgb '#555555'\n",
                     o.steady_window_orbits, t1 - 0.01 * (t1 - t0));
  // The top is set, not autoscaled: an error that stays at the floor would leave no range.
  double peak_deg = 0.0;  // of the finite errors (an undefined one is not drawn)
  for (const double e : err) {
    if (std::isfinite(e)) peak_deg = std::max(peak_deg, e * constants::deg_per_rad);
  }
  if (log_error)
    cmd += fmt::format("set logscale y\nset yrange [{}:{}]\nset format y '10^{{%T}}'\n", floor_deg,
                       std::max(2.0 * peak_deg, 10.0 * floor_deg));
  else
    cmd += "set yrange [0:*]\nset offsets 0,0,graph 0.05,0\n";
  // The key inside, under the window's label, and fixed margins: placed by each terminal's font
  // metrics, the key outside moved the plot between the PNG and the SVG.
  cmd +=
      "set key at graph 0.99,graph 0.92 right top box lw 0.5 font ',10'\n"
      "set lmargin at screen 0.08\nset rmargin at screen 0.97\nset tmargin at screen 0.88\n"
      "set bmargin at screen 0.1\n";
  // Each tolerance as a dashed line, with the orbit after which the error stays inside it.
  static constexpr std::string_view tol_colour[] = {okabe_ito::bluish_green, okabe_ito::orange, okabe_ito::vermillion,
                                                    okabe_ito::reddish_purple, okabe_ito::sky_blue};
  std::string plot =
      fmt::format("plot $err using 1:2 with lines lw 1.8 lc {} title 'pointing error'", rgb(okabe_ito::blue));
  for (std::size_t k = 0; k < o.tolerances.size(); ++k) {
    const double tol = o.tolerances[k] * constants::deg_per_rad;
    const std::string colour = rgb(tol_colour[k % std::size(tol_colour)]);
    std::size_t i = err.size();
    while (i > 0 && err[i - 1] <= o.tolerances[k]) --i;
    const std::string settle =
        i < err.size() ? fmt::format("held from orbit {:.2f} on", tr.samples[i].t_orbits) : std::string("never held");
    plot += fmt::format(", \\\n     {} with lines dt 2 lw 1.5 lc {} title '{:.3g}° ({})'", tol, colour, tol, settle);
    if (i < err.size()) {
      cmd += fmt::format("set arrow {} from {},graph 0 to {},graph 1 nohead dt 3 lw 1 lc {}\n", 10 + k,
                         tr.samples[i].t_orbits, tr.samples[i].t_orbits, colour);
    }
  }
  cmd += plot + "\n";
  s << simulation_terminals(cmd, png, svg);
  return s.str();
}

std::string torque_plot_script(const sim::Trajectory& tr, const std::string& title, const SimulationPlotOptions& o,
                               const std::filesystem::path& png, const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  s << "$tq << EOD\n";
  double peak = 0.0;
  for (const auto& p : tr.samples) {
    const auto& n = p.snapshot;
    const double control = (n.tau_spin_L + n.tau_damping_L + n.tau_potential_L).norm();
    const double env = (n.tau_aero_L + n.tau_solar_L + n.tau_gravity_L).norm();
    peak = std::max({peak, control, env});
    s << fmt::format("{} {} {} {} {} {} {} {}\n", p.t_orbits, n.tau_aero_L.norm(), n.tau_solar_L.norm(),
                     n.tau_gravity_L.norm(), env, (n.tau_spin_L + n.tau_damping_L).norm(), n.tau_potential_L.norm(),
                     control);
  }
  s << "EOD\n";
  std::string cmd = fmt::format("set title \"{}\" font ',13'\n", titled("Torques", title, 130));
  cmd += "set xlabel \"t [orbits]\" font ',12'\nset ylabel \"|τ| [N m]\" font ',12'\n";
  if (o.log_scale) {
    // Four decades below the peak: what is smaller does not act on the attitude.
    const double top = peak > 0.0 ? peak * 2.0 : 1.0;
    cmd += fmt::format("set logscale y\nset yrange [{}:{}]\nset format y '10^{{%T}}'\n", top * 1e-4, top);
  } else {
    // Autoscaled from zero with headroom, so that the largest torque is drawn whole.
    cmd += "set yrange [0:*]\nset offsets 0,0,graph 0.05,0\nset format y '%.1e'\n";
  }
  // Zeros cannot be drawn on a log axis; they are left out there ("1/0" skips a point).
  const auto col = [&](int c) {
    return o.log_scale ? fmt::format("1:(${0} > 0 ? ${0} : 1/0)", c) : fmt::format("1:{}", c);
  };
  cmd += fmt::format(
      "plot $tq using {} with lines lw 1.5 lc {} title 'aerodynamic (17)', \\\n"
      "     $tq using {} with lines lw 1.5 lc {} title 'solar (19)', \\\n"
      "     $tq using {} with lines lw 1.5 lc {} title 'gravity gradient (21)', \\\n"
      "     $tq using {} with lines lw 2.4 lc {} title 'environment total', \\\n"
      "     $tq using {} with lines lw 1.5 dt 2 lc {} title 'spin + damping (65, 66)', \\\n"
      "     $tq using {} with lines lw 1.5 dt 4 lc {} title 'potential (70)', \\\n"
      "     $tq using {} with lines lw 2.4 lc {} title 'control total (metrics)'\n",
      col(2), rgb(okabe_ito::vermillion), col(3), rgb(okabe_ito::orange), col(4), rgb(okabe_ito::bluish_green), col(5),
      rgb(okabe_ito::black), col(6), rgb(okabe_ito::sky_blue), col(7), rgb(okabe_ito::reddish_purple), col(8),
      rgb(okabe_ito::blue));
  s << simulation_terminals(cmd, png, svg);
  return s.str();
}

void write_simulation_plots(const sim::Trajectory& tr, const std::string& title, const SimulationPlotOptions& o,
                            const std::filesystem::path& dir) {
  run_gnuplot_figures(
      {{"path", [&](const auto& p, const auto& v) { return path_plot_script(tr, title, o, p, v); }},
       {"pointing_error", [&](const auto& p, const auto& v) { return pointing_error_plot_script(tr, title, o, p, v); }},
       {"torques", [&](const auto& p, const auto& v) { return torque_plot_script(tr, title, o, p, v); }}},
      dir);
}

}  // namespace sailcone::plot
