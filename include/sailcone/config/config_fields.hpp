// sailcone — the config's key tables: a row for each key of the `simulation` and `trade`
// sections and of the uncertainty box (key, kind, unit, range, default, meaning). The parsers
// read their keys through these same rows (src/config/field_table.hpp, private to the readers), so the
// unknown-key check and its "did you mean", the type and range checks with their messages,
// the tables of docs/reference/config.md and the check of the `init` templates all come from
// one place. No equation of the paper is implemented here; the ranges are those of the
// quantities the paper's Eqs. (17)-(24) and (65)-(70) take.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sailcone::config {

/// The open end of a range (a key with no upper or lower bound).
inline constexpr double unbounded = std::numeric_limits<double>::infinity();

/// An interval of accepted values, for a number's check and its message.
struct Range {
  // A constructor, not an aggregate: rows give only the ends they bound.
  constexpr Range(double lo_ = -unbounded, double hi_ = unbounded, bool lo_inclusive_ = true, bool hi_inclusive_ = true)
      : lo(lo_), hi(hi_), lo_inclusive(lo_inclusive_), hi_inclusive(hi_inclusive_) {}
  double lo;          ///< lower end (may be -inf), in the key's unit
  double hi;          ///< upper end (may be +inf), in the key's unit
  bool lo_inclusive;  ///< lo itself accepted
  bool hi_inclusive;  ///< hi itself accepted
};

/// "must be > 0 [kg]", "must be in [0, 1]" (unit empty: dimensionless).
[[nodiscard]] std::string range_text(const Range& r, std::string_view unit);

/// "> 0", "[0, 1]", "[1e-14, 0.001]", "—" (no bound): a range as the reference tables write it.
[[nodiscard]] std::string range_table_text(const Range& r);

/// What JSON a key takes. Numbers and integers are checked against the row's range by the
/// table reader; the other kinds by the row's own reader (their rule is in `meaning`).
enum class FieldKind { number, integer, string, boolean, object, array, value };

/// "number", "integer", "string", "boolean", "object", "array", "value" (several forms).
[[nodiscard]] std::string_view field_kind_name(FieldKind k);

/// One key of one section.
struct FieldDoc {
  // A constructor, not an aggregate: a row names what it has, the rest is empty.
  FieldDoc(std::string_view key_, FieldKind kind_, std::string_view unit_ = {}, Range range_ = {},
           std::optional<double> default_value_ = {}, std::string_view default_text_ = {},
           std::string_view meaning_ = {}, std::string_view range_note_ = {})
      : key(key_),
        kind(kind_),
        unit(unit_),
        range(range_),
        default_value(default_value_),
        default_text(default_text_),
        meaning(meaning_),
        range_note(range_note_) {}
  std::string_view key;                 ///< the key inside its section
  FieldKind kind;                       ///< the JSON it takes
  std::string_view unit;                ///< SI ("m", "N m s/rad", "rad"), "deg" under *_deg keys, "" dimensionless
  Range range;                          ///< numbers and integers: the accepted values, in `unit`
  std::optional<double> default_value;  ///< numbers: the value taken when the key is absent
  std::string_view default_text;        ///< otherwise what absence means ("required", "the target", "none")
  std::string_view meaning;             ///< one line for the reference table
  std::string_view range_note;          ///< the range column when it is not `range` (e.g. "[0, π]")
};

/// One section: its key path ("simulation.controls"), its rows and the pairs of keys that say
/// the same thing in two forms ("give beta or beta_deg, not both").
struct SectionDoc {
  std::string path;
  std::vector<FieldDoc> fields;
  std::vector<std::pair<std::string_view, std::string_view>> exclusive;
};

/// Every table, in the order of docs/reference/config.md.
[[nodiscard]] std::vector<SectionDoc> config_sections();

/// The section at `path`; throws std::invalid_argument listing the sections if there is none.
[[nodiscard]] SectionDoc config_section(std::string_view path);

/// The reference table of a section, in Markdown (a header row, then a row per key).
[[nodiscard]] std::string fields_markdown(const SectionDoc& section);

/// config.md with every generated table (between `<!-- fields: PATH -->` and
/// `<!-- end fields -->`) replaced by the table of PATH; the text outside them unchanged.
/// Throws std::invalid_argument naming an unknown PATH or an unclosed marker.
[[nodiscard]] std::string with_generated_tables(std::string_view markdown);

// The sections of each parser (defined beside it, from the rows it reads with).
[[nodiscard]] std::vector<SectionDoc> simulation_sections();
[[nodiscard]] std::vector<SectionDoc> trade_sections();
[[nodiscard]] std::vector<SectionDoc> uncertainty_sections();

}  // namespace sailcone::config
