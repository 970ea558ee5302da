#include "sailcone/plot/min_gain_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

namespace {

std::string curve_label(const control::BranchGainCurve& c) {
  if (c.type == equilibria::EquilibriumType::iii_b_plus) {
    return fmt::format("III.B(±π/2){}", c.cos_beta_sign > 0 ? "+" : "−");
  }
  return fmt::format("{}{}", equilibria::type_id(c.type), c.cos_beta_sign > 0 ? "+" : "−");
}

// Okabe-Ito colours with a dash pattern each, so that no two curves look alike even in grey.
constexpr std::array<std::string_view, 7> colours{okabe_ito::black,        okabe_ito::blue,   okabe_ito::vermillion,
                                                  okabe_ito::bluish_green, okabe_ito::orange, okabe_ito::reddish_purple,
                                                  okabe_ito::sky_blue};
constexpr std::array<int, 4> dashes{1, 2, 4, 5};

}  // namespace

MinGainPlotTarget min_gain_plot_target(const control::MinGainResult& r, double orbit_rate) {
  const control::Target& t = r.target;
  return {t.closed ? equilibria::signed_type_id(t.closed->type, t.closed->cos_beta_sign) : std::string("target"),
          t.omega_n / orbit_rate, std::acos(std::clamp(t.n_L.z(), -1.0, 1.0)), r.k_min};
}

