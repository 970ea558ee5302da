// points.csv: one row per record with the header's columns, units in the names, values read
// from the nested record (the same numbers), empty cells where nothing applies, RFC 4180
// quoting, and the table written from a real study's points.jsonl matches it row by row.
#include "sailcone/output/trade_points_csv.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/trade_config.hpp"
#include "sailcone/output/trade_output.hpp"
#include "sailcone/trade/design_point.hpp"
#include "sailcone/trade/design_space.hpp"

namespace sailcone::output {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"')
        out.back() += '"', ++i;
      else
        quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else if (c != '\n') {
      out.back() += c;
    }
  }
  return out;
}

std::size_t column(const std::string& name) {
  const auto h = csv_fields(points_csv_header());
  const auto it = std::find(h.begin(), h.end(), name);
  EXPECT_NE(it, h.end()) << name;
  return static_cast<std::size_t>(it - h.begin());
}

TEST(TradePointsCsv, HeaderNamesUnits) {
  const std::string h = points_csv_header();
  for (const char* c : {"index,", "altitude_m,", "cm_offset_m,", "density_kg_per_m3,", "tau_am_N_m,",
                        "target_k_min_N_m_per_rad,", "target_km_per_day,", "best_raising_km_per_day,"}) {
    EXPECT_NE(h.find(c), std::string::npos) << c;
  }
  EXPECT_EQ(h.back(), '\n');
}

TEST(TradePointsCsv, RowsCarryTheRecordsNumbers) {
  const nlohmann::json r = nlohmann::json::parse(R"({"index":7,"inputs":{"altitude":700000,"cm_offset":0.05,
    "atmosphere":null,"density":1e-13,"spin_ratio":-1},"method":"closed_form","coefficients":{"tau_am":3.4e-05},
    "equilibria":[{"id":"I.A","verdict":"stable"},{"id":"I.B","verdict":"unstable"},{"id":"x","verdict":"stable"}],
    "best_raising":null,"target":{"id":"III.A.2+","k_min":1.5e-06,"binding":"63b","raises":"raise","km_per_day":0.25},
    "optimum":{"found":false,"reason":"none, \"really\""},"class":"I.A"})");
  const auto row = csv_fields(points_csv_row(r));
  ASSERT_EQ(row.size(), csv_fields(points_csv_header()).size());
  EXPECT_EQ(row[column("index")], "7");
  EXPECT_EQ(row[column("altitude_m")], "700000");
  EXPECT_EQ(row[column("atmosphere")], "");  // explicit density: no model
  EXPECT_EQ(row[column("equilibria")], "3");
  EXPECT_EQ(row[column("stable_equilibria")], "2");
  EXPECT_EQ(row[column("best_raising_id")], "");
  EXPECT_EQ(row[column("target_k_min_N_m_per_rad")], "1.5e-06");
  EXPECT_EQ(row[column("target_km_per_day")], "0.25");
  EXPECT_EQ(row[column("optimum_found")], "false");
  EXPECT_EQ(row[column("optimum_reason")], "none, \"really\"");  // quoted and unquoted back
  const auto err = csv_fields(points_csv_row(nlohmann::json::parse(R"({"index":3,"error":"no equilibrium"})")));
  EXPECT_EQ(err[column("index")], "3");
  EXPECT_EQ(err[column("error")], "no equilibrium");
  EXPECT_EQ(err[column("class")], "");
}

TEST(TradePointsCsv, FromARecordFileOneRowPerPoint) {
  const fs::path dir = fs::temp_directory_path() / ("sailcone_points_csv_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const config::TradeConfig tc =
      config::load_trade_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/trade-paper-design.json");
  {
    std::ofstream f(dir / "points.jsonl");
    f << "{\"schema\":\"sailcone.trade.points\"}\n";
    for (std::size_t i : {0u, 1u, 100u}) f << trade_record(trade::evaluate_design_point(tc.spec, i));
  }
  std::ostringstream csv;
  write_points_csv(dir / "points.jsonl", csv);
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line + "\n", points_csv_header());
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(csv_fields(line));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2][column("index")], "100");
  const trade::DesignPointResult p = trade::evaluate_design_point(tc.spec, 100);
  EXPECT_DOUBLE_EQ(std::stod(rows[2][column("altitude_m")]), p.point.design.orbit.altitude);
  EXPECT_DOUBLE_EQ(std::stod(rows[2][column("target_k_min_N_m_per_rad")]), p.target->k_min);
  EXPECT_EQ(rows[2][column("class")], p.stable_class());
  std::ofstream(dir / "bad.jsonl") << "{}\nnot json\n";
  std::ostringstream sink;
  EXPECT_THROW(write_points_csv(dir / "bad.jsonl", sink), std::runtime_error);
  fs::remove_all(dir);
}

