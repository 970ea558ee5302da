#include "sailcone/internal/record_seal.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <iterator>

#include <fmt/format.h>

#include "sailcone/internal/hash.hpp"

namespace sailcone::output {

namespace {
constexpr std::string_view check_key = ",\"check\":\"";
constexpr std::size_t hex_digits = 16;

/// Version 1's checksum of a record (journals written before XXH3): FNV-1a's step over 8-byte words (little-endian, the
/// tail zero-padded, then the length), finished with a xor-shift-multiply mix. Byte-wise FNV-1a cost as much as the
/// analysis of a point; this is eight times fewer multiplications and still changes with any edited byte.
std::uint64_t record_hash_v1(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t w = 0;
    std::memcpy(&w, bytes.data() + i, 8);
    if constexpr (std::endian::native == std::endian::big) w = __builtin_bswap64(w);  // little-endian words everywhere
    h = (h ^ w) * 1099511628211ull;
  }
  std::uint64_t tail = 0;
  for (std::size_t b = bytes.size(); b > i; --b) tail = (tail << 8) | static_cast<unsigned char>(bytes[b - 1]);
  h = (h ^ tail) * 1099511628211ull;
  h = (h ^ bytes.size()) * 1099511628211ull;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  return h;
}

std::uint64_t record_hash(std::string_view bytes, int version) {
  return version == 1 ? record_hash_v1(bytes) : xxh3_64(bytes);
}

}  // namespace

std::string seal_record(std::string line, int version) {
  const bool newline = !line.empty() && line.back() == '\n';
  if (newline) line.pop_back();
  const std::uint64_t h = record_hash(line, version);
  line.pop_back();  // the closing '}'
  line += check_key;
  fmt::format_to(std::back_inserter(line), "{:016x}\"}}", h);
  if (newline) line.push_back('\n');
  return line;
}

std::optional<std::string> seal_error(std::string_view line, int version) {
  const std::size_t tail = check_key.size() + hex_digits + 2;  // ,"check":"<hex>"}
  if (line.size() < tail + 2 || line.front() != '{' || line.substr(line.size() - 2) != "\"}") {
    return std::string("no checksum at its end");
  }
  const std::string_view key = line.substr(line.size() - tail, check_key.size());
  if (key != check_key) return std::string("no checksum at its end");
  const std::string_view hex = line.substr(line.size() - hex_digits - 2, hex_digits);
  std::string body(line.substr(0, line.size() - tail));
  body.push_back('}');
  if (fmt::format("{:016x}", record_hash(body, version)) != hex)
    return std::string("checksum does not match its content");
  return std::nullopt;
}

std::string unsealed(std::string_view line) {
  const std::size_t tail = check_key.size() + hex_digits + 2;
  std::string body(line.substr(0, line.size() - tail));
  body.push_back('}');
  return body;
}

}  // namespace sailcone::output
