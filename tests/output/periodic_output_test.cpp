// The sailcone.periodic document, its CSV and its summary, from a hand-made analysis.
#include "sailcone/output/periodic_output.hpp"

#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/simulation_config.hpp"

namespace sailcone::output {
namespace {

PeriodicAnalysis one_response() {
  PeriodicAnalysis a;
  a.period = 5926.4;
  a.autonomous = false;
  PeriodicResponse r;
  r.orbit.termination = periodic::Termination::converged;
  r.orbit.period = a.period;
  r.orbit.multipliers = {{0.4, 0.2}, {0.4, -0.2}, {0.01, 0.0}};
  r.orbit.max_multiplier_modulus = std::abs(std::complex<double>(0.4, 0.2));
  r.orbit.verdict = equilibria::Verdict::stable;
  r.orbit.newton_residual = 1e-13;
  r.orbit.iterations = 3;
  r.orbit.nodes.push_back({Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 0.0});
  r.continues = "III.A.2+";
  r.continues_n_L = Eigen::Vector3d::UnitZ();
  r.found_from = {"equilibrium III.A.2+ of the unperturbed case, continued", "simulation end state"};
  r.reference_L = Eigen::Vector3d::UnitZ();
  r.reference_source = "test";
  for (int i = 0; i < 4; ++i)
    r.samples.push_back({i * 10.0, 0.1 * i, 0.0, Eigen::Vector3d(0.0, 0.1 * i, 1.0).normalized(), 0.1 * i});
  r.pointing_error_mean = 0.15;
  r.pointing_error_max = 0.3;
  r.pointing_error_peak_to_peak = 0.3;
  a.responses.push_back(r);
  a.lost.push_back({"I.B", -Eigen::Vector3d::UnitZ(), 0.25, "Newton failed"});
  return a;
}

TEST(PeriodicOutput, DocumentHasTheFieldsTheIssueNames) {
  const auto spec = config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) +
                                                 "/analysis/fig8-robust-sun-offset-spin-error.json");
  const auto doc = nlohmann::json::parse(document_text(periodic_document(spec, one_response(), {}), "periodic.json"));
  EXPECT_EQ(doc["schema"], "sailcone.periodic");
  const auto& r = doc["periodic_orbits"][0];
  for (const char* key :
       {"period", "continues", "pointing_error_mean_deg", "pointing_error_max_deg", "pointing_error_peak_to_peak_deg",
        "floquet_multipliers", "stable", "verdict", "newton_residual", "samples"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  EXPECT_EQ(r["continues"], "III.A.2+");
  EXPECT_EQ(r["verdict"], "stable");
  EXPECT_TRUE(r["stable"].get<bool>());
  EXPECT_EQ(r["floquet_multipliers"][1], nlohmann::json::array({0.4, -0.2}));
  EXPECT_NEAR(r["pointing_error_max_deg"].get<double>(), 0.3 * 180.0 / 3.141592653589793, 1e-12);
  for (const char* key : {"t", "beta", "phi", "n_L"}) EXPECT_EQ(r["samples"][key].size(), 4u) << key;
  EXPECT_EQ(doc["lost"][0]["continues"], "I.B");
  EXPECT_EQ(doc["lost"][0]["lost_at_perturbation"], 0.25);
}

TEST(PeriodicOutput, CsvHasOneRowPerSampleAndTheTextNamesTheSettledResponse) {
  std::ostringstream csv;
  write_periodic_csv(csv, one_response());
  const std::string rows = csv.str();
  EXPECT_EQ(rows.rfind("response,t_s,beta_rad,phi_rad,n_r,n_v,n_o,pointing_error_deg\n", 0), 0u);
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 5);
  const std::string text = periodic_text(one_response());
  EXPECT_NE(text.find("1 found, 1 lost"), std::string::npos) << text;
  EXPECT_NE(text.find("(the simulation settles here)"), std::string::npos) << text;
  EXPECT_NE(text.find("lost: I.B at perturbation 0.2500"), std::string::npos) << text;
}

TEST(PeriodicOutput, TheTextGivesALongIdWhole) {
  // Issue 31 item 9: "equilibrium at beta = 1.3618, phi = -1.4067 rad" was cut to "equilibrium at
  // bet"; the column is now as wide as its longest entry, and the numbers stay aligned.
  PeriodicAnalysis a = one_response();
  PeriodicResponse r = a.responses.front();
  r.continues = "equilibrium at beta = 1.3618, phi = -1.4067 rad";
  a.responses.push_back(r);
  const std::string text = periodic_text(a);
  EXPECT_NE(text.find("1  equilibrium at beta = 1.3618, phi = -1.4067 rad   "), std::string::npos) << text;
  const auto col = [&](const std::string& id) {
    return text.find("8.5944", text.find(id)) - text.rfind('\n', text.find(id));
  };
  EXPECT_EQ(col("0  III.A.2+"), col("1  equilibrium at beta"));
}

}  // namespace
}  // namespace sailcone::output
