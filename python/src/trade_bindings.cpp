// sailcone.trade: a trade study's design points (the runner of trade/trade_runner, every core
// or `threads`) kept in memory as their points.csv rows (the command's own formatter), and its
// summary (the sailcone.trade.summary document), with the GIL released and Ctrl-C honoured
// between chunks.
#include <mutex>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/config/trade_config.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/jobs/trade_study.hpp"
#include "sailcone/output/trade_output.hpp"
#include "sailcone/output/trade_points_csv.hpp"
#include "sailcone/trade/trade_runner.hpp"

namespace sailcone::python {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// What one point contributes to the columns (filled by the worker that computed it).
struct Row {
  trade::PointDigest digest;  ///< what the summary is made from
  std::string csv;            ///< its points.csv row, made as `sailcone trade` makes it
  bool filled = false;
};

}  // namespace

void bind_trade(py::module_& m) {
  m.def(
      "_trade",
      [](const py::object& config, std::optional<unsigned> threads, const py::object& progress) {
        const ConfigSource src = config_source(config);
        const config::TradeConfig tc = config::parse_trade(src.json, src.origin);
        if (threads && (*threads == 0 || *threads > 1024)) {
          throw sailcone::input_error(fmt::format("threads: must be an integer in [1, 1024], got '{}'", *threads));
        }
        const std::size_t n = trade::point_count(tc.spec);
        std::vector<Row> rows(n);
        trade::RunOptions ro;
        ro.threads = threads.value_or(0);
        std::optional<jobs::TradeSummaryParts> summary;
        const bool with_season = tc.spec.season.has_value(), with_robust = tc.spec.robust.has_value();
        {
          const py::gil_scoped_release release;
          // Each point's row is written by the worker that evaluated it (its own slot); the text
          // channel of the runner is not needed in memory.
          (void)trade::run_trade(
              tc.spec, ro,
              [&rows, with_season, with_robust](const trade::DesignPointResult& r) {
                Row& row = rows[r.point.index];
                // The row points.csv has, from the record points.jsonl has: the same columns and
                // the same text as the command's files.
                row.csv =
                    output::points_csv_row(nlohmann::json::parse(output::trade_record(r)), with_season, with_robust);
                row.digest = trade::digest_of(r);
                row.filled = true;
                return std::string();
              },
              [](std::size_t, std::size_t, const std::string&) {}, nullptr, progress_hook(progress));
          std::vector<trade::PointDigest> digests;
          digests.reserve(n);
          for (const Row& r : rows) digests.push_back(r.digest);
          summary = jobs::summarize_trade(tc, digests);
        }
        py::dict d;
        d["csv_header"] = output::points_csv_header(with_season, with_robust);
        py::list csv_rows;
        for (const Row& r : rows) csv_rows.append(r.csv);
        d["csv_rows"] = csv_rows;
        d["summary"] = job_parts(to_python(output::trade_summary_document(tc, summary->summary, summary->profile)),
                                 output::trade_summary_text(tc, summary->summary, summary->profile), "");
        return d;
      },
      py::arg("config"), py::arg("threads") = py::none(), py::arg("progress") = py::none());
}

}  // namespace sailcone::python
