#include "sailcone/config/config_fields.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "sailcone/exceptions.hpp"

namespace sailcone::config {

namespace {

/// A bound or a default as a reader writes it: 0.5, 1e-10, 1e+09 -> 1e9, 100.
std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  std::string s = fmt::format("{:g}", v);
  if (const auto e = s.find("e+"); e != std::string::npos) s.erase(e + 1, 1);
  if (const auto e = s.find("e0"); e != std::string::npos) s.erase(e + 1, 1);
  if (const auto e = s.find("e-0"); e != std::string::npos) s.erase(e + 2, 1);
  return s;
}

/// A table cell: the pipe would end the cell.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string range_text(const Range& r, std::string_view unit) {
  const std::string u = unit.empty() ? "" : fmt::format(" [{}]", unit);
  if (std::isinf(r.hi) && std::isinf(r.lo)) return fmt::format("must be finite{}", u);
  if (std::isinf(r.hi)) return fmt::format("must be {} {}{}", r.lo_inclusive ? ">=" : ">", r.lo, u);
  if (std::isinf(r.lo)) return fmt::format("must be {} {}{}", r.hi_inclusive ? "<=" : "<", r.hi, u);
  return fmt::format("must be in {}{}, {}{}{}", r.lo_inclusive ? "[" : "(", r.lo, r.hi, r.hi_inclusive ? "]" : ")", u);
}

std::string range_table_text(const Range& r) {
  if (std::isinf(r.hi) && std::isinf(r.lo)) return "—";
  if (std::isinf(r.hi)) return fmt::format("{} {}", r.lo_inclusive ? "≥" : ">", number_text(r.lo));
  if (std::isinf(r.lo)) return fmt::format("{} {}", r.hi_inclusive ? "≤" : "<", number_text(r.hi));
  return fmt::format("{}{}, {}{}", r.lo_inclusive ? "[" : "(", number_text(r.lo), number_text(r.hi),
                     r.hi_inclusive ? "]" : ")");
}

std::string_view field_kind_name(FieldKind k) {
  switch (k) {
    case FieldKind::number:
      return "number";
    case FieldKind::integer:
      return "integer";
    case FieldKind::string:
      return "string";
    case FieldKind::boolean:
      return "boolean";
    case FieldKind::object:
      return "object";
    case FieldKind::array:
      return "array";
    case FieldKind::value:
      break;
  }
  return "value";
}

std::vector<SectionDoc> config_sections() {
  std::vector<SectionDoc> all = simulation_sections();
  for (auto part : {trade_sections(), uncertainty_sections()}) {
    for (SectionDoc& s : part) all.push_back(std::move(s));
  }
  return all;
}

SectionDoc config_section(std::string_view path) {
  std::string names;
  for (SectionDoc& s : config_sections()) {
    if (s.path == path) return std::move(s);
    names += fmt::format("{}{}", names.empty() ? "" : ", ", s.path);
  }
  throw input_error(fmt::format("section: must be one of {}, got '{}'", names, path));
}

std::string fields_markdown(const SectionDoc& section) {
  std::string out = "| key | kind, unit | range | default | meaning |\n|---|---|---|---|---|\n";
  for (const FieldDoc& f : section.fields) {
    const bool numeric = f.kind == FieldKind::number || f.kind == FieldKind::integer;
    const std::string unit = f.unit.empty() ? std::string(numeric ? ", –" : "") : fmt::format(", {}", f.unit);
    const std::string range = !f.range_note.empty() ? std::string(f.range_note) : range_table_text(f.range);
    bool second_form = false;  // its default is its first form's
    for (const auto& pair : section.exclusive) second_form = second_form || pair.second == f.key;
    const std::string dflt = f.default_value          ? number_text(*f.default_value)
                             : second_form            ? std::string("—")
                             : f.default_text.empty() ? std::string("none")
                                                      : std::string(f.default_text);
    out += fmt::format("| `{}` | {}{} | {} | {} | {} |\n", f.key, field_kind_name(f.kind), unit, cell(range),
                       cell(dflt), cell(f.meaning));
  }
  if (!section.exclusive.empty()) {
    std::string pairs;
    for (const auto& [a, b] : section.exclusive)
      pairs += fmt::format("{}`{}` or `{}`", pairs.empty() ? "" : "; ", a, b);
    out += fmt::format("\nTwo forms of one key, give one: {}.\n", pairs);
  }
  return out;
}

std::string with_generated_tables(std::string_view markdown) {
  static constexpr std::string_view open = "<!-- fields: ";
  static constexpr std::string_view close = "<!-- end fields -->";
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t start = markdown.find(open, at);
    if (start == std::string_view::npos) break;
    const std::size_t name_end = markdown.find(" -->", start);
    if (name_end == std::string_view::npos) throw input_error("config.md: a '<!-- fields: ' marker is not closed");
    const std::string_view path = markdown.substr(start + open.size(), name_end - start - open.size());
    const std::size_t body = markdown.find('\n', name_end);
    const std::size_t end = markdown.find(close, name_end);
    if (body == std::string_view::npos || end == std::string_view::npos) {
      throw input_error(fmt::format("config.md: the table of '{}' has no '{}'", path, close));
    }
    out += markdown.substr(at, body + 1 - at);
    out += fields_markdown(config_section(path));
    out += close;
    at = end + close.size();
  }
  out += markdown.substr(at);
  return out;
}

}  // namespace sailcone::config
