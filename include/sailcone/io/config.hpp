// sailcone — the JSON config of a case and its validation (README "Config schema").
// Two ways to give a case: the physical form (objects `sailcraft`, `orbit`,
// `environment`), from which the coefficients of Eqs. (17), (19), (24) follow, or a
// `coefficients` object given directly, which then wins. Every key is checked where it
// enters: unknown keys (with the nearest valid key suggested), wrong types, NaN and
// infinities, and out-of-range values throw std::invalid_argument whose message starts
// with the key path, e.g. "sailcraft.sail_mass: must be > 0 [kg], got -1".
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/design.hpp"
#include "sailcone/model/sun.hpp"

namespace sailcone::io {

enum class CoefficientSource { physical, coefficients };
[[nodiscard]] std::string_view source_label(CoefficientSource s);

struct Case {
  std::string description;              ///< free text from the config, may be empty
  std::string origin;                   ///< the file it came from, or "embedded default"
  std::optional<model::Design> design;  ///< the physical form, when given
  bool cm_offset_from_bus_position;     ///< r_c was derived from sailcraft.bus_position
  model::Coefficients coefficients;     ///< what every analysis uses
  CoefficientSource source;             ///< which form the coefficients came from
  model::SunDirection sun;              ///< top-level `sun_direction`, default orbit_normal
};

/// Validates a parsed config. `origin` names it in the Case.
[[nodiscard]] Case parse_case(const nlohmann::json& config, std::string origin);
/// Reads and parses a JSON file given to `flag`: missing, not a regular file, oversized,
/// unreadable or non-JSON files throw std::invalid_argument naming the flag and the path.
/// Shared by every file the tool reads (configs, uncertainty boxes, simulations).
[[nodiscard]] nlohmann::json read_json_file(const std::string& path, std::string_view flag);
/// Reads, parses and validates a config file. Missing, unreadable, oversized or
/// non-JSON files throw std::invalid_argument naming the path.
[[nodiscard]] Case load_case_file(const std::string& path);
/// The paper's example (analysis/paper-example.json, embedded at build time).
[[nodiscard]] Case default_case();
[[nodiscard]] std::string_view embedded_default_config();

/// Largest config file accepted [bytes].
inline constexpr std::size_t max_config_bytes = 16u << 20;

/// "null", "a boolean", "a string", "an array", "an object" or "a number", for messages.
[[nodiscard]] std::string json_type_name(const nlohmann::json& v);

/// Throws std::invalid_argument unless `obj` is an object whose keys are all in `valid`:
/// "PATH: must be an object, got an array" or "PATH.KEY: unknown key; did you mean 'X'?".
/// Shared by every JSON reader (cases, simulations, trade studies).
void check_object_keys(const nlohmann::json& obj, std::string_view path, const std::vector<std::string_view>& valid);

/// The valid key nearest to `key` by edit distance (for "did you mean").
[[nodiscard]] std::string nearest_key(std::string_view key,
                                      const std::vector<std::string_view>& candidates);

}  // namespace sailcone::io
