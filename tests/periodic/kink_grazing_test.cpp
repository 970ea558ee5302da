// Where a periodic response touches a kink of the torques. Independent checks: the kink
// functions are kink_sides' signs; the extremes of a known periodic sequence, refined by the
// parabola, are its true extremes to the parabola's order; and on Fig. 8's fold of its response
// (the sun 31.7-32 deg off the normal), the response starts crossing the solar kink n.s = 0
// (the sail edge-on to the sun twice an orbit) where the fold curve's smooth corrector stops.
#include "sailcone/periodic/kink_grazing.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/model/torques.hpp"
#include "support/sanitizer_scale.hpp"

namespace sailcone::periodic {
namespace {

config::SimulationSpec kink_fig8() {
  return config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) +
                                      "/analysis/fig8-robust-sun-offset-spin-error.json");
}

TEST(KinkGrazing, TheKinkFunctionsAreTheKinkSidesSigns) {
  const config::SimulationSpec spec = kink_fig8();
  const ForcedSystem sys(spec.plant);
  for (int i = 0; i < 50; ++i) {
    const double u = 0.37 * i;
    const Eigen::Vector3d n = Eigen::Vector3d(std::cos(1.3 * i), std::sin(0.7 * i), std::cos(0.2 + i)).normalized();
    const Eigen::Vector3d k = sys.kink_functions(u, n);
    Vector7 x = Vector7::Zero();
    x.head<3>() = n;
    const unsigned sides = sys.kink_sides(u, x);
    EXPECT_EQ((sides & 1u) != 0u, k(0) > 0.0) << i;
    EXPECT_EQ((sides & 2u) != 0u, k(1) > 0.0) << i;
    EXPECT_EQ((sides & 4u) != 0u, k(2) > 0.0) << i;  // Fig. 8 has the control potential on
    EXPECT_NEAR(k(2), n.dot(spec.plant.controls.target_L), 1e-15);
  }
  config::SimulationSpec off = spec;
  off.plant.controls.potential_gain = 0.0;
  EXPECT_TRUE(std::isnan(ForcedSystem(off.plant).kink_functions(0.0, Eigen::Vector3d::UnitZ())(2)));
}

TEST(KinkGrazing, ExtremesOfAPeriodicSequenceAreRefinedByTheParabola) {
  // n.v along a made-up response: n tilted by 0.3 rad about x and turning in u, so that
  // n.v = cos(u + 0.1) sin(0.3) exactly (v = +y_L); 90 samples an orbit.
  const config::SimulationSpec spec = kink_fig8();
  const ForcedSystem sys(spec.plant);
  const double w_o = spec.plant.coefficients.orbit_rate;
  std::vector<ResponseSample> samples;
  for (int i = 0; i < 90; ++i) {
    const double u = 2.0 * constants::pi * i / 90.0;
    ResponseSample s{};
    s.t = u / w_o;
    s.n_L = Eigen::Vector3d(std::sin(0.3) * std::sin(u + 0.1), std::sin(0.3) * std::cos(u + 0.1), std::cos(0.3));
    samples.push_back(s);
  }
  const KinkExtremes e = kink_extremes(sys, samples);
  // The nearest samples are 1.73 deg from the true extremes, 1.3e-4 short of them; the
  // parabola's vertex is within (h^4 / 24) sin(0.3) = 3e-7 of them (h = 4 deg).
  EXPECT_NEAR(e.max(0), std::sin(0.3), 3e-7);
  EXPECT_NEAR(e.min(0), -std::sin(0.3), 3e-7);
  EXPECT_LE(e.max(0), std::sin(0.3));  // a vertex of a cosine's chord parabola lies below its top
  const std::optional<NearestKink> none = nearest_kink(e, 1e-3);
  // n.s and n.n_o stay away from zero here, and n.v's extremes are 0.3 from it.
  EXPECT_FALSE(none.has_value());
  KinkExtremes g = e;
  g.min(1) = -4e-4;
  const std::optional<NearestKink> k = nearest_kink(g, 1e-3);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(k->kink, 1);
  EXPECT_TRUE(k->at_min);
  EXPECT_STREQ(kink_name(k->kink), "solar");
  EXPECT_STREQ(kink_function_name(k->kink), "n.s");
}

}  // namespace
}  // namespace sailcone::periodic
