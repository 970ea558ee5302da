// The trade maps: each cell of the stability map is a box of half the gap to its neighbours
// in plotted units (km, deg), one block per stable class, axes trimmed to the swept cells; the
// field maps colour each cell (viridis, k_min on a log scale with its zero cells apart), draw
// contours that never cross a cell with a missing value, and the zero contour of the rates;
// the torque profile marks every crossover.
#include "sailcone/plot/trade_maps.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "support/plot_script.hpp"

namespace sailcone::plot {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::vector<trade::MapCell> cells() {
  // altitude x target beta, 2 x 2; one cell with no value.
  return {{600e3, 0.5, "III.A.2+", 1e-6, 0.1, 0.2, 0},
          {800e3, 0.5, "III.A.2+", 2e-6, 0.3, 0.4, 1},
          {600e3, 1.0, "none", nan, nan, -0.1, 2},
          {800e3, 1.0, "I.A", 3e-6, nan, 0.5, 3}};
}

/// One PNG pixel in plotted units, the overlap of neighbouring boxes: the categorical maps' plot
/// area is 0.65 x 0.78 of 1300 x 900 px, the field maps' 0.75 x 0.7.
constexpr double class_pad_km = 400.0 / (0.65 * 1300.0), class_pad_y = 1.0 / (0.78 * 900.0);
constexpr double field_pad_km = 400.0 / (0.75 * 1300.0), field_pad_y = 1.0 / (0.7 * 900.0);

/// Expects the block to hold exactly these boxes (x, y, half width, half height), to 1e-9.
void expect_boxes(const std::string& script, const std::string& block,
                  const std::vector<std::array<double, 4>>& boxes) {
  const auto rows = test::block_rows(script, block);
  ASSERT_EQ(rows.size(), boxes.size()) << script;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_GE(rows[i].size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(rows[i][k], boxes[i][k], 1e-9) << block << " row " << i;
  }
}

/// Altitude x c.m. offset, 3 x 3: the target's rate from -1 to +1 km/day across altitude.
std::vector<trade::MapCell> rate_grid() {
  std::vector<trade::MapCell> c;
  std::size_t k = 0;
  for (double h : {600e3, 700e3, 800e3}) {
    for (double r : {0.05, 0.1, 0.15}) c.push_back({h, r, "I.A", 1e-6, 0.0, (h - 700e3) / 1e5, k++});
  }
  return c;
}

TEST(TradeMaps, AxisStylesConvertToThePlottedUnits) {
  EXPECT_EQ(axis_style(trade::Axis::altitude).scale, 1e-3);
  EXPECT_EQ(axis_style(trade::Axis::altitude).title, "altitude [km]");
  EXPECT_NEAR(axis_style(trade::Axis::target_beta).scale, 180.0 / M_PI, 1e-12);
}

TEST(TradeMaps, ClassMapHasOneBlockPerClassWithHalfGapBoxes) {
  const std::string s = class_map_script(cells(), trade::Axis::altitude, trade::Axis::cm_offset, "m.png", "m.svg");
  // Classes in sorted order: I.A, III.A.2+, none. Each cell's box reaches half the gap to its
  // neighbours and a pixel more; the two III.A.2+ cells side by side are one box from 500 to 900.
  const double hx = 100.0 + class_pad_km, hy = 0.25 + class_pad_y;
  expect_boxes(s, "b0", {{800, 1, hx, hy}});
  expect_boxes(s, "b1", {{700, 0.5, 100.0 + hx, hy}});
  expect_boxes(s, "b2", {{600, 1, hx, hy}});
  EXPECT_NE(s.find("lc rgb '#dddddd' title 'none: no stable equilibrium'"), std::string::npos);  // gray
  // Raising and lowering apart (issue 31 item 4): a class in its Okabe-Ito colour where its
  // best equilibrium raises the orbit, lighter where it lowers it (I.A has no raising rate).
  EXPECT_NE(s.find("lc rgb '#99C7E0' title 'I.A lowers'"), std::string::npos) << s;
  EXPECT_NE(s.find("lc rgb '#D55E00' title 'III.A.2+ raises'"), std::string::npos);
  EXPECT_EQ(s.find("'I.A raises'"), std::string::npos);  // no cell: no key entry
  EXPECT_NE(s.find("set xlabel \"altitude [km]\""), std::string::npos);
  EXPECT_NE(s.find("set xrange [500:900]\nset yrange [0.25:1.25]"), std::string::npos);
}

using test::block_lines;

TEST(TradeMaps, FieldMapsColourTheCellsAndSetMissingOnesApart) {
  const std::string s =
      field_map_script(cells(), trade::Axis::altitude, trade::Axis::cm_offset, MapField::km_per_day, "f.png", "f.svg");
  const double hx = 100.0 + field_pad_km, hy = 0.25 + field_pad_y;
  // An even grid: the coloured cells are an image, a pixel a cell, rows of constant y with x
  // fastest, NaN where a cell has no colour.
  EXPECT_EQ(block_lines(s, "cells"),
            (std::vector<std::string>{"600 0.5 0.1", "800 0.5 0.3", "", "600 1 NaN", "800 1 NaN", ""}));
  EXPECT_NE(s.find("plot $cells using 1:2:3 with image notitle"), std::string::npos) << s;
  // An uneven one keeps a box per cell.
  std::vector<trade::MapCell> uneven = cells();
  uneven.push_back({1100e3, 0.5, "I.A", 4e-6, 0.2, 0.1, 4});
  const std::string u =
      field_map_script(uneven, trade::Axis::altitude, trade::Axis::cm_offset, MapField::km_per_day, "f.png", "f.svg");
  EXPECT_EQ(u.find("with image"), std::string::npos);
  const auto rows = test::block_rows(u, "cells");
  ASSERT_EQ(rows.size(), 3u) << u;
  EXPECT_EQ(rows[0][0], 600.0);
  EXPECT_EQ(rows[0].back(), 0.1);
  EXPECT_EQ(rows[2][0], 1100.0);
  EXPECT_EQ(rows[2].back(), 0.2);
  EXPECT_NE(u.find("plot $cells using 1:2:3:4:5 with boxxyerror"), std::string::npos);
  expect_boxes(s, "missing", {{700, 1, 100.0 + hx, hy}});  // the two cells of the upper row: one box
  // The axes end at the swept cells' edges, not at autoscaled round numbers.
  EXPECT_NE(s.find("set xrange [500:900]\nset yrange [0.25:1.25]"), std::string::npos) << s;
  EXPECT_EQ(s.find("rgbformulae 33,13,10"), std::string::npos);  // not the rainbow
  // A rate is diverging, white at 0 and each side scaled to its own extreme; every colour bar
  // says what it shows with its unit; the key names what a hatched cell means.
  EXPECT_NE(s.find("set palette defined (0 '#F7F7F7', 0.15 '#67A9CF', 0.3 '#2166AC')"), std::string::npos) << s;
  EXPECT_NE(s.find("set cbrange [0:0.3]"), std::string::npos);
  EXPECT_NE(s.find("set cblabel \"rate [km/day]\""), std::string::npos);
  EXPECT_NE(s.find("title 'no value: no stable equilibrium raises the orbit'"), std::string::npos);
  EXPECT_EQ(s.find("hatched: none"), std::string::npos);
  const std::string t = field_map_script(cells(), trade::Axis::altitude, trade::Axis::cm_offset,
                                         MapField::target_km_per_day, "f.png", "f.svg");
  EXPECT_NE(t.find("set palette defined (-0.1 '#B2182B', -0.05 '#EF8A62', 0 '#F7F7F7', 0.25 '#67A9CF', 0.5 '#2166AC')"),
            std::string::npos)
      << t;
  const std::string k =
      field_map_script(cells(), trade::Axis::altitude, trade::Axis::cm_offset, MapField::k_min, "f.png", "f.svg");
  EXPECT_NE(k.find("#FDE725"), std::string::npos);  // k_min: viridis on a log scale
  EXPECT_NE(k.find("set cblabel \"k_{min} [N m/rad]\""), std::string::npos);
  std::vector<trade::MapCell> empty = cells();
  for (auto& c : empty) c.k_min = nan;
  const std::string e =
      field_map_script(empty, trade::Axis::altitude, trade::Axis::cm_offset, MapField::k_min, "f.png", "f.svg");
  EXPECT_NE(e.find("no value anywhere on this slice"), std::string::npos);
}

TEST(TradeMaps, KMinIsOnALogScaleWithTheStableCellsApart) {
  std::vector<trade::MapCell> c = cells();
  c[0].k_min = 0.0;  // stable without control
  const std::string s =
      field_map_script(c, trade::Axis::altitude, trade::Axis::cm_offset, MapField::k_min, "f.png", "f.svg");
  EXPECT_NE(s.find("set logscale cb\nset cbrange [2e-06:3e-06]"), std::string::npos) << s;
  expect_boxes(s, "zero", {{600, 0.5, 100.0 + field_pad_km, 0.25 + field_pad_y}});
  EXPECT_NE(s.find("k_{min} = 0: stable without control"), std::string::npos);
}

TEST(TradeMaps, RateMapsDrawLabelledContoursAndTheZeroContour) {
  // A 3 x 3 grid of rates from -1 to +1 km/day across altitude, one corner missing.
  std::vector<trade::MapCell> c = rate_grid();
  c[8].target_km_per_day = nan;  // (800 km, 0.15 m)
  const std::string s =
      field_map_script(c, trade::Axis::altitude, trade::Axis::cm_offset, MapField::target_km_per_day, "f.png", "f.svg");
  // The zero contour is the 700 km line, drawn apart (thick, dashed) and named in the key.
  const auto zero = block_lines(s, "zero_contour");
  ASSERT_FALSE(zero.empty());
  for (const auto& r : zero) {
    if (!r.empty()) {
      EXPECT_EQ(r.substr(0, 4), "700 ") << r;
    }
  }
  EXPECT_NE(s.find("where raising turns to lowering"), std::string::npos);
  EXPECT_NE(s.find("\"0.0\" at 700,"), std::string::npos) << s;  // labelled, in the levels' format
  // No contour enters the cell with the missing corner (x > 700, y > 0.1).
  for (const auto& r : block_lines(s, "contours")) {
    if (r.empty() || r == "NaN NaN") continue;
    const double x = std::stod(r), y = std::stod(r.substr(r.find(' ') + 1));
    EXPECT_FALSE(x > 700.0 + 1e-9 && y > 0.1 + 1e-9) << r;
  }
}

TEST(TradeMaps, ASingleValueGetsABarAroundItAndSaysSo) {
  // Issue 31 item 3: one value 0.56 had a colour bar from 0.56 to 1.56.
  std::vector<trade::MapCell> c = cells();
  for (auto& x : c) x.km_per_day = 0.56;
  const std::string s =
      field_map_script(c, trade::Axis::altitude, trade::Axis::cm_offset, MapField::km_per_day, "f.png", "f.svg");
  EXPECT_NE(s.find("set cbrange [-0.028"), std::string::npos) << s;  // 0.56 -+ 5 %, and 0 on the bar
  EXPECT_NE(s.find(":0.588"), std::string::npos) << s;
  EXPECT_NE(s.find("every cell: 0.56"), std::string::npos);
  EXPECT_EQ(s.find("set cbrange [0.56:1.56]"), std::string::npos);
}

TEST(TradeMaps, ContourLabelsShareOneNumberFormat) {
  // Levels -0.5, 0, 0.5, 1 were labelled "-0.5", "0", "0.5", "1": now all with one decimal.
  std::vector<trade::MapCell> c = rate_grid();
  const std::string s =
      field_map_script(c, trade::Axis::altitude, trade::Axis::cm_offset, MapField::target_km_per_day, "f.png", "f.svg");
  std::vector<std::string> labels;
  for (std::size_t at = s.find("set label 1"); at != std::string::npos; at = s.find("set label 1", at + 1)) {
    const auto q = s.find('"', at);
    labels.push_back(s.substr(q + 1, s.find('"', q + 1) - q - 1));
  }
  ASSERT_GE(labels.size(), 3u) << s;
  for (const std::string& l : labels) {
    const auto dot = l.find('.');
    ASSERT_NE(dot, std::string::npos) << l;
    EXPECT_EQ(l.size() - dot - 1, labels.front().size() - labels.front().find('.') - 1) << l;
  }
}

TEST(TradeMaps, TheSeasonMapsShowTheWorstDate) {
  std::vector<trade::MapCell> c = cells();
  for (std::size_t i = 0; i < c.size(); ++i) {
    c[i].has_season = true;
    c[i].season_found = i != 2;
    c[i].season_stable = i == 0;
    c[i].season_km_per_day = i == 2 ? nan : -0.5 + 0.4 * static_cast<double>(i);
  }
  const std::string st = season_stable_map_script(c, trade::Axis::altitude, trade::Axis::ltan_hours, "s.png", "s.svg");
  const double hx = 100.0 + class_pad_km, hy = 0.25 + class_pad_y;
  expect_boxes(st, "b0", {{600, 0.5, hx, hy}});                    // stable
  expect_boxes(st, "b1", {{800, 0.5, hx, hy}, {800, 1, hx, hy}});  // unstable
  expect_boxes(st, "b2", {{600, 1, hx, hy}});                      // not found
  EXPECT_NE(st.find("title 'unstable at its worst date'"), std::string::npos);
  const std::string r = field_map_script(c, trade::Axis::altitude, trade::Axis::ltan_hours, MapField::season_km_per_day,
                                         "r.png", "r.svg");
  EXPECT_NE(r.find("worst date of the season"), std::string::npos);
  expect_boxes(r, "missing", {{600, 1, 100.0 + field_pad_km, 0.25 + field_pad_y}});
  EXPECT_NE(r.find("title 'no value: no response found at the worst date'"), std::string::npos);
}

TEST(TradeMaps, EveryCellIsCoveredByABoxOfItsClassAndNoOther) {
  // Runs of neighbouring cells of one class are drawn as one box: on a random 9 x 6 grid of three
  // classes with uneven spacing, each cell's centre lies in exactly one box, of its own class.
  std::mt19937 rng(11);
  const std::vector<double> xs{500e3, 520e3, 560e3, 600e3, 610e3, 700e3, 720e3, 800e3, 900e3};
  const std::vector<double> ys{0.01, 0.02, 0.05, 0.06, 0.1, 0.2};
  const std::array<std::string, 3> classes{"I.A", "III.A.2+", "none"};
  std::vector<trade::MapCell> c;
  std::map<std::pair<double, double>, std::size_t> class_at;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    for (double y : ys) {
      // Mostly the class of the cell before it along x, so that there are runs to merge.
      const std::size_t k = i > 0 && std::uniform_int_distribution<int>(0, 3)(rng) < 3
                                ? class_at[{xs[i - 1] * 1e-3, y}]
                                : std::uniform_int_distribution<std::size_t>(0, 2)(rng);
      class_at[{xs[i] * 1e-3, y}] = k;
      c.push_back({xs[i], y, classes[k], nan, -1.0, nan, c.size()});
    }
  }
  const std::string s = class_map_script(c, trade::Axis::altitude, trade::Axis::cm_offset, "m.png", "m.svg");
  // Sorted classes, each "lowers" (every km_per_day is -1); "none" holds both of its halves.
  const std::array<std::string, 3> title{"'I.A lowers'", "'III.A.2+ lowers'", "'none: no stable equilibrium'"};
  std::map<std::size_t, std::vector<std::vector<double>>> boxes;  // class -> boxes
  std::size_t drawn = 0;
  for (std::size_t b = 0; b < 3; ++b) {
    const std::string name = "b" + std::to_string(b);
    const auto at = s.find("$" + name + " using");
    ASSERT_NE(at, std::string::npos) << s;
    const std::size_t k =
        static_cast<std::size_t>(std::find_if(title.begin(), title.end(),
                                              [&](const std::string& t) { return s.find(t, at) < s.find('\n', at); }) -
                                 title.begin());
    ASSERT_LT(k, 3u) << s.substr(at, 200);
    boxes[k] = test::block_rows(s, name);
  }
  for (const auto& [xy, k] : class_at) {
    std::size_t own = 0, other = 0;
    for (const auto& [kk, list] : boxes) {
      for (const auto& b : list) {
        if (std::abs(xy.first - b[0]) < b[2] && std::abs(xy.second - b[1]) < b[3]) ++(kk == k ? own : other);
      }
    }
    EXPECT_EQ(own, 1u) << xy.first << " " << xy.second;
    EXPECT_EQ(other, 0u) << xy.first << " " << xy.second;
  }
  for (const auto& [k, list] : boxes) drawn += list.size();
  EXPECT_LT(drawn, c.size() / 2);  // the runs were merged
}

TEST(TradeMaps, TorqueProfileMarksTheCrossovers) {
  trade::TorqueProfile p{};
  p.density_from_model = true;
  p.samples = {{400e3, 1e-4, 1e-5, 2e-5}, {900e3, 1e-7, 1e-5, 1.5e-5}};
  p.crossovers = {{"aero=gravity_gradient", 600e3}};
  const std::string s = torque_profile_script(p, "t.png", "t.svg");
  EXPECT_NE(s.find("$t << EOD\n400 0.0001 1e-05 2e-05\n900 1e-07 1e-05 1.5e-05\nEOD\n"), std::string::npos) << s;
  EXPECT_NE(s.find("set arrow 1 from 600, graph 0 to 600, graph 1"), std::string::npos);
  EXPECT_NE(s.find("\"aero=gravity gradient 600 km\""), std::string::npos);
  EXPECT_NE(s.find("density from the atmosphere model"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::plot
