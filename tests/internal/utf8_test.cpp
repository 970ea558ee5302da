// Text from the operating system made fit for JSON (issue 13 item 13: a file name with a
// 0xFF byte made three commands fail after writing).
#include "sailcone/internal/utf8.hpp"

#include <gtest/gtest.h>

namespace sailcone {
namespace {

TEST(Utf8, WellFormedTextIsUnchanged) {
  for (const char* s : {"", "analysis/paper-example.json", "r\xc3\xa9sum\xc3\xa9", "\xe2\x82\xac 5",
                        "\xf0\x9f\x9b\xb0 sail", "a\\xff literal"}) {
    EXPECT_TRUE(is_utf8(s)) << s;
    EXPECT_EQ(utf8_text(s), s);
  }
}

TEST(Utf8, IllFormedBytesAreEscapedOneByOne) {
  EXPECT_FALSE(is_utf8("t\xff.json"));
  EXPECT_EQ(utf8_text("t\xff.json"), "t\\xff.json");
  // Overlong '/', a lone continuation byte, a truncated 3-byte sequence, a surrogate and a
  // code point above U+10FFFF: each byte of the bad sequence escaped, the rest kept.
  EXPECT_EQ(utf8_text("\xc0\xaf"), "\\xc0\\xaf");
  EXPECT_EQ(utf8_text("a\x80"
                      "b"),
            "a\\x80b");
  EXPECT_EQ(utf8_text("\xe2\x82"), "\\xe2\\x82");
  EXPECT_EQ(utf8_text("\xed\xa0\x80"), "\\xed\\xa0\\x80");
  EXPECT_EQ(utf8_text("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");
  EXPECT_EQ(utf8_text("\xe2\x82\xac\xff"), "\xe2\x82\xac\\xff");
  for (const char* s : {"\xc0\xaf", "a\x80", "\xe2\x82", "\xed\xa0\x80", "\xf4\x90\x80\x80"}) {
    EXPECT_FALSE(is_utf8(s)) << s;
    EXPECT_TRUE(is_utf8(utf8_text(s)));
  }
}

}  // namespace
}  // namespace sailcone
