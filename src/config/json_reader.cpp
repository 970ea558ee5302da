#include "sailcone/config/json_reader.hpp"

#include "sailcone/exceptions.hpp"
#include "sailcone/internal/utf8.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace sailcone::config {

using nlohmann::json;

namespace {

/// A character iterator that tells how far the parser has read, so that the SAX handler
/// below can say where a duplicate key is (nlohmann's SAX calls carry no position).
struct CountingIterator {
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* p = nullptr;
  const char* begin = nullptr;
  std::size_t* read = nullptr;
  reference operator*() const { return *p; }
  CountingIterator& operator++() {
    ++p;
    *read = static_cast<std::size_t>(p - begin);
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p == o.p; }
  bool operator!=(const CountingIterator& o) const { return p != o.p; }
};

/// A DOM parser on nlohmann's public SAX interface (json_sax), with the key path of where it
/// is: refuses a key given twice in one object and says where a number overflows, both with the
/// key path and the line and column.
class TrackingSax final : public nlohmann::json_sax<json> {
 public:
  TrackingSax(json& root, const std::size_t& read) : root_(root), read_(read) {}

  bool null() override { return done(put(nullptr)); }
  bool boolean(bool v) override { return done(put(v)); }
  bool number_integer(number_integer_t v) override { return done(put(v)); }
  bool number_unsigned(number_unsigned_t v) override { return done(put(v)); }
  bool number_float(number_float_t v, const string_t&) override { return done(put(v)); }
  bool string(string_t& v) override { return done(put(std::move(v))); }
  bool binary(binary_t& v) override { return done(put(json::binary(std::move(v)))); }
  bool start_object(std::size_t) override {
    frames_.push_back({false, 0, {}, {}});
    open_.push_back(put(json::object()));
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    value();
    open_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    frames_.push_back({true, 0, {}, {}});
    open_.push_back(put(json::array()));
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    value();
    open_.pop_back();
    return true;
  }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) {
      duplicate_ = path();
      duplicate_at_ = read_;
      return false;  // stops the parser: the caller reports it
    }
    slot_ = &(*open_.back())[k];
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::json::exception& ex) override {
    error_path_ = path();
    error_at_ = position;
    error_token_ = token;
    error_id_ = ex.id;
    error_text_ = ex.what();
    return false;
  }

  [[nodiscard]] std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array)
        p += fmt::format("[{}]", f.index);
      else if (!f.key.empty())
        p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }

  std::string duplicate_;
  std::size_t duplicate_at_ = 0;
  std::string error_path_, error_token_, error_text_;
  std::size_t error_at_ = 0;
  int error_id_ = 0;

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
    std::set<std::string> keys;
  };
  /// A finished value in an array moves its index on (so during a value the index is its own).
  void value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  /// The value goes where the parser is: the root, the end of the open array, or the slot the
  /// last key made in the open object. Returns where it went.
  json* put(json v) {
    if (open_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    json& top = *open_.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    *slot_ = std::move(v);
    return slot_;
  }
  bool done(const json*) {
    value();
    return true;
  }
  json& root_;
  std::vector<json*> open_;  ///< the objects and arrays being filled, innermost last
  json* slot_ = nullptr;     ///< in the innermost object, the member the last key names
  std::vector<Frame> frames_;
  const std::size_t& read_;
};

std::pair<std::size_t, std::size_t> line_and_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace

json parse_json_text(std::string_view text, std::string_view field, std::string_view origin) {
  json root;
  std::size_t read = 0;
  TrackingSax sax(root, read);
  const CountingIterator first{text.data(), text.data(), &read};
  const CountingIterator last{text.data() + text.size(), text.data(), &read};
  if (json::sax_parse(first, last, &sax)) return root;
  if (!sax.duplicate_.empty()) {
    const auto [line, column] = line_and_column(text, sax.duplicate_at_);
    fail(field, fmt::format("{}: the key is given twice; a JSON object takes each key once ('{}' line {}, column {})",
                            sax.duplicate_, origin, line, column));
  }
  // The parser stands just after the offending token: point at its first character.
  const std::size_t start = sax.error_at_ >= sax.error_token_.size() ? sax.error_at_ - sax.error_token_.size() : 0;
  const auto [line, column] = line_and_column(text, start);
  const std::string where = sax.error_path_.empty() ? std::string() : sax.error_path_ + ": ";
  if (sax.error_id_ == 406) {  // out_of_range: a number no double can hold
    fail(field, fmt::format("{}the number {} is outside the range of a double (magnitude at most about 1.8e308) ('{}' "
                            "line {}, column {})",
                            where, sax.error_token_, origin, line, column));
  }
  fail(field, fmt::format("{}'{}' is not valid JSON: {}", where, origin, sax.error_text_));
}

