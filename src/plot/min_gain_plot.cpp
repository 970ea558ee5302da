#include "sailcone/plot/min_gain_plot.hpp"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/plot/bifurcation_plot.hpp"

namespace sailcone::plot {

namespace {
std::string curve_label(const control::BranchGainCurve& c) {
  return fmt::format("{}{}", equilibria::type_id(c.type), c.cos_beta_sign > 0 ? "+" : "−");
}
}  // namespace

std::string min_gain_plot_script(const std::vector<control::BranchGainCurve>& curves, GainAbscissa x,
                                 const std::filesystem::path& png, const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  s << "set logscale y\nset format y '10^{%L}'\nset key outside right top vertical box font ',10'\n";
  s << "set ylabel \"k_{min} = k_n [N m/rad]  (τ_{c2} = k_n (n×n_o)|n·n_o|, Eq. 70)\" font ',12'\n";
  if (x == GainAbscissa::spin_ratio) {
    s << "set xlabel \"ω_{no} / ω_o\" font ',12'\n";
    s << "set title \"Minimum stabilizing potential gain along every branch (closed form, damped system)\" font ',13'\n";
  } else {
    s << "set xlabel \"cone angle β [rad]\" font ',12'\n";
    s << "set title \"Minimum stabilizing potential gain along the orbit-raising branches\" font ',13'\n";
    s << "set xrange [0:pi]\nset xtics ('0' 0, 'π/4' pi/4, 'π/2' pi/2, '3π/4' 3*pi/4, 'π' pi)\n";
  }
  const std::array<const char*, 10> colors{"#000000", "#1f5fa8", "#b22222", "#2e8b57", "#8b4513",
                                           "#6a3d9a", "#ff7f00", "#17becf", "#7f7f7f", "#bcbd22"};
  std::vector<std::string> plots;
  std::vector<std::string> zero_only;
  std::size_t idx = 0;
  double k_max = 0.0;
  for (const auto& c : curves) {
    if (x == GainAbscissa::cone_angle && !c.raises_orbit) continue;
    if (c.type == equilibria::EquilibriumType::iii_b_minus) continue;  // same curve as III.B(+pi/2)
    std::ostringstream block;
    bool any = false;
    for (std::size_t i = 0; i < c.k_min.size(); ++i) {
      if (c.k_min[i] > 0.0) {
        block << fmt::format("{} {}\n", x == GainAbscissa::spin_ratio ? c.spin_ratio[i] : c.beta[i], c.k_min[i]);
        any = true;
        k_max = std::max(k_max, c.k_min[i]);
      } else {
        block << "\n";  // a gap where no gain is needed
      }
    }
    const std::string label = c.type == equilibria::EquilibriumType::iii_b_plus
                                  ? fmt::format("III.B(±π/2){}", c.cos_beta_sign > 0 ? "+" : "−")
                                  : curve_label(c);
    if (!any) {
      if (!c.k_min.empty()) zero_only.push_back(label);
      continue;
    }
    const std::string name = fmt::format("c{}", idx);
    s << '$' << name << " << EOD\n" << block.str() << "EOD\n";
    plots.push_back(fmt::format("${} using 1:2 with lines lw 2.2 lc rgb '{}' title '{}'", name,
                                colors[idx % colors.size()], label));
    ++idx;
  }
  if (plots.empty()) {
    s << "$none << EOD\n0 1\nEOD\n";
    plots.push_back("$none using 1:2 with points pt 0 title 'no branch needs a gain'");
  }
  // Four decades below the largest k_min: where a curve dives toward k_min = 0 (a branch
  // turning stable) it leaves through the bottom instead of squashing the rest.
  if (k_max > 0.0) s << fmt::format("set yrange [{}:{}]\n", k_max * 1e-4, k_max * 2.0);
  std::string note = zero_only.empty() ? "" : "stable without control: ";
  for (std::size_t i = 0; i < zero_only.size(); ++i) note += (i ? ", " : "") + zero_only[i];
  if (!note.empty()) s << fmt::format("set label \"{}\" at graph 0.01, graph 0.03 font ',10'\n", note);
  std::string cmd = "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) cmd += (i ? ", \\\n     " : "") + plots[i];
  cmd += "\n";
  s << "set terminal pngcairo size 1500,900 enhanced font 'Sans,12'\n";
  s << "set output " << gnuplot_quote(png) << "\n" << cmd << "unset output\n";
  s << "set terminal svg size 1200,720 dynamic enhanced font 'Sans,12' background '#ffffff'\n";
  s << "set output " << gnuplot_quote(svg) << "\n" << cmd << "unset output\n";
  return s.str();
}

void write_min_gain_plot(const std::vector<control::BranchGainCurve>& curves, GainAbscissa x,
                         const std::filesystem::path& png, const std::filesystem::path& svg) {
  run_gnuplot_two_outputs([&](const auto& p, const auto& v) { return min_gain_plot_script(curves, x, p, v); }, png, svg);
}

}  // namespace sailcone::plot
