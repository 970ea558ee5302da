// A config the repository ships in analysis/, parsed (tests that run the real cases).
#pragma once

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace sailcone::test {

inline nlohmann::json shipped_config(const std::string& name) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/" + name);
  return nlohmann::json::parse(in);
}

}  // namespace sailcone::test
