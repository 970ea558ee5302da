#include "sailcone/api/cases.hpp"

#include "sailcone/config/case_config.hpp"

namespace sailcone {

Case paper_example() {
  return config::default_case();
}

Case load_case(const std::filesystem::path& path) {
  return config::load_case_file(path.string());
}

}  // namespace sailcone
