#include "sailcone/config/simulation_document.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/json_reader.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone::config {

namespace {

/// The JSON pointer of a key path, each prefix checked to be an object (or made one), so that a
/// key "0" stays an object's key; the leaf must be a number or absent. `out` gets the objects.
nlohmann::json::json_pointer resolve(nlohmann::json& out, const std::string& path) {
  std::stringstream ss(path);
  std::string key, walked;
  std::vector<std::string> keys;
  while (std::getline(ss, key, '.')) keys.push_back(key);
  // getline drops a trailing empty key ("a.b." reads as a, b): the ends are checked as well.
  if (keys.empty() || path.front() == '.' || path.back() == '.' ||
      std::any_of(keys.begin(), keys.end(), [](const std::string& k) { return k.empty(); })) {
    throw input_error(fmt::format("parameter: '{}' is not a key path (keys joined by '.')", path));
  }
  nlohmann::json::json_pointer ptr;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    walked = walked.empty() ? keys[i] : walked + "." + keys[i];
    if (!out[ptr].is_object()) throw input_error(fmt::format("parameter: '{}' is not an object in the config", walked));
    ptr /= keys[i];
    if (i + 1 == keys.size()) {
      if (out.contains(ptr) && !out[ptr].is_number()) {
        throw input_error(
            fmt::format("parameter: '{}' is not a number in the config (it is {})", path, json_type_name(out[ptr])));
      }
    } else if (!out.contains(ptr)) {
      out[ptr] = nlohmann::json::object();
    }
  }
  return ptr;
}

}  // namespace

nlohmann::json with_parameter(const nlohmann::json& config, const std::string& path, double value) {
  nlohmann::json out = config;
  const auto ptr = resolve(out, path);
  out[ptr] = value;
  return out;
}

SimulationDocument::SimulationDocument(const nlohmann::json& config, std::string origin)
    : json_(std::make_shared<const nlohmann::json>(config)), origin_(std::move(origin)) {}

SimulationSpec SimulationDocument::spec() const {
  return parse_simulation(*json_, origin_);
}

SimulationDocument SimulationDocument::with(const std::string& key_path, double value) const {
  return SimulationDocument(with_parameter(*json_, key_path, value), origin_);
}

SimulationFamily SimulationDocument::family(const std::string& key_path) const {
  auto base = std::make_shared<nlohmann::json>(*json_);
  const auto ptr = resolve(*base, key_path);
  struct Last {
    double value;
    SimulationSpec spec;
  };
  auto last = std::make_shared<std::optional<Last>>();
  return [base, ptr, last, origin = origin_](double value) {
    // Same value, same spec: parse_simulation is a pure function of the document.
    if (*last && (*last)->value == value && std::signbit((*last)->value) == std::signbit(value)) return (*last)->spec;
    nlohmann::json j = *base;
    j[ptr] = value;
    SimulationSpec s = parse_simulation(j, origin);
    *last = Last{value, s};
    return s;
  };
}

}  // namespace sailcone::config
