// bifurcation.csv (issue 14): Fig. 4's data as a table, one row per equilibrium per spin
// (Eqs. 28-31) with its two stability conditions (Eqs. 57-64), the same numbers as
// bifurcation.json (read back exactly: round-trip formatting), units in the header, and both
// ids (unsigned + cos_beta_sign, and signed).
#include "sailcone/output/bifurcation_table.hpp"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sailcone/api/cases.hpp"
#include "sailcone/equilibria/equilibrium.hpp"

namespace sailcone::output {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(BifurcationTable, OneRowPerEquilibriumPerSpinWithTheDocumentsNumbers) {
  const Case c = paper_example();
  BifurcationOptions o;
  o.spin_ratio_min = -1.0;
  o.spin_ratio_max = 0.5;
  o.points = 7;
  const BifurcationResult r = bifurcation(c, o);
  std::ostringstream out;
  write_bifurcation_csv(out, r);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "spin_ratio,omega_n_rad_per_s,id,signed_id,type,cos_beta_sign,beta_rad,phi_rad,n_L_r,n_L_v,n_L_o,"
            "condition_1,margin_1_N_m,condition_2,margin_2_N_m,verdict,method");
  std::size_t rows = 0, type_iii = 0;
  for (std::size_t i = 0; i < r.spin_ratios.size(); ++i) {
    const SpinAnalysis a = r.spin(i);
    for (const Equilibrium& e : a.equilibria) {
      ASSERT_TRUE(std::getline(in, line));
      const auto f = split(line);
      ASSERT_EQ(f.size(), 17u) << line;
      ++rows;
      EXPECT_DOUBLE_EQ(std::stod(f[0]), a.spin_ratio);
      EXPECT_EQ(f[2], e.type_id());
      EXPECT_EQ(std::stoi(f[5]), e.cos_beta_sign);
      // Shortest round-trip formatting: the numbers read back exactly.
      EXPECT_EQ(std::stod(f[6]), e.beta);
      EXPECT_EQ(std::stod(f[7]), e.phi);
      EXPECT_EQ(std::stod(f[10]), e.n_L.z());
      ASSERT_TRUE(e.margins.has_value());
      EXPECT_EQ(f[11], e.margins->conditions[0].id);
      EXPECT_EQ(std::stod(f[12]), e.margins->conditions[0].value);
      EXPECT_EQ(f[15], equilibria::verdict_label(e.verdict));
      EXPECT_EQ(f[16], "closed_form");
      if (e.type && equilibria::is_type_iii(*e.type)) {
        ++type_iii;
        EXPECT_EQ(f[3], f[2] + (e.cos_beta_sign > 0 ? "+" : "-"));  // III.A.1 with its sign
      } else {
        EXPECT_EQ(f[3], f[2]);  // types I and II carry no sign
      }
    }
  }
  EXPECT_FALSE(std::getline(in, line));
  EXPECT_GT(rows, r.spin_ratios.size());
  EXPECT_GT(type_iii, 0u);
}

}  // namespace
}  // namespace sailcone::output
