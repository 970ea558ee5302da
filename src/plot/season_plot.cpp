#include "sailcone/plot/season_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

namespace {

constexpr double deg = constants::deg_per_rad;

/// The shading of one run of dates, half a step either side so a single date shows.
std::string shade(const season::SeasonAnalysis& a, const season::SeasonInterval& i, std::string_view colour, int id,
                  double origin) {
  const auto& r = a.records;
  const double half_lo = i.first > 0 ? 0.5 * (r[i.first].jd - r[i.first - 1].jd) : 0.0;
  const double half_hi = i.last + 1 < r.size() ? 0.5 * (r[i.last + 1].jd - r[i.last].jd) : 0.0;
  // Seconds from the first date, the panels' x axis.
  const double x0 = origin + (r[i.first].jd - half_lo - r.front().jd) * constants::day;
  const double x1 = origin + (r[i.last].jd + half_hi - r.front().jd) * constants::day;
  return fmt::format(
      "set object {} rect from first {}, graph 0 to first {}, graph 1 behind fc rgb '{}' fs solid 0.35 noborder\n", id,
      x0, x1 == x0 ? x0 + 0.02 * constants::day : x1, colour);
}

}  // namespace

std::string season_script(const season::SeasonAnalysis& a, const std::string& title, const std::filesystem::path& png,
                          const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  s << "$d << EOD\n";
  for (const season::SeasonRecord& r : a.records) {
    const double x = (r.jd - a.records.front().jd) * constants::day;
    auto v = [&](bool have, double value) {
      return have && std::isfinite(value) ? fmt::format("{}", value) : std::string("NaN");
    };
    s << fmt::format("{} {} {} {} {} {} {}\n", x, r.sun_angle_to_orbit_normal * deg, r.eclipse_fraction * 100.0,
                     v(r.found, r.pointing_error_mean * deg), v(r.found, r.pointing_error_peak_to_peak * deg),
                     v(r.found, r.raise_rate_km_per_day), v(r.found, r.pointing_error_max * deg));
  }
  s << "EOD\n";
  const double span_days = a.records.back().jd - a.records.front().jd;
  // The time axis is gnuplot's (seconds from 1970, JD 2440587.5), so ticks read as dates.
  const double first_unix = (a.records.front().jd - 2440587.5) * constants::day;
  std::string objects;
  int id = 1;
  for (const season::SeasonInterval& i : a.lost) objects += shade(a, i, "#999999", id++, first_unix);
  for (const season::SeasonInterval& i : a.unstable) objects += shade(a, i, okabe_ito::vermillion, id++, first_unix);
  std::string cmd;
  // The title is the whole figure's, above the first panel: set on that panel it left a blank
  // band over the figure. The commands run once per terminal: each pass starts clean.
  cmd += "unset title\nunset xlabel\nunset y2label\nunset y2tics\n";
  cmd += fmt::format("set multiplot layout 3,1 title \"{}\" font ',13' margins 0.08,0.90,0.08,0.93 spacing 0,0.04\n",
                     titled("Season along the year", title, 130));
  cmd += fmt::format("set xdata time\nset format x '{}'\n", span_days > 60 ? "%b %Y" : "%d %b");
  cmd += fmt::format("set xrange [{}:{}]\n", first_unix, first_unix + span_days * constants::day);
  // Keys in a row above the curves: 30 % headroom on every panel.
  cmd += "set key inside top left horizontal font ',10' opaque\nset offsets graph 0, graph 0, graph 0.3, graph 0\n";
  cmd += objects;
  // Panel 1: the geometry.
  double eclipse_max = 0.0;
  for (const season::SeasonRecord& r : a.records) eclipse_max = std::max(eclipse_max, r.eclipse_fraction * 100.0);
  cmd += "set ylabel 'sun to orbit normal [deg]' font ',11'\nset y2label 'eclipse [% of orbit]' font ',11'\n";
  cmd += fmt::format("set y2range [0:{}]\n", std::max(1.0, 1.35 * eclipse_max));
  cmd += "set ytics nomirror\nset y2tics\nset format x ''\n";
  cmd += fmt::format(
      "plot $d using ($1+{0}):2 with lines lw 2 lc rgb '{1}' title 'sun angle to orbit normal', "
      "$d using ($1+{0}):3 axes x1y2 with lines lw 1.6 dt 2 lc rgb '{2}' title 'eclipse fraction'\n",
      first_unix, okabe_ito::blue, okabe_ito::black);
  // The other panels have no right axis: no ticks there either (they read as an unlabelled one).
  cmd += "unset y2label\nunset y2tics\nset ytics nomirror\n";
  // Panel 2: the pointing error.
  cmd += "set ylabel 'pointing error [deg]' font ',11'\n";
  cmd += fmt::format(
      "plot $d using ($1+{0}):4 with lines lw 2 lc rgb '{1}' title 'mean over the period', "
      "$d using ($1+{0}):7 with lines lw 1.2 lc rgb '{2}' title 'max', "
      "$d using ($1+{0}):5 with lines lw 1.6 dt 2 lc rgb '{3}' title 'peak-to-peak'\n",
      first_unix, okabe_ito::blue, okabe_ito::sky_blue, okabe_ito::bluish_green);
  // Panel 3: the raising rate.
  cmd += fmt::format(
      "set format x '{}'\nset xlabel 'date (UTC)   grey: response lost   red: unstable or marginal' font ',11'\n",
      span_days > 60 ? "%b %Y" : "%d %b");
  cmd += "set ylabel 'raising rate [km/day]' font ',11'\n";
  cmd += fmt::format(
      "plot $d using ($1+{0}):6 with lines lw 2 lc rgb '{1}' title 'orbit-averaged da/dt', "
      "0 with lines lw 1 lc rgb '#666666' dt 3 notitle\n",
      first_unix, okabe_ito::vermillion);
  cmd += "unset multiplot\n";
  s << png_and_svg_passes(cmd, png, svg, 1400, 1200, 1100, 950);
  return s.str();
}

void write_season_plot(const season::SeasonAnalysis& a, const std::string& title, const std::filesystem::path& dir) {
  run_gnuplot_two_outputs([&](const auto& p, const auto& v) { return season_script(a, title, p, v); },
                          dir / "season.png", dir / "season.svg");
}

}  // namespace sailcone::plot
