#include "sailcone/plot/sphere_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

namespace {

using Eigen::Vector3d;

/// A locus as a polyline on the sphere, written as two blocks: the part facing the viewer
/// (drawn solid) and the part behind the sphere (dashed). Broken where it crosses the rim.
void locus_blocks(std::ostringstream& s, const std::string& name, const std::vector<Vector3d>& points,
                  SphereView view) {
  std::string front, back;
  bool was_front = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vector3d p = sphere_projection(points[i], view);
    const bool is_front = p.z() >= 0.0;
    if (i > 0 && is_front != was_front) (was_front ? front : back) += "\n";
    (is_front ? front : back) += fmt::format("{} {}\n", p.x(), p.y());
    was_front = is_front;
  }
  s << '$' << name << "_front << EOD\n" << (front.empty() ? "NaN NaN\n" : front) << "EOD\n";
  s << '$' << name << "_back << EOD\n" << (back.empty() ? "NaN NaN\n" : back) << "EOD\n";
}

std::vector<Vector3d> circle(double phi) {
  // beta from 0 to pi at a fixed clock angle: n = (-sin b sin phi, sin b cos phi, cos b).
  std::vector<Vector3d> out;
  for (int k = 0; k <= 180; ++k) {
    const double b = constants::pi * k / 180.0;
    out.emplace_back(-std::sin(b) * std::sin(phi), std::sin(b) * std::cos(phi), std::cos(b));
  }
  return out;
}

std::string signed_label(const Equilibrium& e) {
  if (!e.type) return "root";
  const std::string id = equilibria::signed_type_id(*e.type, e.cos_beta_sign);
  std::string out;
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (id.compare(i, 2, "pi") == 0) {
      out.append("π");
      ++i;
    } else {
      out.push_back(id[i]);
    }
  }
  return out;
}

}  // namespace

Vector3d sphere_projection(const Vector3d& n_L, SphereView view) {
  // (r, v, o) right-handed. From +o: right +v, up -r, depth +o. From +v: right -r, up +o, depth +v.
  if (view == SphereView::from_orbit_normal) return {n_L.y(), -n_L.x(), n_L.z()};
  return {-n_L.x(), n_L.z(), n_L.y()};
}