std::string min_gain_plot_script(const std::vector<control::BranchGainCurve>& curves, GainAbscissa x,
                                 const MinGainPlotOptions& options, const std::filesystem::path& png,
                                 const std::filesystem::path& svg) {
  const bool by_spin = x == GainAbscissa::spin_ratio;
  const auto abscissa = [&](const control::BranchGainCurve& c, std::size_t i) {
    return by_spin ? c.spin_ratio[i] : c.beta[i] * constants::deg_per_rad;
  };
  // The extent of what is drawn: k_min for the log axis, the abscissa for the range.
  double k_max = 0.0, x_lo = 1e300, x_hi = -1e300;
  for (const auto& c : curves) {
    if (!by_spin && !c.raises_orbit) continue;
    for (std::size_t i = 0; i < c.k_min.size(); ++i) {
      k_max = std::max(k_max, c.k_min[i]);
      x_lo = std::min(x_lo, abscissa(c, i));
      x_hi = std::max(x_hi, abscissa(c, i));
    }
  }
  if (options.target) {
    k_max = std::max(k_max, options.target->k_min);
    const double tx = by_spin ? options.target->spin_ratio : options.target->beta * constants::deg_per_rad;
    x_lo = std::min(x_lo, tx), x_hi = std::max(x_hi, tx);
  }
  // Four decades below the largest k_min: where a curve dives toward k_min = 0 (a branch
  // turning stable) it leaves through the bottom instead of squashing the rest. Below that,
  // a strip holds the branches that need no gain.
  const double top = k_max > 0.0 ? k_max * 2.0 : 1e-4;
  const double bottom = top * 5e-5;
  const double strip_lo = bottom / 15.0;

  std::ostringstream s;
  s << embedded_plot_style();
  s << "set logscale y\nset key outside right top vertical box font ',10'\n";
  s << "set ylabel \"k_{min} = k_n [N m/rad]  (τ_{c2} = k_n (n×n_o)|n·n_o|, Eq. 70)\" font ',12'\n";
  const std::string sub = options.title.empty() ? "" : "\\n{/*0.85 " + wrapped_title(options.title, 120, 1) + "}";
  if (by_spin) {
    s << "set xlabel \"ω_{no} / ω_o\" font ',12'\n";
    s << "set title \"Minimum stabilizing potential gain along every branch (closed form, damped system)" << sub
      << "\" font ',13'\n";
  } else {
    s << "set xlabel \"cone angle β [deg]\" font ',12'\n";
    s << "set title \"Minimum stabilizing potential gain along the orbit-raising branches" << sub << "\" font ',13'\n";
  }
  if (x_lo <= x_hi) {
    const double pad = by_spin ? 0.0 : std::max(1.0, 0.03 * (x_hi - x_lo));
    s << fmt::format("set xrange [{}:{}]\n", by_spin ? x_lo : std::max(0.0, x_lo - pad),
                     by_spin ? x_hi : std::min(180.0, x_hi + pad));
  }
  s << fmt::format("set yrange [{}:{}]\n", strip_lo, top);
  // Decade tics on the k_min part only; the strip below is named instead.
  s << "set ytics () \n";
  for (double d = std::pow(10.0, std::ceil(std::log10(bottom))); d <= top; d *= 10.0) {
    s << fmt::format("set ytics add ('10^{{{:.0f}}}' {})\n", std::log10(d), d);
  }
  s << fmt::format("set ytics add ('k_{{min}} = 0' {})\n", std::sqrt(strip_lo * bottom));
  s << fmt::format(
      "set object 1 rect from graph 0, first {} to graph 1, first {} fc rgb '#f2f2f2' fs solid 1.0 noborder behind\n",
      strip_lo, bottom);
  s << fmt::format(
      "set label 1 \"stable without control (k_{{min}} = 0)\" at graph 0.995, first {} right font ',9' tc rgb '#555555'\n",
      bottom / 1.6);

  std::vector<std::string> plots;
  std::size_t idx = 0;
  for (const auto& c : curves) {
    if (!by_spin && !c.raises_orbit) continue;
    if (c.type == equilibria::EquilibriumType::iii_b_minus) continue;  // same curve as III.B(+pi/2)
    if (c.k_min.empty()) continue;
    std::ostringstream need, free;
    bool any_need = false, any_free = false;
    for (std::size_t i = 0; i < c.k_min.size(); ++i) {
      if (c.k_min[i] > 0.0) {
        // A curve diving toward k_min = 0 ends at the strip's edge rather than crossing it.
        need << fmt::format("{} {}\n", abscissa(c, i), std::max(c.k_min[i], bottom));
        free << "\n";
        any_need = true;
      } else {
        need << "\n";  // a gap where no gain is needed
        free << fmt::format("{} {}\n", abscissa(c, i),
                            std::sqrt(strip_lo * bottom) * std::pow(1.5, static_cast<double>(idx % 5) - 2.0));
        any_free = true;
      }
    }
    const std::string colour(colours[idx % colours.size()]);
    const int dash = dashes[idx % dashes.size()];  // 7 colours x 4 dashes: 28 distinct curves
    const std::string name = fmt::format("c{}", idx);
    const std::string label = curve_label(c);
    if (any_need) {
      s << '$' << name << " << EOD\n" << need.str() << "EOD\n";
      plots.push_back(
          fmt::format("${} using 1:2 with lines lw 2.2 dt {} lc rgb '{}' title '{}'", name, dash, colour, label));
    }
    if (any_free) {
      s << '$' << name << "_free << EOD\n" << free.str() << "EOD\n";
      plots.push_back(fmt::format("${}_free using 1:2 with lines lw 4 dt {} lc rgb '{}' title '{}'", name, dash, colour,
                                  any_need ? label + " (k_{min} = 0)" : label + " (stable, k_{min} = 0)"));
    }
    ++idx;
  }
  if (options.target) {
    const auto& t = *options.target;
    const double tx = by_spin ? t.spin_ratio : t.beta * constants::deg_per_rad;
    const double ty = t.k_min > 0.0 ? t.k_min : std::sqrt(strip_lo * bottom);
    s << fmt::format("$target << EOD\n{} {}\nEOD\n", tx, ty);
    const std::string value =
        t.k_min > 0.0 ? fmt::format("k_{{min}} = {:.3g} N m/rad", t.k_min) : std::string("k_{min} = 0");
    s << fmt::format("set label 2 \"{}: {}\" at {},{} left offset 1.2,1.0 font ',10' tc rgb '{}'\n",
                     enhanced_safe_text(t.label), value, tx, ty, okabe_ito::vermillion);
    plots.push_back(fmt::format("$target using 1:2 with points pt 3 ps 1.6 lw 2.5 lc rgb '{}' title 'target ({})'",
                                okabe_ito::vermillion, enhanced_safe_text(t.label)));
  }
  if (plots.empty()) {
    s << "$none << EOD\n0 1\nEOD\n";
    plots.push_back("$none using 1:2 with points pt 0 title 'no branch in the range'");
  }
  std::string cmd = "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) cmd += (i ? ", \\\n     " : "") + plots[i];
  cmd += "\n";
  s << png_and_svg_passes(cmd, png, svg, 1500, 900, 1200, 720);
  return s.str();
}

void write_min_gain_plot(const std::vector<control::BranchGainCurve>& curves, GainAbscissa x,
                         const MinGainPlotOptions& options, const std::filesystem::path& png,
                         const std::filesystem::path& svg) {
  run_gnuplot_two_outputs([&](const auto& p, const auto& v) { return min_gain_plot_script(curves, x, options, p, v); },
                          png, svg);
}

}  // namespace sailcone::plot
