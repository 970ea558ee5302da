// sailcone — reading an equilibrium's name as users write it: the paper's type (I.A, II.B.nadir,
// III.A.2, III.B(+pi/2), ...; Sec. III, Eqs. 28-31) with an optional + or - for the sign of
// cos beta (the paper's designation of the two branches of each type III family).
#pragma once

#include <string_view>

#include "sailcone/equilibria/equilibrium.hpp"

namespace sailcone::config {

struct EquilibriumId {
  equilibria::EquilibriumType type;
  int cos_beta_sign;  ///< +1 or -1 when a sign was written, else 0
};

/// Throws std::invalid_argument "FIELD: unknown type 'X'; did you mean 'Y'? (types: ...)".
[[nodiscard]] EquilibriumId parse_equilibrium_id(std::string_view text, std::string_view field);

}  // namespace sailcone::config
