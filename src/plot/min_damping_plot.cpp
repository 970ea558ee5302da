#include "sailcone/plot/min_damping_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/plot/bifurcation_plot.hpp"

namespace sailcone::plot {

namespace {

void boundary(std::ostringstream& s, const MinDampingResult& r, const std::string& title) {
  s << "$k << EOD\n";
  for (const MinDampingPoint& p : r.points) {
    if (p.damping_gain_min)
      s << fmt::format("{} {}\n", p.misalign_rotation * constants::deg_per_rad, *p.damping_gain_min);
    else
      s << "\n";  // a gap in the curve
  }
  s << "EOD\n$lo << EOD\n";
  for (const MinDampingPoint& p : r.points) {
    if (p.status == MinDampingStatus::stable_over_range) {
      s << fmt::format("{} {}\n", p.misalign_rotation * constants::deg_per_rad, r.gain_from);
    }
  }
  s << "EOD\n$hi << EOD\n";
  for (const MinDampingPoint& p : r.points) {
    if (p.status == MinDampingStatus::unstable_at_top || p.status == MinDampingStatus::branch_ended) {
      s << fmt::format("{} {}\n", p.misalign_rotation * constants::deg_per_rad, r.gain_to);
    }
  }
  s << "EOD\n";
  s << fmt::format("set title \"Minimum damping gain against misalignment: {}\" noenhanced font ',13'\n",
                   noenhanced_safe_text(title));
  s << "set xlabel \"control-torque rotation about n [deg]\" font ',12'\n"
       "set ylabel \"k_{d,min} [N m s/rad]\" font ',12'\nset logscale y\n"
       "set format y '10^{%L}'\n";
  s << fmt::format("set yrange [{}:{}]\n", r.gain_from / 1.5, r.gain_to * 1.5);
  s << "set label 1 'target stable above the curve' at graph 0.03, graph 0.94 font ',11'\n"
       "set key outside right top font ',10'\n";
  // The design's own k_d, against which each rotation's k_d,min is read.
  if (r.design_damping_gain > 0.0) {
    s << fmt::format(
        "set arrow 2 from graph 0, first {0} to graph 1, first {0} nohead lw 1.5 dt 2 lc rgb '#000000' back\n"
        "set label 3 'design k_d = {0:.4g}' at graph 0.99, first {0} right offset 0,0.7 font ',10'\n",
        r.design_damping_gain);
  }
}

/// "neimark_sacker" as words: an underscore in the enhanced-text label would be a subscript.
std::string loss_words(std::string loss) {
  std::replace(loss.begin(), loss.end(), '_', ' ');
  return loss;
}

void single(std::ostringstream& s, const MinDampingResult& r, const std::string& title) {
  const MinDampingPoint& p = r.points.front();
  s << "$m << EOD\n";
  if (p.torus_branch) {
    // The torus's largest normal multiplier modulus, exp of its largest normal exponent.
    for (const TorusBranchPoint& b : p.torus_branch->points) {
      s << fmt::format("{} {}\n", b.parameter, std::exp(b.torus.normal_exponents.front()));
    }
  } else {
    for (const BranchPoint& b : p.branch.points) {
      s << fmt::format("{} {}\n", b.parameter, b.orbit.max_multiplier_modulus);
    }
  }
  s << "EOD\n";
  s << fmt::format("set title \"Target's largest |μ| against k_d, rotation {:.3g} deg: {}\" noenhanced font ',13'\n",
                   p.misalign_rotation * constants::deg_per_rad, noenhanced_safe_text(title));
  s << "set xlabel \"k_d [N m s/rad]\" font ',12'\n"
    << (p.torus_branch ? "set ylabel \"the torus's largest normal |μ|\" font ',12'\n"
                       : "set ylabel \"largest non-trivial |μ|\" font ',12'\n")
    << "set logscale x\nset logscale y\nset format x '10^{%L}'\nset key outside right top font ',10'\n";
  if (r.design_damping_gain > 0.0) {
    s << fmt::format(
        "set arrow 3 from {0}, graph 0 to {0}, graph 1 nohead lw 1.5 dt 2 lc rgb '#000000'\n"
        "set label 4 'design k_d = {0:.4g}' at {0}, graph 0.08 offset 0.5,0 font ',11'\n",
        r.design_damping_gain);
  }
  if (p.damping_gain_min) {
    s << fmt::format(
        "set arrow 1 from {0}, graph 0 to {0}, graph 1 nohead lw 1.5 dt 3 lc rgb '#D55E00'\n"
        "set label 2 'k_{{d,min}} = {0:.4g} ({1})' at {0}, graph 0.92 offset 0.5,0 font ',11' tc rgb '#D55E00'\n",
        *p.damping_gain_min, loss_words(p.loss));
  }
}

}  // namespace

std::string min_damping_script(const MinDampingResult& r, const std::string& title, const std::filesystem::path& png,
                               const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  std::string cmd;
  if (r.points.size() > 1) {
    boundary(s, r, title);
    cmd =
        "plot $k using 1:2 with linespoints lw 2.4 pt 7 ps 0.8 lc rgb '#0072B2' title 'k_{d,min}', \\\n"
        "     $lo using 1:2 with points pt 11 ps 1.2 lc rgb '#009E73' title 'stable over the whole range', \\\n"
        "     $hi using 1:2 with points pt 9 ps 1.2 lc rgb '#D55E00' title 'not stable at the top of the range'\n";
  } else {
    single(s, r, title);
    cmd =
        "plot $m using 1:2 with linespoints lw 2.4 pt 7 ps 0.8 lc rgb '#0072B2' title 'largest |μ|', \\\n"
        "     1 with lines lw 1.2 dt 2 lc rgb '#000000' title '|μ| = 1'\n";
  }
  s << png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
  return s.str();
}

void write_min_damping_plot(const MinDampingResult& r, const std::string& title, const std::filesystem::path& dir) {
  run_gnuplot_two_outputs([&](const auto& p, const auto& v) { return min_damping_script(r, title, p, v); },
                          dir / "min_damping.png", dir / "min_damping.svg");
}

}  // namespace sailcone::plot
