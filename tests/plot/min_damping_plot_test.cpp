// The minimum-damping figure: the boundary k_d,min against the misalignment rotation with the
// design's own k_d marked (issue 31 item 6), and the single-rotation |mu| against k_d.
#include "sailcone/plot/min_damping_plot.hpp"

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

namespace sailcone::plot {
namespace {

MinDampingPoint point(double rotation_deg, MinDampingStatus status, std::optional<double> k) {
  MinDampingPoint p{rotation_deg * M_PI / 180.0, status, k, k ? "hopf" : "", 0.5, {}, "", std::nullopt};
  return p;
}

TEST(MinDampingPlot, TheBoundaryMarksTheDesignGainAndNamesKdMinInSubscript) {
  MinDampingResult r{1e-5, 3e-2, true, {}};
  r.points = {point(-6, MinDampingStatus::located, 4e-3), point(0, MinDampingStatus::stable_over_range, std::nullopt),
              point(6, MinDampingStatus::located, 1.6e-3)};
  r.design_damping_gain = 3e-3;
  const std::string s = min_damping_script(r, "Fig. 7", "m.png", "m.svg");
  // "k_d, min" rendered as k subscript "d," then "min": the label is k_{d,min}.
  EXPECT_NE(s.find("set ylabel \"k_{d,min} [N m s/rad]\""), std::string::npos) << s;
  EXPECT_EQ(s.find("k_d, min"), std::string::npos);
  EXPECT_NE(s.find("set arrow 2 from graph 0, first 0.003 to graph 1, first 0.003"), std::string::npos);
  EXPECT_NE(s.find("'design k_d = 0.003'"), std::string::npos);
  EXPECT_NE(s.find("$lo << EOD\n0 1e-05\nEOD\n"), std::string::npos);
  r.design_damping_gain = 0.0;  // no damping in the design: nothing to mark
  EXPECT_EQ(min_damping_script(r, "Fig. 7", "m.png", "m.svg").find("design k_d"), std::string::npos);
}

TEST(MinDampingPlot, OneRotationDrawsItsLargestMultiplierWithTheDesignGain) {
  MinDampingResult r{1e-5, 3e-2, false, {point(-6, MinDampingStatus::located, 1.778e-3)}};
  r.design_damping_gain = 3e-3;
  const std::string s = min_damping_script(r, "Fig. 7", "m.png", "m.svg");
  EXPECT_NE(s.find("set arrow 3 from 0.003, graph 0 to 0.003, graph 1"), std::string::npos) << s;
  EXPECT_NE(s.find("k_{d,min} = 0.001778 (hopf)"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::plot
