// The bad-input catalogue (issue: hardening): every case through the command line, with the
// exact one-line message, exit status 2 and nothing written.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/cli/app.hpp"
#include "sailcone/config/case_config.hpp"
#include "support/cli_call.hpp"
#include "support/temp_dir.hpp"

namespace sailcone::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using Result = test::CliResult;
Result run_cli(const std::vector<std::string>& args) {
  return test::call_cli(args);
}

fs::path scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("sailcone_bad_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    fs::permissions(d, fs::perms::all);  // traversable by the unprivileged child below
    test::ScratchFolders::instance().add(d);
    return d;
  }();
  return dir;
}

json paper() {
  return json::parse(config::embedded_default_config());
}

struct BadConfig {
  std::string name;
  std::function<std::string()> make_file;  // returns the path given to --config
  std::string message;                     // the error line after "sailcone: error: "
  bool prefix_only = false;                // parser messages: compare the stable prefix
};
void PrintTo(const BadConfig& c, std::ostream* os) {
  *os << c.name;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string edited(const std::string& name, const std::function<void(json&)>& edit) {
  json j = paper();
  edit(j);
  return write(name, j.dump());
}

class BadConfigCli : public ::testing::TestWithParam<BadConfig> {};

TEST_P(BadConfigCli, ExitsTwoNamesTheKeyAndWritesNothing) {
  const std::string path = GetParam().make_file();
  const fs::path out = scratch() / ("out_" + GetParam().name);
  const auto r = run_cli({"bifurcation", "--config", path, "--points", "11", "--out", out.string()});
  EXPECT_EQ(r.code, 2);
  const std::string expected = fmt::format("sailcone: error: {}", GetParam().message);
  if (GetParam().prefix_only) {
    EXPECT_EQ(r.err.rfind(expected, 0), 0u) << r.err;
  } else {
    EXPECT_EQ(r.err, expected + "\n");
  }
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);  // one line
  EXPECT_FALSE(fs::exists(out));
}

std::string p(const std::string& name) {
  return (scratch() / name).string();
}

