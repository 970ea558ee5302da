// sailcone — version of the library and tool (set once, in CMakeLists.txt).
#pragma once

#include <string_view>

namespace sailcone {
[[nodiscard]] std::string_view version();
}  // namespace sailcone
