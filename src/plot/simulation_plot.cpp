#include "sailcone/plot/simulation_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/plot/bifurcation_plot.hpp"

namespace sailcone::plot {

namespace {
std::string simulation_terminals(const std::string& cmd, const std::filesystem::path& png, const std::filesystem::path& svg) {
  return png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
}
}  // namespace

std::string path_plot_script(const sim::Trajectory& tr, const std::string& title, const std::filesystem::path& png,
                             const std::filesystem::path& svg) {
  // Azimuthal equidistant view from o: radius beta, angle phi. Continuous through phi = +-pi
  // and over both hemispheres (beta = pi is the outer circle); phi = 0 points along +v.
  std::ostringstream s;
  s << embedded_plot_style();
  s << "$path << EOD\n";
  for (const auto& p : tr.samples) s << fmt::format("{} {}\n", p.beta * std::cos(p.phi), p.beta * std::sin(p.phi));
  s << "EOD\n";
  const auto& a = tr.samples.front();
  const auto& b = tr.samples.back();
  s << fmt::format("$start << EOD\n{} {}\nEOD\n$end << EOD\n{} {}\nEOD\n", a.beta * std::cos(a.phi), a.beta * std::sin(a.phi),
                   b.beta * std::cos(b.phi), b.beta * std::sin(b.phi));
  s << fmt::format("set title \"Path of the sail normal in L: {}\" font ',13'\n", enhanced_safe_text(title));
  s << "set size square\nset xrange [-3.3:3.3]\nset yrange [-3.3:3.3]\nunset grid\n"
       "set xlabel \"β cos φ [rad]   (φ = 0: toward +v)\" font ',11'\n"
       "set ylabel \"β sin φ [rad]   (φ = π/2: toward -r)\" font ',11'\n";
  for (int i = 1; i <= 4; ++i) {
    s << fmt::format("set object {} circle at 0,0 size {}*pi/4 fc rgb '#dddddd' lw 1 fs empty border lc rgb '#cccccc'\n", i, i);
    s << fmt::format("set label {} \"β = {}π/4\" at {}*pi/4*0.71,{}*pi/4*0.71 font ',9' tc rgb '#888888'\n", 10 + i, i, i, i);
  }
  const std::string cmd =
      "plot $path using 1:2 with lines lw 1.8 lc rgb '#1f5fa8' title 'n(t)', \\\n"
      "     $start using 1:2 with points pt 6 ps 2.5 lw 2 lc rgb '#000000' title 'start', \\\n"
      "     $end using 1:2 with points pt 4 ps 2.5 lw 2 lc rgb '#b22222' title 'end'\n";
  s << simulation_terminals(cmd, png, svg);
  return s.str();
}

std::string torque_plot_script(const sim::Trajectory& tr, const std::string& title, const std::filesystem::path& png,
                               const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  s << "$tq << EOD\n";
  for (const auto& p : tr.samples) {
    const auto& n = p.snapshot;
    s << fmt::format("{} {} {} {} {} {} {}\n", p.t_orbits, n.tau_aero_L.norm(), n.tau_solar_L.norm(), n.tau_gravity_L.norm(),
                     (n.tau_aero_L + n.tau_solar_L + n.tau_gravity_L).norm(),
                     (n.tau_spin_L + n.tau_damping_L).norm(), n.tau_potential_L.norm());
  }
  s << "EOD\n";
  s << fmt::format("set title \"Torques: {}\" font ',13'\n", enhanced_safe_text(title));
  s << "set xlabel \"t [orbits]\" font ',12'\nset ylabel \"|τ| [N m]\" font ',12'\nset format y '%.1e'\n";
  const std::string cmd =
      "plot $tq using 1:2 with lines lw 1.5 lc rgb '#8b4513' title 'aerodynamic (17)', \\\n"
      "     $tq using 1:3 with lines lw 1.5 lc rgb '#ff7f00' title 'solar (19)', \\\n"
      "     $tq using 1:4 with lines lw 1.5 lc rgb '#2e8b57' title 'gravity gradient (21)', \\\n"
      "     $tq using 1:5 with lines lw 2.2 lc rgb '#000000' title 'environment total', \\\n"
      "     $tq using 1:6 with lines lw 1.8 lc rgb '#1f5fa8' title 'spin + damping (65, 66)', \\\n"
      "     $tq using 1:7 with lines lw 1.8 lc rgb '#b22222' title 'potential (70)'\n";
  s << simulation_terminals(cmd, png, svg);
  return s.str();
}

void write_simulation_plots(const sim::Trajectory& tr, const std::string& title, const std::filesystem::path& dir) {
  run_gnuplot_two_outputs([&](const auto& p, const auto& v) { return path_plot_script(tr, title, p, v); },
                          dir / "path.png", dir / "path.svg");
  run_gnuplot_two_outputs([&](const auto& p, const auto& v) { return torque_plot_script(tr, title, p, v); },
                          dir / "torques.png", dir / "torques.svg");
}

}  // namespace sailcone::plot
