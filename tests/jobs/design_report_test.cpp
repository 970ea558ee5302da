// The design report: a bad section is refused before anything is written (the report checks
// every section first), and a case-only config gives the case, the equilibria and k_min, with
// the simulation section saying how to add one; the numbers are the analyses' own.
#include "sailcone/jobs/design_report.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/sanitizer_scale.hpp"
#include "support/temp_dir.hpp"

namespace sailcone::jobs {
namespace {

namespace fs = std::filesystem;

TEST(DesignReport, RefusesABadSectionBeforeWriting) {
  const fs::path dir = test::fresh_dir("design_report");
  std::string bad = test::slurp(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json");
  bad.replace(bad.find("\"duration_orbits\""), 17, "\"duration_orbit\"");
  std::ofstream(dir / "bad.json") << bad;
  try {
    check_design_report_config((dir / "bad.json").string());
    FAIL() << "accepted a misspelt key";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("duration_orbits"), std::string::npos) << e.what();  // the nearest key
  }
  EXPECT_THROW((void)write_design_report((dir / "bad.json").string(), dir), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  EXPECT_FALSE(fs::exists(dir / "bifurcation.svg"));
  fs::remove_all(dir);
}

TEST(DesignReport, ACaseAloneGivesTheCaseTheEquilibriaAndKMin) {
  const fs::path dir = test::fresh_dir("design_report_case");
  DesignReportOptions o;
  o.bifurcation_points = 201;
  const DesignReportResult r =
      write_design_report(std::string(SAILCONE_SOURCE_DIR) + "/analysis/paper-example.json", dir, o);
  EXPECT_FALSE(r.simulation);
  EXPECT_FALSE(r.trade);
  EXPECT_EQ(r.figures, 2u);  // the diagram and k_min along the branches
  EXPECT_EQ(r.files.back(), "report.html");
  const std::string html = test::slurp(dir / "report.html");
  EXPECT_NE(html.find("<td>tau_am</td><td>1.22075e-05</td><td>N m</td><td>Eq. (17)</td>"), std::string::npos);
  EXPECT_NE(html.find("sailcone init simulation"), std::string::npos);
  EXPECT_NE(html.find("III.A.1+"), std::string::npos);  // a stable set of the interval table
  o.bifurcation_points = 1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(DesignReport, OpensWithTheVerdictAndHasASectionForEachAnalysisTheConfigHas) {
  SAILCONE_RELEASE_ONLY("the report's sections on a short config in the other DesignReport tests");
  // Issue 31 item 13, on Fig. 8's config (sun 40 deg off the normal, damping and potential
  // control): the verdict first, from the Floquet multipliers of the response the simulation
  // settles on, with k_n against k_min (Sec. V.C: 3.816e-6 N m/rad at beta = 0.524) and its margin;
  // the date, the version and the config's hash; the assumptions; the periodic responses and the
  // minimum damping, with captions that describe the figures; links to the documentation.
  const fs::path dir = test::fresh_dir("design_report_fig8");
  const std::string file = std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig8-robust-sun-offset-spin-error.json";
  DesignReportOptions o;
  o.bifurcation_points = 201;
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  o.progress = [&](std::size_t done, std::size_t total) { calls.emplace_back(done, total); };
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);  // 2023-11-14 22:13 UTC
  const DesignReportResult r = write_design_report(file, dir, o);
  ::unsetenv("SOURCE_DATE_EPOCH");
  const std::string html = test::slurp(dir / "report.html");
  const auto verdict = html.find("<p class=\"verdict\">Verdict: target III.A.2+");
  ASSERT_NE(verdict, std::string::npos) << html.substr(0, 2000);
  EXPECT_LT(verdict, html.find("<h2>"));  // before every section
  const std::string line = html.substr(verdict, html.find("</p>", verdict) - verdict);
  for (const char* part : {"STABLE (Floquet: the response the simulation settles on", "k_n = 0.0001 N m/rad",
                           "k_min = 3.816e-06 N m/rad", "margin k_n / k_min = 26.2", "worst pointing error"})
    EXPECT_NE(line.find(part), std::string::npos) << part << " in " << line;
  EXPECT_NE(html.find("Made 2023-11-14 22:13 UTC by sailcone"), std::string::npos);
  EXPECT_NE(html.find("SHA-256 "), std::string::npos);
  for (const char* section : {"<h2>Assumptions</h2>", "<h2>Periodic responses (the sun off the normal)</h2>",
                              "<h2>Minimum damping gain</h2>", "<h2>Documentation</h2>"})
    EXPECT_NE(html.find(section), std::string::npos) << section;
  EXPECT_EQ(html.find("<h2>The season</h2>"), std::string::npos);  // the orbit is not placed
  EXPECT_NE(html.find("explanation/model.md\">The model and its torques</a>"), std::string::npos);
  EXPECT_EQ(html.find(".svg)</figcaption>"), std::string::npos);  // captions describe, not name files
  for (const char* f : {"periodic_path.svg", "periodic_error.svg", "min_damping.svg"})
    EXPECT_NE(std::find(r.files.begin(), r.files.end(), f), r.files.end()) << f;
  // The progress: from 0 to every section done, in order.
  ASSERT_GE(calls.size(), 3u);
  EXPECT_EQ(calls.front().first, 0u);
  EXPECT_EQ(calls.back().first, calls.back().second);
  for (std::size_t i = 1; i < calls.size(); ++i) EXPECT_GE(calls[i].first, calls[i - 1].first);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::jobs
