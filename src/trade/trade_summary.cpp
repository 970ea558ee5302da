#include "sailcone/trade/trade_summary.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/constants.hpp"

namespace sailcone::trade {

namespace {

/// The maps whose every row is constant along x (or every column along y) although that axis
/// takes two values or more: a map that cannot show what its axis sweeps says so.
std::vector<std::string> constant_map_warnings(const MapSlice& m, bool season, bool target) {
  using Get = std::function<std::string(const MapCell&)>;
  const auto num = [](double v) { return std::isnan(v) ? std::string("nan") : fmt::format("{:.17g}", v); };
  std::vector<std::pair<std::string, Get>> fields{
      {"stability_map", [](const MapCell& c) { return c.stable_class; }},
      {"km_per_day_map", [&](const MapCell& c) { return num(c.km_per_day); }}};
  if (target) {
    fields.emplace_back("k_min_map", [&](const MapCell& c) { return num(c.k_min); });
    fields.emplace_back("target_km_per_day_map", [&](const MapCell& c) { return num(c.target_km_per_day); });
  }
  if (season) {
    fields.emplace_back("season_stable_map", [](const MapCell& c) {
      return !c.season_found ? std::string("not found") : c.season_stable ? "stable" : "unstable";
    });
    fields.emplace_back("season_raise_rate_map", [&](const MapCell& c) { return num(c.season_km_per_day); });
  }
  std::vector<std::string> out;
  for (const bool along_x : {true, false}) {
    // Cells grouped by the other axis's value: constant along this one when each group is.
    std::map<double, std::vector<const MapCell*>> groups;
    std::set<double> values;
    for (const MapCell& c : m.cells) {
      groups[along_x ? c.y : c.x].push_back(&c);
      values.insert(along_x ? c.x : c.y);
    }
    if (values.size() < 2) continue;
    std::vector<std::string> flat;
    for (const auto& field : fields) {
      // Plain names, not a structured binding: clang 14 cannot capture those.
      const auto& name = field.first;
      const auto& get = field.second;
      const bool constant = std::all_of(groups.begin(), groups.end(), [&](const auto& g) {
        return std::all_of(g.second.begin(), g.second.end(),
                           [&](const MapCell* c) { return get(*c) == get(*g.second.front()); });
      });
      if (constant) flat.push_back(name);
    }
    if (flat.empty()) continue;
    std::string names;
    for (std::size_t i = 0; i < flat.size(); ++i) names += (i ? ", " : "") + flat[i];
    out.push_back(fmt::format("{} {} constant along {}, the map's {} axis: {} not depend on it here", names,
                              flat.size() == 1 ? "is" : "are", axis_key(along_x ? m.x : m.y), along_x ? "x" : "y",
                              flat.size() == 1 ? "it does" : "they do"));
  }
  return out;
}

}  // namespace

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// Whether point `index` has every axis other than x and y at its first value.
bool in_map_slice(const TradeSpec& spec, std::size_t index, Axis x, Axis y) {
  const auto c = point_coordinates(spec, index);
  for (const AxisValues& a : spec.axes) {
    if (a.axis != x && a.axis != y && c[static_cast<std::size_t>(a.axis)] != 0) return false;
  }
  return true;
}

}  // namespace

PointDigest empty_digest() {
  return PointDigest{std::string(), std::string(), std::string(), nan, nan, nan, false, nan, false, false, nan, nan};
}

PointDigest digest_of(const DesignPointResult& r) {
  PointDigest d = empty_digest();
  d.error = r.error;
  if (r.error.empty()) d.stable_class = r.stable_class();
  if (r.best_raising) {
    d.best_id = r.equilibria[*r.best_raising].id;
    d.best_km_per_day = r.equilibria[*r.best_raising].effect.delta_a_per_day / 1e3;
  }
  if (r.target && r.target->error.empty()) {
    d.target_k_min = r.target->k_min;
    d.target_km_per_day = r.target->effect.delta_a_per_day / 1e3;
    d.target_raises = r.target->effect.raises > 0;
  }
  if (r.optimum && r.optimum->found) d.optimum_km_per_day = r.optimum->effect.delta_a_per_day / 1e3;
  if (r.season) {
    d.has_season = true;
    if (r.season->error.empty() && r.season->found) {
      d.season_stable = r.season->stable;
      d.season_km_per_day = r.season->raise_rate_km_per_day;
      d.season_error_mean_deg = r.season->pointing_error_mean * constants::deg_per_rad;
    }
  }
  return d;
}

