// sailcone — the JSON config of a case and its validation (docs/reference/config.md, "Case config").
// Two ways to give a case: the physical form (objects `sailcraft`, `orbit`,
// `environment`), from which the coefficients of Eqs. (17), (19), (24) follow, or a
// `coefficients` object given directly, which then wins. Every key is checked where it
// enters: unknown keys (with the nearest valid key suggested), wrong types, NaN and
// infinities, and out-of-range values throw std::invalid_argument whose message starts
// with the key path, e.g. "sailcraft.sail_mass: must be > 0 [kg], got -1".
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "sailcone/config/json_reader.hpp"
#include "sailcone/model/case.hpp"

namespace sailcone::config {

/// Validates a parsed config. `origin` names it in the Case.
[[nodiscard]] Case parse_case(const nlohmann::json& config, std::string origin);
/// Reads, parses and validates a config file. Missing, unreadable, oversized or
/// non-JSON files throw std::invalid_argument starting "config: " and naming the path.
[[nodiscard]] Case load_case_file(const std::string& path);
/// The paper's example (analysis/paper-example.json, embedded at build time).
[[nodiscard]] Case default_case();
[[nodiscard]] std::string_view embedded_default_config();

}  // namespace sailcone::config
