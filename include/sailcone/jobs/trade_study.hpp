// sailcone jobs — a trade study over a design space (config::TradeConfig): every point's
// equilibria, verdicts, target k_min and orbit-raising rate, written as a resumable journal
// DIR/points.jsonl in index order (any thread count, any number of MPI ranks), then the
// summary (trade/trade_summary) and the torque profile for the maps. A job, above output/:
// it owns the output directory, its journal, points.csv and summary.json.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sailcone/config/trade_config.hpp"
#include "sailcone/trade/torque_profile.hpp"
#include "sailcone/trade/trade_summary.hpp"

namespace sailcone::output {
class DirectoryLock;  // internal/directory_lock: held, never used, by the caller
}  // namespace sailcone::output

namespace sailcone::jobs {

struct TradeStudyOptions {
  std::filesystem::path out_dir = "out";                   ///< DIR for points.jsonl and summary.json
  unsigned threads = 0;                                    ///< 0: every core; else 1 to 1024
  bool resume = false;                                     ///< continue DIR/points.jsonl.partial (same config)
  bool force = false;                                      ///< replace existing outputs
  std::function<void(std::size_t, std::size_t)> progress;  ///< root rank only, optional
  /// Called on the root rank once the journal is open: (points already recorded, total).
  std::function<void(std::size_t, std::size_t)> on_start;
  /// Called on the root rank when a resume dropped records that could not be verified:
  /// (records dropped, why the first was refused). They are recomputed.
  std::function<void(std::size_t, const std::string&)> on_dropped;
  /// Called on the root rank with the summary and the torque profile while points.jsonl and
  /// points.csv are synced to disk (or, resumed, hashed): what it does (the CLI draws the maps)
  /// overlaps that wait. The two files may not have their final names yet.
  std::function<void(const trade::TradeSummary&, const trade::TorqueProfile&)> on_summary;
  std::ostream* error_stream = nullptr;  ///< where a failing MPI rank says why before the abort
  int mpi_abort_status = 1;              ///< status MPI_Abort ends every rank with
  void validate() const;                 ///< throws std::invalid_argument naming the field
};

struct TradeStudyResult {
  bool root;                          ///< false on MPI ranks other than 0: nothing else is set
  bool setup_failed_on_root = false;  ///< a non-root rank stopped because rank 0 could not set up
  std::size_t total = 0;              ///< points in the design space
  std::size_t resumed_from = 0;       ///< points already in the journal
  std::size_t evaluated = 0;          ///< points computed by this run
  double seconds = 0.0;               ///< [s] wall time of the evaluation
  unsigned ranks = 1;                 ///< MPI processes
  std::filesystem::path records;      ///< DIR/points.jsonl
  /// [hex] SHA-256 of DIR/points.jsonl and of DIR/points.csv, for the manifest: taken while they
  /// were written on a fresh study, read back from the files on a resumed one.
  std::string records_sha256, table_sha256;
  std::optional<trade::TorqueProfile> profile;
  std::optional<trade::TradeSummary> summary;  ///< also written to DIR/summary.json
  /// The root's lock on DIR (internal/directory_lock): whoever writes more there (the maps) does
  /// so while the result lives.
  std::shared_ptr<output::DirectoryLock> directory_lock;
};

/// Altitudes of the summary's torque profile (Sec. I's comparison of the three torques).
inline constexpr std::size_t trade_profile_samples = 171;

/// The torque profile and the summary of a study from every point's digest (index order):
/// what trade_study writes to summary.json, for callers that keep the points in memory.
struct TradeSummaryParts {
  trade::TorqueProfile profile;
  trade::TradeSummary summary;
};
[[nodiscard]] TradeSummaryParts summarize_trade(const config::TradeConfig& config,
                                                const std::vector<trade::PointDigest>& digests);

/// The output files the study writes besides points.jsonl (summary and maps), for checks.
[[nodiscard]] const std::vector<const char*>& trade_output_names();

/// Runs the study. Throws std::invalid_argument for a bad output directory or journal (the
/// field named: out, resume), output::io_error when writing fails.
[[nodiscard]] TradeStudyResult trade_study(const config::TradeConfig& config, const TradeStudyOptions& options);

}  // namespace sailcone::jobs
