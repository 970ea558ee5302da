// FNV-1a 64 against the published test vectors (Fowler, Noll, Vo: fnv_test.c).
#include "sailcone/hash.hpp"

#include <gtest/gtest.h>

namespace sailcone {
namespace {

TEST(Hash, PublishedFnv1a64Vectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

}  // namespace
}  // namespace sailcone