TradeSummary summarize(const TradeSpec& spec, const std::vector<PointDigest>& digests,
                       const std::optional<std::pair<Axis, Axis>>& map_axes) {
  const std::size_t n = point_count(spec);
  if (digests.size() != n) throw std::logic_error("trade::summarize: one digest per point is needed");
  TradeSummary s;
  s.points = n;
  std::optional<std::size_t> best, least_gain, least_gain_raising, best_target, best_opt, best_season;
  std::size_t raising = 0, target_raising = 0, target_points = 0, season_points = 0, season_stable = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const PointDigest& d = digests[i];
    if (!d.error.empty()) {
      ++s.errors;
      if (s.error_points.size() < 20) s.error_points.emplace_back(i, d.error);
      continue;
    }
    ++s.stable_class_counts[d.stable_class];
    if (!std::isnan(d.best_km_per_day)) {
      ++raising;
      if (!best || d.best_km_per_day > digests[*best].best_km_per_day) best = i;
    }
    if (!std::isnan(d.target_k_min)) {
      ++target_points;
      if (!least_gain || d.target_k_min < digests[*least_gain].target_k_min) least_gain = i;
      if (d.target_raises) {
        ++target_raising;
        if (!best_target || d.target_km_per_day > digests[*best_target].target_km_per_day) best_target = i;
        if (!least_gain_raising || d.target_k_min < digests[*least_gain_raising].target_k_min) least_gain_raising = i;
      }
    }
    if (!std::isnan(d.optimum_km_per_day) &&
        (!best_opt || d.optimum_km_per_day > digests[*best_opt].optimum_km_per_day)) {
      best_opt = i;
    }
    if (d.has_season) {
      ++season_points;
      if (d.season_stable) {
        ++season_stable;
        if (!best_season || d.season_km_per_day > digests[*best_season].season_km_per_day) best_season = i;
      }
    }
  }
  auto ranked = [&](const std::optional<std::size_t>& i) -> std::optional<RankedPoint> {
    if (!i) return std::nullopt;
    return RankedPoint{*i, digests[*i]};
  };
  s.points_with_stable_raising_equilibrium = raising;
  s.best_uncontrolled_raising = ranked(best);
  if (spec.season) {
    // Off the paper's geometry the best design is the one that does best at its worst date.
    s.worst_season = SeasonRanking{season_points, season_stable, ranked(best_season)};
  }
  if (spec.target_type) {
    s.target = TargetRanking{target_points, target_raising, ranked(least_gain), ranked(least_gain_raising),
                             ranked(best_target)};
  }
  if (spec.optimization) {
    OptimumRanking o;
    // The digests keep only the optimum's rate; the best one is evaluated again (deterministic).
    if (best_opt) o.best = std::pair{*best_opt, *evaluate_design_point(spec, *best_opt).optimum};
    s.optimization = o;
  }
  if (map_axes) {
    const auto [xa, ya] = *map_axes;
    MapSlice m{xa, ya, {}, {}};
    if (spec.target_type && (xa == Axis::spin_ratio || ya == Axis::spin_ratio)) {
      // The target is placed by its cone angle; the spin that makes it an equilibrium follows
      // from that (Eqs. 28-30), so the swept spin never reaches the target's figures.
      m.warnings.emplace_back(
          "spin_ratio is a map axis, but the target's maps (k_min_map, target_km_per_day_map) are "
          "constant along it: the target's spin follows from target_beta (Eqs. 28-30); sweep "
          "target_beta instead");
    }
    for (std::size_t i = 0; i < n; ++i) {
      const PointDigest& d = digests[i];
      // Only the slice's points are decoded: every other axis at coordinate 0.
      if (!d.error.empty() || !in_map_slice(spec, i, xa, ya)) continue;
      const DesignPoint p = design_point(spec, i);
      MapCell c{axis_value(p, xa),
                axis_value(p, ya),
                d.stable_class,
                d.target_k_min,
                d.best_km_per_day,
                d.target_km_per_day,
                i};
      c.has_season = d.has_season;
      c.season_found = d.has_season && std::isfinite(d.season_error_mean_deg);
      c.season_stable = d.season_stable;
      c.season_km_per_day = d.season_km_per_day;
      m.cells.push_back(std::move(c));
    }
    for (std::string& w : constant_map_warnings(m, spec.season.has_value(), spec.target_type.has_value()))
      m.warnings.push_back(std::move(w));
    s.map = std::move(m);
  }
  return s;
}

}  // namespace sailcone::trade
