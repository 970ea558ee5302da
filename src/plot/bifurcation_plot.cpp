#include "sailcone/plot/bifurcation_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "sailcone/equilibria/equilibrium.hpp"

namespace sailcone::plot {

namespace {

using equilibria::EquilibriumType;
using equilibria::Verdict;

struct Point {
  double x;
  double y;
};
using Polyline = std::vector<Point>;

struct Series {
  std::vector<Polyline> stable;
  std::vector<Polyline> unstable;
};

double y_of(double cos_beta, YAxis axis) {
  const double c = std::clamp(cos_beta, -1.0, 1.0);
  return axis == YAxis::cos_beta ? c : std::acos(c);
}

void write_block(std::ostringstream& s, std::string_view name, const std::vector<Polyline>& lines) {
  s << '$' << name << " << EOD\n";
  for (const Polyline& l : lines) {
    for (const Point& p : l) s << fmt::format("{} {}\n", p.x, p.y);
    s << '\n';
  }
  if (lines.empty()) s << "NaN NaN\n";  // keeps the plot command valid with no data
  s << "EOD\n";
}

std::string branch_label(EquilibriumType t, int sign) {
  // The paper's + / - designations are the sign of cos beta.
  const std::string id = t == EquilibriumType::iii_b_plus ? std::string("III.B(±π/2)")
                                                          : std::string(equilibria::type_label(t));
  return fmt::format("{}{}", id, sign > 0 ? "+" : "−");
}

}  // namespace

std::vector<PlotPoint> disagreement_points(const model::Case& c,
                                           const std::vector<numeric::SpinComparison>& cmp, YAxis axis) {
  std::vector<PlotPoint> out;
  const double w_o = c.coefficients.orbit_rate;
  for (const auto& s : cmp) {
    const double x = s.omega_n / w_o;
    for (const auto& m : s.matched) {
      if (!m.verdicts_agree && !m.marginal) out.push_back({x, y_of(m.closed.n_L.z(), axis)});
    }
    for (const auto& e : s.closed_only) out.push_back({x, y_of(e.n_L.z(), axis)});
    for (const auto& e : s.numeric_only) out.push_back({x, y_of(e.n_L.z(), axis)});
  }
  return out;
}

std::string bifurcation_plot_script(const model::Case& c, const BifurcationCurves& curves,
                                    const BifurcationPlotOptions& options,
                                    const std::filesystem::path& png,
                                    const std::filesystem::path& svg) {
  const model::Coefficients& k = c.coefficients;
  const YAxis axis = options.y_axis;
  const double x_min = curves.spin_ratio_min;
  const double x_max = curves.spin_ratio_max;

  Series series;
  std::ostringstream labels;
  std::vector<Point> ends;
  std::vector<Point> changes;

  for (const BranchCurve& b : curves.branches) {
    for (const CurvePiece& piece : b.pieces) {
      Polyline line;
      line.reserve(piece.spin_ratio.size());
      for (std::size_t i = 0; i < piece.spin_ratio.size(); ++i) {
        line.push_back({piece.spin_ratio[i], y_of(piece.cos_beta[i], axis)});
      }
      (piece.stable ? series.stable : series.unstable).push_back(std::move(line));
    }
    const bool type_i = b.type == EquilibriumType::i_a || b.type == EquilibriumType::i_b;
    if (type_i) {
      const double y = y_of(b.cos_beta_sign, axis);
      if (b.threshold_spin_ratio) changes.push_back({*b.threshold_spin_ratio, y});
      const double ly = axis == YAxis::cos_beta ? y + 0.07 * b.cos_beta_sign : y - 0.12 * b.cos_beta_sign;
      labels << fmt::format("set label \"{}\" at {},{} right font ',11' tc rgb '#000000'\n",
                            b.cos_beta_sign > 0 ? "I.A" : "I.B", x_max - 0.02 * (x_max - x_min), ly);
      continue;
    }
    const double end = b.end_spin_ratio;
    if (b.end_inside) {
      ends.push_back({end, y_of(b.cos_beta_sign, axis)});
      const double ly = axis == YAxis::cos_beta ? b.cos_beta_sign * 1.12 : (b.cos_beta_sign > 0 ? -0.14 : 3.28);
      labels << fmt::format("set label \"{:.3f}\" at {},{} center font ',9' tc rgb '#b22222'\n", end, end, ly);
    }
    if (b.type == EquilibriumType::iii_b_minus) continue;  // drawn under III.B(+pi/2), same curve
    // Labels sit part of the way from zero spin toward the |cos b| = 1 end, a different
    // fraction per family so that branches sharing an end region do not share a label spot.
    const double fraction = b.type == EquilibriumType::iii_a_1   ? 0.62
                            : b.type == EquilibriumType::iii_a_2 ? 0.42
                                                                 : 0.80;
    double lx = fraction * end;
    lx = std::clamp(lx, std::max(b.spin_ratio_lo, x_min), std::min(b.spin_ratio_hi, x_max));
    const double ly = y_of(b.cos_beta_at(lx), axis);
    labels << fmt::format("set label \"{}\" at {},{} left offset 0.6,0.7 font ',10' tc rgb '#202020'\n",
                          branch_label(b.type, b.cos_beta_sign), lx, ly);
  }

  std::ostringstream s;
  s << embedded_plot_style();
  write_block(s, "stable", series.stable);
  write_block(s, "unstable", series.unstable);
  write_block(s, "ends", ends.empty() ? std::vector<Polyline>{} : std::vector<Polyline>{ends});
  write_block(s, "changes", changes.empty() ? std::vector<Polyline>{} : std::vector<Polyline>{changes});
  std::vector<Point> bad;
  for (const PlotPoint& p : options.disagreements) bad.push_back({p.x, p.y});
  write_block(s, "disagree", bad.empty() ? std::vector<Polyline>{} : std::vector<Polyline>{bad});

  // Type II at zero spin, one marker per kind, filled when stable.
  const double y0 = y_of(0.0, axis);
  const bool a1 = curves.ii_a_1_stable;
  const bool a2 = curves.ii_a_2_stable;
  const bool bb = curves.ii_b_stable;
  s << "$typeii << EOD\n" << (curves.zero_spin_inside ? fmt::format("0 {}\n", y0) : "NaN NaN\n") << "EOD\n";

  s << labels.str();
  const double tam = k.tau_am / k.torque_scale();
  const double tsm = k.tau_sm / k.torque_scale();
  const double tgm = k.tau_gm() / k.torque_scale();
  s << fmt::format(
      "set title \"Equilibria of the sail normal vs inertial spin (closed form, damped system)\\n"
      "{{/*0.8 τ_{{am}}/ω_o^2I_n = {:.3f},  τ_{{sm}}/ω_o^2I_n = {:.3f},  3τ_{{gm}}/ω_o^2I_n = {:.3f},  "
      "I_T/I_n = {:.3f}}}\" font ',13'\n",
      tam, tsm, 3.0 * tgm, k.inertia_transverse / k.inertia_normal);
  s << "set xlabel \"ω_{no} / ω_o\" font ',12'\n";
  if (axis == YAxis::cos_beta) {
    s << "set ylabel \"cos β\" font ',12'\nset yrange [-1.2:1.2]\nset ytics -1,0.5,1\n";
  } else {
    s << "set ylabel \"β [rad]\" font ',12'\nset yrange [-0.25:3.4]\n"
         "set ytics ('0' 0, 'π/4' pi/4, 'π/2' pi/2, '3π/4' 3*pi/4, 'π' pi)\n";
  }
  s << fmt::format("set xrange [{}:{}]\n", x_min, x_max);
  const std::string plot_cmd = fmt::format(
      "plot $unstable using 1:2 with lines ls 2 title 'unstable', \\\n"
      "     $stable using 1:2 with lines ls 1 title 'stable', \\\n"
      "     $typeii using 1:2 with points ls 5 title 'II.B nadir/antinadir ({})', \\\n"
      "     $typeii using 1:2 with points ls {} title 'II.A.2 antivelocity ({})', \\\n"
      "     $typeii using 1:2 with points ls {} title 'II.A.1 velocity ({})', \\\n"
      "     $ends using 1:2 with points ls 7 title 'branch meets type I (31a-f)', \\\n"
      "     $changes using 1:2 with points ls 8 title 'type I stability change (57, 58)'{}\n",
      bb ? "stable" : "unstable", a2 ? 3 : 4, a2 ? "stable" : "unstable", a1 ? 3 : 4,
      a1 ? "stable" : "unstable",
      options.disagreements.empty()
          ? ""
          : fmt::format(", \\\n     $disagree using 1:2 with points ls 9 title 'closed form and numerical "
                        "disagree ({})'", options.disagreements.size()));
  s << "set terminal pngcairo size 1500,900 enhanced font 'Sans,12'\n";
  s << "set output " << gnuplot_quote(png) << "\n" << plot_cmd << "unset output\n";
  s << "set terminal svg size 1200,720 dynamic enhanced font 'Sans,12' background '#ffffff'\n";
  s << "set output " << gnuplot_quote(svg) << "\n" << plot_cmd << "unset output\n";
  return s.str();
}

std::string numerical_bifurcation_plot_script(
    const model::Case& c, const std::vector<double>& grid,
    const std::vector<std::vector<numeric::NumericalEquilibrium>>& per_spin, YAxis axis,
    const std::filesystem::path& png, const std::filesystem::path& svg) {
  std::ostringstream st, un;
  std::size_t n_st = 0, n_un = 0;
  for (std::size_t i = 0; i < grid.size() && i < per_spin.size(); ++i) {
    for (const auto& e : per_spin[i]) {
      const std::string row = fmt::format("{} {}\n", grid[i], y_of(e.n_L.z(), axis));
      if (e.eigen.verdict == Verdict::stable) {
        st << row;
        ++n_st;
      } else {
        un << row;
        ++n_un;
      }
    }
  }
  std::ostringstream s;
  s << embedded_plot_style();
  s << "$stable << EOD\n" << (n_st ? st.str() : "NaN NaN\n") << "EOD\n";
  s << "$unstable << EOD\n" << (n_un ? un.str() : "NaN NaN\n") << "EOD\n";
  s << fmt::format("set title \"Equilibria of the sail normal vs inertial spin (numerical engine, damped system)\\n"
                   "{{/*0.8 sun direction: {}; closed forms not applicable}}\" font ',13'\n",
                   [&] {
                     std::string label(model::sun_direction_label(c.sun));
                     std::replace(label.begin(), label.end(), '_', ' ');  // '_' is a subscript in enhanced text
                     return label;
                   }());
  s << "set xlabel \"ω_{no} / ω_o\" font ',12'\n";
  if (axis == YAxis::cos_beta) s << "set ylabel \"cos β\" font ',12'\nset yrange [-1.2:1.2]\n";
  else s << "set ylabel \"β [rad]\" font ',12'\nset yrange [-0.25:3.4]\n";
  s << fmt::format("set xrange [{}:{}]\n", grid.front(), grid.back());
  const std::string cmd =
      "plot $unstable using 1:2 with points pt 7 ps 0.35 lc rgb '#9a9a9a' title 'unstable', \\\n"
      "     $stable using 1:2 with points pt 7 ps 0.35 lc rgb '#000000' title 'stable'\n";
  s << "set terminal pngcairo size 1500,900 enhanced font 'Sans,12'\n";
  s << "set output " << gnuplot_quote(png) << "\n" << cmd << "unset output\n";
  s << "set terminal svg size 1200,720 dynamic enhanced font 'Sans,12' background '#ffffff'\n";
  s << "set output " << gnuplot_quote(svg) << "\n" << cmd << "unset output\n";
  return s.str();
}

void write_numerical_bifurcation_plot(const model::Case& c, const std::vector<double>& grid,
                                      const std::vector<std::vector<numeric::NumericalEquilibrium>>& per_spin,
                                      YAxis axis, const std::filesystem::path& png,
                                      const std::filesystem::path& svg) {
  run_gnuplot_two_outputs(
      [&](const auto& p, const auto& v) { return numerical_bifurcation_plot_script(c, grid, per_spin, axis, p, v); },
      png, svg);
}


void write_bifurcation_plot(const model::Case& c, const BifurcationCurves& curves,
                            const BifurcationPlotOptions& options, const std::filesystem::path& png,
                            const std::filesystem::path& svg) {
  run_gnuplot_two_outputs(
      [&](const auto& png_tmp, const auto& svg_tmp) {
        return bifurcation_plot_script(c, curves, options, png_tmp, svg_tmp);
      },
      png, svg);
}

void write_bifurcation_plot(const model::Case& c, const BifurcationResult& r, const BifurcationPlotOptions& options,
                            const std::filesystem::path& png, const std::filesystem::path& svg) {
  const YAxis axis = options.y_axis;
  if (!r.closed_form) {
    std::vector<std::vector<numeric::NumericalEquilibrium>> per_spin;
    per_spin.reserve(r.stored.size());
    for (const SpinAnalysis& s : r.stored) {
      std::vector<numeric::NumericalEquilibrium> roots;
      for (const Equilibrium& e : s.equilibria) roots.push_back(*e.numerical);
      per_spin.push_back(std::move(roots));
    }
    write_numerical_bifurcation_plot(c, r.spin_ratios, per_spin, axis, png, svg);
    return;
  }
  BifurcationPlotOptions opt = options;
  if (r.verified) {
    std::vector<numeric::SpinComparison> cmp;
    cmp.reserve(r.stored.size());
    for (const SpinAnalysis& s : r.stored) cmp.push_back(*s.comparison);
    const std::vector<PlotPoint> found = disagreement_points(c, cmp, axis);
    opt.disagreements.insert(opt.disagreements.end(), found.begin(), found.end());
  }
  write_bifurcation_plot(c, bifurcation_curves(r, opt.max_samples), opt, png, svg);
}

}  // namespace sailcone::plot
