#include "sailcone/plot/bifurcation_curve_plot.hpp"

#include <optional>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

namespace {

std::string codim2_label(const std::string& type) {
  if (type == "generalized_hopf") return "GH";
  if (type == "bogdanov_takens") return "BT";
  if (type == "zero_hopf") return "ZH";
  if (type == "double_hopf") return "HH";
  if (type == "cusp") return "CP";
  if (type == "chenciner") return "CH";
  if (type == "resonance_1_1") return "R1";
  if (type == "resonance_1_2") return "R2";
  if (type == "resonance_1_3") return "R3";
  if (type == "resonance_1_4") return "R4";
  if (type == "fold_neimark_sacker") return "LPNS";
  if (type == "flip_neimark_sacker") return "PDNS";
  if (type == "double_neimark_sacker") return "NSNS";
  if (type == "fold_flip") return "LPPD";
  if (type == "generalized_period_doubling") return "GPD";
  if (type.rfind("grazing_", 0) == 0) return "GR";
  return type;
}

}  // namespace

void write_bifurcation_curve_plot(const BifurcationCurveResult& r, const std::string& title,
                                  const std::filesystem::path& dir) {
  auto script = [&](const std::filesystem::path& png, const std::filesystem::path& svg) {
    std::ostringstream s;
    s << embedded_plot_style();
    // Columns: p1, p2 where supercritical, p2 where subcritical (the other NaN); a change of
    // criticality carries both so that the styles meet.
    s << "$c << EOD\n";
    // (p1, p2, criticality coefficient) of either kind of curve.
    struct Row {
      double p1, p2;
      std::optional<double> c;
    };
    std::vector<Row> pts;
    for (const auto& p : r.curve.points) pts.push_back({p.p1, p.p2, p.lyapunov_coefficient});
    for (const auto& p : r.neimark_sacker_curve.points) pts.push_back({p.p1, p.p2, p.coefficient});
    for (const auto& p : r.cycle_fold_curve.points) pts.push_back({p.p1, p.p2, std::nullopt});
    // The flip coefficient is supercritical when positive: negated, so that > 0 is subcritical
    // for every kind in the columns below.
    for (const auto& p : r.period_doubling_curve.points) {
      pts.push_back({p.p1, p.p2, p.coefficient ? std::optional<double>(-*p.coefficient) : std::nullopt});
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const bool sub = pts[i].c && *pts[i].c > 0.0;
      const bool change = i + 1 < pts.size() && pts[i + 1].c && (*pts[i + 1].c > 0.0) != sub;
      s << fmt::format("{} {} {}\n", pts[i].p1, !sub || change ? fmt::format("{}", pts[i].p2) : "NaN",
                       sub || change ? fmt::format("{}", pts[i].p2) : "NaN");
    }
    if (pts.empty()) s << "NaN NaN NaN\n";
    s << "EOD\n$z << EOD\n";
    for (const periodic::Codim2Point& c : curve_codim2(r)) {
      s << fmt::format("{} {} \"{}\"\n", c.p1, c.p2, codim2_label(c.type));
    }
    s << fmt::format("{} {} \"start\"\n", r.start_p1, r.start_p2);
    s << "EOD\n";
    std::string cmd = "unset arrow\nunset label\nunset logscale\nset autoscale\n";
    cmd += fmt::format("set title \"{}\" noenhanced font ',13'\n",
                       noenhanced_safe_text(fmt::format("{} curve: {}", r.follow, title)));
    cmd +=
        "set lmargin at screen 0.11\nset rmargin at screen 0.97\nset tmargin at screen 0.9\n"
        "set bmargin at screen 0.2\nset offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\n";
    cmd += fmt::format("set xlabel \"{}\" noenhanced font ',12'\n", noenhanced_safe_text(r.parameter));
    cmd += fmt::format("set ylabel \"{}\" noenhanced font ',12'\n", noenhanced_safe_text(r.parameter2));
    cmd += "set key at screen 0.5,screen 0.07 center center horizontal Left reverse box lw 0.5 font ',10'\n";
    if (r.follow == "branch_point") {
      cmd +=
          "plot $c using 1:2 with lines lw 2.4 lc rgb '#000000' title 'branch-point (pitchfork) curve', \\\n"
          "     $z using 1:2 with points pt 7 ps 1.0 lc rgb '#D55E00' title 'start; BT, ZH: codimension two', \\\n"
          "     $z using 1:2:3 with labels offset 0,0.9 font ',10' tc rgb '#D55E00' notitle\n";
    } else if (r.follow == "fold") {
      // A fold has no criticality: one style; its codimension-two points are others.
      cmd += r.forced
                 ? "plot $c using 1:2 with lines lw 2.4 lc rgb '#000000' title 'fold of periodic responses', \\\n"
                   "     $z using 1:2 with points pt 7 ps 1.0 lc rgb '#D55E00' title 'start; CP, R1, LPPD, LPNS: "
                   "codimension two', \\\n"
                 : "plot $c using 1:2 with lines lw 2.4 lc rgb '#000000' title 'fold (limit point) curve', \\\n"
                   "     $z using 1:2 with points pt 7 ps 1.0 lc rgb '#D55E00' title 'start; CP, BT, ZH: codimension "
                   "two', \\\n";
      cmd += "     $z using 1:2:3 with labels offset 0,0.9 font ',10' tc rgb '#D55E00' notitle\n";
    } else if (r.follow == "period_doubling") {
      cmd +=
          "plot $c using 1:2 with lines lw 2.4 lc rgb '#000000' title 'supercritical (c > 0)', \\\n"
          "     $c using 1:3 with lines lw 1.6 dt 2 lc rgb '#888888' title 'subcritical (c < 0)', \\\n"
          "     $z using 1:2 with points pt 7 ps 1.0 lc rgb '#D55E00' title 'start; GPD, R2, LPPD, PDNS: "
          "codimension two', \\\n"
          "     $z using 1:2:3 with labels offset 0,0.9 font ',10' tc rgb '#D55E00' notitle\n";
    } else if (r.follow == "neimark_sacker") {
      cmd +=
          "plot $c using 1:2 with lines lw 2.4 lc rgb '#000000' title 'supercritical (d < 0)', \\\n"
          "     $c using 1:3 with lines lw 1.6 dt 2 lc rgb '#888888' title 'subcritical (d > 0)', \\\n"
          "     $z using 1:2 with points pt 7 ps 1.0 lc rgb '#D55E00' title 'start; R1-R4, CH, LPNS, PDNS, NSNS: "
          "codimension two', \\\n"
          "     $z using 1:2:3 with labels offset 0,0.9 font ',10' tc rgb '#D55E00' notitle\n";
    } else {
      cmd +=
          "plot $c using 1:2 with lines lw 2.4 lc rgb '#000000' title 'supercritical (l1 < 0)', \\\n"
          "     $c using 1:3 with lines lw 1.6 dt 2 lc rgb '#888888' title 'subcritical (l1 > 0)', \\\n"
          "     $z using 1:2 with points pt 7 ps 1.0 lc rgb '#D55E00' title 'start; GH, BT, ZH, HH: codimension two', "
          "\\\n"
          "     $z using 1:2:3 with labels offset 0,0.9 font ',10' tc rgb '#D55E00' notitle\n";
    }
    s << png_and_svg_passes(cmd, png, svg, 1400, 900, 1100, 700);
    return s.str();
  };
  run_gnuplot_two_outputs(script, dir / "bifurcation_curve.png", dir / "bifurcation_curve.svg");
}

}  // namespace sailcone::plot
