// The trade maps: each cell of the stability map is a box of half the gap to its neighbours
// in plotted units (km, deg), one block per stable class; the field maps hold the value or
// NaN where there is none, in splot grid order; the torque profile marks every crossover.
#include "sailcone/plot/trade_maps.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace sailcone::plot {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::vector<output::MapCell> cells() {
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
  EXPECT_NE(s.find("set xlabel \"altitude [km]\""), std::string::npos);
}

TEST(TradeMaps, FieldMapsInGridOrderWithMissingValues) {
  const std::string s = field_map_script(cells(), trade::Axis::altitude, trade::Axis::cm_offset, MapField::km_per_day,
                                         "f.png", "f.svg");
  EXPECT_NE(s.find("$grid << EOD\n600 0.5 0.1\n600 1 NaN\n\n800 0.5 0.3\n800 1 NaN\nEOD\n"), std::string::npos) << s;
  EXPECT_NE(s.find("set xrange [600:800]"), std::string::npos);
  EXPECT_NE(s.find("splot $grid"), std::string::npos);
  std::vector<output::MapCell> empty = cells();
  for (auto& c : empty) c.k_min = nan;
  const std::string e = field_map_script(empty, trade::Axis::altitude, trade::Axis::cm_offset, MapField::k_min, "f.png", "f.svg");
  EXPECT_NE(e.find("no value anywhere on this slice"), std::string::npos);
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
