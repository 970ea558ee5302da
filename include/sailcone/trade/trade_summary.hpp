// sailcone — what a trade study concludes, as data: every point's digest (what the summary
// keeps of it), the counts, the ranking of the designs (the best uncontrolled raiser, the least
// k_min of the target with and without raising, the fastest raising target, the best optimum of
// Sec. V.C's raising rate within the gain bound, the best design at the worst date of a season)
// and the cells of the 2-D maps. Computed here; output/trade_output only translates it to
// summary.json and the text, plot/trade_maps draws the cells.
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sailcone/trade/design_point.hpp"
#include "sailcone/trade/design_space.hpp"

namespace sailcone::trade {

/// What the summary keeps of one point (small: the inputs follow from the index).
struct PointDigest {
  std::string error;  ///< non-empty: the point could not be analysed
  std::string stable_class;
  std::string best_id;       ///< best stable raising equilibrium without control
  double best_km_per_day;    ///< [km/day] NaN if none
  double target_k_min;       ///< [N m/rad] NaN without a target
  double target_km_per_day;  ///< [km/day] NaN without a target
  bool target_raises;
  double optimum_km_per_day;     ///< [km/day] NaN when no optimum
  bool has_season;               ///< the point had a season analysis (mission geometry)
  bool season_stable;            ///< its target's response at the worst date is stable
  double season_km_per_day;      ///< [km/day] its raising rate there (NaN when not found)
  double season_error_mean_deg;  ///< [deg] its mean pointing error there (NaN when not found)
};
[[nodiscard]] PointDigest digest_of(const DesignPointResult& r);
/// A digest with nothing found (every rate NaN).
[[nodiscard]] PointDigest empty_digest();

/// One cell of a 2-D map (the slice where every other axis is at its first value).
struct MapCell {
  double x;                  ///< SI value of the x axis
  double y;                  ///< SI value of the y axis
  std::string stable_class;  ///< see DesignPointResult::stable_class
  double k_min;              ///< [N m/rad] target's k_min (NaN without a target)
  double km_per_day;         ///< [km/day] best stable raising without control (NaN if none)
  double target_km_per_day;  ///< [km/day] target's rate (NaN without a target)
  std::size_t index;
  bool has_season = false;     ///< the point had a season analysis (mission geometry)
  bool season_found = false;   ///< its target's response at the worst date was found
  bool season_stable = false;  ///< that response is stable
  double season_km_per_day = std::numeric_limits<double>::quiet_NaN();  ///< [km/day] its raising rate there
};

/// A point the ranking chose, with its digest.
struct RankedPoint {
  std::size_t index;
  PointDigest digest;
};

struct TargetRanking {
  std::size_t points_with_target = 0;  ///< points where the target has a k_min
  std::size_t points_where_target_raises = 0;
  std::optional<RankedPoint> least_k_min;          ///< over every point with a k_min
  std::optional<RankedPoint> least_k_min_raising;  ///< over those where the target raises
  std::optional<RankedPoint> fastest_raising;      ///< the largest raising rate among those
};

struct SeasonRanking {
  std::size_t points_analysed = 0;
  std::size_t points_stable_at_worst_date = 0;
  /// The largest raising rate at the worst date among points whose target stays stable there.
  std::optional<RankedPoint> best_design;
};

struct OptimumRanking {
  /// The point whose optimum raises fastest, with that optimum (evaluated again: deterministic).
  std::optional<std::pair<std::size_t, RaisingOptimum>> best;
};

struct MapSlice {
  Axis x, y;
  std::vector<std::string> warnings;  ///< a map that cannot show what its axis sweeps
  std::vector<MapCell> cells;
};

struct TradeSummary {
  std::size_t points = 0;
  std::size_t errors = 0;
  std::vector<std::pair<std::size_t, std::string>> error_points;  ///< the first 20: index, why
  std::map<std::string, std::size_t> stable_class_counts;
  std::size_t points_with_stable_raising_equilibrium = 0;
  std::optional<RankedPoint> best_uncontrolled_raising;
  std::optional<TargetRanking> target;         ///< with TradeSpec::target_type
  std::optional<OptimumRanking> optimization;  ///< with TradeSpec::optimization
  std::optional<SeasonRanking> worst_season;   ///< with TradeSpec::season
  std::optional<MapSlice> map;                 ///< with map axes
};

/// The summary from every point's digest (index order, one per point). With an optimization the
/// best point's optimum is evaluated again (evaluate_design_point: the recorded one).
[[nodiscard]] TradeSummary summarize(const TradeSpec& spec, const std::vector<PointDigest>& digests,
                                     const std::optional<std::pair<Axis, Axis>>& map_axes);

}  // namespace sailcone::trade
