// sailcone — the maps of a trade study through gnuplot (PNG and SVG): the stability regions
// (each cell coloured by its stable equilibrium class), heat maps with contours of k_min
// and of km/day over the two map axes, and the torque coefficients against altitude with
// their crossovers (Sec. I). Styling from plots/style.gp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sailcone/config/trade_config.hpp"
#include "sailcone/trade/design_space.hpp"
#include "sailcone/trade/torque_profile.hpp"
#include "sailcone/trade/trade_summary.hpp"

namespace sailcone::plot {

/// What a field map colours: the target's k_min, the best uncontrolled raising rate, the
/// target's rate, and (with a season) the target's rate at its worst date.
enum class MapField { k_min, km_per_day, target_km_per_day, season_km_per_day };

/// Axis title with unit, and the factor from SI to the plotted unit (km for altitude, deg
/// for the cone angle).
struct AxisStyle {
  std::string title;
  double scale;
};
[[nodiscard]] AxisStyle axis_style(trade::Axis a);

[[nodiscard]] std::string class_map_script(const std::vector<trade::MapCell>& cells, trade::Axis x, trade::Axis y,
                                           const std::filesystem::path& png, const std::filesystem::path& svg);
/// The target's verdict at each design's worst date (stable, unstable, not found).
[[nodiscard]] std::string season_stable_map_script(const std::vector<trade::MapCell>& cells, trade::Axis x,
                                                   trade::Axis y, const std::filesystem::path& png,
                                                   const std::filesystem::path& svg);
[[nodiscard]] std::string field_map_script(const std::vector<trade::MapCell>& cells, trade::Axis x, trade::Axis y,
                                           MapField field, const std::filesystem::path& png,
                                           const std::filesystem::path& svg);
[[nodiscard]] std::string torque_profile_script(const trade::TorqueProfile& p, const std::filesystem::path& png,
                                                const std::filesystem::path& svg);

/// Writes DIR/stability_map, k_min_map, km_per_day_map (with a target: target_km_per_day_map;
/// with a season: season_stable_map and season_raise_rate_map, the worst date's) and
/// torque_ratios, each .png and .svg; returns the base names written.
std::vector<std::string> write_trade_plots(const config::TradeConfig& tc, const trade::TradeSummary& s,
                                           const trade::TorqueProfile& p, const std::filesystem::path& dir);

}  // namespace sailcone::plot
