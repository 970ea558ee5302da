// The complete diagram of equilibria by piecewise-smooth continuation (issue 27, item 2),
// checked against what shares no code with it: the closed forms of Sec. III.B (branch ends
// 31a-f and the damped conditions 57-64) in the spin, and the sphere root finder
// (numeric/sphere_roots) at fixed values of a parameter the closed forms do not sweep.
#include "sailcone/api/equilibrium_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/shipped_config.hpp"

#include "sailcone/api/cases.hpp"
#include "sailcone/api/simulation_run.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/model/cone_clock.hpp"
#include "sailcone/numeric/sphere_roots.hpp"
#include "sailcone/numeric/stability.hpp"
#include "support/paper_reference.hpp"

namespace sailcone {
namespace {

namespace ref = test::paper;

using test::shipped_config;

/// Fig. 5's plant (the paper's example, k_d = 3e-3, the sun on the normal, no potential).
config::SimulationDocument fig5() {
  return {shipped_config("fig5-type-IA-acquisition.json"), "fig5"};
}

ContinuationOptions in_spin(double from, double to) {
  ContinuationOptions o;
  o.parameter = "simulation.initial.spin_ratio";
  o.from = from;
  o.to = to;
  o.max_points = 5000;
  return o;
}

/// Every root of the sphere search (numeric/sphere_roots, no continuation) for the config at a
/// value of its key.
std::vector<Eigen::Vector3d> roots_at(const config::SimulationFamily& family, double value) {
  const numeric::EquilibriumProblem pr = equilibrium_problem(family(value));
  std::vector<Eigen::Vector3d> all;
  for (const numeric::SphereRoot& root : numeric::find_equilibria(pr.potential, {}, pr.coefficients.torque_scale())) {
    all.push_back(root.n_L);
  }
  return all;
}

/// Where the full simulator (api/simulation_run) takes the normal from (beta, phi) [rad] in
/// `orbits` orbits, with the key at `value`.
Eigen::Vector3d simulated_normal(const config::SimulationDocument& doc, const std::string& key, double value,
                                 double beta, double phi, double orbits) {
  const config::SimulationSpec spec = doc.with(key, value)
                                          .with("simulation.initial.beta", beta)
                                          .with("simulation.initial.phi", phi)
                                          .with("simulation.duration_orbits", orbits)
                                          .spec();
  return sailcone::simulate(spec).trajectory.samples.back().snapshot.n_L;
}

const EquilibriumDiagramResult& spin_diagram() {
  static const EquilibriumDiagramResult r = continue_all_branches(fig5(), in_spin(-3.0, 1.5));
  return r;
}

TEST(EquilibriumDiagram, FromTheTypeIEquilibriaItReachesEveryBranchEndOfTheClosedForm) {
  const EquilibriumDiagramResult& r = spin_diagram();
  EXPECT_EQ(r.diagram.stop_reason, "every reachable branch traced");
  // At -3 only I.A and I.B exist (the lowest end, 31b, is -2.2028).
  ASSERT_EQ(r.starts.size(), 2u);
  // Eqs. (31a)-(31f), from tests/support/paper_reference.hpp (an independent derivation):
  // each is an event on type I, to 1e-6 relative (the tolerance).
  std::map<std::string, double> ends{{"31a", ref::end_31a}, {"31b", ref::end_31b}, {"31c", ref::end_31c},
                                     {"31d", ref::end_31d}, {"31e", ref::end_31e}, {"31f", ref::end_31f}};
  for (const auto& [eq, spin] : ends) {
    bool found = false;
    for (const numeric::BranchEvent& e : r.diagram.events) {
      if (std::abs(e.parameter - spin) < 1e-6 * std::abs(spin)) found = true;
    }
    EXPECT_TRUE(found) << "no event at the end " << eq << " = " << spin;
  }
  // Every branch of the closed form is passed by some traced branch.
  std::set<std::string> seen;
  for (const auto& ids : r.ids) seen.insert(ids.begin(), ids.end());
  for (const char* id : {"I.A", "I.B", "III.A.1+", "III.A.1-", "III.A.2+", "III.A.2-", "III.B(+pi/2)+", "III.B(+pi/2)-",
                         "III.B(-pi/2)+", "III.B(-pi/2)-"}) {
    EXPECT_TRUE(seen.count(id)) << id;
  }
}

TEST(EquilibriumDiagram, TheBirthsOnTheKinkAreBorderCollisionsAndTheInPlanePairsBranchPoints) {
  const EquilibriumDiagramResult& r = spin_diagram();
  std::map<std::string, int> kinds;
  for (const numeric::BranchEvent& e : r.diagram.events) {
    ++kinds[e.type + (e.kink.empty() ? "" : " " + e.kink)];
    const auto near = [&](double v) { return std::abs(e.parameter - v) < 1e-6 * std::abs(v); };
    // III.A (phi = 0, pi) leave n.v = 0, where type I lies, into one side: border collisions.
    if (near(ref::end_31a) || near(ref::end_31b) || near(ref::end_31c) || near(ref::end_31d)) {
      EXPECT_EQ(e.type, "border_collision") << e.parameter;
      EXPECT_EQ(e.kink, "n.v");
    }
    // III.B (phi = +-pi/2) stay on the kink: a pitchfork within it.
    if (near(ref::end_31e) || near(ref::end_31f)) {
      EXPECT_EQ(e.type, "branch_point") << e.parameter;
    }
  }
  // At zero spin every type III curve passes the solar kink n.s = 0 (type II) into the branch
  // of the other sign of cos beta. Eqs. (28)-(31): the spin is cos b K / (I_n omega_o), so the
  // curve goes on through zero spin (a border crossing) where its two ends have opposite
  // signs, and turns back (a nonsmooth fold) where they have one sign: III.A.1 (0.72,
  // -2.2028) and III.B (-1.7289, 0.2461, twice: phi = +-pi/2) cross, III.A.2 (-1.1965,
  // -0.2862) folds.
  EXPECT_EQ(kinds["border_crossing n.s"], 3);
  EXPECT_EQ(kinds["nonsmooth_fold n.s"], 1);
  for (const numeric::BranchEvent& e : r.diagram.events) {
    if (e.kink == "n.s") {
      EXPECT_NEAR(e.parameter, 0.0, 1e-12);
      EXPECT_NEAR(e.n_L.z(), 0.0, 1e-12);
    }
  }
  // One curve each: I.A, I.B, III.A.1, III.A.2 and the closed loop of III.B.
  EXPECT_EQ(r.diagram.branches.size(), 5u);
  EXPECT_EQ(kinds["fold"], 0);
  EXPECT_EQ(kinds["hopf"], 0);  // Kelvin-Tait-Chetaev: full damping, torques from a potential
}

TEST(EquilibriumDiagram, EveryBranchsStabilityIsTheClosedFormsAt200Points) {
  const EquilibriumDiagramResult& r = spin_diagram();
  const Case c = paper_example();
  std::vector<std::pair<std::size_t, std::size_t>> all;
  for (std::size_t b = 0; b < r.diagram.branches.size(); ++b) {
    for (std::size_t i = 0; i < r.diagram.branches[b].points.size(); ++i) {
      if (!r.diagram.branches[b].points[i].event) all.push_back({b, i});
    }
  }
  ASSERT_GE(all.size(), 200u);
  std::size_t compared = 0;
  for (std::size_t k = 0; k < 200; ++k) {
    const auto [b, i] = all[k * all.size() / 200];
    const numeric::EquilibriumBranchPoint& p = r.diagram.branches[b].points[i];
    const double w = p.parameter * c.coefficients.orbit_rate;
    const equilibria::EquilibriumSet set = equilibria::closed_form_equilibria(c.coefficients, w);
    const equilibria::Equilibrium* match = nullptr;
    for (const equilibria::Equilibrium& e : set) {
      if ((e.n_L - p.n_L).norm() < 1e-6) match = &e;
    }
    ASSERT_NE(match, nullptr) << "no closed-form equilibrium at spin " << p.parameter << " near the branch point";
    if (match->margins.verdict == equilibria::Verdict::marginal || p.verdict == equilibria::Verdict::marginal) continue;
    EXPECT_EQ(match->margins.verdict, p.verdict) << r.ids[b][i] << " at spin " << p.parameter;
    ++compared;
  }
  EXPECT_GE(compared, 190u);
}

TEST(EquilibriumDiagram, InTheCmOffsetEveryPointIsARootOfTheSphereSearchThere) {
  // Fig. 7's potential-controlled case at its spin -1.036, in sailcraft.cm_offset: a parameter
  // Eqs. (28)-(31) do not sweep. Each point is checked against the root finder at that value.
  const config::SimulationDocument doc(shipped_config("fig7-potential-control.json"), "fig7");
  ContinuationOptions o;
  o.parameter = "sailcraft.cm_offset";
  o.from = 0.05;
  o.to = 0.2;
  o.max_points = 3000;
  const EquilibriumDiagramResult r = continue_all_branches(doc, o);
  EXPECT_EQ(r.diagram.stop_reason, "every reachable branch traced");
  ASSERT_GE(r.diagram.branches.size(), 2u);
  const config::SimulationFamily family = doc.family(o.parameter);
  std::size_t checked = 0;
  for (const numeric::EquilibriumBranch& b : r.diagram.branches) {
    for (std::size_t i = 0; i < b.points.size(); i += 7) {
      const numeric::EquilibriumBranchPoint& p = b.points[i];
      double nearest = 10.0;
      for (const Eigen::Vector3d& n : roots_at(family, p.parameter)) nearest = std::min(nearest, (n - p.n_L).norm());
      EXPECT_LT(nearest, 1e-6) << "no root at cm_offset " << p.parameter;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20u);
}

TEST(EquilibriumDiagram, TheShippedFoldIsWhereTwoEquilibriaMeetAndTheSimulationStopsStaying) {
  // Issue 27 item 6: a smooth fold on a shipped case (analysis/fold-target-off-plane.json, whose
  // description says why it has one), checked by what shares no code with the continuation:
  // the sphere root finder on both sides (two equilibria near the fold above it, none below)
  // and the full simulator (started at the stable one, it stays above the fold and leaves
  // below it, where that equilibrium no longer exists).
  const config::SimulationDocument doc(shipped_config("fold-target-off-plane.json"), "fold");
  ContinuationOptions o;
  o.parameter = "sailcraft.cm_offset";
  o.from = 0.3;
  o.to = 0.1;
  const EquilibriumDiagramResult r = continue_all_branches(doc, o);
  // The fold with a stable side: its branch is stable on one side of it and not on the other.
  const numeric::BranchEvent* fold = nullptr;
  for (const numeric::BranchEvent& e : r.diagram.events) {
    if (e.type != "fold") continue;
    const auto& pts = r.diagram.branches[e.branch].points;
    const bool any_stable = std::any_of(pts.begin(), pts.end(), [](const numeric::EquilibriumBranchPoint& p) {
      return p.verdict == equilibria::Verdict::stable;
    });
    if (any_stable) fold = &e;
  }
  ASSERT_NE(fold, nullptr) << "no fold with a stable side";
  const double p_f = fold->parameter;
  EXPECT_GT(p_f, 0.2);
  EXPECT_LT(p_f, 0.23);
  const config::SimulationFamily family = doc.family(o.parameter);
  auto roots = [&](double p) { return roots_at(family, p); };
  auto near_fold = [&](const std::vector<Eigen::Vector3d>& all) {
    return std::count_if(all.begin(), all.end(),
                         [&](const Eigen::Vector3d& n) { return (n - fold->n_L).norm() < 0.3; });
  };
  // Above the fold: the branch's stable point nearest p_f + dp, a root of the sphere search
  // there; the fold's pair (and the other fold's, 0.003 m up) lie near the fold point. Below
  // it: no equilibrium near it at all.
  const double dp = 0.01;  // [m]
  const auto& pts = r.diagram.branches[fold->branch].points;
  const numeric::EquilibriumBranchPoint* above = nullptr;
  for (const numeric::EquilibriumBranchPoint& p : pts) {
    if (p.verdict == equilibria::Verdict::stable &&
        (!above || std::abs(p.parameter - (p_f + dp)) < std::abs(above->parameter - (p_f + dp)))) {
      above = &p;
    }
  }
  ASSERT_NE(above, nullptr);
  const std::vector<Eigen::Vector3d> at_above = roots(above->parameter);
  EXPECT_GE(near_fold(at_above), 2) << "the fold's pair above it";
  EXPECT_TRUE(std::any_of(at_above.begin(), at_above.end(),
                          [&](const Eigen::Vector3d& n) { return (n - above->n_L).norm() < 1e-6; }));
  EXPECT_EQ(near_fold(roots(p_f - dp)), 0) << "none below it";
  const Eigen::Vector3d stable = above->n_L;
  const double p_above = above->parameter;
  const double beta = model::cone_and_clock(stable).first;
  const double phi = model::cone_and_clock(stable).second;
  auto final_normal = [&](double p) { return simulated_normal(doc, o.parameter, p, beta + 1e-3, phi, 30.0); };
  EXPECT_LT((final_normal(p_above) - stable).norm(), 0.01) << "the simulation stays above the fold";
  EXPECT_GT((final_normal(p_f - dp) - stable).norm(), 0.3) << "and leaves below it";
}

TEST(EquilibriumDiagram, ABranchPointOfAShippedCaseIsWhereTheSimulationLeavesThePlane) {
  // Issue 27 item 6 for branch points: Fig. 7's potential-controlled case in sailcraft.cm_offset.
  // The stable in-plane branch (n.r = 0) meets a pitchfork near 0.1945 m; past it, started
  // next to the in-plane equilibrium, the full simulator settles on one of the two off-plane
  // equilibria born there (mirror images in r), and before it it comes back.
  const config::SimulationDocument doc(shipped_config("fig7-potential-control.json"), "fig7");
  ContinuationOptions o;
  o.parameter = "sailcraft.cm_offset";
  o.from = 0.05;
  o.to = 0.2;
  o.max_points = 3000;
  const EquilibriumDiagramResult r = continue_all_branches(doc, o);
  const numeric::BranchEvent* bp = nullptr;
  for (const numeric::BranchEvent& e : r.diagram.events) {
    if (e.type != "branch_point") continue;
    const auto& pts = r.diagram.branches[e.branch].points;
    if (pts.front().verdict == equilibria::Verdict::stable) bp = &e;
  }
  ASSERT_NE(bp, nullptr) << "no branch point on a stable branch";
  ASSERT_EQ(bp->branches.size(), 3u);  // the branch and the two that leave it
  const double dp = 0.004;             // [m]
  // The equilibrium of a branch nearest a parameter value.
  auto on_branch = [&](std::size_t b, double p) {
    const auto& pts = r.diagram.branches[b].points;
    return std::min_element(
               pts.begin(), pts.end(),
               [&](const auto& x, const auto& y) { return std::abs(x.parameter - p) < std::abs(y.parameter - p); })
        ->n_L;
  };
  const Eigen::Vector3d in_plane = on_branch(bp->branch, bp->parameter);
  EXPECT_LT(std::abs(in_plane.x()), 1e-9) << "n.r = 0";
  const double beta = model::cone_and_clock(in_plane).first;
  const double phi = model::cone_and_clock(in_plane).second;
  auto final_normal = [&](double p) { return simulated_normal(doc, o.parameter, p, beta, phi + 0.01, 80.0); };
  const Eigen::Vector3d before = final_normal(bp->parameter - dp);
  EXPECT_LT((before - on_branch(bp->branch, bp->parameter - dp)).norm(), 0.01) << "back to the plane before it";
  const Eigen::Vector3d after = final_normal(bp->parameter + dp);
  double nearest_new = 10.0;
  for (const std::size_t b : bp->branches) {
    if (b == bp->branch) continue;
    nearest_new = std::min(nearest_new, (after - on_branch(b, bp->parameter + dp)).norm());
  }
  EXPECT_LT(nearest_new, 0.01) << "onto a branch born there, after it";
  EXPECT_GT(std::abs(after.x()), 1e-3) << "off the plane";
}

TEST(EquilibriumDiagram, RefusesTheForcedCaseAStartThatIsNotThereAndABadKey) {
  nlohmann::json j = shipped_config("fig5-type-IA-acquisition.json");
  j["simulation"]["imperfections"] = {{"sun_offset_deg", 10.0}};
  EXPECT_THROW((void)continue_all_branches({j, "x"}, in_spin(-1, 1)), input_error);
  j["simulation"]["imperfections"] = {{"misalign_rotation_deg", -6.0}};
  try {
    (void)continue_all_branches({j, "x"}, in_spin(-1, 1));
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("misalign_rotation_deg"), std::string::npos) << e.what();
  }
  ContinuationOptions o = in_spin(-3.0, 1.5);
  o.start = "III.A.1+";  // does not exist at -3
  try {
    (void)continue_all_branches(fig5(), o);
    FAIL();
  } catch (const input_error& e) {
    EXPECT_NE(std::string(e.what()).find("I.A"), std::string::npos) << e.what();
  }
  o.start = "IV";
  EXPECT_THROW((void)continue_all_branches(fig5(), o), input_error);
  o.start.clear();
  o.parameter = "sailcraft.no_such_key";
  EXPECT_THROW((void)continue_all_branches(fig5(), o), input_error);
}

}  // namespace
}  // namespace sailcone
