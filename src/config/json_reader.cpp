#include "sailcone/config/json_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace sailcone::config {

using nlohmann::json;

void fail(std::string_view path, const std::string& msg) {
  throw std::invalid_argument(fmt::format("{}: {}", path, msg));
}

std::string key_path(std::string_view path, std::string_view key) {
  return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

std::string json_type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::binary: return "binary data";
    default: return "a number";
  }
}

void check_object_keys(const json& obj, std::string_view path, const std::vector<std::string_view>& valid) {
  if (!obj.is_object()) fail(path, fmt::format("must be an object, got {}", json_type_name(obj)));
  for (const auto& [key, value] : obj.items()) {
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      fail(key_path(path, key), fmt::format("unknown key; did you mean '{}'?", nearest_key(key, valid)));
    }
  }
}

std::string nearest_key(std::string_view key, const std::vector<std::string_view>& candidates) {
  std::string_view best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    // Levenshtein distance with one rolling row.
    std::vector<std::size_t> row(c.size() + 1);
    for (std::size_t j = 0; j <= c.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= key.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= c.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (key[i - 1] == c[j - 1] ? 0u : 1u)});
        diag = up;
      }
    }
    if (row[c.size()] < best_d) {
      best_d = row[c.size()];
      best = c;
    }
  }
  return std::string(best);
}

std::string range_text(const Range& r, std::string_view unit) {
  const std::string u = unit.empty() ? "" : fmt::format(" [{}]", unit);
  if (std::isinf(r.hi) && std::isinf(r.lo)) return fmt::format("must be finite{}", u);
  if (std::isinf(r.hi)) return fmt::format("must be {} {}{}", r.lo_inclusive ? ">=" : ">", r.lo, u);
  if (std::isinf(r.lo)) return fmt::format("must be {} {}{}", r.hi_inclusive ? "<=" : "<", r.hi, u);
  return fmt::format("must be in {}{}, {}{}{}", r.lo_inclusive ? "[" : "(", r.lo, r.hi, r.hi_inclusive ? "]" : ")", u);
}

std::optional<double> ranged_number(const json& obj, std::string_view path, std::string_view key, const Range& range,
                                    std::string_view unit) {
  const auto it = obj.find(key);
  if (it == obj.end()) return std::nullopt;
  const std::string full = key_path(path, key);
  if (!it->is_number()) {
    fail(full, fmt::format("must be a number{}, got {}", unit.empty() ? "" : fmt::format(" [{}]", unit),
                           json_type_name(*it)));
  }
  const double v = it->get<double>();
  if (!std::isfinite(v)) fail(full, fmt::format("must be finite, got {}", v));
  const bool lo_ok = range.lo_inclusive ? v >= range.lo : v > range.lo;
  const bool hi_ok = range.hi_inclusive ? v <= range.hi : v < range.hi;
  if (!lo_ok || !hi_ok) fail(full, fmt::format("{}, got {}", range_text(range, unit), v));
  return v;
}

std::optional<std::string> choice(const json& obj, std::string_view path, std::string_view key,
                                  const std::vector<std::string_view>& choices) {
  const auto it = obj.find(key);
  if (it == obj.end()) return std::nullopt;
  std::string listed;
  for (const std::string_view c : choices) listed += fmt::format("{}\"{}\"", listed.empty() ? "" : ", ", c);
  if (!it->is_string()) fail(key_path(path, key), fmt::format("must be one of {}, got {}", listed, json_type_name(*it)));
  const std::string v = it->get<std::string>();
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    fail(key_path(path, key), fmt::format("must be one of {}, got \"{}\"", listed, v));
  }
  return v;
}

CaseAndSection split_case_and_section(const json& config, std::string_view section, std::string_view origin) {
  if (!config.is_object()) {
    throw std::invalid_argument(fmt::format("{}: the config must be a JSON object, got {}", origin, json_type_name(config)));
  }
  const auto it = config.find(section);
  if (it == config.end()) fail(section, "required object is missing");
  CaseAndSection out{config, *it};
  out.case_part.erase(std::string(section));
  return out;
}

json read_json_file(const std::string& path, std::string_view field) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) fail(field, fmt::format("cannot read '{}': no such file", path));
  if (!fs::is_regular_file(st)) fail(field, fmt::format("cannot read '{}': not a regular file", path));
  const auto size = fs::file_size(path, ec);
  if (!ec && size > max_config_bytes) {
    fail(field, fmt::format("'{}' is {} bytes; a config must be at most {} bytes", path, size, max_config_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(field, fmt::format("cannot open '{}' for reading: {}", path, std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail(field, fmt::format("error reading '{}'", path));
  try {
    return json::parse(text.str());
  } catch (const json::exception& e) {
    fail(field, fmt::format("'{}' is not valid JSON: {}", path, e.what()));
  }
}

}  // namespace sailcone::config
