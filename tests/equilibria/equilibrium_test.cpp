// Type labels and enum <-> string tables (Sec. III.B classification, Fig. 3).
#include "sailcone/equilibria/equilibrium.hpp"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace sailcone::equilibria {
namespace {

TEST(Equilibrium, IdsAreUniqueAndRoundTrip) {
  std::set<std::string> ids;
  for (EquilibriumType t : all_equilibrium_types) {
    ids.insert(std::string(type_id(t)));
    ASSERT_TRUE(type_from_id(type_id(t)).has_value());
    EXPECT_EQ(*type_from_id(type_id(t)), t);
  }
  EXPECT_EQ(ids.size(), all_equilibrium_types.size());
  EXPECT_FALSE(type_from_id("IV.A").has_value());
}

TEST(Equilibrium, LabelsFollowThePaper) {
  EXPECT_EQ(type_label(EquilibriumType::ii_b_nadir), "II.B");
  EXPECT_EQ(type_variant(EquilibriumType::ii_b_nadir), "nadir");
  EXPECT_EQ(type_label(EquilibriumType::iii_b_minus), "III.B");
  EXPECT_EQ(type_variant(EquilibriumType::iii_b_minus), "phi=-pi/2");
  EXPECT_TRUE(is_type_i(EquilibriumType::i_b));
  EXPECT_TRUE(is_type_ii(EquilibriumType::ii_a_2));
  EXPECT_TRUE(is_type_iii(EquilibriumType::iii_a_1));
  EXPECT_EQ(verdict_label(Verdict::marginal), "marginal");
}

}  // namespace
}  // namespace sailcone::equilibria
