// The design report: a bad section is refused before anything is written (the report checks
// every section first), and a case-only config gives the case, the equilibria and k_min, with
// the simulation section saying how to add one; the numbers are the analyses' own.
#include "sailcone/jobs/design_report.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sailcone::jobs
