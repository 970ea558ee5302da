// Numerical edge cases (issue: hardening): degenerate and extreme parameters must never
// crash, hang or produce NaN, and conditions within rounding of zero are flagged marginal.
#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/control/min_gain.hpp"
#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/numeric/verification.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::equilibria {
namespace {

using nlohmann::json;

/// Every number in the document is finite; null only where the schema allows it.
void expect_no_nan(const output::ojson& j, const std::string& path = "") {
  if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << path;
  } else if (j.is_null()) {
    const bool allowed =
        path.find("birth_spin_ratio") != std::string::npos || path.find("death_spin_ratio") != std::string::npos;
    EXPECT_TRUE(allowed) << "null at " << path;
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) expect_no_nan(v, path + "." + k);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) expect_no_nan(j[i], path + "[" + std::to_string(i) + "]");
  }
}

model::Case coefficients_case(double tau_am, double tau_sm, double i_n, double i_t, double w_o) {
  json j;
  j["coefficients"] = {{"tau_am", tau_am},
                       {"tau_sm", tau_sm},
                       {"inertia_normal", i_n},
                       {"inertia_transverse", i_t},
                       {"orbit_rate", w_o}};
  return config::parse_case(j, "edge");
}

struct Edge {
  std::string name;
  double tau_am, tau_sm, i_n, i_t, w_o;
};
void PrintTo(const Edge& e, std::ostream* os) {
  *os << e.name;
}

class EdgeCases : public ::testing::TestWithParam<Edge> {};

TEST_P(EdgeCases, NoCrashNoNaNAndTheEnginesAgree) {
  const Edge& p = GetParam();
  const model::Case c = coefficients_case(p.tau_am, p.tau_sm, p.i_n, p.i_t, p.w_o);
  const auto& k = c.coefficients;
  std::vector<double> spins{0.0, 1e-12, -1e-12, 0.5, -0.5, 3.0, -3.0};
  for (const auto& b : type_iii_branches(k)) spins.push_back(b.end_spin / k.orbit_rate);  // exactly on (31a-f)
  const auto th = type_i_thresholds(k);
  spins.push_back(th.i_a_stable_above / k.orbit_rate);
  spins.push_back(th.i_b_stable_below / k.orbit_rate);
  for (double ratio : spins) {
    if (!std::isfinite(ratio)) continue;
    expect_no_nan(output::equilibria_document(c, analyze_spin(c, ratio, SpinOptions{true})),
                  p.name + "@" + std::to_string(ratio));
    const auto cmp = numeric::compare_at_spin(k, ratio * k.orbit_rate, numeric::default_damping_gain);
    EXPECT_TRUE(cmp.agrees()) << p.name << " at " << ratio;
  }
}

const Edge edges[] = {
    {"zero_offset", 0.0, 0.0, 10.0, 6.0, 1e-3},         // Thompson / Likins-Pringle
    {"no_aero", 0.0, 5e-6, 10.0, 6.0, 1e-3},            // high orbit
    {"sphere_inertia", 1e-6, 2e-6, 10.0, 10.0, 1e-3},   // I_n = I_T, tau_gm = 0
    {"flat_plate_limit", 1e-6, 2e-6, 10.0, 5.0, 1e-3},  // I_n = 2 I_T
    {"very_high_orbit", 0.0, 1e-15, 10.0, 6.0, 1e-9},   // omega_o tiny
    {"very_low_orbit", 0.2, 1e-6, 10.0, 6.0, 1.2e-3},   // tau_am ~ 1.4e4 omega_o^2 I_n (~200 km)
    {"tiny_craft", 1e-20, 1e-20, 1e-9, 6e-10, 1e-3},   {"prolate", 1e-6, 2e-6, 10.0, 25.0, 1e-3},
};
INSTANTIATE_TEST_SUITE_P(Catalogue, EdgeCases, ::testing::ValuesIn(edges),
                         [](const auto& info) { return info.param.name; });

TEST(EdgeCases, AbsurdAeroTorqueNeverCrashesOrGivesNaN) {
  // tau_am = 1e3 N m, 7e7 omega_o^2 I_n: far below any orbit a sail survives. The closed
  // form still answers; the numerical engine may miss III.B roots a hair from type I (a
  // near-pitchfork it cannot resolve in doubles), and verify then reports them as
  // closed-form-only rather than agreeing silently.
  const model::Case c = coefficients_case(1e3, 1e-6, 10.0, 6.0, 1.2e-3);
  for (double ratio : {-3.0, -0.5, 0.0, 0.53, 3.0}) {
    expect_no_nan(output::equilibria_document(c, analyze_spin(c, ratio, SpinOptions{true})),
                  "absurd@" + std::to_string(ratio));
    const auto cmp = numeric::compare_at_spin(c.coefficients, ratio * c.coefficients.orbit_rate, 3e-3);
    for (const auto& e : cmp.closed_only) EXPECT_LT(std::abs(std::abs(e.n_L.z()) - 1.0), 1e-6);
    EXPECT_TRUE(cmp.numeric_only.empty());
  }
}

TEST(EdgeCases, ConditionWithinRoundingOfZeroIsMarginal) {
  // tau_sm = tau_am + omega_o^2 I_T puts 59a (II.A.1) exactly at zero; 59b stays positive.
  const double w_o = 1e-3, i_n = 10.0, i_t = 6.0, tau_am = 1e-6;
  const model::Coefficients k{tau_am, tau_am + w_o * w_o * i_t, i_n, i_t, w_o};
  const auto set = closed_form_equilibria(k, 0.0);
  const Equilibrium* e = set.find(EquilibriumType::ii_a_1, 0);
  ASSERT_NE(e, nullptr);
  EXPECT_LE(std::abs(e->margins.conditions[0].value), 1e-20);
  EXPECT_EQ(e->margins.verdict, Verdict::marginal);
  const auto cmp = numeric::compare_at_spin(k, 0.0, numeric::default_damping_gain);
  EXPECT_TRUE(cmp.agrees());
  for (const auto& m : cmp.matched) {
    if (m.closed.type == EquilibriumType::ii_a_1) {
      EXPECT_TRUE(m.marginal);
    }
  }
}

TEST(EdgeCases, MinGainTargetsAtBetaZeroHalfPiAndPi) {
  const model::Case c = coefficients_case(1.2e-5, 9.4e-6, 11.3, 5.7, 1.06e-3);
  const auto sun = model::SunDirection::orbit_normal;
  for (double beta : {0.0, 1.5707963267948966, 3.141592653589793}) {
    control::TargetSpec s;
    s.beta = beta;
    s.phi = 0.0;
    s.spin_ratio = beta == 1.5707963267948966 ? 0.0 : 1.5;
    const auto t = control::resolve_target(c.coefficients, sun, s);
    const auto r = control::min_gain(c.coefficients, sun, t, 3e-3);
    EXPECT_TRUE(std::isfinite(r.k_min));
    EXPECT_TRUE(r.agree) << beta;
  }
}

}  // namespace
}  // namespace sailcone::equilibria
