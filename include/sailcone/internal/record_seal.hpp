// sailcone — the checksum of each record of a trade journal: a record line `{...}` is sealed
// as `{...,"check":"<16 hex digits>"}`, a 64-bit checksum of the line without its check field
// (journal version 2: XXH3-64; version 1: FNV-1a's step over 8-byte words, then a mix), so
// that a resumed study can tell a whole, unedited record from a damaged one.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace sailcone::output {

/// The journal format the seals of this version are written in.
inline constexpr int record_seal_version = 2;

/// `line` is one JSON object, optionally followed by '\n' (kept); sealed as journals of
/// `version` (1 or 2) seal their records.
[[nodiscard]] std::string seal_record(std::string line, int version = record_seal_version);

/// Why `line` (one record, without its newline) is not a record sealed as `version` seals;
/// nullopt when it is.
[[nodiscard]] std::optional<std::string> seal_error(std::string_view line, int version = record_seal_version);

/// A sealed record (checked by seal_error) without its check field.
[[nodiscard]] std::string unsealed(std::string_view line);

}  // namespace sailcone::output
