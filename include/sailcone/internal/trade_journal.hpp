// sailcone — the JSON Lines file of a trade study, written so that a run killed at any moment
// loses nothing it reported and can be resumed. Records stream to DIR/points.jsonl.partial
// (one write per chunk, appended in index order); its first line is a header carrying the
// config hash and the format version (2: XXH3 seals; 1, read and upgraded: FNV). On completion the file is synced and
// renamed to DIR/points.jsonl, so that name only ever holds a whole study. Resume checks the header against the config
// (a changed config is refused) and every record: each must be whole, carry a matching checksum (output/record_seal)
// and continue the index sequence. It keeps the records up to the first that does not, drops the rest (saying how many
// and why) and continues there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "sailcone/internal/sha256.hpp"

namespace sailcone::output {

class TradeJournal {
 public:
  /// Opens the journal in `dir` for a study of `points` points with `config_hash`.
  /// Fresh start: refuses (std::invalid_argument) existing files unless `force`. Resume:
  /// continues DIR/points.jsonl.partial, or finds DIR/points.jsonl already complete. A journal
  /// of format version 1 whose header carries `config_hash_v1` (this config's FNV-1a hash) is
  /// read with version 1's seals and rewritten as version 2 before the study goes on.
  TradeJournal(const std::filesystem::path& dir, const std::string& config_hash, std::size_t points, bool resume,
               bool force, const std::string& config_hash_v1 = {});
  TradeJournal(const TradeJournal&) = delete;
  TradeJournal& operator=(const TradeJournal&) = delete;
  ~TradeJournal();

  /// Points already recorded (0 on a fresh start).
  [[nodiscard]] std::size_t done() const { return done_; }
  /// Resume: lines dropped after the last verified record (damaged, edited, out of sequence
  /// or torn), and why the first of them was refused; they are recomputed.
  [[nodiscard]] std::size_t dropped() const { return dropped_; }
  [[nodiscard]] const std::string& drop_reason() const { return drop_reason_; }
  /// Appends whole records (each ending in '\n'); throws io_error on a failed write.
  void append(const std::string& text);
  /// Syncs and renames to points.jsonl; returns its path.
  std::filesystem::path finish();
  /// After finish(): the SHA-256 of points.jsonl, taken as it was written, when this journal
  /// wrote all of it (a fresh start); nullopt when it continued an earlier run's file.
  [[nodiscard]] const std::optional<std::string>& sha256() const { return sha256_; }

  [[nodiscard]] static std::string header_line(const std::string& config_hash, std::size_t points, int version = 2);

 private:
  std::filesystem::path partial_;
  std::filesystem::path final_;
  int fd_ = -1;
  std::size_t done_ = 0;
  std::size_t dropped_ = 0;
  std::string drop_reason_;
  bool complete_ = false;               ///< resume found the finished file
  std::optional<Sha256> running_;       ///< of every byte written, on a fresh start
  std::optional<std::string> sha256_;   ///< its digest, after finish()
  std::uintmax_t unflushed_bytes_ = 0;  ///< [B] appended since the last start_writeback
};

}  // namespace sailcone::output
