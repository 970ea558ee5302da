// sailcone — reading a solar-activity profile table from a file (`environment.solar_activity.
// profile`: a CSV of monthly Ap, F10.7 and F10.7A). The reading is the config layer's; the
// table's format and its interpolation are the model's (atmosphere/solar_activity).
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "sailcone/atmosphere/solar_activity.hpp"

namespace sailcone::config {

/// Reads and parses the table at `path`; errors (unreadable, malformed) name `key`.
[[nodiscard]] std::shared_ptr<const atmosphere::SolarActivityProfile> load_solar_activity_profile(
    const std::string& path, std::string_view key);

}  // namespace sailcone::config
