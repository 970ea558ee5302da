#include "sailcone/plot/bifurcation_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/internal/utf8.hpp"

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

// A label's character in the unit frame of the plot area (font 10 on the 1500 x 900 figure,
// whose plot area is about 1050 x 620 pixels): what the placement keeps clear.
constexpr double label_char_width = 0.0072;
constexpr double label_char_height = 0.026;

/// Plot-area coordinates normalised to [0, 1] on each axis, where distances mean what they look like.
struct Frame {
  double x0, x1, y0, y1;
  [[nodiscard]] Point to_unit(Point p) const { return {(p.x - x0) / (x1 - x0), (p.y - y0) / (y1 - y0)}; }
  [[nodiscard]] Point from_unit(Point u) const { return {x0 + u.x * (x1 - x0), y0 + u.y * (y1 - y0)}; }
};

/// A point a label must keep clear of, with the curve it belongs to (-1: a label or a marker).
struct Obstacle {
  Point u;  ///< unit frame
  int curve;
};

/// Distance (unit frame) from `u` to the nearest obstacle not on curve `own`.
double clearance(Point u, const std::vector<Obstacle>& obstacles, int own = -2) {
  double best = 1e300;
  for (const Obstacle& o : obstacles) {
    if (o.curve != own) best = std::min(best, std::hypot(u.x - o.u.x, u.y - o.u.y));
  }
  return best;
}

/// Every vertex of every line (subdivided so that long straight segments count along their
/// length), in the unit frame: what a label must keep clear of.
void add_obstacles(std::vector<Obstacle>& out, const std::vector<Polyline>& lines, const Frame& f, int curve) {
  for (const Polyline& l : lines) {
    for (std::size_t i = 0; i < l.size(); ++i) {
      const Point a = f.to_unit(l[i]);
      out.push_back({a, curve});
      if (i + 1 == l.size()) continue;
      const Point b = f.to_unit(l[i + 1]);
      const int n = static_cast<int>(std::hypot(b.x - a.x, b.y - a.y) / 0.01);
      for (int k = 1; k < n; ++k) {
        const double t = static_cast<double>(k) / n;
        out.push_back({{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}, curve});
      }
    }
  }
}

// The key under the plot, in columns: beside it, its long entries took a quarter of the width.
// The margins are fixed fractions of the figure: left to each terminal, they follow its font
// metrics, and the PNG and SVG would place the plot differently.
constexpr const char* bifurcation_key =
    "set key at screen 0.52,screen 0.015 center bottom horizontal maxrows 3 width 1 spacing 1.4 box lw 0.5 samplen 2.5 font ',10'\n"
    "set lmargin at screen 0.065\nset rmargin at screen 0.975\nset tmargin at screen 0.89\n"
    "set bmargin at screen 0.2\n";

/// One number per drawn curve: III.B at +pi/2 and -pi/2 are one curve in this view.
int curve_of(const BranchCurve& b) {
  const auto t = b.type == EquilibriumType::iii_b_minus ? EquilibriumType::iii_b_plus : b.type;
  return 2 * static_cast<int>(t) + (b.cos_beta_sign > 0 ? 1 : 0);
}

/// The case's name under the title (its description, one line), or nothing without one.
std::string case_title_line(const model::Case& c) {
  return c.description.empty() ? std::string() : "\\n{/*0.85 " + wrapped_title(c.description, 120, 1) + "}";
}

std::string branch_label(EquilibriumType t, int sign) {
  // The paper's + / - designations are the sign of cos beta.
  // III.B at phi = +pi/2 and -pi/2 share their cos beta: one curve, one name.
  const bool iii_b = t == EquilibriumType::iii_b_plus || t == EquilibriumType::iii_b_minus;
  const std::string id = iii_b ? std::string("III.B(±π/2)") : std::string(equilibria::type_label(t));
  return fmt::format("{}{}", id, sign > 0 ? "+" : "−");
}

}  // namespace

