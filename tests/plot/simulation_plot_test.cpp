// The simulation plots: the path block is the trajectory in the azimuthal view (radius beta,
// angle phi), start and end are the first and last samples, the torque block holds the
// magnitudes of each torque, and gnuplot writes both files with only them left behind.
#include "sailcone/plot/simulation_plot.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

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
  a.phi = 0.0;  // -> (1, 0)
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

/// The rows of a named data block.
std::vector<std::vector<double>> block(const std::string& s, const std::string& name) {
  const auto at = s.find("$" + name + " << EOD\n");
  EXPECT_NE(at, std::string::npos) << name;
  std::istringstream in(s.substr(at + name.size() + 9));
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line) && line != "EOD") {
    std::istringstream l(line);
    std::vector<double> row;
    double v;
    while (l >> v) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

TEST(SimulationPlot, PathIsTheAzimuthalViewOfTheSamples) {
  const std::string s = path_plot_script(two_samples(), "Fig. X", "p.png", "p.svg");
  const auto path = block(s, "path");
  ASSERT_EQ(path.size(), 2u);
  EXPECT_DOUBLE_EQ(path[0][0], 1.0);
  EXPECT_DOUBLE_EQ(path[0][1], 0.0);
  EXPECT_NEAR(path[1][0], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(path[1][1], 2.0);
  EXPECT_EQ(block(s, "start")[0][0], 1.0);
  EXPECT_DOUBLE_EQ(block(s, "end")[0][1], 2.0);
  EXPECT_NE(s.find("Path of the sail normal in L: Fig. X"), std::string::npos);
  EXPECT_NE(s.find("set output 'p.png'"), std::string::npos);
  EXPECT_NE(s.find("set output 'p.svg'"), std::string::npos);
}

TEST(SimulationPlot, TorqueBlockHoldsTheMagnitudes) {
  const std::string s = torque_plot_script(two_samples(), "a_b \"c\"", "t.png", "t.svg");
  const auto tq = block(s, "tq");
  ASSERT_EQ(tq.size(), 2u);
  ASSERT_EQ(tq[0].size(), 7u);
  EXPECT_DOUBLE_EQ(tq[0][1], 5e-6);               // aerodynamic
  EXPECT_DOUBLE_EQ(tq[0][4], 5e-6);               // environment total
  EXPECT_DOUBLE_EQ(tq[1][5], std::sqrt(2.0) * 1e-6);  // spin + damping
  EXPECT_DOUBLE_EQ(tq[1][6], 2e-5);               // potential
  // Underscores and double quotes in the title cannot break the enhanced-text title.
  EXPECT_NE(s.find("Torques: a b 'c'"), std::string::npos) << s;
  const std::string nl = torque_plot_script(two_samples(), "line one\nline two", "t.png", "t.svg");
  EXPECT_NE(nl.find("Torques: line one line two"), std::string::npos);
}

TEST(SimulationPlot, WritesTheFourFiles) {
  const fs::path dir = fs::temp_directory_path() / ("sailcone_simplot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_simulation_plots(two_samples(), "test", dir);
  for (const char* f : {"path.png", "path.svg", "torques.png", "torques.svg"}) {
    EXPECT_GT(fs::file_size(dir / f), 100u) << f;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 4);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::plot
