// The CLI turns the library's field names into its own flags, and nothing else.
#include <gtest/gtest.h>

#include "sailcone/cli/command.hpp"

namespace sailcone::cli {
namespace {

TEST(TranslateFields, LeadingAndQuotedFieldsBecomeFlags) {
  const FieldFlags f{{"beta", "--beta"}, {"phi", "--phi"}, {"spin_ratio", "--spin"}, {"force", "--force"}};
  EXPECT_EQ(translate_fields("beta: must be in [0, pi] rad, got 4", f), "--beta: must be in [0, pi] rad, got 4");
  EXPECT_EQ(translate_fields("`beta`/`phi`: (beta, phi) = (1, 0.3)", f), "--beta/--phi: (beta, phi) = (1, 0.3)");
  EXPECT_EQ(translate_fields("target: give `beta`, `phi` and `spin_ratio`", f),
            "target: give --beta, --phi and --spin");
  // Key paths of configs and unknown quoted words are left alone.
  EXPECT_EQ(translate_fields("sailcraft.sail_mass: must be > 0 [kg], got -1", f),
            "sailcraft.sail_mass: must be > 0 [kg], got -1");
  EXPECT_EQ(translate_fields("out: x; pass `force` or `other`", f), "out: x; pass --force or `other`");
  EXPECT_EQ(translate_fields("no colon `", f), "no colon `");
}

}  // namespace
}  // namespace sailcone::cli
