// sailcone — the non-cryptographic checksums: XXH3-64 (xxHash, libxxhash) of a config (trade
// studies' config_hash) and of each trade record (output/record_seal); FNV-1a 64 only to read
// journals written before version 2. They detect damage and edits, not tampering (the
// manifests' SHA-256 is the cryptographic one).
#pragma once

#include <cstdint>
#include <string_view>

namespace sailcone {

/// XXH3 64-bit, seed 0.
[[nodiscard]] std::uint64_t xxh3_64(std::string_view bytes);

/// FNV-1a 64: the config hash of trade journals of version 1.
[[nodiscard]] std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace sailcone
