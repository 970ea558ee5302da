#include "sailcone/plot/periodic_plot.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/config/config_fields.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/plot/bifurcation_plot.hpp"

namespace sailcone::plot {

namespace {

// Okabe-Ito: told apart with every common colour-vision deficiency.
const char* const palette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};

std::string label(const PeriodicResponse& r, std::size_t i) {
  return enhanced_safe_text(fmt::format("#{} {} ({})", i,
                                        r.continues ? *r.continues : std::string("from the simulation"),
                                        equilibria::verdict_label(r.orbit.verdict)));
}

/// A bifurcation type as a reader names it; data-block labels get no escape processing, so the
/// '_' of "neimark_sacker" would become a subscript.
std::string bifurcation_name(const std::string& type) {
  if (type == "neimark_sacker") return "Neimark-Sacker";
  if (type == "period_doubling") return "period doubling";
  if (type == "hopf") return "Hopf";
  std::string out = type;
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
}

bool settles(const PeriodicResponse& r) {
  return std::find(r.found_from.begin(), r.found_from.end(), "simulation end state") != r.found_from.end();
}

std::string style(const PeriodicResponse& r, std::size_t i) {
  const bool stable = r.orbit.verdict == equilibria::Verdict::stable;
  return fmt::format("lw {} lc rgb '{}' dt {}", stable ? 2.2 : 1.4, palette[i % 7], stable ? 1 : 2);
}

}  // namespace

std::string periodic_path_script(const PeriodicAnalysis& a, const std::string& title, const std::filesystem::path& png,
                                 const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
  auto extend = [&](double x, double y) {
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  };
  // Zoom on the response the simulation settles on when there is one (the others are far
  // away and would shrink it to a dot), else on all of them.
  const bool any_settled = std::any_of(a.responses.begin(), a.responses.end(), settles);
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    s << fmt::format("$r{} << EOD\n", i);
    for (const auto& p : a.responses[i].samples) {
      const double x = p.beta * std::cos(p.phi), y = p.beta * std::sin(p.phi);
      if (!any_settled || settles(a.responses[i])) extend(x, y);
      s << fmt::format("{} {}\n", x, y);
    }
    if (!a.responses[i].samples.empty()) {
      const auto& p = a.responses[i].samples.front();
      s << fmt::format("{} {}\n", p.beta * std::cos(p.phi), p.beta * std::sin(p.phi));  // closed curve
    }
    s << "EOD\n";
  }
  s << "$ref << EOD\n";
  for (const auto& r : a.responses) {
    const Eigen::Vector3d& n = r.reference_L;
    const double beta = std::atan2(std::hypot(n.x(), n.y()), n.z()), phi = std::atan2(-n.x(), n.y());
    const double x = beta * std::cos(phi), y = beta * std::sin(phi);
    // The error is measured from the reference: the zoom shows it beside the response.
    if (!any_settled || settles(r)) extend(x, y);
    s << fmt::format("{} {}\n", x, y);
  }
  s << "EOD\n";
  // Zoom on the responses: a square window with a 15 % margin (at least 0.05 rad).
  if (a.responses.empty()) lo_x = lo_y = -3.0, hi_x = hi_y = 3.0;  // the whole sphere
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
  const double half = std::max({0.5 * (hi_x - lo_x), 0.5 * (hi_y - lo_y), 0.05}) * 1.15;
  // Only what the window shows has a key entry (every response is in periodic.json).
  const auto visible = [&](const PeriodicResponse& r) {
    return std::any_of(r.samples.begin(), r.samples.end(), [&](const auto& p) {
      const double x = p.beta * std::cos(p.phi), y = p.beta * std::sin(p.phi);
      return std::abs(x - cx) <= half && std::abs(y - cy) <= half;
    });
  };
  s << fmt::format("set title \"Periodic responses of n in L over one orbit{}: {}\" noenhanced font ',13'\n",
                   any_settled ? " (zoomed on the one the simulation settles on)" : "", enhanced_safe_text(title));
  s << fmt::format("set size square\nset xrange [{}:{}]\nset yrange [{}:{}]\n", cx - half, cx + half, cy - half,
                   cy + half);
  s << azimuthal_view_with_side_key();
  std::string cmd = "plot ";
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    const PeriodicResponse& r = a.responses[i];
    cmd += fmt::format("$r{} using 1:2 with lines {} {}, \\\n     ", i, style(r, i),
                       visible(r) ? fmt::format("title \"{}\"", label(r, i)) : std::string("notitle"));
  }
  cmd += a.responses.empty() ? "NaN notitle\n"
                             : "$ref using 1:2 with points pt 2 ps 1.4 lw 2 lc rgb '#000000' title 'reference'\n";
  s << png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
  return s.str();
}