const BadConfig catalogue[] = {
    {"empty", [] { return write("empty.json", ""); }, "--config: '" + p("empty.json") + "' is not valid JSON: ", true},
    {"not_json", [] { return write("text.json", "sail_area = 40"); },
     "--config: '" + p("text.json") + "' is not valid JSON: ", true},
    {"truncated", [] { return write("trunc.json", "{\"sailcraft\": {\"sail_area\": 4"); },
     "--config: sailcraft.sail_area: '" + p("trunc.json") + "' is not valid JSON: ", true},
    {"array", [] { return write("array.json", "[1, 2, 3]"); },
     p("array.json") + ": the config must be a JSON object, got an array"},
    {"string_top", [] { return write("string.json", "\"paper\""); },
     p("string.json") + ": the config must be a JSON object, got a string"},
    {"deep_nesting",
     [] { return write("deep.json", "{\"sailcraft\": " + std::string(100000, '[') + std::string(100000, ']') + "}"); },
     "sailcraft: must be an object, got an array"},
    {"huge_number", [] { return write("huge.json", "{\"orbit\": {\"altitude\": 1e400}}"); },
     "--config: orbit.altitude: the number 1e400 is outside the range of a double", true},
    {"nan_literal", [] { return write("nan.json", "{\"orbit\": {\"altitude\": NaN}}"); },
     "--config: orbit.altitude: '" + p("nan.json") + "' is not valid JSON: ", true},
    {"big_file",
     [] {
       const fs::path f = scratch() / "big.json";
       std::ofstream(f) << "{}";
       fs::resize_file(f, 100u << 20);  // 100 MB, sparse
       return f.string();
     },
     "--config: '" + p("big.json") + "' is 104857600 bytes; a config must be at most 16777216 bytes"},
    {"directory", [] { return scratch().string(); },
     "--config: cannot read '" + scratch().string() + "': not a regular file"},
    {"missing", [] { return p("nope.json"); }, "--config: cannot read '" + p("nope.json") + "': no such file"},
    {"unknown_key", [] { return edited("k1.json", [](json& j) { j["sailcraft"]["sail_are"] = 1; }); },
     "sailcraft.sail_are: unknown key; did you mean 'sail_area'?"},
    {"unknown_top", [] { return edited("k2.json", [](json& j) { j["orbitt"] = json::object(); }); },
     "orbitt: unknown key; did you mean 'orbit'?"},
    {"wrong_type", [] { return edited("k3.json", [](json& j) { j["sailcraft"]["bus_mass"] = "1.3"; }); },
     "sailcraft.bus_mass: must be a number [kg], got a string \"1.3\""},
    {"null_value", [] { return edited("k4.json", [](json& j) { j["orbit"]["altitude"] = nullptr; }); },
     "orbit.altitude: must be a number [m], got null"},
    {"neg_sail_mass", [] { return edited("k5.json", [](json& j) { j["sailcraft"]["sail_mass"] = -1; }); },
     "sailcraft.sail_mass: must be > 0 [kg], got -1"},
    {"zero_area", [] { return edited("k6.json", [](json& j) { j["sailcraft"]["sail_area"] = 0; }); },
     "sailcraft.sail_area: must be > 0 [m^2], got 0"},
    {"neg_offset", [] { return edited("k7.json", [](json& j) { j["sailcraft"]["cm_offset"] = -0.1; }); },
     "sailcraft.cm_offset: must be >= 0 [m], got -0.1"},
    {"fs_above_one", [] { return edited("k8.json", [](json& j) { j["sailcraft"]["specular_fraction"] = 1.3; }); },
     "sailcraft.specular_fraction: must be in [0, 1], got 1.3"},
    {"cd_huge", [] { return edited("k9.json", [](json& j) { j["sailcraft"]["drag_coefficient"] = 1e300; }); },
     "sailcraft.drag_coefficient: must be in [0, 10], got 1e+300"},
    {"alt_zero", [] { return edited("k10.json", [](json& j) { j["orbit"]["altitude"] = 0; }); },
     "orbit.altitude: must be > 0 [m], got 0"},
    {"alt_below_surface", [] { return edited("k11.json", [](json& j) { j["orbit"]["altitude"] = -100e3; }); },
     "orbit.altitude: must be > 0 [m], got -100000"},
    {"neg_mu", [] { return edited("k12.json", [](json& j) { j["orbit"]["gravitational_parameter"] = -1; }); },
     "orbit.gravitational_parameter: must be > 0 [m^3/s^2], got -1"},
    {"neg_density", [] { return edited("k13.json", [](json& j) { j["environment"]["density"] = -1e-12; }); },
     "environment.density: must be >= 0 [kg/m^3], got -1e-12"},
    {"neg_pressure", [] { return edited("k14.json", [](json& j) { j["environment"]["solar_pressure"] = -1; }); },
     "environment.solar_pressure: must be >= 0 [N/m^2], got -1"},
    {"zero_inertia", [] { return edited("k15.json", [](json& j) { j["sailcraft"]["inertia_transverse"] = 0; }); },
     "sailcraft.inertia_transverse: must be > 0 [kg m^2], got 0"},
    {"triangle",
     [] {
       return edited("k16.json", [](json& j) {
         j["sailcraft"]["inertia_normal"] = 30;
         j["sailcraft"]["inertia_transverse"] = 10;
       });
     },
     "sailcraft: inertia_normal must be <= 2 * inertia_transverse (triangle inequality of a rigid body), got I_n = 30 kg m^2, I_T = 10 kg m^2"},
    {"both_offsets", [] { return edited("k17.json", [](json& j) { j["sailcraft"]["bus_position"] = 0.2; }); },
     "sailcraft: give either cm_offset or bus_position, not both (got cm_offset = 0.095 m, bus_position = 0.2 m)"},
    {"no_offset", [] { return edited("k18.json", [](json& j) { j["sailcraft"].erase("cm_offset"); }); },
     "sailcraft.cm_offset: required key is missing (or give sailcraft.bus_position); must be >= 0 [m]"},
    {"missing_key", [] { return edited("k19.json", [](json& j) { j["sailcraft"].erase("specular_fraction"); }); },
     "sailcraft.specular_fraction: required key is missing (must be in [0, 1])"},
    {"missing_object", [] { return edited("k20.json", [](json& j) { j.erase("environment"); }); },
     "environment: required object is missing"},
    {"object_type", [] { return edited("k21.json", [](json& j) { j["orbit"] = json::array(); }); },
     "orbit: must be an object, got an array"},
    {"sun_value", [] { return edited("k22.json", [](json& j) { j["sun_direction"] = "up"; }); },
     "sun_direction: must be one of \"orbit_normal\", \"anti_orbit_normal\", got \"up\""},
    {"description_type", [] { return edited("k23.json", [](json& j) { j["description"] = json::object(); }); },
     "description: must be a string, got an object"},
    {"coeff_partial", [] { return write("c1.json", R"({"coefficients": {"tau_am": 1e-6}})"); },
     "coefficients.tau_sm: required key is missing (must be >= 0 [N m])"},
    {"coeff_neg",
     [] {
       return write(
           "c2.json",
           R"({"coefficients": {"tau_am": -1e-6, "tau_sm": 0, "inertia_normal": 10, "inertia_transverse": 6, "orbit_rate": 1e-3}})");
     },
     "coefficients.tau_am: must be >= 0 [N m], got -1e-06"},
    {"coeff_rate_zero",
     [] {
       return write(
           "c3.json",
           R"({"coefficients": {"tau_am": 0, "tau_sm": 0, "inertia_normal": 10, "inertia_transverse": 6, "orbit_rate": 0}})");
     },
     "coefficients.orbit_rate: must be > 0 [rad/s], got 0"},
    {"coeff_triangle",
     [] {
       return write(
           "c4.json",
           R"({"coefficients": {"tau_am": 0, "tau_sm": 0, "inertia_normal": 20, "inertia_transverse": 6, "orbit_rate": 1e-3}})");
     },
     "coefficients: inertia_normal must be <= 2 * inertia_transverse (triangle inequality of a rigid body), got I_n = 20 kg m^2, I_T = 6 kg m^2"},
    {"coeff_unknown", [] { return write("c5.json", R"({"coefficients": {"tau_gm": 1}})"); },
     "coefficients.tau_gm: unknown key; did you mean 'tau_am'?"},
    {"overflow",
     [] {
       return edited("k24.json", [](json& j) {
         j["sailcraft"]["sail_area"] = 1e300;
         j["sailcraft"]["sail_mass"] = 1e300;
       });
     },
     "sailcraft: the physical inputs give a derived inertia_normal of inf, outside its valid range (finite, > 0)"},
    // NRLMSISE-00 and its solar activity (issue: robust design in physical terms)
    {"msis_no_activity",
     [] { return edited("m1.json", [](json& j) {
            j["environment"] = {{"atmosphere", "nrlmsise00"}};
          }); },
     "environment.solar_activity: required key is missing: the \"nrlmsise00\" atmosphere needs the solar and geomagnetic "
     "activity ({\"level\": \"minimum\" | \"mean\" | \"maximum\"}, {\"f107\", \"f107a\", \"ap\"} or {\"profile\": ...})"},
    {"msis_f107_high",
     [] {
       return edited("m2.json", [](json& j) {
         j["environment"] = {{"atmosphere", "nrlmsise00"},
                             {"solar_activity", {{"f107", 500}, {"f107a", 150}, {"ap", 4}}}};
       });
     },
     "environment.solar_activity.f107: must be in [50, 400] [sfu], got 500"},
    {"msis_ap_high",
     [] {
       return edited("m3.json", [](json& j) {
         j["environment"] = {{"atmosphere", "nrlmsise00"},
                             {"solar_activity", {{"f107", 150}, {"f107a", 150}, {"ap", 401}}}};
       });
     },
     "environment.solar_activity.ap: must be in [0, 400], got 401"},
    {"msis_level",
     [] {
       return edited("m4.json", [](json& j) {
         j["environment"] = {{"atmosphere", "nrlmsise00"}, {"solar_activity", {{"level", "max"}}}};
       });
     },
     "environment.solar_activity.level: must be one of \"minimum\", \"mean\", \"maximum\", got \"max\"", true},
    {"msis_two_forms",
     [] {
       return edited("m5.json", [](json& j) {
         j["environment"] = {{"atmosphere", "nrlmsise00"}, {"solar_activity", {{"level", "mean"}, {"f107", 150}}}};
       });
     },
     "environment.solar_activity: exactly one form: give {\"level\": \"minimum\" | \"mean\" | \"maximum\"}, "
     "{\"f107\", \"f107a\", \"ap\"} or {\"profile\": \"predicted\" or a CSV table's path}"},
    {"msis_profile_no_date",
     [] {
       return edited("m6.json", [](json& j) {
         j["environment"] = {{"atmosphere", "nrlmsise00"}, {"solar_activity", {{"profile", "predicted"}}}};
       });
     },
     "environment.solar_activity.profile: a profile needs a date: place the orbit with orbit.epoch (and its inclination "
     "and node), or give the activity as {\"level\": ...} or {\"f107\", \"f107a\", \"ap\"}"},
    {"msis_date_outside_profile",
     [] {
       return edited("m7.json", [](json& j) {
         j["environment"] = {{"atmosphere", "nrlmsise00"}, {"solar_activity", {{"profile", "predicted"}}}};
         j["orbit"]["inclination_deg"] = 98.0;
         j["orbit"]["ltan_hours"] = 18.0;
         j["orbit"]["epoch"] = "2045-06-01";
       });
     },
     "environment.solar_activity.profile: the date 2045-06-01T00:00:00Z is outside the solar-activity profile "
     "\"predicted\" (must be in [2027-02-01, 2041-12-01])"},
    {"activity_without_msis",
     [] { return edited("m8.json", [](json& j) {
            j["environment"]["solar_activity"] = {{"level", "mean"}};
          }); },
     "environment.solar_activity: applies only with environment.atmosphere \"nrlmsise00\", which is missing"},
    {"msis_above_model",
     [] {
       return edited("m9.json", [](json& j) {
         j["environment"] = {{"atmosphere", "nrlmsise00"}, {"solar_activity", {{"level", "mean"}}}};
         j["orbit"]["altitude"] = 1200e3;
       });
     },
     "orbit.altitude: the nrlmsise00 atmosphere is defined for altitudes in [0, 1000] km, got 1200 km (set "
     "environment.extrapolate_above_table to continue the top band)"},
};
INSTANTIATE_TEST_SUITE_P(Catalogue, BadConfigCli, ::testing::ValuesIn(catalogue),
                         [](const auto& info) { return info.param.name; });

