#include "sailcone/model/sun.hpp"

#include <array>
#include <utility>

namespace sailcone::model {

namespace {
constexpr std::array<std::pair<SunDirection, std::string_view>, 2> table{{
    {SunDirection::orbit_normal, "orbit_normal"},
    {SunDirection::anti_orbit_normal, "anti_orbit_normal"},
}};
}  // namespace

Eigen::Vector3d sun_vector_L(SunDirection s) {
  return s == SunDirection::orbit_normal ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d(0, 0, -1);
}

std::string_view sun_direction_label(SunDirection s) {
  for (const auto& [v, name] : table) {
    if (v == s) return name;
  }
  return "unknown";
}

std::optional<SunDirection> sun_direction_from_label(std::string_view s) {
  for (const auto& [v, name] : table) {
    if (name == s) return v;
  }
  return std::nullopt;
}

}  // namespace sailcone::model