std::string periodic_error_script(const PeriodicAnalysis& a, const std::string& title, const std::filesystem::path& png,
                                  const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    s << fmt::format("$e{} << EOD\n", i);
    for (const auto& p : a.responses[i].samples)
      s << fmt::format("{} {}\n", p.t / a.period, p.pointing_error * constants::deg_per_rad);
    s << "EOD\n";
  }
  // The one the simulation settles on, when there is one (the unstable ones are tens of
  // degrees away and would flatten it); every response is in periodic.json.
  const bool any_settled = std::any_of(a.responses.begin(), a.responses.end(), settles);
  s << fmt::format("set title \"Pointing error over one period{}: {}\" noenhanced font ',13'\n",
                   any_settled ? " of the response the simulation settles on" : "", enhanced_safe_text(title));
  s << "set xlabel \"t / T (orbit angle / 2π)\" font ',12'\nset ylabel \"pointing error [deg]\" font ',12'\n"
       "set key outside right top font ',10'\n";
  std::string cmd = "plot ";
  bool first = true;
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    if (any_settled && !settles(a.responses[i])) continue;
    cmd += fmt::format("{}$e{} using 1:2 with lines {} title \"{}\"", first ? "" : ", \\\n     ", i,
                       style(a.responses[i], i), label(a.responses[i], i));
    first = false;
  }
  if (first) cmd += "NaN notitle";
  cmd += "\n";
  s << png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
  return s.str();
}

namespace {

/// "damping_gain [N m s/rad]  (simulation.controls.damping_gain)": a key path as an axis label,
/// its unit from the config's field tables (degrees under *_deg keys; none when no row says).
std::string parameter_label(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  const std::string section = dot == std::string::npos ? std::string() : path.substr(0, dot);
  const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
  std::string unit;
  for (const config::SectionDoc& s : config::config_sections()) {
    if (s.path != section) continue;
    for (const config::FieldDoc& f : s.fields) {
      if (f.key == key) unit = std::string(f.unit);
    }
  }
  if (unit.empty() && key.size() > 4 && key.compare(key.size() - 4, 4, "_deg") == 0) unit = "deg";
  return unit.empty() ? fmt::format("{}  ({})", key, path) : fmt::format("{} [{}]  ({})", key, unit, path);
}

}  // namespace

