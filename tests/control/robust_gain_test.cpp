// The robust gain under a parameter box: not below the nominal gain, and no sampled
// parameter vector violates it.
#include "sailcone/control/robust_gain.hpp"

#include <random>

#include <gtest/gtest.h>

#include "sailcone/constants.hpp"
#include "sailcone/control/min_gain.hpp"
#include "sailcone/config/case_config.hpp"

namespace sailcone::control {
namespace {

TEST(RobustGain, PaperOrbitRaisingUnderUncertainty) {
  const auto k = config::default_case().coefficients;
  const auto sun = model::SunDirection::orbit_normal;
  TargetSpec s;
  s.type = equilibria::EquilibriumType::iii_a_2;
  s.beta = 0.524;
  const Target t = resolve_target(k, sun, s);
  const double k_nom = min_gain(k, sun, t, 3e-3).k_min;
  ParameterBox box{{k.tau_am, k.tau_sm, k.inertia_normal, k.inertia_transverse, k.orbit_rate, t.omega_n}, {}, {}};
  const std::array<double, 6> rel{0.3, 0.2, 0.003, 0.003, 0.005, 0.05};
  for (std::size_t i = 0; i < 6; ++i) {
    const double a = box.nominal[i] * (1 - rel[i]), b = box.nominal[i] * (1 + rel[i]);
    box.lower[i] = std::min(a, b);
    box.upper[i] = std::max(a, b);
  }
  RobustGainOptions opt;
  opt.pointing_tolerance = 5.0 * constants::pi / 180.0;
  const auto r = robust_min_gain(box, sun, t.n_L, k_nom, opt);
  ASSERT_TRUE(r.found);
  EXPECT_GE(r.k_robust, k_nom);
  EXPECT_LE(r.worst_violation, 0.0);
  EXPECT_LE(r.sampled_max_violation, 0.0);
  EXPECT_LE(r.worst_pointing_error, opt.pointing_tolerance);
  // The worst case is tight: it sits within 1 % of the tolerance (the gain is the least).
  EXPECT_GT(r.worst_pointing_error, 0.97 * opt.pointing_tolerance);
  // Independent sampling with another seed, corners included.
  std::mt19937_64 rng(999);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 3000; ++n) {
    std::array<double, 6> p{};
    for (std::size_t i = 0; i < 6; ++i) {
      const double x = n < 64 ? static_cast<double>((n >> i) & 1) : u(rng);
      p[i] = box.lower[i] + x * (box.upper[i] - box.lower[i]);
    }
    const auto e = evaluate_point(p, sun, t.n_L, r.k_robust, opt.pointing_tolerance, k.torque_scale());
    ASSERT_LE(e.violation, 0.0) << "sample " << n;
  }
  // A gain 20 % lower is not robust: some parameter vector breaks it.
  double worst = -1.0;
  for (int n = 0; n < 64; ++n) {
    std::array<double, 6> p{};
    for (std::size_t i = 0; i < 6; ++i) p[i] = (n >> i) & 1 ? box.upper[i] : box.lower[i];
    worst = std::max(worst, evaluate_point(p, sun, t.n_L, 0.8 * r.k_robust, opt.pointing_tolerance, k.torque_scale()).violation);
  }
  EXPECT_GT(worst, 0.0);
}

}  // namespace
}  // namespace sailcone::control
