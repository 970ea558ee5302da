// sailcone — FNV-1a 64, the checksum of a config (trade studies' config_hash). Not
// cryptographic: it detects damage and edits, not tampering.
#pragma once

#include <cstdint>
#include <string_view>

namespace sailcone {

[[nodiscard]] std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace sailcone
