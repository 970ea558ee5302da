// sailcone façade — a mission's season (season/season_sweep): over a span of dates, the
// orbit-periodic attitude response of a `simulate` config whose orbit is placed among the
// seasons, continued from date to date. At the first date the response followed is the one the
// config's simulation settles on, else the first stable, found by a periodic analysis there
// (api/periodic_analysis).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/season/season_sweep.hpp"

namespace sailcone {

using season::plant_at_date;
using season::resolved_season_dates;
using season::SeasonAnalysis;
using season::SeasonEvent;
using season::SeasonInterval;
using season::SeasonOptions;
using season::SeasonRecord;
using season::SeasonRobust;

/// The robust gain per date: the uncertainty box `box` (the uncertainty-box schema) read around
/// each date's case, held to `pointing_tolerance` [rad] (checked by SeasonOptions::validate).
/// Refuses, naming the field `uncertainty`, a config without a potential-control target and a
/// box that is not one (checked once around the config's own case). What `season --uncertainty`
/// and sailcone.season(uncertainty=...) both do.
void set_season_uncertainty(const config::SimulationSpec& spec, const nlohmann::json& box, double pointing_tolerance,
                            SeasonOptions& options);

/// See season::season_sweep for what is refused and why.
[[nodiscard]] SeasonAnalysis season_sweep(const config::SimulationSpec& spec, const SeasonOptions& options = {});

}  // namespace sailcone
