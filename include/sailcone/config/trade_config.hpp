// sailcone — the JSON config of a trade study (docs/reference/config.md, "Trade config"): a physical case
// (sailcraft, orbit, environment; io/config) plus a `trade` object naming the swept axes,
// the target, the optimization and the map axes. Every key is validated where it enters,
// with its path in the message; a sweep that would hold an explicit density fixed across
// altitudes or atmospheres is refused rather than run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include <nlohmann/json_fwd.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/trade/design_space.hpp"

namespace sailcone::config {

struct TradeConfig {
  Case base;  ///< the case every point starts from
  trade::TradeSpec spec;
  std::optional<std::pair<trade::Axis, trade::Axis>> map_axes;  ///< x, y of the 2-D maps
  std::string config_hash;     ///< XXH3-64 of the canonical config and the tool version (hex)
  std::string config_hash_v1;  ///< FNV-1a 64 of the same: journals of version 1 carry it
};

/// Largest design space accepted [points].
inline constexpr std::size_t max_trade_points = 10'000'000;

[[nodiscard]] TradeConfig parse_trade(const nlohmann::json& config, const std::string& origin);
[[nodiscard]] TradeConfig load_trade_file(const std::string& path);

}  // namespace sailcone::config
