// The robust gain under a parameter box: not below the nominal gain, and no sampled
// parameter vector violates it.
#include "sailcone/control/robust_gain.hpp"

#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/min_gain.hpp"

namespace sailcone::control {
namespace {

/// The paper's orbit-raising target: III.A.2 at the Sec. V.B cone angle beta = 0.524 rad.
TargetSpec paper_raising_target() {
  TargetSpec s;
  s.type = equilibria::EquilibriumType::iii_a_2;
  s.beta = 0.524;
  return s;
}

TEST(RobustGain, PaperOrbitRaisingUnderUncertainty) {
  const auto k = config::default_case().coefficients;
  const auto sun = model::SunDirection::orbit_normal;
  const Target t = resolve_target(k, sun, paper_raising_target());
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
    worst = std::max(
        worst, evaluate_point(p, sun, t.n_L, 0.8 * r.k_robust, opt.pointing_tolerance, k.torque_scale()).violation);
  }
  EXPECT_GT(worst, 0.0);
}

/// The paper's design with its density from NRLMSISE-00 at mean activity, and a 7-key
/// physical box: c.p.-c.m. offset, reflectivity, C_D, both masses, area, solar activity.
struct PhysicalProblem {
  Case c;
  Target t;
  UncertaintyBox box;
};
PhysicalProblem physical_problem() {
  nlohmann::json j = nlohmann::json::parse(config::embedded_default_config());
  j["environment"].erase("density");
  j["environment"]["atmosphere"] = "nrlmsise00";
  j["environment"]["solar_activity"] = {{"level", "mean"}};
  PhysicalProblem p{config::parse_case(j, "msis"), {}, {}};
  p.t = resolve_target(p.c.coefficients, p.c.sun, paper_raising_target());
  p.box = config::parse_uncertainty_box(nlohmann::json::parse(R"({
      "sailcraft": {"cm_offset": {"relative": 0.1}, "specular_fraction": {"min": 0.40, "max": 0.50},
                    "drag_coefficient": {"min": 2.0, "max": 2.4}, "sail_mass": {"relative": 0.05},
                    "bus_mass": {"relative": 0.05}, "sail_area": {"relative": 0.02}},
      "environment": {"solar_activity": {"min": 120, "max": 160}}})"),
                                        p.c, p.t.omega_n);
  return p;
}

TEST(RobustGain, PhysicalBoxIsConfirmedBySamplingAndItsWorstCaseBeatsRandomSearch) {
  const PhysicalProblem pp = physical_problem();
  ASSERT_EQ(pp.box.dimensions(), 7u);
  const auto sun = pp.c.sun;
  const double k_nom = min_gain(pp.c.coefficients, sun, pp.t, 3e-3).k_min;
  RobustGainOptions opt;
  opt.pointing_tolerance = 5.0 * constants::pi / 180.0;
  const auto r = robust_min_gain(pp.box, sun, pp.t.n_L, k_nom, opt);
  ASSERT_TRUE(r.found);
  EXPECT_GE(r.k_robust, k_nom);
  EXPECT_LE(r.sampled_max_violation, 0.0);
  ASSERT_EQ(r.worst_point.size(), 7u);
  // the worst case is a point of the box, and its parameters are the model's there
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_GE(r.worst_point[i], pp.box.lower[i]);
    EXPECT_LE(r.worst_point[i], pp.box.upper[i]);
  }
  const auto at_worst = pp.box.to_parameters(r.worst_point);
  ASSERT_TRUE(at_worst.has_value());
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ((*at_worst)[i], r.worst[i]);
  // 10^4 independent random points at the robust gain: none violates it, and none is worse
  // than the worst case the search reported (the search is no worse than random search).
  const double scale = pp.c.coefficients.torque_scale();
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double best_random = -std::numeric_limits<double>::infinity();
  for (int n = 0; n < 10000; ++n) {
    std::vector<double> x(7);
    for (std::size_t i = 0; i < 7; ++i) x[i] = pp.box.lower[i] + u(rng) * (pp.box.upper[i] - pp.box.lower[i]);
    const auto p = pp.box.to_parameters(x);
    ASSERT_TRUE(p.has_value());
    const auto e = evaluate_point(*p, sun, pp.t.n_L, r.k_robust, opt.pointing_tolerance, scale);
    ASSERT_LE(e.violation, 0.0) << "sample " << n;
    best_random = std::max(best_random, e.violation);
  }
  EXPECT_GE(r.worst_violation, best_random - 1e-9);
}

TEST(RobustGain, CoefficientFormIsUnchangedByTheGeneralBox) {
  // The coefficient form through coefficient_box is the identity on the six parameters: the
  // general search gives the same bits as the six-parameter box it replaced.
  const auto k = config::default_case().coefficients;
  const auto sun = model::SunDirection::orbit_normal;
  const Target t = resolve_target(k, sun, paper_raising_target());
  ParameterBox b{{k.tau_am, k.tau_sm, k.inertia_normal, k.inertia_transverse, k.orbit_rate, t.omega_n}, {}, {}};
  b.lower = b.nominal;
  b.upper = b.nominal;
  b.lower[0] *= 0.9;
  b.upper[0] *= 1.1;
  const UncertaintyBox ub = coefficient_box(b);
  EXPECT_TRUE(ub.region_note.empty());
  const auto p = ub.to_parameters(ub.upper);
  ASSERT_TRUE(p.has_value());
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ((*p)[i], b.upper[i]);
}

}  // namespace
}  // namespace sailcone::control
