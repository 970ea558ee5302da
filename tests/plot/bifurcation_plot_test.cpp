// The Fig. 4 diagram: the script's content (labels, markers, styles) and the files.
#include "sailcone/plot/bifurcation_plot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sailcone/api/bifurcation_curves.hpp"
#include "sailcone/config/case_config.hpp"
#include "sailcone/internal/utf8.hpp"

namespace sailcone::plot {
namespace {

namespace fs = std::filesystem;

BifurcationCurves curves_of(const model::Case& c, std::size_t points) {
  BifurcationOptions o;
  o.points = points;
  o.spin_ratio_min = -3.0;
  o.spin_ratio_max = 3.0;
  return bifurcation_curves(bifurcation(c, o));
}

TEST(BifurcationPlot, ScriptLabelsEveryBranchAndMarksTypeII) {
  const auto c = config::default_case();
  const auto grid = curves_of(c, 601);
  const std::string s = bifurcation_plot_script(c, grid, {}, "a.png", "a.svg");
  for (const char* label : {"\"I.A\"", "\"I.B\"", "\"III.A.1+\"", "\"III.A.1−\"", "\"III.A.2+\"", "\"III.A.2−\"",
                            "\"III.B(±π/2)+\"", "\"III.B(±π/2)−\""}) {
    EXPECT_NE(s.find(label), std::string::npos) << label;
  }
  EXPECT_NE(s.find("II.A.1 velocity, zero spin (stable)"), std::string::npos);
  EXPECT_NE(s.find("II.A.2 antivelocity, zero spin (unstable)"), std::string::npos);
  // The case is named under the title.
  EXPECT_NE(s.find("Lawrence \\\\& Whorton, Sec. V.B"), std::string::npos);
  EXPECT_NE(s.find("\"0.720\""), std::string::npos);   // birth of III.A.1+ (31a)
  EXPECT_NE(s.find("\"-2.203\""), std::string::npos);  // death of III.A.1- (31b)
  EXPECT_NE(s.find("set output 'a.png'"), std::string::npos);
  EXPECT_NE(s.find("set output 'a.svg'"), std::string::npos);
  const std::string b = bifurcation_plot_script(c, grid, {YAxis::beta, 4001, {}}, "a.png", "a.svg");
  EXPECT_NE(b.find("β [rad]"), std::string::npos);
  EXPECT_EQ(s.find("disagree ("), std::string::npos);
  const std::string d = bifurcation_plot_script(c, grid, {YAxis::cos_beta, 4001, {{0.5, 0.2}}}, "a.png", "a.svg");
  EXPECT_NE(d.find("closed form and numerical disagree (1)"), std::string::npos);
  EXPECT_NE(d.find("0.5 0.2"), std::string::npos);
}

TEST(BifurcationPlot, DrawsTheCurvesItIsGivenAndComputesNothing) {
  // One made-up branch: the script's data blocks hold exactly its samples, coloured by the
  // verdicts it carries, and the type II markers follow the flags given.
  const auto c = config::default_case();
  BifurcationCurves cv{-1.0, 1.0, {}, false, false, true, false};
  BranchCurve b{equilibria::EquilibriumType::iii_a_1, +1, {}, -0.5, 0.5, 0.5, true, std::nullopt};
  b.orbit_rate = 1.0;
  b.inertia_normal = 1.0;
  b.stiffness = 2.0;
  b.pieces = {CurvePiece{true, {-0.5, 0.0}, {-0.25, 0.0}}, CurvePiece{false, {0.0, 0.5}, {0.0, 0.25}}};
  cv.branches.push_back(b);
  const std::string s = bifurcation_plot_script(c, cv, {}, "a.png", "a.svg");
  EXPECT_NE(s.find("$stable << EOD\n-0.5 -0.25\n0 0\n\nEOD\n"), std::string::npos) << s;
  EXPECT_NE(s.find("$unstable << EOD\n0 0\n0.5 0.25\n\nEOD\n"), std::string::npos);
  EXPECT_NE(s.find("$ends << EOD\n0.5 1\n\nEOD\n"), std::string::npos);
  EXPECT_NE(s.find("$typeii_a1 << EOD\nNaN NaN\nEOD\n"), std::string::npos);
  EXPECT_NE(s.find("II.A.2 antivelocity, zero spin (stable)"), std::string::npos);
  EXPECT_NE(s.find("II.A.1 velocity, zero spin (unstable)"), std::string::npos);
  EXPECT_NE(s.find("\"III.A.1+\""), std::string::npos);
  EXPECT_EQ(s.find("\"I.A\""), std::string::npos);  // no type I branch was given
}

/// The (x, y) of `set label "NAME" at x,y`, or NaN.
std::pair<double, double> label_at(const std::string& s, const std::string& name) {
  const auto at = s.find("set label \"" + name + "\" at ");
  if (at == std::string::npos) return {NAN, NAN};
  const std::size_t p = at + name.size() + 16;
  const double x = std::stod(s.substr(p));
  return {x, std::stod(s.substr(s.find(',', p) + 1))};
}

/// The single row of a one-point data block.
std::pair<double, double> point_of(const std::string& s, const std::string& block) {
  const auto at = s.find("$" + block + " << EOD\n");
  std::istringstream in(s.substr(at + block.size() + 9));
  double x = NAN, y = NAN;
  in >> x >> y;
  return {x, y};
}

TEST(BifurcationPlot, LabelsStayClearOfTheOtherBranchesAndTypeIIAreSetApart) {
  const auto c = config::default_case();
  const auto grid = curves_of(c, 601);
  const std::string s = bifurcation_plot_script(c, grid, {}, "a.png", "a.svg");
  // In the frame's unit square (x over [-3, 3], cos beta over [-1.2, 1.2]): every type III
  // label is nearer its own branch than any other ("III.B(±π/2)+" sat between two lines).
  for (const BranchCurve& b : grid.branches) {
    if (b.type == equilibria::EquilibriumType::i_a || b.type == equilibria::EquilibriumType::i_b ||
        b.type == equilibria::EquilibriumType::iii_b_minus) {
      continue;
    }
    const bool iii_b = b.type == equilibria::EquilibriumType::iii_b_plus;
    const std::string name =
        std::string(iii_b ? "III.B(±π/2)" : equilibria::type_label(b.type)) + (b.cos_beta_sign > 0 ? "+" : "−");
    // Named, not a structured binding: the lambda below captures them (clang 14 cannot capture
    // a binding).
    const std::pair<double, double> label = label_at(s, name);
    const double lx = label.first;
    const double ly = label.second;
    ASSERT_FALSE(std::isnan(lx)) << name;
    ASSERT_NE(s.find(fmt::format("at {},{} center", lx, ly)), std::string::npos) << name;
    // The text box's ends and centre: about 0.0072 of the plot's width per character.
    const double half_w = 0.5 * 0.0072 * 6.0 * static_cast<double>(utf8_length(name));
    const auto dist = [&](const BranchCurve& o) {
      double d = 1e300;
      for (double x = std::max(o.spin_ratio_lo, -3.0); x <= std::min(o.spin_ratio_hi, 3.0); x += 0.002) {
        for (const double ex : {-half_w, 0.0, half_w}) {
          d = std::min(d, std::hypot((x - lx - ex) / 6.0, (std::clamp(o.cos_beta_at(x), -1.0, 1.0) - ly) / 2.4));
        }
      }
      return d;
    };
    const double own = dist(b);
    for (const BranchCurve& o : grid.branches) {
      if (&o == &b || o.type == equilibria::EquilibriumType::iii_b_minus) continue;
      if (o.type == b.type && o.cos_beta_sign == b.cos_beta_sign) continue;
      EXPECT_GT(dist(o), own) << name << " is nearer " << equilibria::type_label(o.type) << o.cos_beta_sign;
    }
  }
  // The three type II markers are drawn apart (not on one point), each tied to zero spin.
  const auto a1 = point_of(s, "typeii_a1"), a2 = point_of(s, "typeii_a2"), bb = point_of(s, "typeii_b");
  EXPECT_GT(std::hypot(a1.first - a2.first, a1.second - a2.second), 0.1);
  EXPECT_GT(std::hypot(a2.first - bb.first, a2.second - bb.second), 0.1);
  EXPECT_NE(s.find(fmt::format("set arrow 20 from {},{} to 0,0", a1.first, a1.second)), std::string::npos);
  EXPECT_EQ(point_of(s, "origin"), std::make_pair(0.0, 0.0));
}

/// Every polyline of a data block.
std::vector<std::vector<std::pair<double, double>>> lines_of(const std::string& s, const std::string& block) {
  const auto at = s.find("$" + block + " << EOD\n");
  const auto end = s.find("EOD\n", at + block.size() + 9);
  std::istringstream in(s.substr(at + block.size() + 9, end - at - block.size() - 9));
  std::vector<std::vector<std::pair<double, double>>> out(1);
  std::string row;
  while (std::getline(in, row)) {
    if (row.empty()) {
      out.emplace_back();
      continue;
    }
    std::istringstream r(row);
    double x = NAN, y = NAN;
    r >> x >> y;
    out.back().emplace_back(x, y);
  }
  return out;
}

TEST(BifurcationPlot, UnstableBranchesAreDashedAndTheTypeIILeadersCrossNoBranch) {
  // The paper's convention, readable in greyscale: the unstable branches' style is dashed.
  const std::string style(embedded_plot_style());
  const auto ls2 = style.find("set style line 2 ");
  ASSERT_NE(ls2, std::string::npos);
  EXPECT_NE(style.substr(ls2, style.find('\n', ls2) - ls2).find(" dt "), std::string::npos);
  const auto c = config::default_case();
  const auto grid = curves_of(c, 601);
  for (const YAxis axis : {YAxis::cos_beta, YAxis::beta}) {
    const std::string s = bifurcation_plot_script(c, grid, {axis, 4001, {}}, "a.png", "a.svg");
    // In the plot's unit square, every point of each leader farther than 0.04 from the zero-spin
    // point (where all branches meet) keeps clear of every branch: with --y beta they crossed
    // III.A.1+. The leaders are dotted, unlike any branch.
    const double y0 = axis == YAxis::beta ? -0.25 : -1.2, y1 = axis == YAxis::beta ? 3.4 : 1.2;
    const auto unit = [&](double x, double y) { return std::make_pair((x + 3.0) / 6.0, (y - y0) / (y1 - y0)); };
    auto lines = lines_of(s, "stable");
    const auto unstable = lines_of(s, "unstable");
    lines.insert(lines.end(), unstable.begin(), unstable.end());
    const auto origin = point_of(s, "origin");
    for (const char* block : {"typeii_a1", "typeii_a2", "typeii_b"}) {
      const auto m = point_of(s, block);
      const auto arrow =
          s.find(fmt::format(" from {},{} to {},{} nohead", m.first, m.second, origin.first, origin.second));
      ASSERT_NE(arrow, std::string::npos) << block;
      EXPECT_NE(s.substr(arrow, s.find('\n', arrow) - arrow).find(" dt 3 "), std::string::npos);
      const auto [ox, oy] = unit(origin.first, origin.second);
      const auto [mx, my] = unit(m.first, m.second);
      double nearest = 1e300;
      for (int j = 0; j <= 200; ++j) {
        const double t = j / 200.0;
        const double qx = ox + t * (mx - ox), qy = oy + t * (my - oy);
        if (std::hypot(qx - ox, qy - oy) < 0.04) continue;
        for (const auto& l : lines) {
          for (std::size_t i = 0; i + 1 < l.size(); ++i) {
            // The distance from q to the segment.
            const auto [ax, ay] = unit(l[i].first, l[i].second);
            const auto [bx, by] = unit(l[i + 1].first, l[i + 1].second);
            const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
            const double u = len2 > 0 ? std::clamp(((qx - ax) * dx + (qy - ay) * dy) / len2, 0.0, 1.0) : 0.0;
            nearest = std::min(nearest, std::hypot(qx - ax - u * dx, qy - ay - u * dy));
          }
        }
      }
      EXPECT_GT(nearest, 0.005) << block << (axis == YAxis::beta ? " (beta axis)" : " (cos beta axis)");
    }
    // Two branches end at -1.729 and at 0.246 (III.B at phi = +-pi/2): each end is labelled once.
    for (const char* end : {"\"-1.729\"", "\"0.246\"", "\"0.720\""}) {
      const auto first = s.find(std::string("set label ") + end);
      ASSERT_NE(first, std::string::npos) << end;
      EXPECT_EQ(s.find(std::string("set label ") + end, first + 1), std::string::npos) << end << " twice";
    }
    // The key sits under the plot in columns, not beside it.
    EXPECT_NE(s.find("set key at screen 0.52,screen 0.015 center bottom horizontal"), std::string::npos);
  }
}

TEST(BifurcationPlot, NumericalEngineRootsAreJoinedIntoNamedBranches) {
  // Two made-up branches over five spins: one stable throughout near the orbit normal, one
  // that turns unstable halfway; a stray root far from both starts a branch of its own.
  const auto c = config::default_case();
  const std::vector<double> grid{0.0, 0.1, 0.2, 0.3, 0.4};
  std::vector<std::vector<numeric::NumericalEquilibrium>> per_spin(grid.size());
  const auto root = [](double beta, bool stable) {
    numeric::NumericalEquilibrium e{};
    e.n_L = {0.0, std::sin(beta), std::cos(beta)};
    e.type = std::nullopt;
    e.eigen.verdict = stable ? equilibria::Verdict::stable : equilibria::Verdict::unstable;
    return e;
  };
  for (std::size_t i = 0; i < grid.size(); ++i) {
    per_spin[i].push_back(root(0.1 + 0.01 * static_cast<double>(i), true));
    per_spin[i].push_back(root(2.0 + 0.02 * static_cast<double>(i), i < 2));
  }
  per_spin[2].push_back(root(1.0, false));
  const std::string s = numerical_bifurcation_plot_script(c, grid, per_spin, YAxis::beta, "a.png", "a.svg");
  const auto rows = [&](const std::string& block) {
    const auto at = s.find("$" + block + " << EOD\n");
    const auto end = s.find("EOD\n", at + block.size() + 9);
    const std::string body = s.substr(at + block.size() + 9, end - at - block.size() - 9);
    return static_cast<std::size_t>(std::count(body.begin(), body.end(), '\n'));
  };
  // Stable: four segments of the first branch and the half-segments of the second up to its
  // change (3 segments x 2 halves... each segment is two half-segments of 2 rows + a blank).
  EXPECT_NE(s.find("with lines ls 1 title 'stable'"), std::string::npos);
  EXPECT_NE(s.find("with lines ls 2 title 'unstable'"), std::string::npos);
  // 8 segments in all, each written as two halves of two rows and a blank line: 48 rows.
  EXPECT_EQ(rows("stable") + rows("unstable"), 48u);
  EXPECT_EQ(rows("roots"), 11u);  // every root is also a dot
  // Both five-root branches are named at their middle; the lone root is not named.
  EXPECT_NE(s.find("\"#1 (φ ≈ 0°)\""), std::string::npos) << s;
  EXPECT_NE(s.find("\"#2 (φ ≈ 0°)\""), std::string::npos);
  EXPECT_EQ(s.find("\"#3"), std::string::npos);
}

TEST(BifurcationPlot, WritesPngAndSvg) {
  const fs::path dir = fs::temp_directory_path() / ("sailcone_plot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto c = config::default_case();
  write_bifurcation_plot(c, curves_of(c, 301), {}, dir / "b.png", dir / "b.svg");
  std::ifstream png(dir / "b.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  std::ifstream svg(dir / "b.svg");
  std::string all((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("<svg"), std::string::npos);
  EXPECT_NE(all.find("III.A.1"), std::string::npos);
  // Only the two outputs remain: temporaries renamed or removed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
  fs::remove_all(dir);
}

TEST(BifurcationPlot, OnlyWholeFilesCountAsWritten) {
  // What gnuplot writes whole passes; the same files cut short (a full disk) do not.
  const fs::path dir = fs::temp_directory_path() / ("sailcone_whole_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto c = config::default_case();
  write_bifurcation_plot(c, curves_of(c, 101), {}, dir / "b.png", dir / "b.svg");
  EXPECT_TRUE(plot_file_complete(dir / "b.png"));
  EXPECT_TRUE(plot_file_complete(dir / "b.svg"));
  for (const char* name : {"b.png", "b.svg"}) {
    const fs::path cut = dir / (std::string("cut_") + name);
    fs::copy_file(dir / name, cut);
    fs::resize_file(cut, fs::file_size(cut) / 2);
    EXPECT_FALSE(plot_file_complete(cut)) << name;
  }
  EXPECT_FALSE(plot_file_complete(dir / "missing.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::plot
