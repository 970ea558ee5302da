// The outputs of a trade study: a record line says everything the point's analysis found
// (it parses, its numbers read back bit for bit), a digest made from the line equals the
// digest made from the analysis (what resume and MPI rely on), and the summary ranks the
// points by their digests (trade/trade_summary) with the best optimum evaluated again, and the
// document and text translate exactly that.
#include "sailcone/output/trade_output.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "sailcone/output/io_error.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/trade/trade_summary.hpp"
#include "trade/trade_fixture.hpp"

namespace sailcone::output {
namespace {

using trade::digest_of;
using trade::MapCell;
using trade::PointDigest;
namespace fs = std::filesystem;

bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

void expect_same(const PointDigest& a, const PointDigest& b, std::size_t i) {
  EXPECT_EQ(a.error, b.error) << i;
  EXPECT_EQ(a.stable_class, b.stable_class) << i;
  EXPECT_EQ(a.best_id, b.best_id) << i;
  EXPECT_TRUE(same(a.best_km_per_day, b.best_km_per_day)) << i;
  EXPECT_TRUE(same(a.target_k_min, b.target_k_min)) << i;
  EXPECT_TRUE(same(a.target_km_per_day, b.target_km_per_day)) << i;
  EXPECT_EQ(a.target_raises, b.target_raises) << i;
  EXPECT_TRUE(same(a.optimum_km_per_day, b.optimum_km_per_day)) << i;
}

config::TradeConfig optimizing_trade() {
  nlohmann::json j = test::small_trade_json(4, 3);
  j["trade"]["optimization"] = {{"gain_bound", 1e-4}};
  return config::parse_trade(j, "test");
}

TEST(TradeOutput, RecordAndItsDigestCarryThePointsAnalysis) {
  const config::TradeConfig tc = optimizing_trade();
  for (std::size_t i = 0; i < trade::point_count(tc.spec); ++i) {
    const trade::DesignPointResult r = trade::evaluate_design_point(tc.spec, i);
    const std::string line = trade_record(r);
    ASSERT_EQ(line.back(), '\n');
    ASSERT_EQ(line.find('\n'), line.size() - 1);  // one line per record
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_EQ(j["index"].get<std::size_t>(), i);
    EXPECT_EQ(j["inputs"]["altitude"].get<double>(), r.point.design.orbit.altitude);
    EXPECT_EQ(j["inputs"]["cm_offset"].get<double>(), r.point.design.sailcraft.cm_offset);
    EXPECT_EQ(j["coefficients"]["tau_am"].get<double>(), r.coefficients.tau_am);
    EXPECT_EQ(j["class"].get<std::string>(), r.stable_class());
    EXPECT_EQ(j["equilibria"].size(), r.equilibria.size());
    if (r.target && r.target->error.empty()) {
      EXPECT_EQ(j["target"]["k_min"].get<double>(), r.target->k_min);
    }
    expect_same(digest_of(r), digest_of_line(line), i);
  }
}

TEST(TradeOutput, ErrorRecordsEscapeTheirText) {
  trade::DesignPointResult r{};
  r.point.index = 42;
  r.error = "bad \"value\"\nwith a newline\\ and a tab\t";
  const std::string line = trade_record(r);
  ASSERT_EQ(line.find('\n'), line.size() - 1);
  const nlohmann::json j = nlohmann::json::parse(line);
  EXPECT_EQ(j["index"], 42);
  EXPECT_EQ(j["error"].get<std::string>(), r.error);
  expect_same(digest_of(r), digest_of_line(line), 42);
}

TEST(TradeOutput, DigestsFromAFileAreTheDigestsOfItsLines) {
  const config::TradeConfig tc = optimizing_trade();
  const fs::path f = fs::temp_directory_path() / ("sailcone_records_" + std::to_string(::getpid()) + ".jsonl");
  std::vector<PointDigest> direct;
  {
    std::ofstream out(f, std::ios::binary);
    out << "{\"header\":true}\n";
    for (std::size_t i = 0; i < 7; ++i) {
      const auto r = trade::evaluate_design_point(tc.spec, i);
      direct.push_back(digest_of(r));
      out << trade_record(r);
    }
  }
  const auto read = digests_from_file(f, 7, 3);
  ASSERT_EQ(read.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) expect_same(direct[i], read[i], i);
  EXPECT_THROW((void)digests_from_file(f, 8, 1), io_error);  // fewer records than asked
  fs::remove(f);
}

TEST(TradeOutput, SummaryRanksByTheDigestsAndEvaluatesTheBestOptimumAgain) {
  const config::TradeConfig tc = optimizing_trade();
  const std::size_t n = trade::point_count(tc.spec);
  std::vector<PointDigest> digests;
  std::vector<trade::DesignPointResult> results;
  for (std::size_t i = 0; i < n; ++i) {
    results.push_back(trade::evaluate_design_point(tc.spec, i));
    digests.push_back(digest_of(results.back()));
  }
  const auto [lo, hi] = trade::default_profile_range(tc.spec.base);
  const trade::TorqueProfile profile = trade::torque_profile(tc.spec.base, lo, hi, 50);
  const trade::TradeSummary s = trade::summarize(tc.spec, digests, tc.map_axes);
  const ojson d = trade_summary_document(tc, s, profile);
  EXPECT_EQ(d["schema"], "sailcone.trade.summary");
  EXPECT_EQ(d["points"].get<std::size_t>(), n);
  std::size_t counted = 0;
  for (const auto& [k, v] : d["stable_class_counts"].items()) counted += v.get<std::size_t>();
  EXPECT_EQ(counted + d["errors"].get<std::size_t>(), n);
  // The best uncontrolled raiser is the digest with the largest rate.
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isnan(digests[i].best_km_per_day) &&
        (!best || digests[i].best_km_per_day > digests[*best].best_km_per_day))
      best = i;
  }
  if (best) {
    EXPECT_EQ(d["best_uncontrolled_raising"]["index"].get<std::size_t>(), *best);
  } else {
    EXPECT_TRUE(d["best_uncontrolled_raising"].is_null());
  }
  std::optional<std::size_t> best_opt;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isnan(digests[i].optimum_km_per_day) &&
        (!best_opt || digests[i].optimum_km_per_day > digests[*best_opt].optimum_km_per_day))
      best_opt = i;
  }
  ASSERT_TRUE(best_opt.has_value());
  ASSERT_TRUE(s.optimization && s.optimization->best);
  EXPECT_EQ(s.optimization->best->first, *best_opt);
  // The optimum evaluated again is the one the analysis recorded (deterministic).
  EXPECT_EQ(s.optimization->best->second.effect.delta_a_per_day, results[*best_opt].optimum->effect.delta_a_per_day);
  EXPECT_EQ(d["optimization"]["best"]["index"].get<std::size_t>(), *best_opt);
  EXPECT_EQ(d["optimization"]["best"]["optimum"]["km_per_day"].get<double>(), digests[*best_opt].optimum_km_per_day);
  // The map slice: altitude x cm_offset, every point of this 2-axis study.
  if (tc.map_axes) {
    ASSERT_TRUE(s.map.has_value());
    EXPECT_EQ(s.map->cells.size(), n);
  }
  // Issue 14: each target line names the set it ranges over, and the least k_min among the
  // raising points is a raising point (it was the least over all, a lowering one).
  ASSERT_TRUE(d.contains("target"));
  {
    const auto& t = d["target"];
    std::optional<std::size_t> least_raising;
    std::size_t with = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isnan(digests[i].target_k_min)) continue;
      ++with;
      if (digests[i].target_raises &&
          (!least_raising || digests[i].target_k_min < digests[*least_raising].target_k_min)) {
        least_raising = i;
      }
    }
    EXPECT_EQ(t["points_with_target"].get<std::size_t>(), with);
    if (least_raising) {
      EXPECT_EQ(t["least_k_min_raising"]["index"].get<std::size_t>(), *least_raising);
      EXPECT_TRUE(t["least_k_min_raising"]["raises"].get<bool>());
    } else {
      EXPECT_FALSE(t.contains("least_k_min_raising"));
    }
    // The small study has raising and lowering target points both.
    EXPECT_TRUE(least_raising.has_value());
    EXPECT_LT(t["points_where_target_raises"].get<std::size_t>(), with);
  }
  const std::string t = trade_summary_text(tc, s, profile);
  EXPECT_NE(t.find(fmt::format("trade study: {} design points, 0 errors", n)), std::string::npos) << t;
  EXPECT_NE(t.find("optimum (k_n <= 0.0001 N m/rad; the largest raising rate over every equilibrium's beta and spin): "
                   "point " +
                   std::to_string(*best_opt) + " ("),
            std::string::npos)
      << t;
  // Issue 31 item 7: every ranked design is named by its swept values, with their units.
  const trade::DesignPoint bp = trade::design_point(tc.spec, *best_opt);
  EXPECT_NE(
      t.find(fmt::format("point {} (altitude {:.0f} m, cm_offset {:.6g} m)", *best_opt,
                         trade::axis_value(bp, trade::Axis::altitude), trade::axis_value(bp, trade::Axis::cm_offset))),
      std::string::npos)
      << t;
}

}  // namespace
}  // namespace sailcone::output

