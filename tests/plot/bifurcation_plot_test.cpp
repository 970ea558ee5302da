// The Fig. 4 diagram: the script's content (labels, markers, styles) and the files.
#include "sailcone/plot/bifurcation_plot.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sailcone/config/case_config.hpp"
#include "sailcone/api/bifurcation_curves.hpp"

namespace sailcone::plot {
namespace {

namespace fs = std::filesystem;

BifurcationCurves curves_of(const model::Case& c, std::size_t points) {
  BifurcationOptions o;
  o.points = points;
  o.spin_ratio_min = -3.0;
  o.spin_ratio_max = 3.0;
  return bifurcation_curves(bifurcation(c, o));
}

TEST(BifurcationPlot, ScriptLabelsEveryBranchAndMarksTypeII) {
  const auto c = config::default_case();
  const auto grid = curves_of(c, 601);
  const std::string s = bifurcation_plot_script(c, grid, {}, "a.png", "a.svg");
  for (const char* label : {"\"I.A\"", "\"I.B\"", "\"III.A.1+\"", "\"III.A.1−\"", "\"III.A.2+\"",
                            "\"III.A.2−\"", "\"III.B(±π/2)+\"", "\"III.B(±π/2)−\""}) {
    EXPECT_NE(s.find(label), std::string::npos) << label;
  }
  EXPECT_NE(s.find("II.A.1 velocity (stable)"), std::string::npos);
  EXPECT_NE(s.find("II.A.2 antivelocity (unstable)"), std::string::npos);
  EXPECT_NE(s.find("\"0.720\""), std::string::npos);   // birth of III.A.1+ (31a)
  EXPECT_NE(s.find("\"-2.203\""), std::string::npos);  // death of III.A.1- (31b)
  EXPECT_NE(s.find("set output 'a.png'"), std::string::npos);
  EXPECT_NE(s.find("set output 'a.svg'"), std::string::npos);
  const std::string b = bifurcation_plot_script(c, grid, {YAxis::beta, 4001, {}}, "a.png", "a.svg");
  EXPECT_NE(b.find("β [rad]"), std::string::npos);
  EXPECT_EQ(s.find("disagree ("), std::string::npos);
  const std::string d = bifurcation_plot_script(c, grid, {YAxis::cos_beta, 4001, {{0.5, 0.2}}}, "a.png", "a.svg");
  EXPECT_NE(d.find("closed form and numerical disagree (1)"), std::string::npos);
  EXPECT_NE(d.find("0.5 0.2"), std::string::npos);
}

TEST(BifurcationPlot, DrawsTheCurvesItIsGivenAndComputesNothing) {
  // One made-up branch: the script's data blocks hold exactly its samples, coloured by the
  // verdicts it carries, and the type II markers follow the flags given.
  const auto c = config::default_case();
  BifurcationCurves cv{-1.0, 1.0, {}, false, false, true, false};
  BranchCurve b{equilibria::EquilibriumType::iii_a_1, +1, {}, -0.5, 0.5, 0.5, true, std::nullopt};
  b.orbit_rate = 1.0;
  b.inertia_normal = 1.0;
  b.stiffness = 2.0;
  b.pieces = {CurvePiece{true, {-0.5, 0.0}, {-0.25, 0.0}}, CurvePiece{false, {0.0, 0.5}, {0.0, 0.25}}};
  cv.branches.push_back(b);
  const std::string s = bifurcation_plot_script(c, cv, {}, "a.png", "a.svg");
  EXPECT_NE(s.find("$stable << EOD\n-0.5 -0.25\n0 0\n\nEOD\n"), std::string::npos) << s;
  EXPECT_NE(s.find("$unstable << EOD\n0 0\n0.5 0.25\n\nEOD\n"), std::string::npos);
  EXPECT_NE(s.find("$ends << EOD\n0.5 1\n\nEOD\n"), std::string::npos);
  EXPECT_NE(s.find("$typeii << EOD\nNaN NaN\nEOD\n"), std::string::npos);
  EXPECT_NE(s.find("II.A.2 antivelocity (stable)"), std::string::npos);
  EXPECT_NE(s.find("II.A.1 velocity (unstable)"), std::string::npos);
  EXPECT_NE(s.find("\"III.A.1+\""), std::string::npos);
  EXPECT_EQ(s.find("\"I.A\""), std::string::npos);  // no type I branch was given
}

TEST(BifurcationPlot, WritesPngAndSvg) {
  const fs::path dir = fs::temp_directory_path() / ("sailcone_plot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto c = config::default_case();
  write_bifurcation_plot(c, curves_of(c, 301), {}, dir / "b.png", dir / "b.svg");
  std::ifstream png(dir / "b.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  std::ifstream svg(dir / "b.svg");
  std::string all((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("<svg"), std::string::npos);
  EXPECT_NE(all.find("III.A.1"), std::string::npos);
  // Only the two outputs remain: temporaries renamed or removed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
  fs::remove_all(dir);
}

TEST(BifurcationPlot, OnlyWholeFilesCountAsWritten) {
  // What gnuplot writes whole passes; the same files cut short (a full disk) do not.
  const fs::path dir = fs::temp_directory_path() / ("sailcone_whole_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto c = config::default_case();
  write_bifurcation_plot(c, curves_of(c, 101), {}, dir / "b.png", dir / "b.svg");
  EXPECT_TRUE(plot_file_complete(dir / "b.png"));
  EXPECT_TRUE(plot_file_complete(dir / "b.svg"));
  for (const char* name : {"b.png", "b.svg"}) {
    const fs::path cut = dir / (std::string("cut_") + name);
    fs::copy_file(dir / name, cut);
    fs::resize_file(cut, fs::file_size(cut) / 2);
    EXPECT_FALSE(plot_file_complete(cut)) << name;
  }
  EXPECT_FALSE(plot_file_complete(dir / "missing.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::plot
