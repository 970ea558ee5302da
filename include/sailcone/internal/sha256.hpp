// sailcone — SHA-256 (FIPS 180-4) of a file or of bytes, for the manifest of an output set
// (output/manifest): a reader can check that each file is the one the run wrote. The digest is
// OpenSSL's (libcrypto).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace sailcone::output {

/// Lower-case hex digest of `bytes`.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);
/// Of a file's contents, read in blocks; throws output::io_error when it cannot be read.
[[nodiscard]] std::string sha256_file_hex(const std::filesystem::path& file);

}  // namespace sailcone::output
