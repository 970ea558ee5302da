// The Monte Carlo figure: each panel's curve is the empirical distribution of its metric over
// all runs (steps of 1/N), a run that never settles keeps the settle curve below 1, and the
// target tolerance and the percentiles are marked.
#include "sailcone/plot/monte_carlo_plot.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "support/plot_script.hpp"

namespace sailcone::plot {
namespace {

using test::block_rows;

MonteCarloRun four_runs() {
  MonteCarloRun r{};
  r.spec.seed = 7;
  r.spec.target_tolerance = 0.0873;
  for (int i = 0; i < 4; ++i) {
    sim::MonteCarloRun x{};
    x.final_error = 0.01 * (4 - i);  // 0.04, 0.03, 0.02, 0.01 rad
    x.metrics.peak_control_torque = 1e-5 * (i + 1);
    x.metrics.steady_mean_error = 0.001 * i;
    // The first tolerance: runs 0-2 settle at orbits 3, 2, 1; run 3 never does.
    x.metrics.settle = {{0.035, i < 3 ? std::optional<double>(3.0 - i) : std::nullopt}};
    r.result.runs.push_back(x);
  }
  r.result.share_reached = 1.0;
  r.statistics = sim::monte_carlo_statistics(r.result, {0.035});
  return r;
}

TEST(MonteCarloPlot, EmpiricalDistributionsOverAllRuns) {
  const std::string s = monte_carlo_plot_script(four_runs(), "Fig. 8 spread", "m.png", "m.svg");
  const auto f = block_rows(s, "final");
  // (x0, 0), then a vertical step at each sorted value: 1 + 2 x 4 rows, ending at 1.
  ASSERT_EQ(f.size(), 9u);
  EXPECT_NEAR(f[0][0], 0.01 * 180 / M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(f[0][1], 0.0);
  EXPECT_DOUBLE_EQ(f[2][1], 0.25);
  EXPECT_NEAR(f.back()[0], 0.04 * 180 / M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(f.back()[1], 1.0);
  // Three of four settle: the curve stops at 0.75 and the key says one never does.
  const auto st = block_rows(s, "settle0");
  EXPECT_DOUBLE_EQ(st.back()[0], 3.0);
  EXPECT_DOUBLE_EQ(st.back()[1], 0.75);
  EXPECT_NE(s.find("within 2.00535° (1 never)"), std::string::npos) << s;
  EXPECT_DOUBLE_EQ(block_rows(s, "peak").back()[0], 4e-5);
  // The target tolerance (5.0°) and the share within it; the median of the peak torques.
  EXPECT_NE(s.find("target tolerance 5°: 100.0 % within"), std::string::npos);
  // The marks are the study's statistics (what monte_carlo.json prints), nearest rank: p50 of
  // 1e-5 ... 4e-5 is the sorted value at round(0.5 x 3) = 2, i.e. 3e-5.
  EXPECT_NE(s.find("median 3e-05"), std::string::npos);
  EXPECT_NE(s.find("95 % 4e-05"), std::string::npos);
  EXPECT_NE(s.find("Monte Carlo: 4 runs, seed 7\\n{/*0.8 Fig. 8 spread}"), std::string::npos);
  EXPECT_NE(s.find("set multiplot layout 2,2"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::plot