namespace {
/// Control bytes (a NUL would cut the message short, an ESC would reach the terminal) and
/// bytes that are not UTF-8 shown as \xNN; everything else as it is.
std::string printable(std::string_view raw) {
  const std::string text = utf8_text(raw);
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", static_cast<unsigned>(u));
    else
      out += c;
  }
  return out;
}
}  // namespace

void fail(std::string_view path, const std::string& msg) {
  throw input_error(fmt::format("{}: {}", printable(path), printable(msg)));
}

std::string key_path(std::string_view path, std::string_view key) {
  return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

std::string json_type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::binary:
      return "binary data";
    default:
      return "a number";
  }
}

void check_object_keys(const json& obj, std::string_view path, const std::vector<std::string_view>& valid) {
  if (!obj.is_object()) fail(path, fmt::format("must be an object, got {}", json_type_name(obj)));
  for (const auto& [key, value] : obj.items()) {
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      fail(key_path(path, key), fmt::format("unknown key; did you mean '{}'?", nearest_key(key, valid)));
    }
  }
}

std::string nearest_key(std::string_view key, const std::vector<std::string_view>& candidates) {
  std::string_view best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    // Levenshtein distance with one rolling row.
    std::vector<std::size_t> row(c.size() + 1);
    for (std::size_t j = 0; j <= c.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= key.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= c.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (key[i - 1] == c[j - 1] ? 0u : 1u)});
        diag = up;
      }
    }
    if (row[c.size()] < best_d) {
      best_d = row[c.size()];
      best = c;
    }
  }
  return std::string(best);
}

std::optional<double> ranged_number(const json& obj, std::string_view path, std::string_view key, const Range& range,
                                    std::string_view unit) {
  const auto it = obj.find(key);
  if (it == obj.end()) return std::nullopt;
  const std::string full = key_path(path, key);
  if (!it->is_number()) {
    // A string or a boolean is quoted too (an array or an object could be long; null says itself).
    fail(full, fmt::format("must be a number{}, got {}{}", unit.empty() ? "" : fmt::format(" [{}]", unit),
                           json_type_name(*it), it->is_string() || it->is_boolean() ? " " + it->dump() : ""));
  }
  const double v = it->get<double>();
  if (!std::isfinite(v)) fail(full, fmt::format("must be finite, got {}", v));
  const bool lo_ok = range.lo_inclusive ? v >= range.lo : v > range.lo;
  const bool hi_ok = range.hi_inclusive ? v <= range.hi : v < range.hi;
  if (!lo_ok || !hi_ok) fail(full, fmt::format("{}, got {}", range_text(range, unit), v));
  return v;
}

std::optional<std::string> choice(const json& obj, std::string_view path, std::string_view key,
                                  const std::vector<std::string_view>& choices) {
  const auto it = obj.find(key);
  if (it == obj.end()) return std::nullopt;
  std::string listed;
  for (const std::string_view c : choices) listed += fmt::format("{}\"{}\"", listed.empty() ? "" : ", ", c);
  if (!it->is_string())
    fail(key_path(path, key), fmt::format("must be one of {}, got {}", listed, json_type_name(*it)));
  const std::string v = it->get<std::string>();
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    fail(key_path(path, key), fmt::format("must be one of {}, got \"{}\"", listed, v));
  }
  return v;
}

CaseAndSection split_case_and_section(const json& config, std::string_view section, std::string_view origin) {
  if (!config.is_object()) {
    throw input_error(fmt::format("{}: the config must be a JSON object, got {}", origin, json_type_name(config)));
  }
  const auto it = config.find(section);
  if (it == config.end()) fail(section, "required object is missing");
  CaseAndSection out{config, *it};
  out.case_part.erase(std::string(section));
  return out;
}

json read_json_file(const std::string& path, std::string_view field) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) {
    fail(field, fmt::format("cannot read '{}': {}", path, ec.message()));  // a symlink loop, a name too long, ...
  }
  if (ec || !fs::exists(st)) fail(field, fmt::format("cannot read '{}': no such file", path));
  if (!fs::is_regular_file(st)) fail(field, fmt::format("cannot read '{}': not a regular file", path));
  const auto size = fs::file_size(path, ec);
  if (!ec && size > max_config_bytes) {
    fail(field, fmt::format("'{}' is {} bytes; a config must be at most {} bytes", path, size, max_config_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(field, fmt::format("cannot open '{}' for reading: {}", path, std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail(field, fmt::format("error reading '{}'", path));
  return parse_json_text(text.str(), field, path);
}

}  // namespace sailcone::config
