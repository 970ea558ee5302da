// The season figure (issue 31 item 6): the title is the figure's, above the first panel (it
// left a blank band there), and only the first panel, which has a right axis, has right ticks.
#include "sailcone/plot/season_plot.hpp"

#include <gtest/gtest.h>

namespace sailcone::plot {
namespace {

season::SeasonAnalysis three_dates() {
  season::SeasonAnalysis a{};
  for (int i = 0; i < 3; ++i) {
    season::SeasonRecord r{};
    r.jd = 2461000.5 + 30.0 * i;
    r.sun_angle_to_orbit_normal = 0.1 * (i + 1);
    r.eclipse_fraction = 0.05 * i;
    r.found = true;
    r.pointing_error_mean = 0.01;
    r.pointing_error_max = 0.02;
    r.pointing_error_peak_to_peak = 0.015;
    r.raise_rate_km_per_day = -0.3;
    a.records.push_back(r);
  }
  return a;
}

TEST(SeasonPlot, TheTitleIsTheFiguresAndOnlyTheFirstPanelHasARightAxis) {
  const std::string s = season_script(three_dates(), "Fig. 8 design", "s.png", "s.svg");
  EXPECT_NE(s.find("set multiplot layout 3,1 title \"Season along the year\\n{/*0.8 Fig. 8 design}\""),
            std::string::npos)
      << s;
  EXPECT_EQ(s.find("set title \"Season"), std::string::npos);  // not on a panel
  EXPECT_EQ(s.find("set ytics mirror"), std::string::npos);    // no unlabelled ticks on the right
  EXPECT_NE(s.find("unset y2tics\nset ytics nomirror"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::plot
