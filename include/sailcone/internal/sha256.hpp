// sailcone — SHA-256 (FIPS 180-4) of a file or of bytes, for the manifest of an output set
// (output/manifest): a reader can check that each file is the one the run wrote. The digest is
// OpenSSL's (libcrypto).
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

struct evp_md_ctx_st;

namespace sailcone::output {

/// A digest fed piece by piece: the trade study hashes its two large files as it writes them,
/// instead of reading 250 MB back for the manifest.
class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t n);
  void update(std::string_view bytes) { update(bytes.data(), bytes.size()); }
  /// Lower-case hex digest of everything fed so far; ends the digest (call once).
  [[nodiscard]] std::string hex();

 private:
  struct Free {
    void operator()(evp_md_ctx_st* ctx) const;
  };
  std::unique_ptr<evp_md_ctx_st, Free> ctx_;
};

/// Lower-case hex digest of `bytes`.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);
/// Of a file's contents, read in blocks; throws output::io_error when it cannot be read.
[[nodiscard]] std::string sha256_file_hex(const std::filesystem::path& file);

}  // namespace sailcone::output
