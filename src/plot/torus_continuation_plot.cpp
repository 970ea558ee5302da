#include "sailcone/plot/torus_continuation_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

std::string torus_continuation_script(const TorusContinuationResult& r, const std::string& parameter,
                                      const std::string& title, const std::filesystem::path& png,
                                      const std::filesystem::path& svg) {
  constexpr double deg = constants::deg_per_rad;
  std::ostringstream s;
  s << embedded_plot_style();
  // parameter, stable mean, unstable mean (the other NaN), min, max, largest |mu_n|. At each
  // located stability change a row interpolated between its two points carries both means, so
  // that the two styles meet there.
  s << "$t << EOD\n";
  const auto row = [&](double p, double mean, bool st, bool un, double lo, double hi, double mu) {
    s << fmt::format("{} {} {} {} {} {}\n", p, st ? fmt::format("{}", mean) : "NaN",
                     un ? fmt::format("{}", mean) : "NaN", lo, hi, mu);
  };
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const periodic::InvariantTorus& t = r.points[i].torus;
    if (i > 0) {
      const TorusBranchPoint& a = r.points[i - 1];
      for (const TorusStabilityChange& c : r.changes) {
        const double lo_p = std::min(a.parameter, r.points[i].parameter);
        const double hi_p = std::max(a.parameter, r.points[i].parameter);
        if (c.parameter < lo_p || c.parameter > hi_p || a.torus.stable == t.stable) continue;
        const double w = (c.parameter - a.parameter) / (r.points[i].parameter - a.parameter);
        const auto mix = [&](double u, double v) { return u + w * (v - u); };
        const periodic::InvariantTorus& u = a.torus;
        row(c.parameter, mix(u.pointing_error_mean, t.pointing_error_mean) * deg, true, true,
            mix(u.pointing_error_max - u.pointing_error_peak_to_peak,
                t.pointing_error_max - t.pointing_error_peak_to_peak) *
                deg,
            mix(u.pointing_error_max, t.pointing_error_max) * deg, std::exp(c.largest_exponent));
      }
    }
    row(r.points[i].parameter, t.pointing_error_mean * deg, t.stable, !t.stable,
        (t.pointing_error_max - t.pointing_error_peak_to_peak) * deg, t.pointing_error_max * deg,
        std::exp(t.normal_exponents.front()));
  }
  s << "EOD\n";
  bool any_change = !r.changes.empty();
  if (any_change) {
    s << "$c << EOD\n";
    for (const TorusStabilityChange& c : r.changes) {
      s << fmt::format("{} \"{}\"\n", c.parameter,
                       c.at_fold                  ? "fold"
                       : c.exponents_at_zero == 2 ? "torus NS"
                                                  : "real multiplier");
    }
    s << "EOD\n";
  }
  s << fmt::format("set title \"Invariant torus continued in {}: {}\" noenhanced font ',13'\n",
                   noenhanced_safe_text(parameter), noenhanced_safe_text(title));
  s << fmt::format("set xlabel \"{}\" noenhanced font ',12'\n", noenhanced_safe_text(parameter));
  s << "set ylabel \"pointing error over the torus [deg]\" font ',12'\n"
       "set y2label \"largest normal multiplier modulus\" font ',12'\nset y2tics\nset ytics nomirror\n"
       "set key outside right top font ',10'\nset grid\n";
  std::string cmd =
      "plot $t using 1:4:5 with filledcurves fs transparent solid 0.15 lc rgb '#0072B2' title 'min-max over the "
      "torus', \\\n"
      "     $t using 1:2 with lines lw 2 lc rgb 'black' title 'mean, stable', \\\n"
      "     $t using 1:3 with lines lw 2 dt 2 lc rgb 'black' title 'mean, unstable', \\\n"
      "     $t using 1:6 axes x1y2 with lines lw 1.2 lc rgb '#D55E00' title 'largest |mu_n|', \\\n"
      "     1 axes x1y2 with lines lw 0.8 dt 3 lc rgb '#D55E00' notitle";
  if (any_change) {
    cmd +=
        ", \\\n     $c using 1:(1):2 axes x1y2 with labels point pt 7 ps 1.2 lc rgb '#D55E00' offset 0,1 "
        "font ',10' title 'stability change'";
  }
  cmd += "\n";
  s << png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
  return s.str();
}

void write_torus_continuation_plot(const TorusContinuationResult& r, const std::string& parameter,
                                   const std::string& title, const std::filesystem::path& dir) {
  run_gnuplot_figures(
      {{"continuation",
        [&](const auto& png, const auto& svg) { return torus_continuation_script(r, parameter, title, png, svg); }}},
      dir);
}

}  // namespace sailcone::plot