std::string sphere_plot_script(const model::Case& c, const SpinAnalysis& sa, const std::filesystem::path& png,
                               const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  const std::array<std::pair<SphereView, std::string>, 2> views{
      std::pair{SphereView::from_orbit_normal, std::string("o")},
      std::pair{SphereView::from_velocity, std::string("v")}};
  // Plain references, not structured bindings: a lambda may not capture a binding before
  // clang 16 (the fuzz build's compiler is Debian 12's clang 14).
  for (const auto& view_tag : views) {
    const SphereView& view = view_tag.first;
    const std::string& tag = view_tag.second;
    locus_blocks(s, "a1_" + tag, circle(0.0), view);
    locus_blocks(s, "a2_" + tag, circle(constants::pi), view);
    std::vector<Vector3d> b = circle(constants::pi / 2);
    const std::vector<Vector3d> b2 = circle(-constants::pi / 2);
    b.insert(b.end(), b2.rbegin(), b2.rend());
    locus_blocks(s, "b_" + tag, b, view);
    // The fixed points: type I (+-o), II.A (+-v), II.B (+-r), each with its own marker.
    const auto points = [&](const std::string& name, const std::vector<Vector3d>& v) {
      s << '$' << name << '_' << tag << " << EOD\n";
      for (const Vector3d& p : v) {
        const Vector3d q = sphere_projection(p, view);
        s << fmt::format("{} {} {}\n", q.x(), q.y(), q.z() >= -1e-12 ? 1 : 0);
      }
      s << "EOD\n";
    };
    points("type_i", {{0, 0, 1}, {0, 0, -1}});
    points("type_iia", {{0, 1, 0}, {0, -1, 0}});
    points("type_iib", {{1, 0, 0}, {-1, 0, 0}});
    std::string st, un, lab;
    // Equilibria that fall on one point of the view (I.A in front of I.B) share one label.
    std::vector<std::pair<Vector3d, std::string>> named;
    for (const Equilibrium& e : sa.equilibria) {
      const Vector3d q = sphere_projection(e.n_L, view);
      (e.stable() ? st : un) += fmt::format("{} {}\n", q.x(), q.y());
      const std::string text = signed_label(e) + (q.z() < -1e-9 ? " (behind)" : "");
      auto same = std::find_if(named.begin(), named.end(), [&](const auto& p) {
        return std::hypot(p.first.x() - q.x(), p.first.y() - q.y()) < 0.03;
      });
      if (same == named.end())
        named.emplace_back(q, text);
      else
        same->second += ", " + text;
    }
    for (const auto& [q, text] : named) lab += fmt::format("{} {} \"{}\"\n", q.x(), q.y(), text);
    s << "$stable_" << tag << " << EOD\n" << (st.empty() ? "NaN NaN\n" : st) << "EOD\n";
    s << "$unstable_" << tag << " << EOD\n" << (un.empty() ? "NaN NaN\n" : un) << "EOD\n";
    s << "$labels_" << tag << " << EOD\n" << (lab.empty() ? "NaN NaN \"\"\n" : lab) << "EOD\n";
  }
  const std::string head = fmt::format(
      "Equilibria of the sail normal in L at ω_{{no}}/ω_o = {:g} ({} exist){}", sa.spin_ratio, sa.equilibria.size(),
      c.description.empty() ? "" : "\\n{/*0.8 " + wrapped_title(c.description, 120, 1) + "}");
  std::string cmd = fmt::format("set multiplot layout 1,2 title \"{}\" font ',13'\n", head);
  cmd +=
      "set size ratio -1\nunset grid\nunset xtics\nunset ytics\nunset border\nunset xzeroaxis\n"
      "set xrange [-1.35:1.35]\nset yrange [-1.35:1.35]\nset key at screen 0.5, screen 0.08 center horizontal "
      "font ',10' samplen 2 maxrows 3\n";
  for (const auto& view_tag : views) {
    const SphereView& view = view_tag.first;
    const std::string& tag = view_tag.second;
    const bool from_o = view == SphereView::from_orbit_normal;
    cmd += "unset label\nunset object\n";
    cmd += fmt::format("set title \"seen from {} ({})\" font ',12'\n", from_o ? "the orbit normal ô" : "the velocity v̂",
                       from_o ? "right: +v, up: -r" : "right: -r, up: +o");
    cmd += "set object 1 circle at 0,0 size 1 fc rgb '#444444' fs empty border lc rgb '#444444' lw 1.2\n";
    // The axis points named at the rim.
    const auto name = [&](const Vector3d& d, const char* text, int no) {
      const Vector3d q = sphere_projection(d, view);
      if (std::abs(q.z()) > 0.5) return;  // along the line of sight: marked at the centre instead
      cmd += fmt::format("set label {} \"{}\" at {},{} center font ',10' tc rgb '#444444'\n", no, text, 1.2 * q.x(),
                         1.2 * q.y());
    };
    name({1, 0, 0}, "+r", 1), name({-1, 0, 0}, "-r", 2), name({0, 1, 0}, "+v", 3), name({0, -1, 0}, "-v", 4);
    name({0, 0, 1}, "+o", 5), name({0, 0, -1}, "-o", 6);
    cmd += fmt::format(
        "set label 7 \"centre: +{0} (front), -{0} behind\" at 0,-1.3 center font ',9' tc rgb '#444444'\n", tag);
    const bool first = from_o;
    const auto t = [&](const char* title) { return first ? fmt::format("title '{}'", title) : std::string("notitle"); };
    cmd += fmt::format(
        "plot $a1_{0}_front using 1:2 with lines lw 2.5 lc rgb '#8c8c8c' {1}, "
        "$a1_{0}_back using 1:2 with lines lw 1.5 dt 2 lc rgb '#8c8c8c' notitle, \\\n"
        "     $a2_{0}_front using 1:2 with lines lw 2.5 lc rgb '#000000' {2}, "
        "$a2_{0}_back using 1:2 with lines lw 1.5 dt 2 lc rgb '#000000' notitle, \\\n"
        "     $b_{0}_front using 1:2 with lines lw 2.5 lc rgb '#c8c8c8' {3}, "
        "$b_{0}_back using 1:2 with lines lw 1.5 dt 2 lc rgb '#c8c8c8' notitle, \\\n"
        "     $type_i_{0} using 1:2 with points pt 8 ps 1.2 lw 1.5 lc rgb '#444444' {4}, \\\n"
        "     $type_iia_{0} using 1:2 with points pt 6 ps 1.0 lw 1.5 lc rgb '#444444' {5}, \\\n"
        "     $type_iib_{0} using 1:2 with points pt 4 ps 1.1 lw 1.5 lc rgb '#444444' {6}, \\\n"
        "     $unstable_{0} using 1:2 with points pt 6 ps 1.7 lw 2.5 lc rgb '{7}' {8}, \\\n"
        "     $stable_{0} using 1:2 with points pt 7 ps 1.6 lc rgb '{9}' {10}, \\\n"
        "     $labels_{0} using 1:2:3 with labels left offset 1.6,0.9 font ',9' notitle\n",
        tag, t("III.A.1 locus (φ = 0)"), t("III.A.2 locus (φ = π)"), t("III.B locus (φ = ±π/2)"), t("type I (±o)"),
        t("type II.A (±v, zero spin)"), t("type II.B (±r, zero spin)"), okabe_ito::vermillion,
        t("unstable at this spin"), okabe_ito::blue, t("stable at this spin (damped)"));
  }
  cmd += "unset multiplot\n";
  s << png_and_svg_passes(cmd, png, svg, 1500, 860, 1200, 690);
  return s.str();
}

void write_sphere_plot(const model::Case& c, const SpinAnalysis& s, const std::filesystem::path& png,
                       const std::filesystem::path& svg) {
  run_gnuplot_two_outputs([&](const auto& p, const auto& v) { return sphere_plot_script(c, s, p, v); }, png, svg);
}

}  // namespace sailcone::plot
