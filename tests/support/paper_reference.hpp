// Reference values of the paper example from the independent derivation in
// tools/paper_example_reference.py (pure Python, no code shared with the library).
// Regenerate with: python3 tools/paper_example_reference.py
#pragma once

#include "sailcone/api/min_gain_analysis.hpp"
#include "sailcone/config/case_config.hpp"

namespace sailcone::test {

namespace paper {
inline constexpr double inertia_normal = 11.333333333333334;      // [kg m^2]
inline constexpr double inertia_transverse = 5.7020724358974366;  // [kg m^2]
inline constexpr double orbit_rate = 0.0010602064484506297;       // [rad/s]
inline constexpr double orbit_speed = 7504.2864904169946;         // [m/s]
inline constexpr double tau_gm = 6.3297496223539526e-06;          // [N m]
inline constexpr double tau_am = 1.2207536470157375e-05;          // [N m]
inline constexpr double tau_sm = 9.4447331914572743e-06;          // [N m]
// Ends of the existence intervals (31a-f) in omega_no/omega_o.
inline constexpr double end_31a = 0.720000000000;                     // III.A.1 +
inline constexpr double end_31b = -2.202795107537;                    // III.A.1 -
inline constexpr double end_31c = -1.196547030614;                    // III.A.2 +
inline constexpr double end_31d = -0.286248076923;                    // III.A.2 -
inline constexpr double end_31e = -1.728901399922;                    // III.B +
inline constexpr double end_31f = 0.246106292385;                     // III.B -
inline constexpr double beta_iii_a_1_minus_at_1036 = 2.060440112184;  // [rad] fact (iii)
inline constexpr double i_a_stable_above = 0.720000000000;            // (57a) binds
inline constexpr double i_b_stable_below = -2.202795107537;           // (58a) binds
}  // namespace paper

/// The paper example as a coefficients-only case built from the reference values.
model::Coefficients paper_coefficients();

/// The paper's orbit raiser as a min-gain target: III.A.2+ at beta = 0.524 rad (Sec. V.C).
MinGainOptions paper_orbit_raiser();

}  // namespace sailcone::test
