// sailcone periodic's output set when no response is found (issue 32 item 15): the eccentric
// placed orbit of the report (e = 0.05, the Vallado table extrapolated) loses all ten starts,
// and `periodic --out` failed with exit 3 ("gnuplot did not write 'o/periodic_error.png'
// whole"), leaving periodic.json, a header-only CSV and the path plots without a manifest. That
// case takes minutes; the set it writes depends only on the analysis result, so the result is
// built here: ten lost starts, no response. The set is then the document and its table, with
// their manifest, and no figure.
#include "sailcone/cli/periodic_set.hpp"

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/periodic_output.hpp"
#include "support/temp_dir.hpp"

namespace sailcone::cli {
namespace {

namespace fs = std::filesystem;

TEST(PeriodicSet, NoResponseWritesTheDocumentAndTableWithTheirManifestAndNoFigure) {
  const config::SimulationSpec spec = config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) +
                                                                   "/analysis/fig8-robust-sun-offset-spin-error.json");
  PeriodicAnalysis r;
  r.period = 5926.4;
  r.autonomous = false;
  for (int i = 0; i < 10; ++i) {
    r.lost.push_back(
        {"III.A.2+", Eigen::Vector3d(0.0, 0.5, std::sqrt(0.75)), 0.125, "Newton failed below a step of 1/1024"});
  }
  const std::string text = output::document_text(output::periodic_document(spec, r, {}), "periodic.json");

  const fs::path dir = test::fresh_dir("periodic_set_none");
  RunContext ctx;
  ctx.command = {"sailcone", "periodic", "eccentric.json", "--out", dir.string()};
  {
    OutputSet set(dir.string(), {"periodic.json", "periodic.csv", "periodic_path.png", "periodic_error.png"}, ctx);
    set.open();
    write_periodic_set(set, r, text, "eccentric");
  }
  const auto doc = nlohmann::json::parse(test::slurp(dir / "periodic.json"));
  EXPECT_TRUE(doc["periodic_orbits"].empty());
  EXPECT_EQ(doc["lost"].size(), 10u);
  EXPECT_TRUE(fs::exists(dir / "periodic.csv"));
  const auto manifest = nlohmann::json::parse(test::slurp(dir / "manifest.json"));
  ASSERT_EQ(manifest["files"].size(), 2u);
  EXPECT_EQ(manifest["files"][0]["file"], "periodic.json");
  EXPECT_EQ(manifest["files"][1]["file"], "periodic.csv");
  for (const char* figure : {"periodic_path.png", "periodic_path.svg", "periodic_error.png", "periodic_error.svg"}) {
    EXPECT_FALSE(fs::exists(dir / figure)) << figure;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::cli
