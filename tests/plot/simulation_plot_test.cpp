// The simulation plots: the path block is the trajectory in the azimuthal view (radius beta,
// angle phi), start, end and target are marked, the zoom frames the motion; the pointing error
// is the metrics' error with tolerances, settle times and window; the torque block holds the
// magnitudes of each torque and the control total; gnuplot writes the files and nothing else.
#include "sailcone/plot/simulation_plot.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>
#include "support/plot_script.hpp"

namespace sailcone::plot {
namespace {

namespace fs = std::filesystem;

/// A sample with every vector zero (Eigen does not zero-initialize).
sim::Sample zero_sample() {
  sim::Sample x{};
  sim::Snapshot& n = x.snapshot;
  for (Eigen::Vector3d* v : {&n.n_L, &n.omega_BL_L, &n.tau_aero_L, &n.tau_solar_L, &n.tau_gravity_L, &n.tau_spin_L,
                             &n.tau_damping_L, &n.tau_potential_L, &n.s_L}) {
    v->setZero();
  }
  return x;
}

sim::Trajectory two_samples() {
  sim::Trajectory tr{};
  sim::Sample a = zero_sample(), b = zero_sample();
  a.t_orbits = 0.0;
  a.beta = 1.0;
  a.phi = 0.0;                                // -> (1, 0)
  a.snapshot.tau_aero_L = {3e-6, 4e-6, 0.0};  // |.| = 5e-6
  b.t_orbits = 0.5;
  b.beta = 2.0;
  b.phi = M_PI / 2;  // -> (0, 2)
  b.snapshot.tau_potential_L = {0.0, 0.0, -2e-5};
  b.snapshot.tau_spin_L = {1e-6, 0.0, 0.0};
  b.snapshot.tau_damping_L = {0.0, 1e-6, 0.0};
  tr.samples = {a, b};
  return tr;
}

using test::block_rows;

SimulationPlotOptions full_view() {
  SimulationPlotOptions o;
  o.path_view = PathView::full;
  return o;
}

TEST(SimulationPlot, PathIsTheAzimuthalViewOfTheSamples) {
  const std::string s = path_plot_script(two_samples(), "Fig. X", full_view(), "p.png", "p.svg");
  const auto path = block_rows(s, "path");
  ASSERT_EQ(path.size(), 2u);
  EXPECT_DOUBLE_EQ(path[0][0], 1.0);
  EXPECT_DOUBLE_EQ(path[0][1], 0.0);
  EXPECT_NEAR(path[1][0], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(path[1][1], 2.0);
  EXPECT_EQ(block_rows(s, "start")[0][0], 1.0);
  EXPECT_DOUBLE_EQ(block_rows(s, "end")[0][1], 2.0);
  EXPECT_NE(s.find("Path of the sail normal in L\\n{/*0.8 Fig. X}"), std::string::npos);
  EXPECT_NE(s.find("set output 'p.png'"), std::string::npos);
  EXPECT_NE(s.find("set output 'p.svg'"), std::string::npos);
  // Rings at pi/4 ... pi, named as fractions of pi ("1π/4" and "4π/4" were printed before).
  for (const char* ring : {"β = π/4", "β = π/2", "β = 3π/4", "β = π\""})
    EXPECT_NE(s.find(ring), std::string::npos) << ring;
  EXPECT_EQ(s.find("1π/4"), std::string::npos);
  EXPECT_EQ(s.find("set multiplot"), std::string::npos);
}

TEST(SimulationPlot, ZoomFramesTheMotionAndTheTargetAndKeepsTheSphereInAnInset) {
  sim::Trajectory tr = two_samples();
  tr.samples[0].beta = 0.50, tr.samples[0].phi = 0.0;   // (28.6 deg, 0)
  tr.samples[1].beta = 0.52, tr.samples[1].phi = 0.02;  // about 0.6 deg away
  SimulationPlotOptions o;
  o.reference_L = {0.0, std::sin(0.51), std::cos(0.51)};  // target at beta 0.51, phi 0
  const std::string s = path_plot_script(tr, "Fig. Z", o, "p.png", "p.svg");
  EXPECT_NE(s.find("set multiplot"), std::string::npos);
  const auto target = block_rows(s, "target_deg");
  ASSERT_EQ(target.size(), 1u);
  EXPECT_NEAR(target[0][0], 0.51 * 180 / M_PI, 1e-9);
  // The x range is a few degrees around 29 deg, not +-3.3 rad.
  const auto at = s.find("set xrange [");
  ASSERT_NE(at, std::string::npos);
  const double lo = std::stod(s.substr(at + 12));
  const double hi = std::stod(s.substr(s.find(':', at) + 1));
  EXPECT_GT(lo, 27.0);
  EXPECT_LT(hi, 31.5);
  EXPECT_LT(lo, 0.50 * 180 / M_PI);
  EXPECT_GT(hi, 0.52 * 180 / M_PI);
  EXPECT_NE(s.find("full sphere"), std::string::npos);
}

TEST(SimulationPlot, PointingErrorMarksTolerancesSettleTimesAndTheSteadyWindow) {
  sim::Trajectory tr{};
  for (int i = 0; i <= 100; ++i) {
    sim::Sample x = zero_sample();
    x.t_orbits = 0.05 * i;
    const double e = 0.2 * std::exp(-0.05 * i * 2.0);  // [rad] decaying from 0.2
    x.snapshot.n_L = {0.0, std::sin(e), std::cos(e)};
    tr.samples.push_back(x);
  }
  SimulationPlotOptions o;
  o.tolerances = {0.01, 0.087};
  o.steady_window_orbits = 1.5;
  const std::string s = pointing_error_plot_script(tr, "decay", o, "e.png", "e.svg");
  const auto err = block_rows(s, "err");
  ASSERT_EQ(err.size(), 101u);
  EXPECT_NEAR(err[0][1], 0.2 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(err[50][1], 0.2 * std::exp(-5.0) * 180 / M_PI, 1e-9);
  // 0.2 e^{-2t} <= 0.087 from t = ln(0.2/0.087)/2 = 0.416: the first sample inside is t = 0.45.
  EXPECT_NE(s.find("0.573° (held from orbit 1.50 on)"), std::string::npos) << s;
  EXPECT_NE(s.find("4.98° (held from orbit 0.45 on)"), std::string::npos) << s;
  EXPECT_NE(s.find("set object 1 rect from 3.5,graph 0 to 5,graph 1"), std::string::npos);
  EXPECT_NE(s.find("steady window (1.5 orbits)"), std::string::npos);
  // Logarithmic by default (issue: linear from 160 deg squashed the sub-degree tolerances onto
  // the axis); linear only when asked, and --log-scale cannot undo the default.
  EXPECT_NE(s.find("set logscale y"), std::string::npos);
  o.linear_error = true;
  const std::string lin = pointing_error_plot_script(tr, "decay", o, "e.png", "e.svg");
  EXPECT_EQ(lin.find("logscale"), std::string::npos);
  o.log_scale = true;
  const std::string lg = pointing_error_plot_script(tr, "decay", o, "e.png", "e.svg");
  EXPECT_NE(lg.find("set logscale y"), std::string::npos);
}

TEST(SimulationPlot, TorqueBlockHoldsTheMagnitudesAndTheControlTotal) {
  const std::string s = torque_plot_script(two_samples(), "a_b \"c\"", {}, "t.png", "t.svg");
  const auto tq = block_rows(s, "tq");
  ASSERT_EQ(tq.size(), 2u);
  ASSERT_EQ(tq[0].size(), 8u);
  EXPECT_DOUBLE_EQ(tq[0][1], 5e-6);                      // aerodynamic
  EXPECT_DOUBLE_EQ(tq[0][4], 5e-6);                      // environment total
  EXPECT_DOUBLE_EQ(tq[1][5], std::sqrt(2.0) * 1e-6);     // spin + damping
  EXPECT_DOUBLE_EQ(tq[1][6], 2e-5);                      // potential
  EXPECT_DOUBLE_EQ(tq[1][7], std::sqrt(2e-12 + 4e-10));  // the control total the metrics report
  // Underscores are shown as written and double quotes cannot end the title.
  EXPECT_NE(s.find("Torques\\n{/*0.8 a\\\\_b 'c'}"), std::string::npos) << s;
  const std::string nl = torque_plot_script(two_samples(), "line one\nline two", {}, "t.png", "t.svg");
  EXPECT_NE(nl.find("Torques\\n{/*0.8 line one line two}"), std::string::npos);
  // Okabe-Ito colours: aerodynamic and potential no longer near-identical reds.
  const std::string cmd = s.substr(s.find("plot $tq"));
  EXPECT_NE(cmd.find("#D55E00"), std::string::npos);
  EXPECT_NE(cmd.find("#CC79A7"), std::string::npos);
  EXPECT_EQ(cmd.find("#b22222"), std::string::npos);
  // Drawn whole: autoscaled from zero with headroom, no fixed top.
  EXPECT_NE(s.find("set yrange [0:*]"), std::string::npos);
}

TEST(SimulationPlot, WritesTheSixFiles) {
  const fs::path dir = fs::temp_directory_path() / ("sailcone_simplot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_simulation_plots(two_samples(), "test", {}, dir);
  for (const char* f :
       {"path.png", "path.svg", "pointing_error.png", "pointing_error.svg", "torques.png", "torques.svg"}) {
    EXPECT_GT(fs::file_size(dir / f), 100u) << f;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 6);
  fs::remove_all(dir);
}

TEST(SimulationPlot, TheSvgDrawsEveryRingOfThePathPlotInItsGray) {
  // Issue 31 item 1: the SVG stroked the "fs empty" ring objects with their fill colour, white,
  // so the beta = 3pi/4 and pi rings (and their labels' context) vanished from path.svg and the
  // report. Every stroke in the SVG must be visible: none white, and the rings' gray there.
  const fs::path dir = fs::temp_directory_path() / ("sailcone_simplot_rings_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_simulation_plots(two_samples(), "test", full_view(), dir);
  std::ifstream in(dir / "path.svg");
  std::ostringstream svg;
  svg << in.rdbuf();
  const std::string t = svg.str();
  for (const char* white : {"stroke='#FFFFFF'", "stroke='white'", "stroke='#ffffff'"})
    EXPECT_EQ(t.find(white), std::string::npos) << white;
  std::size_t gray = 0;
  for (std::size_t at = t.find("stroke='rgb(187, 187, 187)'"); at != std::string::npos;
       at = t.find("stroke='rgb(187, 187, 187)'", at + 1))
    ++gray;
  EXPECT_GE(gray, 4u) << "the four rings beta = pi/4 ... pi";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::plot
