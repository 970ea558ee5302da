#include "sailcone/plot/equilibrium_diagram_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "sailcone/model/cone_clock.hpp"
#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

std::string event_abbreviation(const std::string& type) {
  if (type == "fold") return "LP";
  if (type == "branch_point") return "BP";
  if (type == "hopf") return "H";
  if (type == "border_collision") return "BC";
  if (type == "border_crossing") return "X";
  if (type == "nonsmooth_fold") return "NF";
  return type;
}

void write_equilibrium_diagram_plot(const EquilibriumDiagramResult& r, bool beta, const std::string& title,
                                    const std::filesystem::path& dir) {
  auto y_of = [beta](const Eigen::Vector3d& n) { return beta ? model::cone_and_clock(n).first : n.z(); };
  auto script = [&](const std::filesystem::path& png, const std::filesystem::path& svg) {
    std::ostringstream s;
    s << embedded_plot_style();
    // Two columns per row, stable and unstable (the other NaN); a point where the verdict
    // changes carries both so that the two styles meet. A blank line ends a branch.
    s << "$b << EOD\n";
    for (const numeric::EquilibriumBranch& br : r.diagram.branches) {
      for (std::size_t i = 0; i < br.points.size(); ++i) {
        const numeric::EquilibriumBranchPoint& p = br.points[i];
        const bool st = p.verdict == equilibria::Verdict::stable;
        // An event (often marginal: a stability change) joins both styles.
        const bool change = p.event.has_value() || (i + 1 < br.points.size() &&
                                                    (br.points[i + 1].verdict == equilibria::Verdict::stable) != st);
        const double y = y_of(p.n_L);
        s << fmt::format("{} {} {}\n", p.parameter, st || change ? fmt::format("{}", y) : "NaN",
                         !st || change ? fmt::format("{}", y) : "NaN");
      }
      s << "\n";
    }
    if (r.diagram.branches.empty()) s << "NaN NaN NaN\n";
    s << "EOD\n$e << EOD\n";
    // Events at one place (a crossing and a nonsmooth fold at zero spin, on different
    // branches) get one label: their kinds joined.
    const double dx = 0.01 * std::abs(r.to - r.from);
    const double dy = beta ? 0.03 : 0.02;
    std::vector<bool> done(r.diagram.events.size(), false);
    for (std::size_t i = 0; i < r.diagram.events.size(); ++i) {
      if (done[i]) continue;
      const numeric::BranchEvent& e = r.diagram.events[i];
      std::vector<std::string> kinds{event_abbreviation(e.type)};
      for (std::size_t k = i + 1; k < r.diagram.events.size(); ++k) {
        const numeric::BranchEvent& f = r.diagram.events[k];
        if (done[k] || std::abs(f.parameter - e.parameter) > dx || std::abs(y_of(f.n_L) - y_of(e.n_L)) > dy) continue;
        done[k] = true;
        const std::string a = event_abbreviation(f.type);
        if (std::find(kinds.begin(), kinds.end(), a) == kinds.end()) kinds.push_back(a);
      }
      s << fmt::format("{} {} \"{}\"\n", e.parameter, y_of(e.n_L), fmt::join(kinds, ", "));
    }
    if (r.diagram.events.empty()) s << "NaN NaN \"\"\n";
    s << "EOD\n";
    std::string cmd = "unset arrow\nunset label\nunset logscale\nset autoscale\n";
    cmd += fmt::format("set title \"{}\" noenhanced font ',13'\n",
                       noenhanced_safe_text(fmt::format("Every branch of equilibria in {}: {}", r.parameter, title)));
    cmd +=
        "set lmargin at screen 0.09\nset rmargin at screen 0.97\nset tmargin at screen 0.9\n"
        "set bmargin at screen 0.2\n";
    cmd += fmt::format("set xrange [{}:{}]\n", std::min(r.from, r.to), std::max(r.from, r.to));
    cmd += beta ? "set yrange [-0.05:3.2]\nset ylabel \"β [rad]\" font ',12'\n"
                : "set yrange [-1.08:1.08]\nset ylabel \"cos β\" font ',12'\n";
    cmd += fmt::format("set xlabel \"{}\" noenhanced font ',12'\n", noenhanced_safe_text(r.parameter));
    cmd += "set key at screen 0.5,screen 0.07 center center horizontal Left reverse box lw 0.5 font ',10'\n";
    cmd +=
        "plot $b using 1:2 with lines lw 2.4 lc rgb '#000000' title 'stable', \\\n"
        "     $b using 1:3 with lines lw 1.6 dt 2 lc rgb '#888888' title 'unstable', \\\n"
        "     $e using 1:2 with points pt 7 ps 1.0 lc rgb '#D55E00' title 'event (LP fold, BP branch point, H Hopf, "
        "BC border collision, X crossing, NF nonsmooth fold)', \\\n"
        "     $e using 1:2:3 with labels offset 0,0.9 font ',10' tc rgb '#D55E00' notitle\n";
    s << png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
    return s.str();
  };
  run_gnuplot_two_outputs(script, dir / "all_branches.png", dir / "all_branches.svg");
}

}  // namespace sailcone::plot
