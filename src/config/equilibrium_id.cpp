#include "sailcone/config/equilibrium_id.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "sailcone/config/json_reader.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone::config {

EquilibriumId parse_equilibrium_id(std::string_view text, std::string_view field) {
  std::string id(text);
  int sign = 0;
  if (!id.empty() && (id.back() == '+' || id.back() == '-')) {
    sign = id.back() == '+' ? 1 : -1;
    id.pop_back();
  }
  const auto type = equilibria::type_from_id(id);
  if (!type) {
    std::vector<std::string_view> ids;
    for (auto t : equilibria::all_equilibrium_types) ids.push_back(equilibria::type_id(t));
    throw input_error(
        fmt::format("{}: unknown type '{}'; did you mean '{}'? (types: I.A, I.B, "
                    "II.A.1, II.A.2, II.B.nadir, II.B.antinadir, III.A.1, III.A.2, "
                    "III.B(+pi/2), III.B(-pi/2), with an optional + or - for the sign of cos beta)",
                    field, text, nearest_key(id, ids)));
  }
  return {*type, sign};
}

}  // namespace sailcone::config
