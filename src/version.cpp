#include "sailcone/version.hpp"

namespace sailcone {
std::string_view version() {
  return SAILCONE_VERSION;
}
}  // namespace sailcone
