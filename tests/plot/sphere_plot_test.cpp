// The equilibrium sphere (Fig. 3): the projections are the named orthographic views, the loci
// hold the directions of their clock angle, and every equilibrium of the spin is marked in the
// block of its verdict, with its signed id.
#include "sailcone/plot/sphere_plot.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sailcone/config/case_config.hpp"
#include "support/plot_script.hpp"

namespace sailcone::plot {
namespace {

using Eigen::Vector3d;

TEST(SpherePlot, ProjectionsAreTheNamedViews) {
  // From o: +v to the right, -r up, +o toward the viewer.
  EXPECT_EQ(sphere_projection({0, 1, 0}, SphereView::from_orbit_normal), Vector3d(1, 0, 0));
  EXPECT_EQ(sphere_projection({-1, 0, 0}, SphereView::from_orbit_normal), Vector3d(0, 1, 0));
  EXPECT_EQ(sphere_projection({0, 0, 1}, SphereView::from_orbit_normal), Vector3d(0, 0, 1));
  // From v: -r to the right, +o up, +v toward the viewer; a right-handed screen (x cross y = depth).
  EXPECT_EQ(sphere_projection({-1, 0, 0}, SphereView::from_velocity), Vector3d(1, 0, 0));
  EXPECT_EQ(sphere_projection({0, 0, 1}, SphereView::from_velocity), Vector3d(0, 1, 0));
  EXPECT_EQ(sphere_projection({0, 1, 0}, SphereView::from_velocity), Vector3d(0, 0, 1));
  for (const auto v : {SphereView::from_orbit_normal, SphereView::from_velocity}) {
    const Vector3d x = sphere_projection({1, 0, 0}, v), y = sphere_projection({0, 1, 0}, v),
                   z = sphere_projection({0, 0, 1}, v);
    EXPECT_NEAR(x.cross(y).dot(z), 1.0, 1e-15);  // a rotation, not a reflection
  }
}

TEST(SpherePlot, LociAndTheSpinsEquilibria) {
  const auto c = config::default_case();
  const SpinAnalysis s = analyze_spin(c, -1.036);
  const std::string script = sphere_plot_script(c, s, "s.png", "s.svg");
  // III.A.1 (phi = 0) seen from o lies on the +v half of the r = 0 line: x >= 0, y = 0.
  for (const auto& row : test::block_rows(script, "a1_o_front")) {
    EXPECT_GE(row[0], -1e-12);
    EXPECT_NEAR(row[1], 0.0, 1e-12);
  }
  // III.B (phi = +-pi/2) seen from o lies on the v = 0 line.
  for (const auto& row : test::block_rows(script, "b_o_front")) EXPECT_NEAR(row[0], 0.0, 1e-12);
  // Seen from v, the III.A loci are the vertical diameter (r = 0) and III.B the whole rim.
  for (const auto& row : test::block_rows(script, "b_v_front")) EXPECT_NEAR(std::hypot(row[0], row[1]), 1.0, 1e-12);
  // Every equilibrium of the spin in the block of its verdict, at its projection.
  std::size_t stable = 0, unstable = 0;
  for (const Equilibrium& e : s.equilibria) (e.stable() ? stable : unstable) += 1;
  ASSERT_GT(stable, 0u);
  ASSERT_GT(unstable, 0u);
  EXPECT_EQ(test::block_rows(script, "stable_o").size(), stable);
  EXPECT_EQ(test::block_rows(script, "unstable_v").size(), unstable);
  // Seen from o, I.A and I.B fall on the centre: one label names both; the rest have one each.
  const auto labels = test::block_lines(script, "labels_o");
  EXPECT_EQ(labels.size(), s.equilibria.size() - 1);
  EXPECT_NE(script.find("\"I.A, I.B (behind)\""), std::string::npos);
  EXPECT_NE(script.find("III.B(+π/2)+"), std::string::npos);
  bool found = false;
  for (const auto& l : labels) found = found || l.find("\"III.A.2+\"") != std::string::npos;
  EXPECT_TRUE(found);
  EXPECT_NE(script.find("ω_{no}/ω_o = -1.036 (" + std::to_string(s.equilibria.size()) + " exist)"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::plot