void write_continuation_plot(const ContinuationResult& r, const std::string& parameter, bool beta,
                             const std::string& title, const std::filesystem::path& dir) {
  auto script = [&](const std::filesystem::path& png, const std::filesystem::path& svg) {
    std::ostringstream s;
    s << embedded_plot_style();
    // Two columns per row: stable and unstable values (the other NaN), so each is drawn in its
    // own style and the line breaks where the verdict changes.
    // A bifurcation's own row carries both columns, so the two styles meet there.
    auto y_of = [&](const BranchPoint& p) {
      return beta ? p.beta_mean : p.pointing_error_mean * constants::deg_per_rad;
    };
    auto y_at = [&](const Bifurcation& b) {  // on the branch, between its bracketing points
      const BranchPoint& a = r.points[b.point - 1];
      const BranchPoint& c = r.points[std::min(b.point, r.points.size() - 1)];
      const double w = c.parameter != a.parameter ? (b.parameter - a.parameter) / (c.parameter - a.parameter) : 0.0;
      return y_of(a) + w * (y_of(c) - y_of(a));
    };
    s << "$b << EOD\n";
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      for (const Bifurcation& b : r.bifurcations) {
        if (b.point == i) s << fmt::format("{} {} {}\n", b.parameter, y_at(b), y_at(b));
      }
      const BranchPoint& p = r.points[i];
      const bool st = p.orbit.verdict == equilibria::Verdict::stable;
      s << fmt::format("{} {} {}\n", p.parameter, st ? fmt::format("{}", y_of(p)) : "NaN",
                       st ? "NaN" : fmt::format("{}", y_of(p)));
    }
    s << "EOD\n$f << EOD\n";
    for (const Bifurcation& b : r.bifurcations)
      s << fmt::format(
          "{} {} \"{}\" {}\n", b.parameter, y_at(b), bifurcation_name(b.type),
          std::accumulate(b.multipliers.begin(), b.multipliers.end(), 0.0,
                          [](double m, const std::complex<double>& z) { return std::max(m, std::abs(z)); }));
    s << "EOD\n";
    // Each point's pointing error range over its period (min = max - peak-to-peak), and its
    // largest Floquet multiplier modulus: the lower panel, where stability is read off |mu| = 1.
    s << "$band << EOD\n";
    double x_lo = INFINITY, x_hi = -INFINITY;
    for (const BranchPoint& p : r.points) {
      const double mx = p.pointing_error_max * constants::deg_per_rad;
      s << fmt::format("{} {} {} {}\n", p.parameter, mx - p.pointing_error_peak_to_peak * constants::deg_per_rad, mx,
                       p.orbit.max_multiplier_modulus);
      x_lo = std::min(x_lo, p.parameter);
      x_hi = std::max(x_hi, p.parameter);
    }
    if (r.points.empty()) s << "NaN NaN NaN NaN\n";
    s << "EOD\n";
    // The branches of period 2 T switched onto at period doublings: parameter, the stable and
    // unstable value (as $b), largest |mu|; a blank line between branches.
    bool any_doubled = false;
    for (const DoubledBranchResult& d : r.doubled_branches)
      any_doubled = any_doubled || (d.branch && !d.branch->branch.points.empty());
    if (any_doubled) {
      s << "$d << EOD\n";
      for (const DoubledBranchResult& d : r.doubled_branches) {
        if (!d.branch) continue;
        for (const BranchPoint& p : d.branch->branch.points) {
          const bool st = p.orbit.verdict == equilibria::Verdict::stable;
          s << fmt::format("{} {} {} {}\n", p.parameter, st ? fmt::format("{}", y_of(p)) : "NaN",
                           st ? "NaN" : fmt::format("{}", y_of(p)), p.orbit.max_multiplier_modulus);
        }
        s << "\n";
      }
      s << "EOD\n";
    }
    s << fmt::format("set title \"Continuation in {}: {}\" noenhanced font ',13'\n", noenhanced_safe_text(parameter),
                     noenhanced_safe_text(title));
    // A branch along which the value is constant to round-off (a response that does not move
    // with the parameter) would autoscale onto the noise: the y axis spans at least 10 % of the
    // value (or 1e-3 near zero) around it. The pointing error's band counts.
    double lo = INFINITY, hi = -INFINITY;
    for (const BranchPoint& p : r.points) {
      lo = std::min(lo, y_of(p));
      hi = std::max(hi, y_of(p));
      if (!beta) {
        lo = std::min(lo, (p.pointing_error_max - p.pointing_error_peak_to_peak) * constants::deg_per_rad);
        hi = std::max(hi, p.pointing_error_max * constants::deg_per_rad);
      }
    }
    for (const DoubledBranchResult& d : r.doubled_branches) {
      if (!d.branch) continue;
      for (const BranchPoint& p : d.branch->branch.points) {
        lo = std::min(lo, y_of(p));
        hi = std::max(hi, y_of(p));
      }
    }
    std::string top_range;
    if (std::isfinite(lo) && std::isfinite(hi)) {
      const double mid = 0.5 * (lo + hi), least = std::max(1e-3, 0.1 * std::abs(mid));
      if (hi - lo < least) top_range = fmt::format("set yrange [{}:{}]\n", mid - 0.5 * least, mid + 0.5 * least);
    }
    const std::string x_range =
        std::isfinite(x_lo) && x_hi > x_lo ? fmt::format("set xrange [{}:{}]\n", x_lo, x_hi) : std::string();
    // Two panels on one parameter axis, margins fixed so that they line up (and so that the PNG
    // and the SVG place them alike). The commands run once per terminal: each pass starts clean.
    std::string cmd = "unset arrow\nunset label\nunset logscale\nset autoscale\nset multiplot\n";
    cmd +=
        "set lmargin at screen 0.09\nset rmargin at screen 0.78\nset tmargin at screen 0.89\n"
        "set bmargin at screen 0.43\n";
    cmd += x_range + top_range + "set format x ''\nunset xlabel\n";
    cmd += beta ? "set ylabel \"mean β over one period [rad]\" font ',12'\n"
                : "set ylabel \"pointing error over one period [deg]\" font ',12'\n";
    cmd += "set key at screen 0.79,screen 0.89 left top Left reverse box lw 0.5 font ',10'\n";
    cmd += "plot ";
    if (!beta)
      cmd +=
          "$band using 1:2:3 with filledcurves fc rgb '#d9d9d9' fs solid 1.0 noborder title 'min–max over one "
          "period', \\\n     ";
    cmd += fmt::format(
        "$b using 1:2 with linespoints lw 2.4 pt 7 ps 0.5 lc rgb '#000000' title 'stable{}', \\\n"
        "     $b using 1:3 with linespoints lw 1.6 dt 2 pt 6 ps 0.5 lc rgb '#888888' title 'unstable{}'",
        beta ? "" : " (mean)", beta ? "" : " (mean)");
    if (any_doubled) {
      cmd +=
          ", \\\n     $d using 1:2 with linespoints lw 2.4 pt 5 ps 0.5 lc rgb '#0072B2' title 'period 2T, stable', \\\n"
          "     $d using 1:3 with linespoints lw 1.6 dt 2 pt 4 ps 0.5 lc rgb '#56B4E9' title 'period 2T, unstable'";
    }
    if (!r.bifurcations.empty()) {
      cmd +=
          ", \\\n     $f using 1:2 with points pt 7 ps 1.2 lc rgb '#D55E00' title 'bifurcation', \\\n"
          "     $f using 1:2:3 with labels offset 0,1.2 font ',10' notitle";
    }
    cmd += "\n";
    // The lower panel: max |mu| against the parameter, with the stability boundary.
    cmd +=
        "unset title\nset format x '%g'\nset yrange [0:*]\nset offsets 0,0,graph 0.1,0\nset tmargin at screen 0.39\nset bmargin at screen 0.1\n";
    cmd += fmt::format("set xlabel \"{}\" noenhanced font ',12'\n", noenhanced_safe_text(parameter_label(parameter)));
    cmd +=
        "set ylabel \"largest |μ|\" font ',12'\nset key at screen 0.79,screen 0.39 left top Left reverse box "
        "lw 0.5 font ',10'\n";
    cmd +=
        "plot $band using 1:4 with linespoints lw 2 pt 7 ps 0.5 lc rgb '#0072B2' title 'largest |μ| (Floquet)', "
        "\\\n     1 with lines dt 2 lw 1.5 lc rgb '#000000' title '|μ| = 1: stable below'";
    if (any_doubled)
      cmd += ", \\\n     $d using 1:4 with linespoints lw 1.5 pt 5 ps 0.4 lc rgb '#56B4E9' title 'period 2T'";
    if (!r.bifurcations.empty()) cmd += ", \\\n     $f using 1:4 with points pt 7 ps 1.2 lc rgb '#D55E00' notitle";
    cmd += "\nunset multiplot\n";
    s << png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
    return s.str();
  };
  run_gnuplot_two_outputs(script, dir / "continuation.png", dir / "continuation.svg");
}

void write_periodic_plots(const PeriodicAnalysis& a, const std::string& title, const std::filesystem::path& dir) {
  run_gnuplot_figures(
      {{"periodic_path", [&](const auto& p, const auto& v) { return periodic_path_script(a, title, p, v); }},
       {"periodic_error", [&](const auto& p, const auto& v) { return periodic_error_script(a, title, p, v); }}},
      dir);
}

}  // namespace sailcone::plot
