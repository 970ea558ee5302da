#include "sailcone/config/solar_activity_file.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "sailcone/exceptions.hpp"

namespace sailcone::config {

std::shared_ptr<const atmosphere::SolarActivityProfile> load_solar_activity_profile(const std::string& path,
                                                                                    std::string_view key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(fmt::format("{}: cannot read the profile table \"{}\"", key, path));
  std::ostringstream s;
  s << in.rdbuf();
  return std::make_shared<const atmosphere::SolarActivityProfile>(
      atmosphere::parse_solar_activity_profile(s.str(), path, key));
}

}  // namespace sailcone::config
