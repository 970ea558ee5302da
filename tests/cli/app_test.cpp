// The command line: help and version, the three commands, and bad input (exit status 2,
// a one-line message naming the flag or key, nothing written).
#include "sailcone/cli/app.hpp"
#include "sailcone/cli/output_set.hpp"
#include "sailcone/plot/gnuplot.hpp"
#include "support/cli_call.hpp"
#include "support/sanitizer_scale.hpp"
#include "support/temp_dir.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace sailcone::cli {
namespace {

namespace fs = std::filesystem;

using Result = test::CliResult;
Result call(const std::vector<std::string>& args) {
  return test::call_cli(args);
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("sailcone_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(Cli, HelpAndVersion) {
  EXPECT_EQ(call({"--help"}).code, 0);
  EXPECT_NE(call({"--help"}).out.find("bifurcation"), std::string::npos);
  EXPECT_EQ(call({"--version"}).code, 0);
  for (const char* sub : {"params", "equilibria", "bifurcation"}) {
    const auto r = call({sub, "--help"});
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("--config"), std::string::npos) << sub;
  }
  EXPECT_EQ(call({}).code, 2);              // a subcommand is required
  EXPECT_EQ(call({"frobnicate"}).code, 2);  // unknown subcommand
}

TEST_F(Cli, OneFlagReadsTheSameInEveryHelp) {
  // Issue 31 item 10: --damping-gain's default was shown in two commands of four, --out's in
  // two styles ("DIR=out" and words), positionals as "FILE FILE REQUIRED", and verify's spin
  // range without the default bifurcation states.
  std::map<std::string, std::set<std::string>> lines;  // flag -> the help lines it has
  for (const char* sub : {"params", "equilibria", "bifurcation", "verify", "min-gain", "simulate", "trade", "periodic",
                          "continue", "min-damping", "init", "report", "season", "linearize", "root-locus"}) {
    const auto r = call({sub, "--help"});
    ASSERT_EQ(r.code, 0) << sub;
    EXPECT_EQ(r.out.find("FILE FILE"), std::string::npos) << sub << ":\n" << r.out;
    EXPECT_EQ(r.out.find("DIR="), std::string::npos) << sub << ":\n" << r.out;
    std::istringstream in(r.out);
    for (std::string line; std::getline(in, line);) {
      const auto at = line.find("--damping-gain ");
      if (at != std::string::npos) lines["--damping-gain"].insert(line.substr(at));
    }
  }
  ASSERT_EQ(lines["--damping-gain"].size(), 1u) << "different --damping-gain lines";
  EXPECT_NE(lines["--damping-gain"].begin()->find("(default 3e-3"), std::string::npos);
  EXPECT_NE(call({"verify", "--help"}).out.find("(default: -H"), std::string::npos);
}

TEST_F(Cli, ParamsAndEquilibriaJson) {
  const auto p = call({"params", "--json"});
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(nlohmann::json::parse(p.out)["schema"], "sailcone.params");
  const auto e = call({"equilibria", "--spin", "-1.036", "--json"});
  ASSERT_EQ(e.code, 0) << e.err;
  const auto doc = nlohmann::json::parse(e.out);
  EXPECT_EQ(doc["count"], 6);
  const auto t = call({"equilibria", "--spin", "1.5"});
  EXPECT_NE(t.out.find("I.A"), std::string::npos);
  EXPECT_NE(t.out.find("stable"), std::string::npos);
}

TEST_F(Cli, BifurcationWritesJsonPngSvg) {
  const auto out = dir / "run";
  const auto r = call({"bifurcation", "--points", "401", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"bifurcation.json", "bifurcation.png", "bifurcation.svg"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream in(out / "bifurcation.json");
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["grid"]["points"], 401);
  EXPECT_EQ(doc["grid"]["spin_ratio_min"], -3.0);  // default: covers every branch end
}

struct BadFlags {
  std::string name;
  std::vector<std::string> args;
  std::string message;  // the whole error line, without "sailcone: error: "
};

void PrintTo(const BadFlags& c, std::ostream* os) {
  *os << c.name;
}

class CliBad : public Cli, public ::testing::WithParamInterface<BadFlags> {};

TEST_P(CliBad, ExitsTwoWithOneLineAndWritesNothing) {
  const auto out = dir / "never";
  std::vector<std::string> args = GetParam().args;
  for (auto& a : args) {
    if (a == "@OUT") a = out.string();
    if (a == "@DIR") a = dir.string();
  }
  const auto r = call(args);
  EXPECT_EQ(r.code, 2);
  if (!GetParam().message.empty()) {
    EXPECT_EQ(r.err, fmt::format("sailcone: error: {}\n", GetParam().message));
  }
  EXPECT_FALSE(fs::exists(out));
}

const BadFlags bad_flags[] = {
    {"min_ge_max",
     {"bifurcation", "--spin-min", "1", "--spin-max", "1", "--out", "@OUT"},
     "--spin-min: must be < --spin-max, got --spin-min 1 and --spin-max 1"},
    {"points_one",
     {"bifurcation", "--points", "1", "--out", "@OUT"},
     "--points: must be an integer in [2, 10000000], got '1'"},
    {"points_huge",
     {"bifurcation", "--points", "10000001", "--out", "@OUT"},
     "--points: must be an integer in [2, 10000000], got '10000001'"},
    {"points_text",
     {"bifurcation", "--points", "many", "--out", "@OUT"},
     "--points: must be an integer in [2, 10000000], got 'many'"},
    {"points_negative",
     {"bifurcation", "--points", "-5", "--out", "@OUT"},
     "--points: must be an integer in [2, 10000000], got '-5'"},
    {"spin_nan",
     {"bifurcation", "--spin-min", "nan", "--out", "@OUT"},
     "--spin-min: must be a finite number (omega_no/omega_o), got 'nan'"},
    {"spin_inf",
     {"bifurcation", "--spin-max", "inf", "--out", "@OUT"},
     "--spin-max: must be a finite number (omega_no/omega_o), got 'inf'"},
    {"y_axis",
     {"bifurcation", "--y", "sin_beta", "--out", "@OUT"},
     "--y: must be one of cos_beta, beta, got 'sin_beta'"},
    {"missing_config",
     {"bifurcation", "--config", "/nonexistent/c.json", "--out", "@OUT"},
     "--config: cannot read '/nonexistent/c.json': no such file"},
    {"config_is_dir", {"bifurcation", "--config", "@DIR", "--out", "@OUT"}, ""},
    {"eq_spin_text",
     {"equilibria", "--spin", "fast"},
     "--spin: must be a finite number (omega_no/omega_o), got 'fast'"},
    {"eq_no_spin", {"equilibria"}, ""},
    {"unknown_flag", {"bifurcation", "--pionts", "5"}, ""},
    {"mg_both_gains",
     {"min-gain", "--target", "III.A.2", "--beta", "0.524", "--gain", "1", "--gain-kp", "1"},
     "--gain: give the gain once, as --gain (k_n [N m/rad]) or --gain-kp (k_p [N m]), not both"},
    {"mg_negative_gain",
     {"min-gain", "--target", "III.A.2", "--beta", "0.524", "--gain", "-1"},
     "--gain: must be >= 0 [N m/rad], got -1"},
    {"mg_bad_type", {"min-gain", "--target", "III.A.3", "--beta", "0.524"}, ""},
    {"mg_not_equilibrium",
     {"min-gain", "--beta", "1.0", "--phi", "0.3"},
     "--phi: (beta, phi) = (1, 0.3) is not an equilibrium at any spin: Fig. 3 needs cos phi sin phi = 0 (phi in {0, pi, +-pi/2})"},
    {"mg_tol_without_file",
     {"min-gain", "--target", "III.A.2", "--beta", "0.524", "--pointing-tol", "5"},
     "--uncertainty: give both --uncertainty FILE and --pointing-tol DEG"},
    {"mg_missing_unc",
     {"min-gain", "--target", "III.A.2", "--beta", "0.524", "--pointing-tol", "5", "--uncertainty", "/nonexistent.json",
      "--out", "@OUT"},
     "--uncertainty: cannot read '/nonexistent.json': no such file"},
    {"mg_tol_range",
     {"min-gain", "--target", "III.A.2", "--beta", "0.524", "--pointing-tol", "200", "--uncertainty",
      "/nonexistent.json"},
     "--pointing-tol: must be in (0, 180) deg, got 200"},
    {"mg_unique_half",
     {"min-gain", "--target", "III.A.2", "--beta", "0.524", "--unique-min", "1e-6"},
     "--unique-min: give both --unique-min and --unique-max (k_n [N m/rad])"},
    {"damping_zero",
     {"bifurcation", "--damping-gain", "0", "--out", "@OUT"},
     "--damping-gain: must be > 0 [N m s/rad], got 0"},
    {"damping_text",
     {"equilibria", "--spin", "1", "--damping-gain", "x"},
     "--damping-gain: must be a finite number (N m s/rad), got 'x'"},
    {"verify_points",
     {"bifurcation", "--verify", "--points", "200000", "--out", "@OUT"},
     "--points: with --verify must be an integer in [2, 100001], got '200000'"},
    {"verify_random_zero", {"verify", "--random", "0"}, "--random: must be an integer in [1, 1000000], got '0'"},
    // Found by the CLI fuzz target: a flag of the other mode was silently ignored.
    {"verify_seed_without_random",
     {"verify", "--seed", "3", "--points", "3"},
     "--seed: applies only with --random, got '3'"},
    {"verify_spins_without_random",
     {"verify", "--random-spins", "2"},
     "--random-spins: applies only with --random, got '2'"},
    {"verify_grid_with_random",
     {"verify", "--random", "2", "--spin-min", "1"},
     "--spin-min: applies only to the grid, not with --random, got '1'"},
    {"verify_seed_text",
     {"verify", "--random", "3", "--seed", "abc"},
     "--seed: must be an integer in [0, 9223372036854775807], got 'abc'"},
};
INSTANTIATE_TEST_SUITE_P(Catalogue, CliBad, ::testing::ValuesIn(bad_flags),
                         [](const auto& info) { return info.param.name; });

TEST_F(Cli, VerifyNearABranchEndCountsMarginalNotDisagreement) {
  // Issue 13 item 10: two roots 1.5e-3 rad apart next to I.B were reported as missing.
  const auto r = call({"verify", "--spin-min", "0.246106", "--spin-max", "0.3", "--points", "2", "--json"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["totals"]["closed_form_only"], 0);
  EXPECT_EQ(doc["totals"]["marginal"], 1);
  EXPECT_TRUE(doc["all_agree"].get<bool>());
}

TEST_F(Cli, VerifyAgreesOnThePaperExampleAndOnRandomSets) {
  const auto grid = call({"verify", "--points", "401"});
  EXPECT_EQ(grid.code, 0) << grid.out << grid.err;
  EXPECT_NE(grid.out.find("verification: all agree"), std::string::npos);
  const auto rnd = call({"verify", "--random", "40", "--seed", "3", "--json"});
  ASSERT_EQ(rnd.code, 0) << rnd.err;
  const auto doc = nlohmann::json::parse(rnd.out);
  EXPECT_EQ(doc["schema"], "sailcone.verification");
  EXPECT_EQ(doc["totals"]["spins"], 160);
  EXPECT_EQ(doc["totals"]["disagreements"], 0);
  EXPECT_TRUE(doc["all_agree"].get<bool>());
}

TEST_F(Cli, EquilibriaVerifyAddsNumericalVerdicts) {
  const auto r = call({"equilibria", "--spin", "-1.036", "--verify", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_TRUE(doc["agree"].get<bool>());
  for (const auto& e : doc["equilibria"]) {
    EXPECT_EQ(e["numerical"]["hessian"]["verdict"], e["verdict"]);
    EXPECT_EQ(e["numerical"]["eigenvalues"]["verdict"], e["verdict"]);
  }
}

TEST_F(Cli, AntiSunUsesTheNumericalEngine) {
  const auto cfg = dir / "anti.json";
  nlohmann::json j = nlohmann::json::parse(R"({"sun_direction": "anti_orbit_normal",
      "coefficients": {"tau_am": 1.2e-5, "tau_sm": 9.4e-6, "inertia_normal": 11.3,
                       "inertia_transverse": 5.7, "orbit_rate": 1.06e-3}})");
  std::ofstream(cfg) << j.dump();
  const auto e = call({"equilibria", "--config", cfg.string(), "--spin", "-1.0", "--json"});
  ASSERT_EQ(e.code, 0) << e.err;
  const auto doc = nlohmann::json::parse(e.out);
  EXPECT_FALSE(doc["method"]["closed_form_applicable"].get<bool>());
  for (const auto& x : doc["equilibria"]) EXPECT_EQ(x["method"], "numerical");
  const auto v = call({"verify", "--config", cfg.string(), "--points", "101"});
  EXPECT_EQ(v.code, 0) << v.out;
  const auto b = call({"bifurcation", "--config", cfg.string(), "--points", "101", "--out", (dir / "anti").string()});
  ASSERT_EQ(b.code, 0) << b.err;
  std::ifstream in(dir / "anti" / "bifurcation.json");
  const auto bd = nlohmann::json::parse(in);
  EXPECT_TRUE(bd["branches"].is_null());  // closed-form results are not given
  EXPECT_EQ(bd["spins"][0]["equilibria"][0]["method"], "numerical");
  EXPECT_TRUE(fs::exists(dir / "anti" / "bifurcation.png"));
}

TEST_F(Cli, BifurcationVerifyWritesNumericalVerdicts) {
  const auto out = dir / "v";
  const auto r = call({"bifurcation", "--points", "201", "--verify", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out / "bifurcation.json");
  const auto doc = nlohmann::json::parse(in);
  EXPECT_TRUE(doc["verification"]["all_agree"].get<bool>());
  EXPECT_TRUE(doc["spins"][0]["equilibria"][0].contains("numerical"));
}

TEST_F(Cli, MinGainForTheOrbitRaisingEquilibrium) {
  const auto out = dir / "mg";
  const auto unc = dir / "unc.json";
  std::ofstream(unc) << R"({"tau_am": {"relative": 0.3}, "tau_sm": {"relative": 0.2},
      "inertia_normal": {"relative": 0.003}, "inertia_transverse": {"relative": 0.003},
      "orbit_rate": {"relative": 0.005}, "spin": {"relative": 0.05}})";
  const auto r = call({"min-gain", "--target", "III.A.2", "--beta", "0.524", "--gain", "1e-4", "--json",
                       "--uncertainty", unc.string(), "--pointing-tol", "5", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["schema"], "sailcone.min_gain");
  EXPECT_NE(doc["gain_convention"].get<std::string>().find("k_n"), std::string::npos);
  EXPECT_NEAR(doc["k_min"]["value"].get<double>(), 3.816029e-6, 1e-11);
  EXPECT_EQ(doc["k_min"]["closed_form"]["binding_condition"], "63a");
  EXPECT_TRUE(doc["k_min"]["agree"].get<bool>());
  EXPECT_TRUE(doc["global_picture"]["target_stable"].get<bool>());
  EXPECT_FALSE(doc["global_picture"]["target_only_stable"].get<bool>());
  EXPECT_GE(doc["global_picture"]["other_stable_equilibria"].size(), 1u);
  EXPECT_TRUE(doc["robust"]["confirmation"]["confirmed"].get<bool>());
  EXPECT_GE(doc["robust"]["gain"].get<double>(), doc["k_min"]["value"].get<double>());
  for (const char* f : {"min_gain.json", "min_gain_branches.json", "min_gain_spin.png", "min_gain_spin.svg",
                        "min_gain_cone.png", "min_gain_cone.svg"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  // The other gain name is accepted only explicitly, and converted (k_n = 2 k_p).
  const auto kp = call({"min-gain", "--target", "III.A.2", "--beta", "0.524", "--gain-kp", "5e-5", "--json"});
  ASSERT_EQ(kp.code, 0) << kp.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(kp.out)["global_picture"]["gain"].get<double>(), 1e-4);
}

TEST_F(Cli, SimulateWritesSeriesMetricsAndPlots) {
  const auto out = dir / "sim";
  const auto r = call({"simulate", std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig6-orbit-raiser-unstable.json",
                       "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"trajectory.csv", "trajectory.json", "metrics.json", "path.png", "path.svg",
                        "pointing_error.png", "pointing_error.svg", "torques.png", "torques.svg"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream in(out / "metrics.json");
  const auto m = nlohmann::json::parse(in);
  EXPECT_EQ(m["schema"], "sailcone.simulation_metrics");
  EXPECT_EQ(m["reached"]["equilibrium"], "III.A.1-");  // Fig. 6
  EXPECT_NEAR(m["final_beta"].get<double>(), 2.06, 0.01);
  std::ifstream csv(out / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_orbits,beta_rad,phi_rad,n_r,n_v,n_o,omega_n_rad_s,tau_aero_r_Nm", 0), 0u);
  EXPECT_EQ(call({"simulate", "/nonexistent.json", "--out", (dir / "never").string()}).code, 2);
  EXPECT_FALSE(fs::exists(dir / "never"));
}

TEST_F(Cli, PeriodicFindsFig8sResponseAndWritesItsSet) {
  // Issue 12: `sailcone periodic FILE [--json] [--out DIR] [--force]`, schema sailcone.periodic.
  const std::string cfg = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json";
  const auto out = dir / "periodic";
  const auto r = call({"periodic", cfg, "--json", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["schema"], "sailcone.periodic");
  bool settled = false;
  for (const auto& o : doc["periodic_orbits"]) {
    for (const char* key :
         {"period", "continues", "pointing_error_mean_deg", "pointing_error_max_deg", "pointing_error_peak_to_peak_deg",
          "floquet_multipliers", "stable", "verdict", "newton_residual", "samples"}) {
      EXPECT_TRUE(o.contains(key)) << key;
    }
    for (const char* key : {"t", "beta", "phi", "n_L"}) EXPECT_EQ(o["samples"][key].size(), 360u) << key;
    if (o["continues"] == "III.A.2+") {
      settled = true;
      EXPECT_TRUE(o["stable"].get<bool>());
      EXPECT_NEAR(o["pointing_error_mean_deg"].get<double>(), 4.167, 0.01);
    }
  }
  EXPECT_TRUE(settled);
  for (const char* f : {"periodic.json", "periodic.csv", "periodic_path.png", "periodic_path.svg", "periodic_error.png",
                        "periodic_error.svg", "manifest.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  // The same directory again needs --force; nothing changes without it.
  const auto again = call({"periodic", cfg, "--out", out.string()});
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("pass --force"), std::string::npos) << again.err;
}

TEST_F(Cli, AContinuationAlongWhichNothingMovesIsNotPlottedOnItsRoundOff) {
  // Issue 31 item 2: Fig. 7 rotated -6 deg has a mean error constant to 1e-10 along k_d; the
  // axis autoscaled onto the noise and every tick read "99.0208". The x label was the raw key.
  const std::string out = (dir / "flat").string();
  const auto r =
      call({"continue", std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-misaligned-minus-6deg.json", "--parameter",
            "simulation.controls.damping_gain", "--from", "3e-3", "--to", "5e-4", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(std::filesystem::path(out) / "continuation.svg");
  std::ostringstream svg;
  svg << in.rdbuf();
  EXPECT_EQ(svg.str().find("99.0208"), std::string::npos) << "the ticks are on the round-off";
  EXPECT_NE(svg.str().find("damping_gain [N m s/rad]"), std::string::npos) << "the x label has no unit";
}

TEST_F(Cli, ContinueLocatesAHopfPointAndWritesTheDiagram) {
  SAILCONE_RELEASE_ONLY(
      "the Hopf location in Continuation.* and the command's outputs in Cli.ContinueInTwoParametersFollowsTheHopfPoint");
  // Issue 12: `sailcone continue FILE --parameter KEY.PATH --from A --to B`, schema
  // sailcone.continuation. Fig. 7's case with the control torque rotated -6 deg, k_d lowered.
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["simulation"]["imperfections"] = {{"misalign_rotation_deg", -6.0}};
  const auto cfg = dir / "misaligned.json";
  std::ofstream(cfg) << j.dump();
  const auto out = dir / "continuation";
  const auto r = call({"continue", cfg.string(), "--parameter", "simulation.controls.damping_gain", "--from", "3e-3",
                       "--to", "5e-4", "--json", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["schema"], "sailcone.continuation");
  ASSERT_EQ(doc["bifurcations"].size(), 1u);
  EXPECT_EQ(doc["bifurcations"][0]["type"], "hopf");
  EXPECT_NEAR(doc["bifurcations"][0]["parameter"].get<double>(), 1.778e-3, 1e-5);
  for (const auto& p : doc["points"]) {
    for (const char* key : {"parameter", "pointing_error_mean_deg", "floquet_multipliers", "verdict"}) {
      EXPECT_TRUE(p.contains(key)) << key;
    }
  }
  for (const char* f :
       {"continuation.json", "continuation.csv", "continuation.png", "continuation.svg", "manifest.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  // Issue 31 item 2: the diagram has the pointing error's min-max band over each period and a
  // second panel with the largest |mu| against the parameter, the boundary |mu| = 1 drawn.
  std::ifstream svg_in(out / "continuation.svg");
  std::ostringstream svg;
  svg << svg_in.rdbuf();
  for (const char* text : {"min–max over one period", "largest |μ| (Floquet)", "|μ| = 1: stable below", "largest |μ|"})
    EXPECT_NE(svg.str().find(text), std::string::npos) << text;
  const auto bad = call({"continue", cfg.string(), "--parameter", "simulation.controls.dampng_gain", "--from", "1",
                         "--to", "2", "--out", (dir / "never").string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "sailcone: error: simulation.controls.dampng_gain: unknown key; did you mean 'damping_gain'?\n");
  EXPECT_FALSE(fs::exists(dir / "never"));
  // Issue 27 item 1: --start picks the response; one that is not there is refused (exit 2)
  // naming the flag, with the list, and nothing is written.
  const auto start = call({"continue", cfg.string(), "--parameter", "simulation.controls.damping_gain", "--from",
                           "3e-3", "--to", "1e-2", "--max-points", "2", "--start", "III.A.2+", "--json"});
  ASSERT_EQ(start.code, 0) << start.err;
  EXPECT_LT(nlohmann::json::parse(start.out)["points"][0]["pointing_error_mean_deg"].get<double>(), 1e-6);
  const auto wrong = call({"continue", cfg.string(), "--parameter", "simulation.controls.damping_gain", "--from",
                           "3e-3", "--to", "1e-2", "--start", "IV", "--out", (dir / "never").string()});
  EXPECT_EQ(wrong.code, 2);
  EXPECT_EQ(
      wrong.err.rfind("sailcone: error: --start: no response 'IV' at simulation.controls.damping_gain = 0.003", 0), 0u)
      << wrong.err;
  EXPECT_FALSE(fs::exists(dir / "never"));
}

TEST_F(Cli, ContinueAllBranchesTracesFig4AndRefusesTheForcedCase) {
  // Issue 27 item 2: `continue --all-branches`, schema sailcone.equilibrium_branches, files
  // all_branches.{json,csv,png,svg}. Fig. 5's plant in the spin from -3 to 1.5: from I.A and
  // I.B it reaches I.A, I.B, III.A.1, III.A.2 and the closed loop of III.B (Fig. 4).
  const std::string cfg = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig5-type-IA-acquisition.json";
  const auto out = dir / "all";
  const auto r = call({"continue", cfg, "--parameter", "simulation.initial.spin_ratio", "--from", "-3", "--to", "1.5",
                       "--all-branches", "--json", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["schema"], "sailcone.equilibrium_branches");
  EXPECT_EQ(doc["branches"].size(), 5u);
  std::map<std::string, int> kinds;
  for (const auto& e : doc["events"]) ++kinds[e["type"].get<std::string>()];
  EXPECT_EQ(kinds["border_collision"], 4);  // (31a-d): III.A leaves the kink n.v = 0
  EXPECT_EQ(kinds["branch_point"], 2);      // (31e, f): III.B, on the kink
  EXPECT_EQ(kinds["border_crossing"], 3);
  EXPECT_EQ(kinds["nonsmooth_fold"], 1);
  for (const auto& b : doc["branches"]) {
    for (const char* key : {"label", "sliding_on", "stop_reason", "points"}) EXPECT_TRUE(b.contains(key)) << key;
    for (const char* key : {"parameter", "n_L", "beta", "phi", "id", "verdict", "max_real_part", "min_hessian_N_m"})
      EXPECT_TRUE(b["points"][0].contains(key)) << key;
  }
  for (const char* f :
       {"all_branches.json", "all_branches.csv", "all_branches.png", "all_branches.svg", "manifest.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream svg_in(out / "all_branches.svg");
  std::ostringstream svg;
  svg << svg_in.rdbuf();
  for (const char* text : {"cos β", "BC", "BP", "X, NF", "unstable"})
    EXPECT_NE(svg.str().find(text), std::string::npos) << text;
  // The forced case has no equilibria: refused naming the key, nothing written.
  const std::string fig8 = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json";
  const auto forced = call({"continue", fig8, "--parameter", "simulation.initial.spin_ratio", "--from", "-1.1", "--to",
                            "-1", "--all-branches", "--out", (dir / "never").string()});
  EXPECT_EQ(forced.code, 2);
  EXPECT_NE(forced.err.find("simulation.imperfections.sun_offset_deg"), std::string::npos) << forced.err;
  const auto y = call({"continue", cfg, "--parameter", "simulation.initial.spin_ratio", "--from", "-3", "--to", "1.5",
                       "--all-branches", "--y", "error", "--out", (dir / "never").string()});
  EXPECT_EQ(y.code, 2);
  EXPECT_NE(y.err.find("--y: with --all-branches must be cos_beta or beta, got 'error'"), std::string::npos) << y.err;
  const auto start = call({"continue", cfg, "--parameter", "simulation.initial.spin_ratio", "--from", "-3", "--to",
                           "1.5", "--all-branches", "--start", "III.A.1+", "--out", (dir / "never").string()});
  EXPECT_EQ(start.code, 2);
  EXPECT_NE(start.err.find("--start: no equilibrium 'III.A.1+' at simulation.initial.spin_ratio = -3; the equilibria "
                           "there: "),
            std::string::npos)
      << start.err;
  EXPECT_FALSE(fs::exists(dir / "never"));
}

TEST_F(Cli, ContinueInTwoParametersFollowsTheHopfPoint) {
  // Issue 27 item 4: `continue --parameter K1 --from A --to B --parameter2 K2 --follow hopf`,
  // schema sailcone.bifurcation_curve with points [{p1, p2, type, eigenvalues,
  // lyapunov_coefficient}] and codim2 [{type, p1, p2}].
  const std::string cfg = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-misaligned-minus-6deg.json";
  const auto out = dir / "curve";
  const std::vector<std::string> base{
      "continue", cfg,        "--parameter",  "simulation.controls.damping_gain",
      "--from",   "6e-3",     "--to",         "1e-3",
      "--start",  "III.A.2+", "--parameter2", "simulation.imperfections.misalign_rotation_deg",
      "--from2",  "-7",       "--to2",        "-5"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> v = base;
    v.insert(v.end(), extra.begin(), extra.end());
    return call(v);
  };
  const auto r = with({"--follow", "hopf", "--json", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["schema"], "sailcone.bifurcation_curve");
  ASSERT_GE(doc["points"].size(), 5u);
  for (const char* key : {"p1", "p2", "type", "eigenvalues", "lyapunov_coefficient"})
    EXPECT_TRUE(doc["points"][0].contains(key)) << key;
  EXPECT_TRUE(doc["codim2"].is_array());
  EXPECT_NEAR(doc["start"]["p1"].get<double>(), 3.9226e-3, 1e-6);
  for (const char* f : {"bifurcation_curve.json", "bifurcation_curve.csv", "bifurcation_curve.png",
                        "bifurcation_curve.svg", "manifest.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto fold = with({"--follow", "period_doubling", "--out", (dir / "never").string()});
  EXPECT_EQ(fold.code, 2);
  EXPECT_NE(fold.err.find("period_doubling curves need the forced case (the sun off the normal)"), std::string::npos)
      << fold.err;
  const auto alone = call({"continue", cfg, "--parameter", "simulation.controls.damping_gain", "--from", "6e-3", "--to",
                           "1e-3", "--follow", "hopf"});
  EXPECT_EQ(alone.code, 2);
  EXPECT_NE(alone.err.find("--parameter2: --follow, --from2 and --to2 need it"), std::string::npos) << alone.err;
  const auto half = call({"continue", cfg, "--parameter", "simulation.controls.damping_gain", "--from", "6e-3", "--to",
                          "1e-3", "--parameter2", "simulation.imperfections.misalign_rotation_deg", "--from2", "-8",
                          "--out", (dir / "never").string()});
  EXPECT_EQ(half.code, 2);
  EXPECT_EQ(half.err, "sailcone: error: --to2: give from2 and to2 together (or neither), got only from2 = -8\n");
  EXPECT_FALSE(fs::exists(dir / "never"));
}

TEST_F(Cli, ContinueInTwoParametersFollowsTheNeimarkSackerPointOfTheForcedCase) {
  SAILCONE_RELEASE_ONLY(
      "the façade's curves in BifurcationCurve.TheNeimarkSackerCurveIsTheForcedCasesMinimumDampingBoundary, the "
      "engines in NeimarkSackerCurve.* and CycleFoldCurve.*");
  // `--follow neimark_sacker` with the sun off the normal: the same schema, points with the
  // Floquet multipliers instead of eigenvalues, d as lyapunov_coefficient, and the CSV's columns.
  const std::string cfg = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-rotation-only.json";
  const auto out = dir / "ns";
  const auto r = call({"continue", cfg, "--parameter", "simulation.controls.damping_gain", "--from", "1e-2", "--to",
                       "1e-3", "--parameter2", "simulation.imperfections.misalign_rotation_deg", "--from2", "-6.5",
                       "--to2", "-5.5", "--follow", "neimark_sacker", "--json", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["schema"], "sailcone.bifurcation_curve");
  EXPECT_EQ(doc["follow"], "neimark_sacker");
  ASSERT_GE(doc["points"].size(), 2u);
  for (const char* key : {"p1", "p2", "type", "multipliers", "theta", "lyapunov_coefficient", "criticality"})
    EXPECT_TRUE(doc["points"][0].contains(key)) << key;
  EXPECT_EQ(doc["points"][0]["criticality"], "supercritical");
  EXPECT_NEAR(doc["start"]["p1"].get<double>(), 4.684e-3, 1e-6);
  std::ifstream csv(out / "bifurcation_curve.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "simulation.controls.damping_gain,simulation.imperfections.misalign_rotation_deg,theta_rad,mu_modulus,"
            "lyapunov_coefficient,n_L_r,n_L_v,n_L_o");
  // The autonomous case has none to follow.
  const auto autonomous =
      call({"continue",     std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-misaligned-minus-6deg.json",
            "--parameter",  "simulation.controls.damping_gain",
            "--from",       "6e-3",
            "--to",         "1e-3",
            "--start",      "III.A.2+",
            "--parameter2", "simulation.imperfections.misalign_rotation_deg",
            "--from2",      "-7",
            "--to2",        "-5",
            "--follow",     "neimark_sacker",
            "--out",        (dir / "never").string()});
  EXPECT_EQ(autonomous.code, 2);
  EXPECT_NE(autonomous.err.find("neimark_sacker curves need the forced case"), std::string::npos) << autonomous.err;
  EXPECT_FALSE(fs::exists(dir / "never"));
}

TEST_F(Cli, ContinueInTwoParametersFollowsAFoldOfPeriodicResponses) {
  SAILCONE_RELEASE_ONLY(
      "the façade's curves in BifurcationCurve.TheNeimarkSackerCurveIsTheForcedCasesMinimumDampingBoundary, the "
      "engines in NeimarkSackerCurve.* and CycleFoldCurve.*");
  // `--follow fold` with the sun off the normal: the fold of Fig. 8's response at a spin set
  // point error of 2.2042 followed in (error, sun offset); the points' multipliers (one at +1)
  // and fold coefficients, and the CSV's columns.
  const std::string cfg = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json";
  const auto out = dir / "lpc";
  const auto r = call({"continue", cfg, "--parameter", "simulation.imperfections.spin_setpoint_error", "--from", "2.0",
                       "--to", "2.4", "--parameter2", "simulation.imperfections.sun_offset_deg", "--from2", "39.5",
                       "--to2", "40.5", "--follow", "fold", "--json", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["follow"], "fold");
  EXPECT_EQ(doc["stop_reason"], "one end: reached the parameters' box; the other: reached the parameters' box");
  ASSERT_GE(doc["points"].size(), 3u);
  for (const auto& p : doc["points"]) {
    double nearest = 1e9;
    for (const auto& m : p["multipliers"])
      nearest = std::min(nearest, std::hypot(m[0].get<double>() - 1.0, m[1].get<double>()));
    EXPECT_LT(nearest, 1e-6);
    EXPECT_TRUE(p["fold_coefficient"].is_number());
  }
  EXPECT_NEAR(doc["start"]["p1"].get<double>(), 2.2042, 1e-4);
  std::ifstream csv(out / "bifurcation_curve.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "simulation.imperfections.spin_setpoint_error,simulation.imperfections.sun_offset_deg,fold_coefficient,"
            "n_L_r,n_L_v,n_L_o");
}

TEST_F(Cli, ContinueSwitchesAtAPeriodDoublingAndWritesTheDoubledBranch) {
  SAILCONE_RELEASE_ONLY("the switch itself in PeriodDoublingBranch.*; the command writes what the document holds");
  // `--switch-at-period-doubling` on the shipped case with a period doubling: the document's
  // doubled_branches, the period_orbits column of the CSV (1 and 2), the text's line for the
  // branch, and the diagram; refused with --all-branches before any work.
  const std::string cfg = std::string(SAILCONE_SOURCE_DIR) + "/analysis/period-doubling-slow-spin.json";
  const auto out = dir / "pd";
  const std::vector<std::string> args{"continue", cfg,    "--parameter", "simulation.controls.damping_gain", "--from",
                                      "1e-3",     "--to", "2e-4",        "--switch-at-period-doubling"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> v = args;
    v.insert(v.end(), extra.begin(), extra.end());
    return v;
  };
  const auto r = call(with({"--json", "--out", out.string()}));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["bifurcations"].size(), 1u);
  EXPECT_EQ(doc["bifurcations"][0]["type"], "period_doubling");
  EXPECT_LT(doc["bifurcations"][0]["period_doubling_coefficient"].get<double>(), 0.0);
  ASSERT_EQ(doc["doubled_branches"].size(), 1u);
  const auto& d = doc["doubled_branches"][0];
  EXPECT_EQ(d["bifurcation"], 0);
  EXPECT_EQ(d["subharmonic"], 2);
  ASSERT_GE(d["points"].size(), 3u);
  std::ifstream csv(out / "continuation.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "period_orbits");
  std::size_t doubled_rows = 0, rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    if (line.substr(line.rfind(',') + 1) == "2") ++doubled_rows;
  }
  EXPECT_EQ(doubled_rows, d["points"].size());
  EXPECT_EQ(rows, doc["points"].size() + doubled_rows);
  EXPECT_TRUE(fs::exists(out / "continuation.png"));
  const auto text = call(args);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("subcritical: period-doubling coefficient c = "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("branch of period 2 T from the period doubling at 0.0007141"), std::string::npos) << text.out;
  const auto refused = call(with({"--all-branches"}));
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("--switch-at-period-doubling"), std::string::npos) << refused.err;
}

TEST_F(Cli, MinDampingGivesTheBoundaryAndRefusesBadRangesBeforeWriting) {
  // `sailcone min-damping FILE --rotation-from A --rotation-to B --points N`: schema
  // sailcone.min_damping, one point per rotation; k_min on the (rotation, k_d) boundary.
  const std::string cfg = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json";
  const auto out = dir / "min_damping";
  const auto r = call({"min-damping", cfg, "--gain-to", "1e-2", "--gain-from", "1e-4", "--rotation-from", "-6",
                       "--rotation-to", "0", "--points", "2", "--json", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["schema"], "sailcone.min_damping");
  ASSERT_EQ(doc["points"].size(), 2u);
  EXPECT_DOUBLE_EQ(doc["points"][0]["misalign_rotation_deg"].get<double>(), -6.0);
  EXPECT_EQ(doc["points"][0]["status"], "located");
  EXPECT_EQ(doc["points"][0]["loss"], "hopf");
  // The Hopf point of the -6 deg target (tests/api/min_damping_test.cpp checks it against the
  // linearization's eigenvalues to 3e-9).
  EXPECT_NEAR(doc["points"][0]["damping_gain_min"].get<double>(), 3.9226e-3, 1e-6);
  EXPECT_EQ(doc["points"][1]["status"], "stable_over_range");
  EXPECT_TRUE(doc["points"][1]["damping_gain_min"].is_null());
  for (const char* f : {"min_damping.json", "min_damping.csv", "min_damping.png", "min_damping.svg", "manifest.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream csv(out / "min_damping.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "misalign_rotation_deg,damping_gain_min_N_m_s_per_rad,status,loss,max_multiplier_at_top");
  const auto bad =
      call({"min-damping", cfg, "--gain-from", "2e-2", "--gain-to", "1e-2", "--out", (dir / "never").string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "sailcone: error: --gain-from: must be below --gain-to (0.01), got 0.02\n");
  // Only --gain-from, above the default top (10 x the config's 3e-3): refused before writing.
  const auto above = call({"min-damping", cfg, "--gain-from", "0.05", "--out", (dir / "never").string()});
  EXPECT_EQ(above.code, 2);
  EXPECT_EQ(above.err, "sailcone: error: --gain-from: must be below the top of the range (0.03 N m s/rad), got 0.05\n");
  const auto half = call({"min-damping", cfg, "--rotation-from", "-6", "--out", (dir / "never").string()});
  EXPECT_EQ(half.code, 2);
  EXPECT_EQ(half.err, "sailcone: error: --rotation-from/--rotation-to: give both for a boundary, or neither\n");
  EXPECT_FALSE(fs::exists(dir / "never"));
  // min-gain: an angle in rad and in degrees at once is refused, naming the flag.
  const auto both = call({"min-gain", "--target", "III.A.2+", "--beta", "pi/6", "--beta-deg", "30"});
  EXPECT_EQ(both.code, 2);
  EXPECT_EQ(both.err, "sailcone: error: --beta-deg: give --beta or --beta-deg, not both\n");
}

TEST_F(Cli, MinDampingTakesATorqueTiltByItsInvariantTorus) {
  SAILCONE_RELEASE_ONLY("41 tori, hundreds of orbit integrations each");
  const auto out = dir / "min_damping_tilt";
  const auto r = call({"min-damping", std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json",
                       "--gain-from", "1e-3", "--gain-to", "2e-3", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("torus_neimark_sacker"), std::string::npos) << r.out;
  std::ifstream in(out / "min_damping.json");
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["points"][0]["target_kind"], "invariant_torus");
  EXPECT_EQ(doc["points"][0]["status"], "located");
  // Inside the searched range; its value is checked against the periodic engine and the
  // simulator in TorusContinuation.*.
  EXPECT_GT(doc["points"][0]["damping_gain_min"].get<double>(), 1e-3);
  EXPECT_LT(doc["points"][0]["damping_gain_min"].get<double>(), 2e-3);
  EXPECT_TRUE(fs::exists(out / "min_damping.png"));
}

TEST_F(Cli, ContinueFollowsATorqueTiltsInvariantTorus) {
  // Fig. 10's tilt: no periodic response to continue; the invariant torus is followed instead.
  const std::string f = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json";
  const auto out = dir / "continue_tilt";
  const auto r = call({"continue", f, "--parameter", "simulation.controls.damping_gain", "--from", "5e-3", "--to",
                       "4.5e-3", "--points", "2", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("invariant torus continued in simulation.controls.damping_gain"), std::string::npos) << r.out;
  std::ifstream in(out / "continuation.json");
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["schema"], "sailcone.torus_continuation");
  ASSERT_EQ(doc["points"].size(), 2U);
  EXPECT_TRUE(doc["points"][1]["stable"].get<bool>());
  for (const char* file : {"continuation.csv", "continuation.png", "continuation.svg", "manifest.json"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  // A start to choose, or a doubling to switch at, does not exist on a torus: refused, exit 2.
  const auto s = call({"continue", f, "--parameter", "simulation.controls.damping_gain", "--from", "5e-3", "--to",
                       "4.5e-3", "--start", "III.A.2+"});
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.err.find("--start: a quasi-periodic config"), std::string::npos) << s.err;
  const auto p = call({"continue", f, "--parameter", "simulation.controls.damping_gain", "--from", "5e-3", "--to",
                       "4.5e-3", "--points", "1"});
  EXPECT_EQ(p.code, 2);
  EXPECT_NE(p.err.find("--points"), std::string::npos) << p.err;
}

TEST_F(Cli, PeriodicTakesATorqueTiltByALongSimulation) {
  // Fig. 10's tilt was refused: the response is quasi-periodic. Now the long simulation's
  // statistics and the largest Lyapunov exponent, saying what they are (issue 27 item 7).
  const auto out = dir / "periodic_tilt";
  const auto r = call({"periodic", std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig10-torque-misalignment.json",
                       "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("by a long simulation:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("invariant torus: converged"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("largest Lyapunov exponent"), std::string::npos) << r.out;
  std::ifstream in(out / "periodic.json");
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["schema"], "sailcone.quasi_periodic");
  EXPECT_TRUE(doc["converged"].get<bool>());
  EXPECT_EQ(doc["verdict"], "stable");
  for (const char* k : {"pointing_error_mean_deg", "pointing_error_max_deg", "pointing_error_peak_to_peak_deg",
                        "lyapunov_exponent_per_orbit"}) {
    EXPECT_TRUE(doc[k].is_number()) << k;
  }
  EXPECT_NE(doc["method"]["why_not_periodic"].get<std::string>().find("misalign_tilt_deg"), std::string::npos);
  EXPECT_TRUE(doc["torus"]["converged"].get<bool>());
  EXPECT_TRUE(doc["torus"]["stable"].get<bool>());
  EXPECT_EQ(doc["torus"]["circle"].size(), doc["torus"]["nodes"].get<std::size_t>());
  EXPECT_TRUE(fs::exists(out / "periodic.csv"));
  EXPECT_TRUE(fs::exists(out / "manifest.json"));
  // The figures of the periodic set, from the last window, whole and listed in the manifest.
  std::ifstream m(out / "manifest.json");
  const auto manifest = nlohmann::json::parse(m);
  std::vector<std::string> listed;
  for (const auto& f : manifest["files"]) listed.push_back(f["file"].get<std::string>());
  for (const char* f : {"periodic_path.png", "periodic_path.svg", "periodic_error.png", "periodic_error.svg"}) {
    EXPECT_TRUE(plot::plot_file_complete(out / f)) << f;
    EXPECT_NE(std::find(listed.begin(), listed.end(), f), listed.end()) << f;
  }
  EXPECT_NE(r.out.find("periodic_path.png/.svg, periodic_error.png/.svg"), std::string::npos) << r.out;
}

TEST_F(Cli, MonteCarloWritesDistributions) {
  const auto out = dir / "mc";
  const auto r = call({"simulate", std::string(SAILCONE_SOURCE_DIR) + "/analysis/monte-carlo-fig8.json",
                       "--monte-carlo", "--runs", "6", "--threads", "2", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out / "monte_carlo.json");
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["schema"], "sailcone.monte_carlo");
  EXPECT_EQ(doc["runs"], 6);
  EXPECT_EQ(doc["run_records"].size(), 6u);
  EXPECT_TRUE(doc["distributions"]["final_error"].contains("p95"));
  const auto bad = call({"simulate", std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig5-type-IA-acquisition.json",
                         "--monte-carlo", "--out", (dir / "never").string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "sailcone: error: --monte-carlo: the config has no simulation.monte_carlo object\n");
  EXPECT_FALSE(fs::exists(dir / "never"));
}

TEST_F(Cli, UnwritableOutIsBadInput) {
  const auto file = dir / "a_file";
  std::ofstream(file) << "x";
  const auto r = call({"bifurcation", "--out", file.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out: '" + file.string() + "' exists and is not a directory"), std::string::npos);
}

TEST_F(Cli, UncreatableOutIsBadInput) {
  // /proc refuses new directories even to root.
  const auto r = call({"bifurcation", "--out", "/proc/sailcone-test/out"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("sailcone: error: --out: cannot create directory '/proc/sailcone-test/out'", 0), 0u) << r.err;
}

TEST_F(Cli, BadConfigKeyIsBadInput) {
  const auto cfg = dir / "c.json";
  std::ofstream(cfg) << R"({"coefficients": {"tau_am": 1e-6, "tau_sm": 1e-6, "inertia_normal": 10,
                           "inertia_transverse": 6, "orbit_rat": 1e-3}})";
  const auto r = call({"params", "--config", cfg.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "sailcone: error: coefficients.orbit_rat: unknown key; did you mean 'orbit_rate'?\n");
}

}  // namespace
}  // namespace sailcone::cli

namespace sailcone::cli {
namespace {

TEST_F(Cli, EquilibriaOutWritesTheSphere) {
  const auto out = dir / "eq";
  const auto r = call({"equilibria", "--spin", "-1.036", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"equilibria.json", "sphere.png", "sphere.svg", "manifest.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(r.out.find("wrote " + out.string() + "/equilibria.json, sphere.png/.svg"), std::string::npos) << r.out;
  // A second run refuses to overwrite (exit 2) unless --force.
  EXPECT_EQ(call({"equilibria", "--spin", "-1.036", "--out", out.string()}).code, 2);
  EXPECT_EQ(call({"equilibria", "--spin", "-1.036", "--out", out.string(), "--force"}).code, 0);
}

}  // namespace
}  // namespace sailcone::cli

namespace sailcone::cli {
namespace {

TEST_F(Cli, NewFlagsAndCommandsRefuseBadInputWritingNothing) {
  const std::string fig7 = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json";
  const std::string mc = std::string(SAILCONE_SOURCE_DIR) + "/analysis/monte-carlo-fig8.json";
  struct Bad {
    std::vector<std::string> args;
    std::string message;
  };
  const fs::path out = dir / "bad";
  const std::vector<Bad> cases{
      {{"simulate", fig7, "--out", out.string(), "--path-view", "wide"},
       "--path-view: must be zoom or full, got 'wide'"},
      {{"simulate", mc, "--monte-carlo", "--out", out.string(), "--log-scale"},
       "--log-scale: applies only without --monte-carlo"},
      {{"simulate", mc, "--monte-carlo", "--out", out.string(), "--linear-error"},
       "--linear-error: applies only without --monte-carlo"},
      {{"simulate", mc, "--monte-carlo", "--out", out.string(), "--path-view", "full"},
       "--path-view: applies only without --monte-carlo, got 'full'"},
      {{"report", fig7, "--out", out.string(), "--points", "1"}, "--points"},
      {{"report", fig7, "--out", out.string(), "--threads", "0"}, "--threads"},
      {{"periodic", fig7, "--out", out.string(), "--threads", "0"}, "--threads"},
      {{"periodic", fig7, "--out", out.string(), "--threads", "two"}, "--threads"},
      {{"report", (dir / "missing.json").string(), "--out", out.string()}, "no such file"},
      {{"equilibria", "--spin", "nan", "--out", out.string()}, "--spin"},
  };
  for (const Bad& b : cases) {
    const auto r = call(b.args);
    EXPECT_EQ(r.code, 2) << b.args[0] << " " << b.message;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out) && !fs::is_empty(out)) << b.message << ": something was written";
  }
  // A report that exists is refused without --force, before any work, and kept as it was.
  fs::create_directories(out);
  std::ofstream(out / "report.html") << "earlier";
  const auto again = call({"report", fig7, "--out", out.string()});
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("report.html"), std::string::npos) << again.err;
  EXPECT_EQ(test::slurp(out / "report.html"), "earlier");
  EXPECT_FALSE(fs::exists(out / "bifurcation.svg"));
}

}  // namespace
}  // namespace sailcone::cli
