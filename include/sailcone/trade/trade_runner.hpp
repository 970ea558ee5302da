// sailcone — running a trade study's design points on all cores, and across processes.
// The points are cut into chunks of consecutive indices; chunk c belongs to process
// (rank) c mod K. Within a process the chunks go through a oneTBB pipeline: read in order,
// evaluated and formatted in parallel (by the thread that computed them), written in order
// (serial_in_order), at most 8 chunks per thread in flight; the root emits every chunk,
// its own and the other ranks', strictly in index order, so the output is the same bytes
// whatever the thread or process count.
// A Transport carries chunks from the other ranks to the root (trade/mpi_transport).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "sailcone/trade/design_point.hpp"
#include "sailcone/trade/design_space.hpp"

namespace sailcone::trade {

/// Chunks between processes; the single-process run has no transport.
class Transport {
 public:
  virtual ~Transport() = default;
  [[nodiscard]] virtual std::size_t rank() const = 0;
  [[nodiscard]] virtual std::size_t ranks() const = 0;
  /// Non-root: hand a finished chunk to the root (blocking).
  virtual void send(std::size_t chunk, const std::string& text) = 0;
  /// Root: a chunk from another rank, if one has arrived (non-blocking).
  virtual std::optional<std::pair<std::size_t, std::string>> poll() = 0;
};

struct RunOptions {
  unsigned threads = 0;           ///< worker threads in this process; 0 = all cores
  std::size_t first_index = 0;    ///< resume: points before this are done
  std::size_t chunk_points = 32;  ///< points per chunk
};

/// Points per chunk for a study: 1 where a point takes 0.1-10 s (a season, a robust gain), so
/// that every thread has work and a kill loses only the points in flight (each is journalled as
/// soon as those before it are); 32 for the closed-form points (10^5 of them in about a second).
[[nodiscard]] std::size_t chunk_points_for(const TradeSpec& spec);

/// Formats one result as its output text (one JSON Lines record with its newline).
using Formatter = std::function<std::string(const DesignPointResult&)>;
/// Root only: consecutive text of points [first, last), in index order.
using Sink = std::function<void(std::size_t first, std::size_t last, const std::string& text)>;
using Progress = std::function<void(std::size_t done, std::size_t total)>;

/// Evaluates points [first_index, point_count) and streams them to `sink` on the root.
/// Returns the number of points this process evaluated.
std::size_t run_trade(const TradeSpec& spec, const RunOptions& options, const Formatter& format, const Sink& sink,
                      Transport* transport = nullptr, const Progress& progress = {});

}  // namespace sailcone::trade
