// sailcone — the outputs of a trade study: one JSON Lines record per design point
// (schema sailcone.trade.point), and the summary (sailcone.trade.summary) with the counts,
// the best designs and the torque crossovers, translated from trade/trade_summary. The summary is the
// same whether the study ran at once, was resumed, or was split across processes: points are digested as they are
// computed, and points recorded by an earlier run or another rank are digested from their record lines. Each quantity
// says whether it is closed-form or numerical (the "methods" table).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sailcone/config/trade_config.hpp"
#include "sailcone/trade/design_point.hpp"
#include "sailcone/trade/torque_profile.hpp"
#include "sailcone/trade/trade_summary.hpp"

namespace sailcone::output {

/// One record line, with its newline, sealed with its checksum (output/record_seal).
[[nodiscard]] std::string trade_record(const trade::DesignPointResult& r);

/// The digest of a record line (points from an earlier run or another rank).
[[nodiscard]] trade::PointDigest digest_of_line(const std::string& line);
/// Digests of the first `count` records of a records file (after its header).
[[nodiscard]] std::vector<trade::PointDigest> digests_from_file(const std::filesystem::path& records, std::size_t count,
                                                                unsigned threads);

/// summary.json (schema sailcone.trade.summary): the summary with the config's names, the axes,
/// the methods and the torque crossovers of `profile`.
[[nodiscard]] nlohmann::ordered_json trade_summary_document(const config::TradeConfig& tc, const trade::TradeSummary& s,
                                                            const trade::TorqueProfile& profile);

/// The text printed at the end of a study.
[[nodiscard]] std::string trade_summary_text(const config::TradeConfig& tc, const trade::TradeSummary& s,
                                             const trade::TorqueProfile& profile);

}  // namespace sailcone::output
