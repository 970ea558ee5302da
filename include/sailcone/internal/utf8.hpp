// sailcone — text from the operating system (file names, command-line arguments) made fit
// for a JSON document. POSIX file names are bytes, JSON strings are UTF-8: a name such as
// "t\xff.json" is legal on disk but cannot be written as JSON text. No paper equations.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sailcone {

/// Whether `bytes` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at
/// most U+10FFFF).
[[nodiscard]] bool is_utf8(std::string_view bytes);

/// `bytes` with every byte that is not part of a well-formed UTF-8 sequence written as the
/// four characters \xNN (lower-case hex); well-formed text is returned unchanged, so a
/// name that was valid reads exactly as before and an invalid one can be told apart from
/// it and mapped back byte for byte.
[[nodiscard]] std::string utf8_text(std::string_view bytes);

/// The number of characters (code points) of UTF-8 text: what a title's width is measured in
/// ("β" is two bytes, one character). Bytes that are not continuation bytes are counted.
[[nodiscard]] std::size_t utf8_length(std::string_view text);

}  // namespace sailcone