TEST(TradePointsCsv, TheOnePassRowIsTheParsedRowByteForByte) {
  // points_csv_row_of_line reads the record's text without the JSON tree; the tree's row is
  // the reference, on real records (the paper's design study, a season study, a robust study)
  // and on lines written to catch the text cases: escapes, quoting, numbers in every form fmt
  // writes, nulls, nesting, and lines the pass must hand back to the parse.
  std::vector<std::string> lines;
  for (const char* name : {"trade-paper-design.json", "trade-season-sun-synchronous.json"}) {
    const config::TradeConfig tc = config::load_trade_file(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name);
    const std::size_t n = std::string(name).find("season") != std::string::npos ? 2u : 150u;
    const std::size_t total = trade::point_count(tc.spec);
    for (std::size_t i = 0; i < n && i < total; ++i)
      lines.push_back(trade_record(trade::evaluate_design_point(tc.spec, i)));
  }
  const std::vector<std::string> crafted{
      R"({"index":1,"error":"a \"quoted\", comma\nline \u0001 back\\slash \/"})",
      R"({"index":2,"inputs":{"altitude":1e+16,"cm_offset":-3,"sail_area":0.5,"density":1e-07,"atmosphere":null,)"
      R"("spin_ratio":-1.25e-300,"target_beta":123456789012345680000},"method":"closed_form",)"
      R"("equilibria":[{"verdict":"stable","id":"I.A"},{"id":"x"},{"verdict":"unstable"}],"best_raising":null,)"
      R"("target":{"id":"III.A.2+","robust":{"found":true,"confirmed":false,"gain":2e-06,"worst_case":{"a":1}}},)"
      R"("season":{"worst_date":null,"found":false,"reason":"none"},"class":"I.A","check":"0123456789abcdef"})",
      R"(  { "index" : 3 , "class" : "caf\u00e9" , "method" : "é" }  )",
      R"({"index":4,"equilibria":[]})",
      R"({"index":5,"class":"a","class":"b"})",
      R"({"index":6,"equilibria":[1,2]})",
      R"({"index":7,"target":{"id":{"nested":true}}})",
      R"({"index":8,"inputs":{"altitude":012}})",
      R"({"index":11,"inputs":{"altitude":1e-400,"cm_offset":-1e-400,"sail_area":5e-324,"density":1E5,"spin_ratio":0.10}})",
      R"({"index":12,"inputs":{"altitude":18446744073709551615,"cm_offset":18446744073709551616,"sail_area":-0}})",
      R"({"index":13,"inputs":{"altitude":1e999}})",
      R"({"index":14,"inputs":{"altitude":1.},"class":"x"})",
      R"({"index":9})",
      R"(not a record)",
      R"({"index":10,"optimum":{"found":true,"reason":""}} trailing)",
  };
  lines.insert(lines.end(), crafted.begin(), crafted.end());
  std::size_t compared = 0;
  for (const std::string& line : lines) {
    for (const bool season : {false, true}) {
      for (const bool robust : {false, true}) {
        std::string expected, got;
        bool expected_throws = false, got_throws = false;
        try {
          expected = points_csv_row(nlohmann::json::parse(line), season, robust);
        } catch (const nlohmann::json::exception&) {
          expected_throws = true;
        }
        try {
          got = points_csv_row_of_line(line, season, robust);
        } catch (const nlohmann::json::exception&) {
          got_throws = true;
        }
        EXPECT_EQ(got_throws, expected_throws) << line;
        EXPECT_EQ(got, expected) << line;
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 4u * (152u + crafted.size()));
}

}  // namespace
}  // namespace sailcone::output
