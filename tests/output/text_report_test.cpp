// The terminal tables: every number they print is the one the analysis produced (read back
// from the text and compared with the independent reference values of the paper example),
// the units are stated, and nothing is printed that the result does not carry.
#include "sailcone/output/text_report.hpp"

#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/api/cases.hpp"
#include "sailcone/model/sun.hpp"
#include "support/paper_reference.hpp"

namespace sailcone::output {
namespace {

namespace ref = test::paper;

/// The number printed after `name` on its row of a params table.
double row_value(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto at = line.find("  " + name + " ");
    if (at == 0) return std::stod(line.substr(2 + name.size()));
  }
  ADD_FAILURE() << "no row " << name << " in\n" << text;
  return 0.0;
}

std::size_t count_lines(const std::string& s, const std::string& prefix) {
  std::istringstream in(s);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) n += line.rfind(prefix, 0) == 0;
  return n;
}

TEST(TextReport, ParamsRowsAreTheDerivedQuantitiesWithUnits) {
  // Eqs. (17), (19), (24) for the 3 kg, 40 m^2 example at 700 km, printed to 10 digits.
  const std::string t = params_text(paper_example());
  EXPECT_NEAR(row_value(t, "omega_o (orbit rate)"), ref::orbit_rate, 1e-9 * ref::orbit_rate);
  EXPECT_NEAR(row_value(t, "v (orbit speed)"), ref::orbit_speed, 1e-9 * ref::orbit_speed);
  EXPECT_NEAR(row_value(t, "I_n"), ref::inertia_normal, 1e-9 * ref::inertia_normal);
  EXPECT_NEAR(row_value(t, "I_T"), ref::inertia_transverse, 1e-9 * ref::inertia_transverse);
  EXPECT_NEAR(row_value(t, "tau_am (Eq. 17)"), ref::tau_am, 1e-9 * ref::tau_am);
  EXPECT_NEAR(row_value(t, "tau_sm (Eq. 19)"), ref::tau_sm, 1e-9 * ref::tau_sm);
  EXPECT_NEAR(row_value(t, "tau_gm (Eq. 24)"), ref::tau_gm, 1e-9 * ref::tau_gm);
  EXPECT_NEAR(row_value(t, "I_T / I_n"), ref::inertia_transverse / ref::inertia_normal, 1e-9);
  EXPECT_NE(t.find("tau_am (Eq. 17)"), std::string::npos);
  EXPECT_NE(t.find(" N m\n"), std::string::npos);
  EXPECT_NE(t.find(" rad/s\n"), std::string::npos);
  EXPECT_NE(t.find("coefficients from: physical"), std::string::npos);
}

TEST(TextReport, EquilibriaTableHasOneRowPerEquilibrium) {
  // At -1.036 the paper lists six equilibria (Sec. V.B); fact (iii): III.A.1- at 2.0604 rad.
  const Case c = paper_example();
  const SpinAnalysis a = analyze_spin(c, -1.036);
  const std::string t = equilibria_text(c, a);
  EXPECT_NE(t.find(": 6 equilibria"), std::string::npos) << t;
  std::size_t rows = 0;
  for (const char* id : {"  I.", "  II.", "  III."}) rows += count_lines(t, id);
  EXPECT_EQ(rows, a.equilibria.size());
  // The III.A.1 row with sign '-': its beta column.
  std::istringstream rows_in(t);
  std::string line;
  bool found = false;
  while (std::getline(rows_in, line)) {
    std::istringstream cells(line);
    std::string id, sign;
    double beta = 0.0;
    if (cells >> id >> sign >> beta && id == "III.A.1" && sign == "-") {
      EXPECT_NEAR(beta, ref::beta_iii_a_1_minus_at_1036, 1e-6);
      found = true;
    }
  }
  EXPECT_TRUE(found) << t;
  EXPECT_EQ(t.find("numerical:"), std::string::npos);  // not verified: no numerical column
  const std::string v = equilibria_text(c, analyze_spin(c, -1.036, SpinOptions{true}));
  EXPECT_EQ(count_lines(v, "  III."), count_lines(t, "  III."));
  EXPECT_NE(v.find("| Hessian "), std::string::npos);
  EXPECT_EQ(v.find("NOT FOUND"), std::string::npos);
  EXPECT_EQ(v.find("DISAGREE"), std::string::npos);
}

TEST(TextReport, NumericalOnlyTableSaysWhy) {
  Case c = paper_example();
  c.sun = model::SunDirection::anti_orbit_normal;
  const SpinAnalysis a = analyze_spin(c, -1.036);
  ASSERT_FALSE(a.method.closed_form());
  const std::string t = equilibria_text(c, a);
  EXPECT_NE(t.find("closed form not applicable: " + a.method.reason), std::string::npos) << t;
  EXPECT_NE(t.find(fmt::format(": {} equilibria", a.equilibria.size())), std::string::npos);
  EXPECT_NE(t.find("stability: numerical"), std::string::npos);
}

TEST(TextReport, VerificationTotalsArePrintedAsGiven) {
  numeric::VerificationTotals tot;
  tot.spins = 11;
  tot.closed_equilibria = 66;
  tot.numeric_equilibria = 65;
  tot.matched = 64;
  tot.closed_only = 2;
  tot.numeric_only = 1;
  tot.max_location_error = 1.5e-9;
  tot.verdicts_compared = 64;
  tot.verdicts_agree = 60;
  tot.marginal = 3;
  tot.disagreements = 1;
  const std::string t = verification_text(tot);
  EXPECT_NE(t.find("spins 11, closed-form equilibria 66, numerical 65, matched 64"), std::string::npos) << t;
  EXPECT_NE(t.find("closed-form only 2, numerical only 1, max location error 1.500e-09 rad"), std::string::npos);
  EXPECT_NE(t.find("verdicts compared 64, all three agree 60, marginal (excluded) 3, disagreements 1"),
            std::string::npos);
}

TEST(TextReport, BifurcationSummaryListsTheBranchEnds) {
  // Eqs. (31a-f) and the type I thresholds (57a), (58a) of the paper example, 6 decimals.
  const Case c = paper_example();
  BifurcationOptions o;
  o.points = 21;
  const std::string t = bifurcation_summary_text(c, bifurcation(c, o));
  EXPECT_NE(t.find("grid: 21 spins, omega_no/omega_o from -3 to 3"), std::string::npos) << t;
  for (double end : {ref::end_31a, ref::end_31b, ref::end_31c, ref::end_31d, ref::end_31e, ref::end_31f}) {
    EXPECT_NE(t.find(fmt::format("{:.6f}", end)), std::string::npos) << end;
  }
  EXPECT_NE(t.find(fmt::format("I.A stable for omega_no/omega_o > {:.6f} (57a)", ref::i_a_stable_above)),
            std::string::npos);
  EXPECT_NE(t.find(fmt::format("I.B stable for < {:.6f} (58a)", ref::i_b_stable_below)), std::string::npos);
  EXPECT_EQ(count_lines(t, "  III."), 8u);
}

}  // namespace
}  // namespace sailcone::output