TEST(BadInputCli, UnreadableFileAsAnUnprivilegedUser) {
  // Root reads any file, so the check drops to 'nobody' in a child process.
  const fs::path f = scratch() / "secret.json";
  std::ofstream(f) << paper().dump();
  fs::permissions(f, fs::perms::none);
  int pipe_fd[2];
  ASSERT_EQ(::pipe(pipe_fd), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(pipe_fd[0]);
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(99);
    std::ostringstream out, err;
    const int code = run({"params", "--config", f.string()}, out, err);
    const std::string e = err.str();
    if (::write(pipe_fd[1], e.data(), e.size()) < 0) ::_exit(98);
    ::_exit(code);
  }
  ::close(pipe_fd[1]);
  std::string msg;
  char buf[512];
  ssize_t n;
  while ((n = ::read(pipe_fd[0], buf, sizeof buf)) > 0) msg.append(buf, static_cast<std::size_t>(n));
  ::close(pipe_fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(msg, "sailcone: error: --config: cannot open '" + f.string() + "' for reading: Permission denied\n");
}

TEST(BadInputCli, NonPhysicalUncertaintyBoxIsRefusedBeforeAnythingIsWritten) {
  // a negative mass, an f_s above 1: one line naming the key, the range and the value; exit 2
  const std::pair<std::string, std::string> boxes[] = {
      {R"({"sailcraft": {"bus_mass": {"min": -0.5, "max": 1.5}}})",
       "uncertainty.sailcraft.bus_mass: the box [-0.5, 1.5] kg holds a non-physical body: must stay > 0 kg, got min -0.5"},
      {R"({"sailcraft": {"specular_fraction": {"min": 0.4, "max": 1.2}}})",
       "uncertainty.sailcraft.specular_fraction: the box [0.4, 1.2] holds a non-physical body: must stay in [0, 1], got max 1.2"},
  };
  for (const auto& [text, message] : boxes) {
    const std::string box = write("box_" + std::to_string(&text - &boxes[0].first) + ".json", text);
    const fs::path out = scratch() / "out_box";
    const auto r = run_cli({"min-gain", "--target", "III.A.2+", "--beta", "0.524", "--uncertainty", box,
                            "--pointing-tol", "5", "--out", out.string()});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err.rfind(fmt::format("sailcone: error: {}", message), 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(BadInputCli, EmptyValuesAndMalformedKeyPathsAreRefused) {
  // Issue 32 item 13: an empty value is not "not given", and a key path has no empty key.
  const std::string season = std::string(SAILCONE_SOURCE_DIR) + "/analysis/season-fig8-dawn-dusk.json";
  const std::string fig7 = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json";
  const fs::path out = scratch() / "empty_values";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"season", season, "--from", "", "--out", out.string()},
       "sailcone: error: --from: must not be empty, got \"\"\n"},
      {{"season", season, "--to", " ", "--out", out.string()}, "sailcone: error: --to: must not be empty, got \" \"\n"},
      {{"init", "case", "--out", ""}, "sailcone: error: --out: must not be empty, got \"\"\n"},
      {{"continue", fig7, "--parameter", "simulation.controls.damping_gain.", "--from", "3e-3", "--to", "1e-3", "--out",
        out.string()},
       "sailcone: error: --parameter: 'simulation.controls.damping_gain.' is not a key path (keys joined by '.')\n"},
      {{"season", season, "--from", "2027-03-20T00:00:0x1p3", "--out", out.string()},
       "sailcone: error: --from: must be a UTC date YYYY-MM-DD or YYYY-MM-DDThh:mm[:ss][Z] (the seconds are not ss or "
       "ss.fff), got \"2027-03-20T00:00:0x1p3\"\n"},
  };
  for (const auto& [args, says] : cases) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.code, 2) << args[0];
    EXPECT_EQ(r.err, says);
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(BadInputCli, MonteCarloFlagsWithoutMonteCarloAreRefused) {
  const std::string cfg = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig5-type-IA-acquisition.json";
  const fs::path out = scratch() / "mc_flags";
  const auto r = run_cli({"simulate", cfg, "--runs", "5", "--out", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "sailcone: error: --runs: applies only with --monte-carlo, got '5'\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(BadInputCli, ASimulationOfHoursIsRefusedBeforeAnythingIsWritten) {
  // Issue 13 item 15: initial.spin_ratio 1e6 (allowed) ran for hours with no word.
  const fs::path d = scratch() / "fast_spin";
  fs::create_directories(d);
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig5-type-IA-acquisition.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["simulation"]["initial"]["spin_ratio"] = 1e6;
  std::ofstream(d / "fast.json") << j.dump();
  const fs::path out = d / "out";
  const auto r = run_cli({"simulate", (d / "fast.json").string(), "--out", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("sailcone: error: simulation.max_rhs_evaluations: this run needs about ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("= 1e+06 omega_o"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // The bound is a config key, validated like any other.
  j["simulation"]["max_rhs_evaluations"] = 0;
  std::ofstream(d / "bound.json") << j.dump();
  const auto b = run_cli({"simulate", (d / "bound.json").string(), "--out", out.string()});
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("simulation.max_rhs_evaluations: must be in [1000, 10000000000000], got 0"), std::string::npos)
      << b.err;
}

TEST(BadInputCli, MessagesShowWhatWasGivenAsItWasGiven) {
  // Unexpected arguments in the order typed; a symlink loop said as such; control bytes in a
  // key shown as \xNN (an ESC would reach the terminal, a NUL would cut the message).
  const auto extras = run_cli({"params", "a", "b", "c"});
  EXPECT_EQ(extras.code, 2);
  EXPECT_EQ(extras.err.rfind("sailcone: error: The following arguments were not expected: a b c\n", 0), 0u)
      << extras.err;
  const fs::path d = scratch() / "messages";
  fs::create_directories(d);
  fs::remove(d / "loop1");
  fs::remove(d / "loop2");
  fs::create_symlink(d / "loop2", d / "loop1");
  fs::create_symlink(d / "loop1", d / "loop2");
  const auto loop = run_cli({"params", "--config", (d / "loop1").string()});
  EXPECT_EQ(loop.code, 2);
  EXPECT_NE(loop.err.find("Too many levels of symbolic links"), std::string::npos) << loop.err;
  std::ofstream(d / "esc.json") << "{\"coefficients\": {\"tau\\u001b[31mam\": 1, \"x\\u0000y\": 2}}";
  const auto esc = run_cli({"params", "--config", (d / "esc.json").string()});
  EXPECT_EQ(esc.code, 2);
  EXPECT_EQ(esc.err, "sailcone: error: coefficients.tau\\x1b[31mam: unknown key; did you mean 'tau_am'?\n");
}

TEST(BadInputCli, ExistingOutputNeedsForce) {
  const fs::path out = scratch() / "existing";
  fs::create_directories(out);
  std::ofstream(out / "bifurcation.json") << "OLD";
  const auto r = run_cli({"bifurcation", "--points", "11", "--out", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "sailcone: error: --out: '" + (out / "bifurcation.json").string() +
                       "' exists; pass --force to replace it, or choose a new --out directory\n");
  std::ifstream in(out / "bifurcation.json");
  std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(old, "OLD");
  EXPECT_EQ(run_cli({"bifurcation", "--points", "11", "--out", out.string(), "--force"}).code, 0);
}

TEST(BadInputCli, WriteFailureIsExitThree) {
  // The target name is taken by a directory: the rename of the finished file fails.
  const fs::path out = scratch() / "blocked";
  fs::create_directories(out / "bifurcation.json" / "x");
  const auto r = run_cli({"bifurcation", "--points", "11", "--out", out.string(), "--force"});
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err.rfind("sailcone: I/O error: cannot rename to '" + (out / "bifurcation.json").string() + "'", 0), 0u)
      << r.err;
  // The temporary is gone: nothing half-written stays beside the outputs (the directory's
  // lock file is all there is besides them).
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_TRUE(e.path().filename() == "bifurcation.json" || e.path().filename() == ".sailcone.lock") << e.path();
  }
}

}  // namespace
}  // namespace sailcone::cli
