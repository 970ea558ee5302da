#include "sailcone/output/record_seal.hpp"

#include <fmt/format.h>

#include "sailcone/hash.hpp"

namespace sailcone::output {

namespace {
constexpr std::string_view check_key = ",\"check\":\"";
constexpr std::size_t hex_digits = 16;
}  // namespace

std::string seal_record(std::string line) {
  const bool newline = !line.empty() && line.back() == '\n';
  if (newline) line.pop_back();
  const std::uint64_t h = fnv1a64(line);
  line.pop_back();  // the closing '}'
  line += fmt::format("{}{:016x}\"}}", check_key, h);
  if (newline) line.push_back('\n');
  return line;
}

std::optional<std::string> seal_error(std::string_view line) {
  const std::size_t tail = check_key.size() + hex_digits + 2;  // ,"check":"<hex>"}
  if (line.size() < tail + 2 || line.front() != '{' || line.substr(line.size() - 2) != "\"}") {
    return std::string("no checksum at its end");
  }
  const std::string_view key = line.substr(line.size() - tail, check_key.size());
  if (key != check_key) return std::string("no checksum at its end");
  const std::string_view hex = line.substr(line.size() - hex_digits - 2, hex_digits);
  std::string body(line.substr(0, line.size() - tail));
  body.push_back('}');
  if (fmt::format("{:016x}", fnv1a64(body)) != hex) return std::string("checksum does not match its content");
  return std::nullopt;
}

}  // namespace sailcone::output
