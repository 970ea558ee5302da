// sailcone — the kit every config reader is built on (cases, simulations, trade studies,
// uncertainty boxes): one way to fail, to name the JSON type received, to check an
// object's keys (unknown keys name the nearest valid one), to read a ranged number or a
// choice, to split "a case plus one section", and to read a JSON file. Every message starts
// with the key path ("sailcraft.sail_mass: must be > 0 [kg], got -1"); NaN and infinities
// are never accepted. Nothing here knows the command line: a file is named by the field it
// fills ("config", "uncertainty"), and the CLI maps fields to its flags.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sailcone/config/config_fields.hpp"

namespace sailcone::config {

/// Largest config file accepted [bytes].
inline constexpr std::size_t max_config_bytes = 16u << 20;

/// Throws std::invalid_argument("PATH: MSG").
[[noreturn]] void fail(std::string_view path, const std::string& msg);

/// "PATH.KEY", or "KEY" when PATH is empty.
[[nodiscard]] std::string key_path(std::string_view path, std::string_view key);

/// "null", "a boolean", "a string", "an array", "an object" or "a number", for messages.
[[nodiscard]] std::string json_type_name(const nlohmann::json& v);

/// Throws std::invalid_argument unless `obj` is an object whose keys are all in `valid`:
/// "PATH: must be an object, got an array" or "PATH.KEY: unknown key; did you mean 'X'?".
void check_object_keys(const nlohmann::json& obj, std::string_view path, const std::vector<std::string_view>& valid);

/// The valid key nearest to `key` by edit distance (for "did you mean").
[[nodiscard]] std::string nearest_key(std::string_view key, const std::vector<std::string_view>& candidates);

/// The number under `key` of `obj`, checked to be finite and in `range`; nullopt when the
/// key is absent. A wrong type names the type received.
[[nodiscard]] std::optional<double> ranged_number(const nlohmann::json& obj, std::string_view path,
                                                  std::string_view key, const Range& range, std::string_view unit);

/// The string under `key`, which must be one of `choices`; nullopt when absent.
[[nodiscard]] std::optional<std::string> choice(const nlohmann::json& obj, std::string_view path, std::string_view key,
                                                const std::vector<std::string_view>& choices);

/// A config made of a case and one more top-level object `section` (e.g. "simulation"):
/// the case part (every other key) and the section, which must be present.
struct CaseAndSection {
  nlohmann::json case_part;
  nlohmann::json section;
};
[[nodiscard]] CaseAndSection split_case_and_section(const nlohmann::json& config, std::string_view section,
                                                    std::string_view origin);

/// Parses JSON text from `origin` (a file name, for messages). Refuses a key given twice in
/// one object and a number no double holds (1e400), each with its key path, line and column;
/// other syntax errors with nlohmann's text. Throws std::invalid_argument naming `field`.
[[nodiscard]] nlohmann::json parse_json_text(std::string_view text, std::string_view field, std::string_view origin);

/// Reads and parses the JSON file given for `field`: missing, not a regular file,
/// oversized, unreadable or non-JSON files throw std::invalid_argument naming the field
/// and the path.
[[nodiscard]] nlohmann::json read_json_file(const std::string& path, std::string_view field);

}  // namespace sailcone::config
