// Design optimization (trade/design_optimization): the optimum is feasible, no point of an
// independent dense scan beats it, and the active constraint is named correctly.
#include "sailcone/trade/design_optimization.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/control/controlled_margins.hpp"
#include "sailcone/equilibria/closed_form.hpp"

namespace sailcone::trade {
namespace {

using equilibria::EquilibriumType;

struct Best {
  double rate = 0.0;
  double beta = 0.0;
};

/// Brute force over 40 000 cone angles per branch, from the closed forms alone.
Best brute_force(const model::Coefficients& k, const model::OrbitEffectInputs& in, const OptimizationSpec& lim,
                 int points = 40000) {
  Best b;
  for (const EquilibriumType t : {EquilibriumType::iii_a_1, EquilibriumType::iii_a_2}) {
    for (int j = 1; j < points; ++j) {
      const double beta = 3.141592653589793 * j / points;
      if (std::abs(std::cos(beta)) < 1e-6) continue;
      const auto e = equilibria::type_iii_equilibrium_at(k, t, beta);
      if (control::closed_form_min_gain(k, e).k_min > lim.gain_bound) continue;
      if (lim.max_spin_ratio && std::abs(e.omega_n / k.orbit_rate) > *lim.max_spin_ratio) continue;
      const double rate = model::orbit_effect(in, e.n_L, Eigen::Vector3d(0, 0, 1)).semimajor_rate;
      if (rate > b.rate) b = {rate, beta};
    }
  }
  return b;
}

struct Case1000 {
  model::Coefficients k;
  model::OrbitEffectInputs in;
};

Case1000 paper_craft_at(double altitude, double cm_offset = 0.095) {
  nlohmann::json j = nlohmann::json::parse(config::embedded_default_config());
  j["orbit"]["altitude"] = altitude;
  j["sailcraft"]["cm_offset"] = cm_offset;
  j["environment"] = {{"atmosphere", "harris_priester_orbit_average"}};
  const model::Case c = config::parse_case(j, "t");
  return {c.coefficients, model::orbit_effect_inputs(*c.design)};
}

Case1000 paper_craft_at_1000km() {
  return paper_craft_at(1000e3);
}

TEST(DesignOptimization, NoDenseScanPointBeatsTheOptimum) {
  const Case1000 c = paper_craft_at_1000km();
  for (const double bound : {1e-7, 1e-6, 1e-5, 1e-3}) {
    const OptimizationSpec lim{bound, std::nullopt};
    const RaisingOptimum o = optimize_raising(c.k, c.in, lim);
    const Best b = brute_force(c.k, c.in, lim);
    ASSERT_TRUE(o.found) << bound;
    EXPECT_LE(o.k_min, bound * (1.0 + 1e-9));
    EXPECT_GT(o.effect.along_track_total, 0.0);
    // Tolerance: 1e-6 relative (the scan's own resolution is finer than that near a smooth maximum).
    EXPECT_GE(o.effect.semimajor_rate, b.rate * (1.0 - 1e-6)) << bound << " scan beta " << b.beta;
  }
}

TEST(DesignOptimization, NoBranchLeftUnpolishedBeatsTheOptimumOverManyDesigns) {
  // The polish is skipped on a branch whose best scan point plus the rate's slope bound times
  // the polish's reach stays below another branch's: over designs where drag or the sun
  // dominates and the two III.A branches trade places, an independent scan never beats the
  // optimum. Tolerance 1e-6 relative, as above; a wrongly skipped winner loses by far more.
  for (const double altitude : {450e3, 600e3, 800e3, 1000e3}) {
    for (const double cm_offset : {0.02, 0.095, 0.3}) {
      const Case1000 c = paper_craft_at(altitude, cm_offset);
      for (const double bound : {1e-6, 1e-4}) {
        const OptimizationSpec lim{bound, std::nullopt};
        const RaisingOptimum o = optimize_raising(c.k, c.in, lim);
        const Best b = brute_force(c.k, c.in, lim, 10000);
        if (b.rate <= 0.0) continue;
        ASSERT_TRUE(o.found) << altitude << " " << cm_offset << " " << bound;
        EXPECT_GE(o.effect.semimajor_rate, b.rate * (1.0 - 1e-6))
            << altitude << " m, r_c " << cm_offset << ", bound " << bound << ", scan beta " << b.beta;
      }
    }
  }
}

TEST(DesignOptimization, NamesTheActiveConstraint) {
  const Case1000 c = paper_craft_at_1000km();
  // A generous bound: the unconstrained maximum of the raising rate is interior.
  const RaisingOptimum free = optimize_raising(c.k, c.in, {1.0, std::nullopt});
  ASSERT_TRUE(free.found);
  EXPECT_EQ(free.active_constraint, "none (interior maximum)");
  // A bound below the k_min there must bind.
  const RaisingOptimum tight = optimize_raising(c.k, c.in, {0.5 * std::max(free.k_min, 1e-9), std::nullopt});
  if (free.k_min > 0.0) {
    ASSERT_TRUE(tight.found);
    EXPECT_EQ(tight.active_constraint, "gain_bound");
    EXPECT_NEAR(tight.k_min, 0.5 * free.k_min, 1e-6 * free.k_min);
    EXPECT_LT(tight.effect.semimajor_rate, free.effect.semimajor_rate);
  }
  // A spin bound well below the free optimum's spin binds instead. (The maximum has a
  // mirror image, III.A.1 at beta and III.A.2 at pi - beta, with another spin: the cap is
  // below both, measured -1.180 and -0.346.)
  const double spin_cap = 0.1;
  const RaisingOptimum capped = optimize_raising(c.k, c.in, {1.0, spin_cap});
  ASSERT_TRUE(capped.found);
  EXPECT_LE(std::abs(capped.spin_ratio), spin_cap * (1.0 + 1e-9));
  EXPECT_EQ(capped.active_constraint, "max_spin_ratio");
  const Best b = brute_force(c.k, c.in, {1.0, spin_cap});
  EXPECT_GE(capped.effect.semimajor_rate, b.rate * (1.0 - 1e-6));
}

}  // namespace
}  // namespace sailcone::trade
