// sailcone — a `simulate` config as a document that analyses can vary: the parsed JSON held
// once, a copy with one number changed (`with`), and the spec at any value of one key
// (`family`), its key path resolved and checked once. This is how the continuation and the
// minimum damping gain reach "any scalar config key" without the engine (periodic/) or the
// façade seeing JSON: they receive a setter, value -> SimulationSpec (or -> Plant).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "sailcone/config/simulation_config.hpp"

namespace sailcone::config {

/// The spec at a value of one key (in the key's own unit, degrees for a *_deg key). Throws
/// input_error naming the key for a value its validation refuses.
using SimulationFamily = std::function<SimulationSpec(double)>;

class SimulationDocument {
 public:
  /// `config` is a simulate config, `origin` its name in messages (a file name).
  SimulationDocument(const nlohmann::json& config, std::string origin);
  [[nodiscard]] const std::string& origin() const { return origin_; }
  [[nodiscard]] const nlohmann::json& json() const { return *json_; }
  /// The parsed spec (config/simulation_config's validation).
  [[nodiscard]] SimulationSpec spec() const;
  /// The same document with the number at `key_path` (keys joined by '.') set to `value`,
  /// intermediate objects created. Throws input_error naming `parameter` for a path that is
  /// not a key path or that runs through something that is not an object or a number.
  [[nodiscard]] SimulationDocument with(const std::string& key_path, double value) const;
  /// The spec at each value of `key_path`, the path checked here once. The setter remembers
  /// the last value it parsed (the continuation asks for one value many times in a row), so
  /// it is for one thread.
  [[nodiscard]] SimulationFamily family(const std::string& key_path) const;

 private:
  std::shared_ptr<const nlohmann::json> json_;
  std::string origin_;
};

/// The config with the key at `path` set to `value` (intermediate objects created); the check
/// behind SimulationDocument::with.
[[nodiscard]] nlohmann::json with_parameter(const nlohmann::json& config, const std::string& path, double value);

}  // namespace sailcone::config
