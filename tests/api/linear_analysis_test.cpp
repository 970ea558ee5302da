// sailcone::linearize and sailcone::root_locus (api/linear_analysis) on the shipped configs:
//  * Fig. 7 (damping and potential control toward III.A.2+): every equilibrium's model, the
//    target's stable with margins on both transverse loops;
//  * two engines, one answer: with the sun on the normal the periodic engine's responses are
//    the equilibria, and their Floquet multipliers (variational equations over one orbit)
//    equal exp(lambda T) of the linear model's eigenvalues;
//  * the forced case (Fig. 8's sun offset) gives each response's monodromy and Floquet table;
//  * a target that is not there is refused with the list of those that are.
#include "sailcone/api/linear_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/simulation_config.hpp"

namespace sailcone {
namespace {

config::SimulationSpec load(const std::string& name, const nlohmann::json& patch = nullptr) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name);
  nlohmann::json j = nlohmann::json::parse(in);
  if (!patch.is_null()) j.merge_patch(patch);
  return config::parse_simulation(j, name);
}

TEST(LinearAnalysis, Fig7sTargetIsStableWithMarginsOnBothLoops) {
  const config::SimulationSpec spec = load("fig7-potential-control.json");
  const LinearAnalysis a = linearize(spec);
  ASSERT_TRUE(a.autonomous);
  ASSERT_TRUE(a.primary);
  const LinearEquilibrium& e = a.equilibria[*a.primary];
  EXPECT_EQ(e.id, "III.A.2+");
  EXPECT_TRUE(e.control_target);
  EXPECT_EQ(e.verdict, equilibria::Verdict::stable);
  ASSERT_TRUE(e.margins);
  ASSERT_EQ(e.margins->loops.size(), 2u);
  for (const linear::LoopMargin& l : e.margins->loops) {
    EXPECT_TRUE(l.loop);
    EXPECT_GT(l.disk.alpha, 0.0);
  }
  EXPECT_GT(e.margins->mimo.alpha, 0.0);
  EXPECT_LE(e.margins->mimo.alpha, std::min(e.margins->loops[0].disk.alpha, e.margins->loops[1].disk.alpha) + 1e-9);
  EXPECT_EQ(e.modes.size(), 4u);
  EXPECT_GE(a.equilibria.size(), 4u);
}

TEST(LinearAnalysis, FloquetMultipliersOfTheEquilibriaAreTheExponentialsOfTheEigenvalues) {
  const config::SimulationSpec spec = load("fig7-potential-control.json");
  const LinearAnalysis a = linearize(spec);
  PeriodicAnalysisOptions po;
  po.from_simulation = false;
  const PeriodicAnalysis p = periodic_responses(spec, po);
  int compared = 0;
  for (const PeriodicResponse& r : p.responses) {
    if (!r.continues || r.orbit.crosses_kink) continue;
    const auto e = std::find_if(a.equilibria.begin(), a.equilibria.end(), [&](const LinearEquilibrium& x) {
      return (x.model.n_L - r.orbit.nodes.front().n_L).norm() < 1e-6 && x.branch.empty();
    });
    ASSERT_NE(e, a.equilibria.end()) << *r.continues;
    std::vector<double> mine;
    std::vector<double> theirs;
    for (const linear::Mode& m : e->modes) mine.push_back(std::abs(std::exp(m.eigenvalue * r.orbit.period)));
    for (const auto& mu : r.orbit.multipliers) theirs.push_back(std::abs(mu));
    std::sort(mine.begin(), mine.end());
    std::sort(theirs.begin(), theirs.end());
    ASSERT_EQ(mine.size(), theirs.size());
    // A monodromy resolves its small multipliers only to rounding of its largest one.
    const double largest = theirs.back();
    for (std::size_t i = 0; i < mine.size(); ++i) {
      EXPECT_NEAR(mine[i], theirs[i], 1e-6 * std::max(1.0, theirs[i]) + 1e-12 * largest) << *r.continues;
    }
    ++compared;
  }
  EXPECT_GE(compared, 3);
}

TEST(LinearAnalysis, TheForcedCaseGivesEachResponsesMonodromyAndFloquetTable) {
  const config::SimulationSpec spec = load("fig8-robust-sun-offset-spin-error.json");
  const LinearAnalysis a = linearize(spec);
  EXPECT_FALSE(a.autonomous);
  EXPECT_TRUE(a.equilibria.empty());
  ASSERT_FALSE(a.responses.empty());
  for (const LinearResponse& r : a.responses) {
    ASSERT_EQ(r.modes.size(), r.orbit.multipliers.size());
    EXPECT_GT(r.orbit.monodromy.rows(), 0);
    for (const linear::Mode& m : r.modes) {
      EXPECT_LT(std::abs(std::exp(m.eigenvalue * r.orbit.period) - *m.multiplier),
                1e-12 * std::abs(*m.multiplier) + 1e-15);
    }
  }
}

TEST(LinearAnalysis, AnAbsentTargetIsRefusedWithTheIdsThatExist) {
  const config::SimulationSpec spec = load("fig7-potential-control.json");
  LinearizeOptions o;
  o.target = "II.A.1";
  try {
    (void)linearize(spec, o);
    FAIL() << "not refused";
  } catch (const std::invalid_argument& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.rfind("target:", 0), 0u) << w;
    EXPECT_NE(w.find("III.A.2+"), std::string::npos) << w;
  }
  o.target = "III.A.2+";
  const LinearAnalysis a = linearize(spec, o);
  ASSERT_EQ(a.equilibria.size(), 1u);
  EXPECT_EQ(a.equilibria.front().id, "III.A.2+");
}

}  // namespace
}  // namespace sailcone
