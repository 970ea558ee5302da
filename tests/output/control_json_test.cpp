// The sailcone.min_gain documents and text: each number is the analysis' own (k_min three
// ways, the chosen gain and the target's controlled margins there), the gain convention is
// stated (docs/corrections.md §9), and the margins at the chosen gain agree with the definition of k_min:
// at k_n = 2 k_min the binding margin is positive, and it is linear in k_n (Eq. 70).
#include "sailcone/output/control_json.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/paper_reference.hpp"

#include "sailcone/api/cases.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/equilibria/equilibrium.hpp"

namespace sailcone::output {
namespace {

TEST(ControlJson, MinGainDocumentCarriesTheAnalysis) {
  const Case c = paper_example();
  const MinGainAnalysis a = min_gain(c, test::paper_orbit_raiser());
  const ojson j = min_gain_document(c, a);
  EXPECT_EQ(j["schema"], "sailcone.min_gain");
  EXPECT_EQ(j["gain_convention"], std::string(control::gain_convention));
  // Sec. V.C with docs/corrections.md §10: k_min = 3.816e-6 N m/rad, 63a binding.
  EXPECT_EQ(j["k_min"]["value"].get<double>(), a.result.k_min);
  EXPECT_NEAR(j["k_min"]["value"].get<double>(), 3.81603e-6, 1e-10);
  EXPECT_EQ(j["k_min"]["closed_form"]["binding_condition"], "63a");
  EXPECT_EQ(j["k_min"]["numerical"]["hessian"].get<double>(), a.result.k_min_hessian);
  EXPECT_EQ(j["k_min"]["in_k_p"].get<double>(), control::kp_from_kn(a.result.k_min));
  EXPECT_TRUE(j["k_min"]["agree"].get<bool>());
  EXPECT_NEAR(j["target"]["spin_ratio"].get<double>(), -1.036, 1e-6);
  EXPECT_NEAR(j["target"]["beta"].get<double>(), 0.524, 1e-12);
  const ojson& gp = j["global_picture"];
  EXPECT_EQ(gp["gain"].get<double>(), 2.0 * a.result.k_min);
  ASSERT_TRUE(a.chosen_gain_margins.has_value());
  ASSERT_TRUE(gp.contains("closed_form_margins"));
  EXPECT_EQ(gp["closed_form_margins"].size(), 2u);
  EXPECT_GT(gp["closed_form_margins"]["63a"].get<double>(), 0.0);
  EXPECT_EQ(gp["closed_form_verdict"], "stable");
  EXPECT_TRUE(gp["target_stable"].get<bool>());
  EXPECT_EQ(gp["equilibria"].size(), a.picture.equilibria.size());
  std::size_t targets = 0;
  for (const auto& e : gp["equilibria"]) targets += e["is_target"].get<bool>();
  EXPECT_EQ(targets, 1u);
  EXPECT_FALSE(j.contains("robust"));
  EXPECT_FALSE(j.contains("unique_stable_gain"));
}

TEST(ControlJson, ControlledMarginIsLinearInTheGain) {
  // 63a with the control is m(0) + s k_n (Eq. 70): zero at k_min, so at 2 k_min and 3 k_min
  // the margins are in the ratio 1 : 2.
  const Case c = paper_example();
  MinGainOptions o = test::paper_orbit_raiser();
  const MinGainAnalysis base = min_gain(c, o);
  o.gain = 2.0 * base.result.k_min;
  const double m2 = min_gain_document(c, min_gain(c, o))["global_picture"]["closed_form_margins"]["63a"].get<double>();
  o.gain = 3.0 * base.result.k_min;
  const double m3 = min_gain_document(c, min_gain(c, o))["global_picture"]["closed_form_margins"]["63a"].get<double>();
  EXPECT_NEAR(m3 / m2, 2.0, 1e-6);
}

TEST(ControlJson, MinGainTextStatesEachMethod) {
  const Case c = paper_example();
  const MinGainAnalysis a = min_gain(c, test::paper_orbit_raiser());
  const std::string t = min_gain_text(c, a);
  EXPECT_NE(t.find(fmt::format("k_min = {:.9g} N m/rad", a.result.k_min)), std::string::npos) << t;
  EXPECT_NE(t.find("binding 63a"), std::string::npos);
  EXPECT_NE(t.find(fmt::format("  Hessian      {:.9g}", a.result.k_min_hessian)), std::string::npos);
  EXPECT_NE(t.find("agree: yes"), std::string::npos);
  EXPECT_NE(t.find("target stable"), std::string::npos);
}

TEST(ControlJson, MinGainTextNamesEachOtherStableEquilibriumByItsId) {
  // Issue 31 item 9: the "also stable" lines gave only angles. Below k_min the target is not
  // stable and the uncontrolled stable equilibria still are.
  const Case c = paper_example();
  MinGainOptions o = test::paper_orbit_raiser();
  o.gain = 0.5 * min_gain(c, o).result.k_min;
  const MinGainAnalysis a = min_gain(c, o);
  const std::string t = min_gain_text(c, a);
  std::size_t others = 0;
  for (std::size_t i = 0; i < a.picture.equilibria.size(); ++i) {
    const auto& e = a.picture.equilibria[i];
    if (e.eigen.verdict != equilibria::Verdict::stable || (a.picture.target_index && *a.picture.target_index == i))
      continue;
    ++others;
    const std::string id = e.type ? equilibria::signed_type_id(*e.type, e.cos_beta_sign) : "unclassified";
    EXPECT_NE(t.find(fmt::format("  also stable: {} at beta = {:.6f} rad", id, e.beta)), std::string::npos) << t;
  }
  EXPECT_GT(others, 0u) << t;
  std::size_t lines = 0;
  for (std::size_t at = t.find("also stable:"); at != std::string::npos; at = t.find("also stable:", at + 1)) ++lines;
  EXPECT_EQ(lines, others);
}

TEST(ControlJson, ARobustGainOverACoefficientBoxPrintsItsWorstCase) {
  // Issue 31 item 9: only a physical box printed its worst case.
  const Case c = paper_example();
  MinGainAnalysis a = min_gain(c, test::paper_orbit_raiser());
  const model::Coefficients& k = c.coefficients;
  const std::array<double, 6> nominal{
      k.tau_am, k.tau_sm, k.inertia_normal, k.inertia_transverse, k.orbit_rate, a.result.target.omega_n};
  const control::ParameterBox pb = config::parse_uncertainty(nlohmann::json{{"tau_am", {{"relative", 0.05}}}}, nominal);
  robust_gain(c, a, RobustGainOptions{control::coefficient_box(pb), 5.0 * constants::pi / 180.0});
  ASSERT_TRUE(a.robust && a.robust->found);
  const std::string t = min_gain_text(c, a);
  EXPECT_NE(t.find(fmt::format("  worst case: tau_am = {:.6g} N m,", a.robust->worst_point[0])), std::string::npos)
      << t;
}

TEST(ControlJson, BranchDocumentKeepsEveryCurve) {
  const Case c = paper_example();
  MinGainOptions o = test::paper_orbit_raiser();
  o.branch_spin_ratios = std::vector<double>{-1.5, -1.036, -0.5, 0.5, 1.5};
  const MinGainAnalysis a = min_gain(c, o);
  const ojson j = branch_gain_document(c, a.branches);
  EXPECT_EQ(j["schema"], "sailcone.min_gain_branches");
  ASSERT_EQ(j["branches"].size(), a.branches.size());
  for (std::size_t i = 0; i < a.branches.size(); ++i) {
    const auto& b = j["branches"][i];
    EXPECT_EQ(b["k_min"].size(), a.branches[i].k_min.size());
    EXPECT_EQ(b["spin_ratio"].size(), b["k_min"].size());
    double dev = 0.0;
    for (std::size_t n = 0; n < a.branches[i].k_min.size(); ++n) {
      dev = std::max(dev, std::abs(a.branches[i].k_min[n] - a.branches[i].k_min_hessian[n]));
    }
    EXPECT_EQ(b["max_abs_difference_closed_vs_hessian"].get<double>(), dev);
    EXPECT_LT(dev, 1e-9);  // closed form and Hessian agree along the branches
  }
}

}  // namespace
}  // namespace sailcone::output
