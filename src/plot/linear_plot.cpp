#include "sailcone/plot/linear_plot.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

namespace {

constexpr std::string_view loop_colours[] = {"#0072B2", "#D55E00", "#009E73"};

}  // namespace

std::string root_locus_script(const RootLocusAnalysis& a, const std::string& title, const std::filesystem::path& png,
                              const std::filesystem::path& svg) {
  const linear::RootLocus& l = a.locus;
  const double w_o = a.orbit_rate;
  std::ostringstream s;
  s << embedded_plot_style() << viridis_palette() << "\n";
  s << "$ev << EOD\n";
  for (const linear::LocusPoint& p : l.points) {
    for (const auto& z : p.eigenvalues)
      s << fmt::format("{} {} {}\n", z.real() / w_o, z.imag() / w_o, std::log10(p.gain));
  }
  s << "EOD\n$config << EOD\n";
  // The eigenvalues at the grid gain nearest the config's (log distance).
  const linear::LocusPoint* at_config = nullptr;
  if (l.config_gain > 0.0) {
    for (const linear::LocusPoint& p : l.points) {
      if (!at_config ||
          std::abs(std::log(p.gain / l.config_gain)) < std::abs(std::log(at_config->gain / l.config_gain)))
        at_config = &p;
    }
  }
  if (at_config) {
    for (const auto& z : at_config->eigenvalues) s << fmt::format("{} {}\n", z.real() / w_o, z.imag() / w_o);
  }
  s << "EOD\n$zeta << EOD\n";
  for (const linear::LocusPoint& p : l.points) s << fmt::format("{} {}\n", p.gain, p.least_damping_ratio);
  s << "EOD\n";
  const std::string key(linear::gain_key(l.gain));
  const std::string unit(linear::gain_unit(l.gain));
  std::ostringstream cmd;
  // The commands run once per terminal: what the second panel sets (the gains' log axis and
  // range, the crossings' arrows) must not reach the first panel of the SVG pass, which was
  // drawn empty.
  cmd << "unset arrow\nunset label\nunset logscale\nset autoscale\n";
  cmd << "set multiplot layout 2,1 margins 0.1,0.86,0.08,0.9 spacing 0,0.1\n";
  cmd << fmt::format("set title \"Root locus of {} in {}: {}\" noenhanced font ',13'\n", noenhanced_safe_text(a.target),
                     key, noenhanced_safe_text(title));
  cmd << "set xlabel 'Re({/Symbol l}) / {/Symbol w}_o' font ',12'\nset ylabel 'Im({/Symbol l}) / {/Symbol w}_o' font ',12'\n"
         "unset logscale\nset format x '%g'\nset format y '%g'\n";
  cmd << fmt::format("set cblabel 'log10 of {} [{}]' noenhanced font ',11'\nset colorbox\n", key, unit);
  cmd << "set arrow 1 from 0, graph 0 to 0, graph 1 nohead lw 1.5 dt 2 lc rgb '#000000' front\n"
         "set label 1 'stability boundary (Re = 0)' at first 0, graph 0.96 offset 0.5,0 font ',10'\n"
         "set key top left font ',10'\n";
  cmd << "plot $ev using 1:2:3 with points pt 7 ps 0.5 lc palette title 'eigenvalues'";
  if (at_config) {
    cmd << fmt::format(
        ", $config using 1:2 with points pt 2 ps 1.5 lw 2 lc rgb '#000000' title 'at the config gain {:.4g}' noenhanced",
        at_config->gain);
  }
  cmd << "\n";
  cmd << "unset arrow 1\nunset label 1\nunset colorbox\n";
  cmd << fmt::format("set title \"Least-damped mode against {}\" noenhanced font ',12'\n", key);
  cmd << fmt::format(
      "set xlabel '{} [{}]' noenhanced font ',12'\nset ylabel 'least damping ratio {{/Symbol z}}' font ',12'\n", key,
      unit);
  cmd << "set logscale x\nset format x '10^{%L}'\n";
  if (!l.points.empty()) cmd << fmt::format("set xrange [{}:{}]\n", l.points.front().gain, l.points.back().gain);
  int arrow = 2;
  for (const linear::Crossing& c : l.crossings) {
    cmd << fmt::format(
        "set arrow {0} from {1}, graph 0 to {1}, graph 1 nohead lw 1.5 dt 3 lc rgb '#D55E00'\n"
        "set label {0} '{2} {1:.4g}' noenhanced at {1}, graph 0.9 offset 0.5,0 font ',10' tc rgb '#D55E00'\n",
        arrow, c.gain, c.kind == "hopf" ? "Hopf" : "real crossing");
    ++arrow;
  }
  if (l.config_gain > 0.0) {
    cmd << fmt::format(
        "set arrow {0} from {1}, graph 0 to {1}, graph 1 nohead lw 1.5 lc rgb '#0072B2'\n"
        "set label {0} 'config {1:.4g}' noenhanced at {1}, graph 0.1 offset 0.5,0 font ',10' tc rgb '#0072B2'\n",
        arrow, l.config_gain);
  }
  cmd << "plot $zeta using 1:2 with lines lw 2.2 lc rgb '#000000' title 'least {/Symbol z}', 0 with lines dt 2 lc rgb '#888888' notitle\n";
  cmd << "unset multiplot\n";
  s << png_and_svg_passes(cmd.str(), png, svg, 1300, 1300, 1000, 1000);
  return s.str();
}

