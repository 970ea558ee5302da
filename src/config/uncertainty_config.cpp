#include "sailcone/config/uncertainty_config.hpp"

#include "sailcone/config/json_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "sailcone/config/case_config.hpp"

namespace sailcone::config {

namespace {

using nlohmann::json;

[[noreturn]] void fail_at(const std::string& path, const std::string& msg) {
  throw std::invalid_argument(fmt::format("uncertainty.{}: {}", path, msg));
}

double finite_number(const json& obj, const std::string& key, const std::string& path) {
  const auto it = obj.find(key);
  if (it == obj.end()) fail_at(path + "." + key, "required key is missing");
  if (!it->is_number()) {
    fail_at(path + "." + key, fmt::format("must be a number, got {} {}", json_type_name(*it), it->dump()));
  }
  const double v = it->get<double>();
  if (!std::isfinite(v)) fail_at(path + "." + key, fmt::format("must be finite, got {}", v));
  return v;
}

}  // namespace

control::ParameterBox parse_uncertainty(const json& j, const std::array<double, 6>& nominal) {
  if (!j.is_object()) throw std::invalid_argument("uncertainty: must be a JSON object");
  const std::vector<std::string_view> names(control::uncertain_parameter_names.begin(),
                                            control::uncertain_parameter_names.end());
  control::ParameterBox box{nominal, nominal, nominal};
  for (const auto& [key, value] : j.items()) {
    const auto pos = std::find(names.begin(), names.end(), key);
    if (pos == names.end()) {
      throw std::invalid_argument(fmt::format("uncertainty.{}: unknown key; did you mean '{}'?", key, nearest_key(key, names)));
    }
    const auto i = static_cast<std::size_t>(pos - names.begin());
    if (!value.is_object()) fail_at(key, "must be an object with \"relative\", or \"min\" and \"max\"");
    const std::string unit = control::uncertain_parameter_units[i];
    const bool spin = key == "spin";
    const double orbit_rate = nominal[4];
    for (const auto& [k2, v2] : value.items()) {
      const bool known = k2 == "relative" || k2 == "min" || k2 == "max" || (spin && (k2 == "min_ratio" || k2 == "max_ratio"));
      if (!known) {
        std::vector<std::string_view> opts{"relative", "min", "max"};
        if (spin) { opts.push_back("min_ratio"); opts.push_back("max_ratio"); }
        throw std::invalid_argument(fmt::format("uncertainty.{}.{}: unknown key; did you mean '{}'?", key, k2, nearest_key(k2, opts)));
      }
      (void)v2;
    }
    if (value.contains("relative")) {
      if (value.size() != 1) fail_at(key, "give either \"relative\" or absolute bounds, not both");
      const double r = finite_number(value, "relative", key);
      if (!(r >= 0.0 && r < 1.0)) fail_at(key + ".relative", fmt::format("must be in [0, 1), got {}", r));
      const double a = nominal[i] * (1.0 - r), b = nominal[i] * (1.0 + r);
      box.lower[i] = std::min(a, b);
      box.upper[i] = std::max(a, b);
    } else if (spin && (value.contains("min_ratio") || value.contains("max_ratio"))) {
      box.lower[i] = finite_number(value, "min_ratio", key) * orbit_rate;
      box.upper[i] = finite_number(value, "max_ratio", key) * orbit_rate;
    } else {
      box.lower[i] = finite_number(value, "min", key);
      box.upper[i] = finite_number(value, "max", key);
    }
    if (!(box.lower[i] <= box.upper[i])) {
      fail_at(key, fmt::format("min must be <= max, got [{}, {}] {}", box.lower[i], box.upper[i], unit));
    }
    if (!(box.lower[i] <= nominal[i] && nominal[i] <= box.upper[i])) {
      fail_at(key, fmt::format("the box [{}, {}] {} must contain the nominal value {}", box.lower[i], box.upper[i], unit, nominal[i]));
    }
    const bool positive = i >= 2 && i <= 4;
    if ((i <= 1 && box.lower[i] < 0.0) || (positive && box.lower[i] <= 0.0)) {
      fail_at(key, fmt::format("the box must stay {} 0 {}, got lower bound {}", positive ? ">" : ">=", unit, box.lower[i]));
    }
  }
  if (box.upper[2] > 2.0 * box.lower[3]) {
    throw std::invalid_argument(fmt::format(
        "uncertainty: the box allows inertia_normal {} > 2 * inertia_transverse {} kg m^2 (no rigid body)",
        box.upper[2], box.lower[3]));
  }
  return box;
}

control::ParameterBox load_uncertainty_file(const std::string& path, const std::array<double, 6>& nominal) {
  return parse_uncertainty(read_json_file(path, "uncertainty"), nominal);
}

}  // namespace sailcone::config