namespace sailcone::output {
namespace {

TEST(TradeOutput, SpinRatioAsAMapAxisIsWarnedAbout) {
  using trade::MapCell;
  using trade::PointDigest;
  // The target's spin follows from its cone angle (Eqs. 28-30): its maps cannot vary along a
  // swept spin ratio, and the summary says so (and says nothing when spin is not an axis).
  const auto summary_of = [](const nlohmann::json& j) {
    const config::TradeConfig tc = config::parse_trade(j, "test");
    std::vector<PointDigest> digests;
    for (std::size_t i = 0; i < trade::point_count(tc.spec); ++i) {
      digests.push_back(trade::digest_of(trade::evaluate_design_point(tc.spec, i)));
    }
    const trade::TradeSummary s = trade::summarize(tc.spec, digests, tc.map_axes);
    return std::tuple{s, trade_summary_document(tc, s, trade::TorqueProfile{}),
                      trade_summary_text(tc, s, trade::TorqueProfile{})};
  };
  nlohmann::json j = test::small_trade_json(3, 2);
  j["trade"]["sweep"]["spin_ratio"] = {{"from", -1.5}, {"to", -0.5}, {"count", 3}};
  j["trade"]["maps"] = {{"x", "altitude"}, {"y", "spin_ratio"}};
  const auto [s, doc, text] = summary_of(j);
  ASSERT_EQ(doc["maps"]["warnings"].size(), 2u);
  EXPECT_NE(doc["maps"]["warnings"][0].get<std::string>().find("constant along it"), std::string::npos);
  // And the maps found constant along the spin axis from their cells, by name.
  const std::string flat = doc["maps"]["warnings"][1].get<std::string>();
  EXPECT_NE(flat.find("k_min_map, target_km_per_day_map are constant along spin_ratio, the map's y axis"),
            std::string::npos)
      << flat;
  EXPECT_NE(text.find("warning: spin_ratio is a map axis"), std::string::npos);
  // Indeed constant: every cell at one altitude has the same target k_min.
  ASSERT_TRUE(s.map.has_value());
  for (const MapCell& a : s.map->cells) {
    for (const MapCell& b : s.map->cells) {
      if (a.x == b.x) {
        EXPECT_EQ(a.k_min, b.k_min);
      }
    }
  }
  const auto [plain, plain_doc, plain_text] = summary_of(test::small_trade_json(3, 2));
  for (const auto& w : plain_doc["maps"]["warnings"])
    EXPECT_EQ(w.get<std::string>().find("spin_ratio"), std::string::npos);
  EXPECT_EQ(plain_text.find("warning: spin_ratio"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::output
