// Derived quantities of a case against the paper example's independent reference values
// (tools/paper_example_reference.py) and the relations that define them.
#include "sailcone/model/derived.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sailcone/api/cases.hpp"
#include "sailcone/constants.hpp"
#include "support/paper_reference.hpp"

namespace sailcone::model {
namespace {

namespace ref = test::paper;

TEST(Derived, PaperExample) {
  const Case c = paper_example();
  const DerivedQuantities d = derive_quantities(c.design, c.coefficients);
  EXPECT_NEAR(d.orbit_rate, ref::orbit_rate, 1e-15);
  EXPECT_NEAR(d.orbit_period, 2.0 * constants::pi / ref::orbit_rate, 1e-9);  // [s] 2 pi / omega_o
  EXPECT_NEAR(d.inertia_normal, ref::inertia_normal, 1e-12);
  EXPECT_NEAR(d.inertia_transverse, ref::inertia_transverse, 1e-12);
  EXPECT_NEAR(d.tau_gm, ref::tau_gm, 1e-18);  // Eq. (24)
  EXPECT_NEAR(d.torque_scale, ref::orbit_rate * ref::orbit_rate * ref::inertia_normal, 1e-18);
  // docs/corrections.md §14: tau_am = 0.958274 and tau_sm = 0.741398 of omega_o^2 I_n (6 digits).
  EXPECT_NEAR(d.tau_am_ratio, 0.958274, 5e-7);
  EXPECT_NEAR(d.tau_sm_ratio, 0.741398, 5e-7);
  EXPECT_NEAR(d.inertia_ratio, ref::inertia_transverse / ref::inertia_normal, 1e-15);
  ASSERT_TRUE(d.orbit.has_value());
  EXPECT_NEAR(d.orbit->speed, ref::orbit_speed, 1e-9);
  ASSERT_TRUE(d.mass.has_value());
  EXPECT_NEAR(d.mass->total_mass, 3.0, 1e-15);
}

TEST(Derived, CoefficientsFormHasNoOrbitOrMass) {
  const Coefficients k{1e-6, 2e-6, 10.0, 6.0, 1.1e-3};
  const DerivedQuantities d = derive_quantities(std::nullopt, k);
  EXPECT_FALSE(d.orbit.has_value());
  EXPECT_FALSE(d.mass.has_value());
  EXPECT_NEAR(d.tau_gm, 1.1e-3 * 1.1e-3 * 4.0, 1e-20);
  EXPECT_NEAR(d.tau_am_ratio, 1e-6 / (1.1e-3 * 1.1e-3 * 10.0), 1e-12);
}

}  // namespace
}  // namespace sailcone::model
