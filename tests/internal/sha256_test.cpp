// SHA-256 against the FIPS 180-4 examples (NIST CSRC "SHA256.pdf" and the long-message test).
#include "sailcone/internal/sha256.hpp"

#include <fstream>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "sailcone/output/io_error.hpp"
#include "support/temp_dir.hpp"

namespace sailcone::output {
namespace {

TEST(Sha256, FipsExamples) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PiecesEqualTheWhole) {
  // The trade study hashes its files as it writes them, record by record.
  std::string text;
  for (int i = 0; i < 300000; ++i) text += static_cast<char>(i * 13 + i / 7);
  Sha256 s;
  for (std::size_t at = 0, n = 1; at < text.size(); at += n, n = n * 3 % 70001 + 1)
    s.update(std::string_view(text).substr(at, n));
  EXPECT_EQ(s.hex(), sha256_hex(text));
  Sha256 abc;
  for (char c : std::string("abc")) abc.update(&c, 1);
  EXPECT_EQ(abc.hex(), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");  // FIPS 180-4
}

TEST(Sha256, FileEqualsBytes) {
  const auto dir = test::fresh_dir("sha");
  std::string text;
  for (int i = 0; i < 100000; ++i) text += static_cast<char>(i * 7);
  std::ofstream(dir / "f", std::ios::binary) << text;
  EXPECT_EQ(sha256_file_hex(dir / "f"), sha256_hex(text));
  EXPECT_THROW((void)sha256_file_hex(dir / "missing"), io_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::output
