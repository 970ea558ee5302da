// Equilibrium names as users write them: every paper type, with or without the sign of cos b.
#include "sailcone/config/equilibrium_id.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace sailcone::config {
namespace {

using equilibria::EquilibriumType;

TEST(EquilibriumId, EveryTypeWithAndWithoutSign) {
  for (EquilibriumType t : equilibria::all_equilibrium_types) {
    const std::string id(equilibria::type_id(t));
    EXPECT_EQ(parse_equilibrium_id(id, "target").type, t) << id;
    EXPECT_EQ(parse_equilibrium_id(id, "target").cos_beta_sign, 0);
    EXPECT_EQ(parse_equilibrium_id(id + "+", "target").cos_beta_sign, 1);
    EXPECT_EQ(parse_equilibrium_id(id + "-", "target").cos_beta_sign, -1);
  }
  EXPECT_EQ(parse_equilibrium_id("III.B(+pi/2)-", "t").type, EquilibriumType::iii_b_plus);
}

TEST(EquilibriumId, UnknownNamesTheFieldAndTheNearest) {
  try {
    (void)parse_equilibrium_id("III.A.3+", "target");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("target: unknown type 'III.A.3+'; did you mean 'III.A.1'?", 0), 0u)
        << e.what();
  }
  EXPECT_THROW((void)parse_equilibrium_id("", "target"), std::invalid_argument);
}

}  // namespace
}  // namespace sailcone::config