std::vector<PlotPoint> disagreement_points(const model::Case& c, const std::vector<numeric::SpinComparison>& cmp,
                                           YAxis axis) {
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
                                    const BifurcationPlotOptions& options, const std::filesystem::path& png,
                                    const std::filesystem::path& svg) {
  const model::Coefficients& k = c.coefficients;
  const YAxis axis = options.y_axis;
  const double x_min = curves.spin_ratio_min;
  const double x_max = curves.spin_ratio_max;

  Series series;
  std::ostringstream labels;
  std::vector<Point> ends;
  std::vector<Point> changes;
  std::vector<const BranchCurve*> to_label;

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
    // Two branches that end at one point (III.B at phi = +-pi/2) get one marker and one label.
    const bool seen = std::any_of(ends.begin(), ends.end(), [&](const Point& e) {
      return std::abs(e.x - end) < 5e-4 * (x_max - x_min) && e.y == y_of(b.cos_beta_sign, axis);
    });
    if (b.end_inside && !seen) {
      ends.push_back({end, y_of(b.cos_beta_sign, axis)});
      const double ly = axis == YAxis::cos_beta ? b.cos_beta_sign * 1.12 : (b.cos_beta_sign > 0 ? -0.14 : 3.28);
      labels << fmt::format("set label \"{:.3f}\" at {},{} center font ',9' tc rgb '#D55E00'\n", end, end, ly);
    }
    if (b.type == EquilibriumType::iii_b_minus) continue;  // drawn under III.B(+pi/2), same curve
    to_label.push_back(&b);
  }

  // Each type III label goes where it is clearest of every other line and label: candidates
  // along its own branch, set off to the side of the branch that is farther from the rest.
  const Frame frame{x_min, x_max, axis == YAxis::cos_beta ? -1.2 : -0.25, axis == YAxis::cos_beta ? 1.2 : 3.4};
  std::vector<Obstacle> obstacles;
  for (const BranchCurve& b : curves.branches) {
    std::vector<Polyline> lines;
    for (const CurvePiece& piece : b.pieces) {
      Polyline line;
      for (std::size_t i = 0; i < piece.spin_ratio.size(); ++i)
        line.push_back({piece.spin_ratio[i], y_of(piece.cos_beta[i], axis)});
      lines.push_back(std::move(line));
    }
    add_obstacles(obstacles, lines, frame, curve_of(b));
  }
  for (const Point& e : ends) obstacles.push_back({frame.to_unit(e), -1});
  for (const BranchCurve* b : to_label) {
    const std::string name = branch_label(b->type, b->cos_beta_sign);
    // The text's half extent in the unit frame (font 10 on the 1500 x 900 figure's plot area).
    const double half_w = 0.5 * label_char_width * static_cast<double>(utf8_length(name));
    const double half_h = 0.5 * label_char_height;
    const double lo = std::max(b->spin_ratio_lo, x_min), hi = std::min(b->spin_ratio_hi, x_max);
    const auto own_distance = [&](Point c) {
      double d = 1e300;
      for (int j = 0; j <= 400; ++j) {
        const double xx = lo + (hi - lo) * j / 400.0;
        const Point q = frame.to_unit({xx, y_of(b->cos_beta_at(xx), axis)});
        d = std::min(d, std::hypot(c.x - q.x, c.y - q.y));
      }
      return d;
    };
    double best_score = -1.0;
    Point best_centre{};
    for (int k = 2; k <= 18; ++k) {
      const double t = 0.05 * k;
      const double x = b->end_inside ? t * b->end_spin_ratio : lo + t * (hi - lo);
      if (x < lo || x > hi) continue;
      const double dx = 1e-4 * (x_max - x_min);
      const Point u = frame.to_unit({x, y_of(b->cos_beta_at(x), axis)});
      const Point u2 = frame.to_unit({x + dx, y_of(b->cos_beta_at(x + dx), axis)});
      double nx = -(u2.y - u.y), ny = u2.x - u.x;
      const double len = std::hypot(nx, ny);
      if (len == 0.0) continue;
      nx /= len, ny /= len;
      for (const double side : {1.0, -1.0}) {
        // The text box set off from the line by a small gap plus its own extent along the normal.
        const double off = 0.012 + half_w * std::abs(nx) + half_h * std::abs(ny);
        const Point c{u.x + side * nx * off, u.y + side * ny * off};
        if (c.x - half_w < 0.01 || c.x + half_w > 0.99 || c.y < 0.05 || c.y > 0.95) continue;
        // Scored by the clearance of the box (its ends and centre) from every other line and
        // label; a box nearer another line than its own would name the wrong one.
        double others = 1e300, own = 1e300;
        for (const double ex : {-half_w, 0.0, half_w}) {
          const Point e{c.x + ex, c.y};
          others = std::min(others, clearance(e, obstacles, curve_of(*b)));
          own = std::min(own, own_distance(e));
        }
        const double score = others > own ? others : 0.1 * others;
        if (score > best_score) best_score = score, best_centre = c;
      }
    }
    if (best_score < 0.0) continue;
    const Point at = frame.from_unit(best_centre);
    labels << fmt::format("set label \"{}\" at {},{} center font ',10' tc rgb '#202020'\n", name, at.x, at.y);
    // What is labelled becomes an obstacle for the next label.
    for (int j = -4; j <= 4; ++j) obstacles.push_back({{best_centre.x + half_w * j / 4.0, best_centre.y}, -1});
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

  // Type II exist at zero spin only, all three at the same point of the diagram: drawn side by
  // side in a callout where the diagram is clearest, each joined to that point by a leader.
  const double y0 = y_of(0.0, axis);
  const bool a1 = curves.ii_a_1_stable;
  const bool a2 = curves.ii_a_2_stable;
  const bool bb = curves.ii_b_stable;
  std::array<Point, 3> callout{Point{NAN, NAN}, Point{NAN, NAN}, Point{NAN, NAN}};
  if (curves.zero_spin_inside) {
    const Point o = frame.to_unit({0.0, y0});
    // The nearest spot that is clear enough wins; failing that, the clearest.
    double best = -1.0;
    for (const double dy : {-0.16, 0.16, -0.26, 0.26, -0.36, 0.36}) {
      if (best >= 0.05) break;
      for (const double dx : {0.06, -0.20, 0.16, -0.30, 0.26}) {
        if (best >= 0.05) break;
        std::array<Point, 3> at{};
        double score = 1e300;
        for (int i = 0; i < 3; ++i) {
          const Point m{o.x + dx + 0.045 * i, o.y + dy};
          at[static_cast<std::size_t>(i)] = m;
          score = std::min(score, clearance(m, obstacles));
          if (m.x < 0.02 || m.x > 0.98) score = -1.0;
          // A leader that crosses a branch reads as one: each must keep clear of every line
          // except near the zero-spin point, where all branches meet and it ends.
          for (int j = 1; j < 20; ++j) {
            const double t = j / 20.0;
            const Point q{o.x + t * (m.x - o.x), o.y + t * (m.y - o.y)};
            if (std::hypot(q.x - o.x, q.y - o.y) < 0.04) continue;
            if (clearance(q, obstacles) < 0.008) score = std::min(score, 0.0);
          }
        }
        if (score > best) {
          best = score;
          for (int i = 0; i < 3; ++i)
            callout[static_cast<std::size_t>(i)] = frame.from_unit(at[static_cast<std::size_t>(i)]);
        }
      }
    }
    const Point origin{0.0, y0};
    static constexpr const char* name[] = {"II.A.1", "II.A.2", "II.B"};
    for (int i = 0; i < 3; ++i) {
      const Point& m = callout[static_cast<std::size_t>(i)];
      labels << fmt::format("set arrow {} from {},{} to {},{} nohead lw 0.8 dt 3 lc rgb '#8c8c8c' back\n", 20 + i, m.x,
                            m.y, origin.x, origin.y);
      labels << fmt::format("set label {} \"{}\" at {},{} center offset 0,{} font ',9' tc rgb '#202020'\n", 30 + i,
                            name[i], m.x, m.y, m.y < y0 ? -1.6 : 1.6);
    }
  }
  const auto point_block = [&](const char* name, const Point& p) {
    s << '$' << name << " << EOD\n"
      << (curves.zero_spin_inside ? fmt::format("{} {}\n", p.x, p.y) : "NaN NaN\n") << "EOD\n";
  };
  point_block("typeii_a1", callout[0]);
  point_block("typeii_a2", callout[1]);
  point_block("typeii_b", callout[2]);
  s << "$origin << EOD\n" << (curves.zero_spin_inside ? fmt::format("0 {}\n", y0) : "NaN NaN\n") << "EOD\n";

  s << labels.str();
  const double tam = k.tau_am / k.torque_scale();
  const double tsm = k.tau_sm / k.torque_scale();
  const double tgm = k.tau_gm() / k.torque_scale();
  s << fmt::format(
      "set title \"Equilibria of the sail normal vs inertial spin (closed form, damped system){}\\n"
      "{{/*0.8 τ_{{am}}/ω_o^2I_n = {:.3f},  τ_{{sm}}/ω_o^2I_n = {:.3f},  3τ_{{gm}}/ω_o^2I_n = {:.3f},  "
      "I_T/I_n = {:.3f}}}\" font ',13'\n",
      case_title_line(c), tam, tsm, 3.0 * tgm, k.inertia_transverse / k.inertia_normal);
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
      "     $origin using 1:2 with points pt 7 ps 0.6 lc rgb '#000000' notitle, \\\n"
      "     $typeii_b using 1:2 with points ls {} title 'II.B nadir/antinadir, zero spin ({})', \\\n"
      "     $typeii_a2 using 1:2 with points ls {} title 'II.A.2 antivelocity, zero spin ({})', \\\n"
      "     $typeii_a1 using 1:2 with points ls {} title 'II.A.1 velocity, zero spin ({})', \\\n"
      "     $ends using 1:2 with points ls 7 title 'branch meets type I (31a-f)', \\\n"
      "     $changes using 1:2 with points ls 8 title 'type I stability change (57, 58)'{}\n",
      bb ? 6 : 5, bb ? "stable" : "unstable", a2 ? 3 : 4, a2 ? "stable" : "unstable", a1 ? 3 : 4,
      a1 ? "stable" : "unstable",
      options.disagreements.empty()
          ? ""
          : fmt::format(", \\\n     $disagree using 1:2 with points ls 9 title 'closed form and numerical "
                        "disagree ({})'",
                        options.disagreements.size()));
  s << bifurcation_key;
  s << png_and_svg_passes(plot_cmd, png, svg, 1500, 900, 1200, 720);
  return s.str();
}

