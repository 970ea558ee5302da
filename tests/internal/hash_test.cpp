// FNV-1a 64 against the published test vectors (Fowler, Noll, Vo: fnv_test.c); XXH3-64 against
// the empty-input value of xxHash's own sanity check, and its sensitivity to every byte.
#include "sailcone/internal/hash.hpp"

#include <string>

#include <gtest/gtest.h>

namespace sailcone {
namespace {

TEST(Hash, PublishedFnv1a64Vectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(Hash, Xxh3OfTheEmptyInputAndEveryByteMatters) {
  EXPECT_EQ(xxh3_64(""), 0x2D06800538D394C2ull);  // xxHash's sanity check, seed 0
  const std::string base(300, 'a');
  for (std::size_t i = 0; i < base.size(); i += 37) {
    std::string edited = base;
    edited[i] = 'b';
    EXPECT_NE(xxh3_64(edited), xxh3_64(base)) << i;
  }
}

}  // namespace
}  // namespace sailcone
