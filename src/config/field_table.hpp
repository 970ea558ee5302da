// sailcone (private to src/config) — a config section read through its table: the keys allowed (and the
// nearest one for an unknown key), each number checked against its row's range and unit, the
// defaults of absent keys, the pairs of exclusive forms, and a setter per row that puts the
// value where it belongs. The rows' documentation is public (config/config_fields.hpp); the
// setters are the parser's own.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/config_fields.hpp"
#include "sailcone/config/json_reader.hpp"

namespace sailcone::config::internal {

/// One row: its documentation and how its value reaches the draft being filled.
template <class Draft>
struct Field {
  using Setter = void (*)(Draft&, double);
  using JsonSetter = void (*)(Draft&, const nlohmann::json&, const std::string&);
  Field(FieldDoc doc_, Setter set_ = nullptr, JsonSetter set_json_ = nullptr, bool absent_as_empty_ = false)
      : doc(doc_), set(set_), set_json(set_json_), absent_as_empty(absent_as_empty_) {}
  FieldDoc doc;
  /// Numbers and integers: the checked value, in the row's unit.
  Setter set;
  /// Every other kind: the JSON value and its key path, checked by the setter.
  JsonSetter set_json;
  /// An object row whose setter also runs when the key is absent (with {}), so that the
  /// defaults of its own rows apply.
  bool absent_as_empty;
};

template <class Draft>
struct Section {
  Section(std::string_view path_, std::vector<Field<Draft>> fields_,
          std::vector<std::pair<std::string_view, std::string_view>> exclusive_ = {})
      : path(path_), fields(std::move(fields_)), exclusive(std::move(exclusive_)) {}
  std::string_view path;  ///< for the reference table; a read may be at another path
  std::vector<Field<Draft>> fields;
  std::vector<std::pair<std::string_view, std::string_view>> exclusive;

  [[nodiscard]] std::vector<std::string_view> keys() const {
    std::vector<std::string_view> k;
    k.reserve(fields.size());
    for (const Field<Draft>& f : fields) k.push_back(f.doc.key);
    return k;
  }

  [[nodiscard]] SectionDoc doc() const {
    SectionDoc d{std::string(path), {}, exclusive};
    for (const Field<Draft>& f : fields) d.fields.push_back(f.doc);
    return d;
  }

  [[nodiscard]] const FieldDoc& row(std::string_view key) const {
    for (const Field<Draft>& f : fields) {
      if (f.doc.key == key) return f.doc;
    }
    throw std::logic_error(fmt::format("{}: no row '{}' in the field table", path, key));
  }

  /// Reads `obj` (an object at key path `at`) into `d`, row by row in the table's order.
  void read(const nlohmann::json& obj, std::string_view at, Draft& d) const {
    check_object_keys(obj, at, keys());
    for (const auto& [a, b] : exclusive) {
      if (obj.contains(a) && obj.contains(b)) fail(at, fmt::format("give {} or {}, not both", a, b));
    }
    for (const Field<Draft>& f : fields) {
      const auto it = obj.find(f.doc.key);
      if (f.doc.kind == FieldKind::number || f.doc.kind == FieldKind::integer) {
        const auto v = ranged_number(obj, at, f.doc.key, f.doc.range, f.doc.unit);
        if (v && f.doc.kind == FieldKind::integer && *v != std::floor(*v)) {
          fail(key_path(at, f.doc.key), fmt::format("must be a whole number, got {}", *v));
        }
        if (v)
          f.set(d, *v);
        else if (f.doc.default_value)
          f.set(d, *f.doc.default_value);
      } else if (it != obj.end()) {
        f.set_json(d, *it, key_path(at, f.doc.key));
      } else if (f.absent_as_empty) {
        f.set_json(d, nlohmann::json::object(), key_path(at, f.doc.key));
      }
    }
  }
};

}  // namespace sailcone::config::internal