std::string numerical_bifurcation_plot_script(const model::Case& c, const std::vector<double>& grid,
                                              const std::vector<std::vector<numeric::NumericalEquilibrium>>& per_spin,
                                              YAxis axis, const std::filesystem::path& png,
                                              const std::filesystem::path& svg) {
  // Roots are joined into branches between neighbouring grid spins: each root continues the
  // branch whose last root (at the previous spin) is nearest on the sphere, within a limit;
  // what finds no branch starts one. Stable and unstable parts are drawn as in the closed-form
  // diagram, the point where the verdict changes belonging to both.
  struct Node {
    double x;
    Eigen::Vector3d n_L;
    bool stable;
    std::string id;  ///< the paper's id of the root's shape, "" for none
  };
  struct Track {
    std::vector<Node> nodes;
    std::size_t last_grid;
  };
  std::vector<Track> tracks;
  constexpr double join_limit = 0.15;  // [rad] farther roots at the next spin are another branch
  for (std::size_t i = 0; i < grid.size() && i < per_spin.size(); ++i) {
    std::vector<bool> used(per_spin[i].size(), false);
    std::vector<std::size_t> open;
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      if (i > 0 && tracks[t].last_grid == i - 1) open.push_back(t);
    }
    // Greedy by distance: the closest pairs are joined first.
    std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
    for (std::size_t t : open) {
      for (std::size_t r = 0; r < per_spin[i].size(); ++r) {
        const Eigen::Vector3d& a = tracks[t].nodes.back().n_L;
        const Eigen::Vector3d& b = per_spin[i][r].n_L;
        const double d = std::atan2(a.cross(b).norm(), a.dot(b));
        if (d < join_limit) pairs.emplace_back(d, t, r);
      }
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<bool> joined(tracks.size(), false);
    const auto node_of = [&](const numeric::NumericalEquilibrium& e) {
      std::string id;
      if (e.type) {
        const bool type_i = *e.type == EquilibriumType::i_a || *e.type == EquilibriumType::i_b;
        id = type_i ? std::string(equilibria::type_label(*e.type))
                    : branch_label(*e.type, e.cos_beta_sign >= 0 ? 1 : -1);
      }
      return Node{grid[i], e.n_L, e.eigen.verdict == Verdict::stable, id};
    };
    for (const auto& [d, t, r] : pairs) {
      if (joined[t] || used[r]) continue;
      joined[t] = used[r] = true;
      tracks[t].nodes.push_back(node_of(per_spin[i][r]));
      tracks[t].last_grid = i;
    }
    for (std::size_t r = 0; r < per_spin[i].size(); ++r) {
      if (used[r]) continue;
      tracks.push_back(Track{{node_of(per_spin[i][r])}, i});
    }
  }
  std::ostringstream st, un, dots;
  std::size_t n_st = 0, n_un = 0;
  std::ostringstream labels;
  int label_no = 0;
  std::vector<std::pair<std::string, Point>> placed;
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const auto& nodes = tracks[t].nodes;
    for (const Node& nd : nodes) dots << fmt::format("{} {}\n", nd.x, y_of(nd.n_L.z(), axis));
    for (std::size_t j = 0; j + 1 < nodes.size(); ++j) {
      // A segment takes the verdict of its ends; where they differ, its halves take one each.
      const Node& a = nodes[j];
      const Node& b = nodes[j + 1];
      const Point pa{a.x, y_of(a.n_L.z(), axis)}, pb{b.x, y_of(b.n_L.z(), axis)};
      const Point mid{0.5 * (pa.x + pb.x), 0.5 * (pa.y + pb.y)};
      auto& first = a.stable ? st : un;
      auto& second = b.stable ? st : un;
      first << fmt::format("{} {}\n{} {}\n\n", pa.x, pa.y, mid.x, mid.y);
      second << fmt::format("{} {}\n{} {}\n\n", mid.x, mid.y, pb.x, pb.y);
      (a.stable ? n_st : n_un) += 1;
      (b.stable ? n_st : n_un) += 1;
    }
    if (nodes.size() >= 3 && label_no < 24) {
      // Each branch is named at its middle: the paper's id where its shape has one, else a
      // number with the clock angle it has there.
      // A branch through zero spin changes type there: the middle is where its name holds.
      const Node& m = nodes[nodes.size() / 2];
      const double phi = std::round(std::atan2(-m.n_L.x(), m.n_L.y()) * 180.0 / constants::pi) + 0.0;  // no "-0"
      const std::string name = !m.id.empty() ? m.id : fmt::format("#{} (φ ≈ {:.0f}°)", t + 1, phi);
      const Point at{m.x, y_of(m.n_L.z(), axis)};
      // Branches that coincide in this view (III.B at phi = +-pi/2) are named once.
      const bool repeat = std::any_of(placed.begin(), placed.end(), [&](const auto& q) {
        return q.first == name && std::abs(q.second.x - at.x) < 0.05 * (grid.back() - grid.front()) &&
               std::abs(q.second.y - at.y) < 0.05;
      });
      if (repeat) continue;
      placed.emplace_back(name, at);
      labels << fmt::format("set label {} \"{}\" at {},{} left offset 0.5,0.6 font ',9' tc rgb '#202020'\n",
                            40 + label_no++, enhanced_safe_text(name), m.x, y_of(m.n_L.z(), axis));
    }
  }
  std::ostringstream s;
  s << embedded_plot_style();
  s << "$stable << EOD\n" << (n_st ? st.str() : "NaN NaN\n") << "EOD\n";
  s << "$unstable << EOD\n" << (n_un ? un.str() : "NaN NaN\n") << "EOD\n";
  const std::string dot_rows = dots.str();
  s << "$roots << EOD\n" << (dot_rows.empty() ? "NaN NaN\n" : dot_rows) << "EOD\n";
  s << labels.str();
  s << fmt::format(
      "set title \"Equilibria of the sail normal vs inertial spin (numerical engine, damped system){}\\n"
      "{{/*0.8 sun direction: {}; closed forms not applicable}}\" font ',13'\n",
      case_title_line(c), enhanced_safe_text(std::string(model::sun_direction_label(c.sun))));
  s << "set xlabel \"ω_{no} / ω_o\" font ',12'\n";
  if (axis == YAxis::cos_beta)
    s << "set ylabel \"cos β\" font ',12'\nset yrange [-1.2:1.2]\n";
  else
    s << "set ylabel \"β [rad]\" font ',12'\nset yrange [-0.25:3.4]\n";
  s << fmt::format("set xrange [{}:{}]\n", grid.front(), grid.back());
  const std::string cmd =
      "plot $unstable using 1:2 with lines ls 2 title 'unstable', \\\n"
      "     $stable using 1:2 with lines ls 1 title 'stable', \\\n"
      "     $roots using 1:2 with points pt 7 ps 0.3 lc rgb '#555555' title 'root found (grid spin)'\n";
  s << bifurcation_key;
  s << png_and_svg_passes(cmd, png, svg, 1500, 900, 1200, 720);
  return s.str();
}

void write_numerical_bifurcation_plot(const model::Case& c, const std::vector<double>& grid,
                                      const std::vector<std::vector<numeric::NumericalEquilibrium>>& per_spin,
                                      YAxis axis, const std::filesystem::path& png, const std::filesystem::path& svg) {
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