void write_root_locus_plot(const RootLocusAnalysis& a, const std::string& title, const std::filesystem::path& dir) {
  run_gnuplot_two_outputs([&](const auto& p, const auto& v) { return root_locus_script(a, title, p, v); },
                          dir / "root_locus.png", dir / "root_locus.svg");
}

std::string bode_script(const LinearEquilibrium& e, const std::string& title, const std::filesystem::path& png,
                        const std::filesystem::path& svg) {
  const linear::FrequencyResponse r = linear::loop_frequency_response(e.model);
  std::ostringstream s;
  s << embedded_plot_style();
  std::vector<std::size_t> loops;
  for (std::size_t j = 0; j < r.loops.size(); ++j) {
    if (e.model.K.row(static_cast<Eigen::Index>(j)).norm() > 0.0) loops.push_back(j);
  }
  for (std::size_t j : loops) {
    s << fmt::format("$l{} << EOD\n", j);
    double unwrap = 0.0;
    double prev = 0.0;
    for (std::size_t i = 0; i < r.omega.size(); ++i) {
      double ph = std::arg(r.loops[j][i]) * 180.0 / std::numbers::pi;
      if (i > 0) {
        while (ph + unwrap - prev > 180.0) unwrap -= 360.0;
        while (ph + unwrap - prev < -180.0) unwrap += 360.0;
      }
      prev = ph + unwrap;
      s << fmt::format("{} {} {}\n", r.omega[i], 20.0 * std::log10(std::abs(r.loops[j][i])), prev);
    }
    s << "EOD\n";
  }
  std::ostringstream cmd;
  cmd << "set multiplot layout 2,1 margins 0.1,0.95,0.08,0.9 spacing 0,0.08\n";
  cmd << fmt::format("set title \"Loop transfer at the control-torque input, {}: {}\" noenhanced font ',13'\n",
                     noenhanced_safe_text(e.id), noenhanced_safe_text(title));
  cmd << "set logscale x\nset format x '10^{%L}'\nset xlabel ''\nset ylabel 'magnitude [dB]' font ',12'\n"
         "set key top right font ',10'\n";
  std::string mag = "plot 0 with lines dt 2 lc rgb '#888888' notitle";
  std::string pha = "plot -180 with lines dt 2 lc rgb '#888888' notitle";
  for (std::size_t j : loops) {
    const std::string& name = e.model.inputs[j].name;
    const std::string_view c = loop_colours[j % 3];
    mag += fmt::format(", $l{0} using 1:2 with lines lw 2.2 lc rgb '{1}' title 'L({2})' noenhanced", j, c, name);
    pha += fmt::format(", $l{0} using 1:3 with lines lw 2.2 lc rgb '{1}' title 'L({2})' noenhanced", j, c, name);
  }
  cmd << mag << "\n";
  cmd << "set title ''\nset xlabel 'frequency [rad/s]' font ',12'\nset ylabel 'phase [deg]' font ',12'\n";
  cmd << pha << "\nunset multiplot\n";
  s << png_and_svg_passes(cmd.str(), png, svg, 1300, 1100, 1000, 850);
  return s.str();
}

void write_bode_plot(const LinearEquilibrium& e, const std::string& title, const std::filesystem::path& dir) {
  run_gnuplot_two_outputs([&](const auto& p, const auto& v) { return bode_script(e, title, p, v); }, dir / "bode.png",
                          dir / "bode.svg");
}

}  // namespace sailcone::plot
