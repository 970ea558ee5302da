// sailcone — the outputs of a trade study: one JSON Lines record per design point
// (schema sailcone.trade.point), and the summary (sailcone.trade.summary) with the counts,
// the best designs, the torque crossovers and the data of the maps. The summary is built
// from the records file itself, so it is the same whether the study ran at once, was
// resumed, or was split across processes. Each quantity says whether it is closed-form or
// numerical (the "methods" table).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sailcone/io/trade_config.hpp"
#include "sailcone/trade/design_point.hpp"
#include "sailcone/trade/torque_profile.hpp"

namespace sailcone::io {

/// One record line, with its newline.
[[nodiscard]] std::string trade_record(const trade::DesignPointResult& r);

/// One cell of a 2-D map (the slice where every other axis is at its first value).
struct MapCell {
  double x;                 ///< SI value of the x axis
  double y;                 ///< SI value of the y axis
  std::string stable_class; ///< see DesignPointResult::stable_class
  double k_min;             ///< [N m/rad] target's k_min (NaN without a target)
  double km_per_day;        ///< best stable raising without control [km/day] (NaN if none)
  double target_km_per_day; ///< target's rate [km/day] (NaN without a target)
  std::size_t index;
};

struct TradeSummary {
  nlohmann::ordered_json document;
  std::vector<MapCell> map;  ///< empty without map axes
};

/// Reads DIR/points.jsonl (all `points` records) and builds the summary; `threads` parse it.
[[nodiscard]] TradeSummary trade_summary(const TradeConfig& tc, const std::filesystem::path& records,
                                         const trade::TorqueProfile& profile, unsigned threads);

/// The text printed at the end of a study.
[[nodiscard]] std::string trade_summary_text(const TradeSummary& s);

}  // namespace sailcone::io
