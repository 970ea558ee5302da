// sailcone — the checksum of each record of a trade journal: a record line `{...}` is sealed
// as `{...,"check":"<16 hex digits>"}`, a 64-bit checksum of the line without its check field
// (FNV-1a's step over 8-byte words, then a mix),
// so that a resumed study can tell a whole, unedited record from a damaged one.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace sailcone::output {

/// `line` is one JSON object, optionally followed by '\n' (kept).
[[nodiscard]] std::string seal_record(std::string line);

/// Why `line` (one record, without its newline) is not a sealed record; nullopt when it is.
[[nodiscard]] std::optional<std::string> seal_error(std::string_view line);

}  // namespace sailcone::output
