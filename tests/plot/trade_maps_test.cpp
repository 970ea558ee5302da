// The trade maps: each cell of the stability map is a box of half the gap to its neighbours
// in plotted units (km, deg), one block per stable class, axes trimmed to the swept cells; the
// field maps colour each cell (viridis, k_min on a log scale with its zero cells apart), draw
// contours that never cross a cell with a missing value, and the zero contour of the rates;
// the torque profile marks every crossover.
#include "sailcone/plot/trade_maps.hpp"

#include <cmath>
#include <limits>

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

TEST(TradeMaps, AxisStylesConvertToThePlottedUnits) {
  EXPECT_EQ(axis_style(trade::Axis::altitude).scale, 1e-3);
  EXPECT_EQ(axis_style(trade::Axis::altitude).title, "altitude [km]");
  EXPECT_NEAR(axis_style(trade::Axis::target_beta).scale, 180.0 / M_PI, 1e-12);
}

TEST(TradeMaps, ClassMapHasOneBlockPerClassWithHalfGapBoxes) {
  const std::string s = class_map_script(cells(), trade::Axis::altitude, trade::Axis::cm_offset, "m.png", "m.svg");
  // Classes in sorted order: I.A, III.A.2+, none.
  EXPECT_NE(s.find("$b0 << EOD\n800 1 100 0.25\nEOD\n"), std::string::npos) << s;
  EXPECT_NE(s.find("$b1 << EOD\n600 0.5 100 0.25\n800 0.5 100 0.25\nEOD\n"), std::string::npos);
  EXPECT_NE(s.find("$b2 << EOD\n600 1 100 0.25\nEOD\n"), std::string::npos);
  EXPECT_NE(s.find("lc rgb '#dddddd' title 'none'"), std::string::npos);  // no stable equilibrium: gray
  EXPECT_NE(s.find("lc rgb '#0072B2' title 'I.A'"), std::string::npos);   // Okabe-Ito
  EXPECT_NE(s.find("set xlabel \"altitude [km]\""), std::string::npos);
  EXPECT_NE(s.find("set xrange [500:900]\nset yrange [0.25:1.25]"), std::string::npos);
}

using test::block_lines;

TEST(TradeMaps, FieldMapsColourTheCellsAndSetMissingOnesApart) {
  const std::string s =
      field_map_script(cells(), trade::Axis::altitude, trade::Axis::cm_offset, MapField::km_per_day, "f.png", "f.svg");
  EXPECT_EQ(block_lines(s, "cells"), (std::vector<std::string>{"600 0.5 101 0.2525 0.1", "800 0.5 101 0.2525 0.3"}))
      << s;
  EXPECT_EQ(block_lines(s, "missing").size(), 2u);
  // The axes end at the swept cells' edges, not at autoscaled round numbers.
  EXPECT_NE(s.find("set xrange [500:900]\nset yrange [0.25:1.25]"), std::string::npos) << s;
  EXPECT_NE(s.find("#FDE725"), std::string::npos);               // viridis
  EXPECT_EQ(s.find("rgbformulae 33,13,10"), std::string::npos);  // not the rainbow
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
  EXPECT_EQ(block_lines(s, "zero"), std::vector<std::string>{"600 0.5 101 0.2525"});
  EXPECT_NE(s.find("k_{min} = 0: stable without control"), std::string::npos);
}

TEST(TradeMaps, RateMapsDrawLabelledContoursAndTheZeroContour) {
  // A 3 x 3 grid of rates from -1 to +1 km/day across altitude, one corner missing.
  std::vector<trade::MapCell> c;
  std::size_t k = 0;
  for (double h : {600e3, 700e3, 800e3}) {
    for (double r : {0.05, 0.1, 0.15}) c.push_back({h, r, "I.A", 1e-6, 0.0, (h - 700e3) / 1e5, k++});
  }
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
  EXPECT_NE(s.find("\"0\" at 700,"), std::string::npos) << s;  // labelled
  // No contour enters the cell with the missing corner (x > 700, y > 0.1).
  for (const auto& r : block_lines(s, "contours")) {
    if (r.empty() || r == "NaN NaN") continue;
    const double x = std::stod(r), y = std::stod(r.substr(r.find(' ') + 1));
    EXPECT_FALSE(x > 700.0 + 1e-9 && y > 0.1 + 1e-9) << r;
  }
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
