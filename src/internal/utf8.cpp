#include "sailcone/internal/utf8.hpp"

#include <cstddef>
#include <cstdint>

namespace sailcone {

namespace {

/// Length of the well-formed UTF-8 sequence starting at bytes[i], or 0 when there is none.
std::size_t sequence_length(std::string_view bytes, std::size_t i) {
  const auto at = [&](std::size_t j) { return static_cast<std::uint8_t>(bytes[j]); };
  const std::uint8_t b0 = at(i);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  std::uint8_t lo = 0x80, hi = 0xbf;  // allowed range of the second byte (Table 3-7, Unicode)
  if (b0 >= 0xc2 && b0 <= 0xdf)
    n = 2;
  else if (b0 == 0xe0) {
    n = 3;
    lo = 0xa0;
  } else if (b0 >= 0xe1 && b0 <= 0xec)
    n = 3;
  else if (b0 == 0xed) {
    n = 3;
    hi = 0x9f;
  }  // no surrogates
  else if (b0 >= 0xee && b0 <= 0xef)
    n = 3;
  else if (b0 == 0xf0) {
    n = 4;
    lo = 0x90;
  } else if (b0 >= 0xf1 && b0 <= 0xf3)
    n = 4;
  else if (b0 == 0xf4) {
    n = 4;
    hi = 0x8f;
  }  // at most U+10FFFF
  else
    return 0;
  if (i + n > bytes.size()) return 0;
  if (at(i + 1) < lo || at(i + 1) > hi) return 0;
  for (std::size_t j = 2; j < n; ++j) {
    if (at(i + j) < 0x80 || at(i + j) > 0xbf) return 0;
  }
  return n;
}

}  // namespace

bool is_utf8(std::string_view bytes) {
  for (std::size_t i = 0; i < bytes.size();) {
    const std::size_t n = sequence_length(bytes, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string utf8_text(std::string_view bytes) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size());
  for (std::size_t i = 0; i < bytes.size();) {
    const std::size_t n = sequence_length(bytes, i);
    if (n == 0) {
      const auto b = static_cast<std::uint8_t>(bytes[i]);
      out += "\\x";
      out += hex[b >> 4];
      out += hex[b & 0xf];
      ++i;
    } else {
      out.append(bytes.substr(i, n));
      i += n;
    }
  }
  return out;
}

std::size_t utf8_length(std::string_view text) {
  std::size_t n = 0;
  for (char ch : text) n += (static_cast<unsigned char>(ch) & 0xC0u) != 0x80u;
  return n;
}

}  // namespace sailcone
