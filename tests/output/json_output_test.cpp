// The versioned JSON documents: schema fields, content and determinism.
#include "sailcone/output/json_output.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/equilibria/bifurcation.hpp"

namespace sailcone::output {
namespace {

using nlohmann::json;

TEST(JsonOutput, EquilibriaDocumentHasTheRequiredFields) {
  const auto doc = equilibria_document(config::default_case(), analyze_spin(config::default_case(), -1.036));
  EXPECT_EQ(doc["schema"], "sailcone.equilibria");
  EXPECT_EQ(doc["schema_version"], schema_version);
  ASSERT_EQ(doc["equilibria"].size(), 6u);
  for (const auto& e : doc["equilibria"]) {
    for (const char* key : {"type", "cos_beta_sign", "beta", "phi", "n_L", "margins", "stable", "verdict", "method"}) {
      EXPECT_TRUE(e.contains(key)) << key;
    }
    EXPECT_EQ(e["n_L"].size(), 3u);
    EXPECT_EQ(e["margins"].size(), 2u);
  }
  // Sec. V.B: III.A.2+ at beta = 0.524 is unstable, with margin 63a negative.
  const auto& a2 = doc["equilibria"][3];
  EXPECT_EQ(a2["type"], "III.A.2");
  EXPECT_NEAR(a2["beta"].get<double>(), 0.524, 1e-9);
  EXPECT_LT(a2["margins"]["63a"].get<double>(), 0.0);
  EXPECT_FALSE(a2["stable"].get<bool>());
}

TEST(JsonOutput, ParamsDocumentCarriesUnitsAndSource) {
  const auto doc = params_document(config::default_case());
  EXPECT_EQ(doc["schema"], "sailcone.params");
  EXPECT_EQ(doc["case"]["coefficient_source"], "physical");
  EXPECT_EQ(doc["derived"]["tau_am"]["unit"], "N m");
  EXPECT_EQ(doc["derived"]["orbit_rate"]["unit"], "rad/s");
}

TEST(JsonOutput, BifurcationDocumentParsesAndIsDeterministic) {
  const Case c = config::default_case();
  const auto grid = equilibria::spin_ratio_grid(-3.0, 3.0, 201);
  BifurcationOptions o;
  o.spin_ratio_min = -3.0;
  o.spin_ratio_max = 3.0;
  o.points = 201;
  const BifurcationResult r = bifurcation(c, o);
  ASSERT_EQ(r.spin_ratios, grid);
  std::ostringstream a, b;
  write_bifurcation_document(a, c, r);
  write_bifurcation_document(b, c, r);
  EXPECT_EQ(a.str(), b.str());
  const json doc = json::parse(a.str());
  EXPECT_EQ(doc["schema"], "sailcone.bifurcation");
  EXPECT_EQ(doc["spins"].size(), grid.size());
  EXPECT_EQ(doc["branches"].size(), 8u);
  EXPECT_NEAR(doc["only_type_I_above_spin_ratio"].get<double>(), 0.72, 1e-9);
  // Round-trip exact numbers: the grid values read back bit for bit.
  for (std::size_t i = 0; i < grid.size(); ++i) {
    EXPECT_EQ(doc["spins"][i]["spin_ratio"].get<double>(), grid[i]);
    EXPECT_EQ(doc["spins"][i]["count"].get<std::size_t>(), doc["spins"][i]["equilibria"].size());
  }
  EXPECT_EQ(doc["spins"][100]["spin_ratio"].get<double>(), 0.0);
  EXPECT_EQ(doc["spins"][100]["count"].get<int>(), 6);
  EXPECT_EQ(doc["branches"][0]["birth_spin_ratio"].get<double>(),
            doc["branches"][0]["spin_ratio_interval"][1].get<double>());
}

TEST(JsonOutput, NonFiniteNumbersFailTheRunNamingTheirPath) {
  // JSON would write NaN as null where a number belongs; deliberate nulls pass.
  ojson doc = {{"a", {{"b", ojson::array({1.0, std::numeric_limits<double>::quiet_NaN()})}}}, {"never", nullptr}};
  try {
    check_finite(doc, "metrics.json");
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("metrics.json: a.b[1] is nan, not a finite number", 0), 0u) << e.what();
  }
  doc["a"]["b"][1] = -std::numeric_limits<double>::infinity();
  EXPECT_THROW(check_finite(doc, "x"), std::runtime_error);
  doc["a"]["b"][1] = 2.0;
  EXPECT_EQ(document_text(doc, "x"), doc.dump(2) + "\n");
  // Text that is not UTF-8 fails the same way, before a byte is written.
  doc["a"]["name"] = "t\xff";
  try {
    (void)document_text(doc, "summary.json");
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "summary.json: a.name is not UTF-8 text");
  }
}

TEST(JsonOutput, BifurcationSizeEstimateIsCloseToTheDocument) {
  // The estimate decides whether a run may start writing: within 15 % of the real size.
  const auto c = config::default_case();
  BifurcationOptions o;
  o.points = 5001;
  const BifurcationResult r = bifurcation(c, o);
  std::ostringstream out;
  write_bifurcation_document(out, c, r);
  const double real = static_cast<double>(out.str().size());
  const double estimate = static_cast<double>(estimate_bifurcation_document_bytes(c, r));
  EXPECT_GT(estimate, real);
  EXPECT_LT(estimate, 1.15 * real + 70000.0);
}

}  // namespace
}  // namespace sailcone::output
