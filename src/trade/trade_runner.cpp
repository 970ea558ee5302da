#include "sailcone/trade/trade_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace sailcone::trade {

namespace {

/// Finished chunks waiting to be emitted, keyed by chunk number.
class ChunkBoard {
 public:
  void post(std::size_t chunk, std::string text) {
    {
      const std::lock_guard lock(m_);
      done_.emplace(chunk, std::move(text));
    }
    cv_.notify_all();
  }
  /// Waits up to `timeout` for `chunk`.
  std::optional<std::string> take(std::size_t chunk, std::chrono::milliseconds timeout) {
    std::unique_lock lock(m_);
    cv_.wait_for(lock, timeout, [&] { return done_.count(chunk) > 0 || failed_; });
    const auto it = done_.find(chunk);
    if (it == done_.end()) return std::nullopt;
    std::string t = std::move(it->second);
    done_.erase(it);
    cv_.notify_all();
    return t;
  }
  /// Workers stay at most `window` chunks ahead of the emitted frontier (bounded memory).
  void wait_room(std::size_t chunk, std::size_t window) {
    std::unique_lock lock(m_);
    cv_.wait(lock, [&] { return chunk < frontier_ + window || failed_; });
  }
  void advance(std::size_t frontier) {
    {
      const std::lock_guard lock(m_);
      frontier_ = frontier;
    }
    cv_.notify_all();
  }
  void fail(std::exception_ptr e) {
    {
      const std::lock_guard lock(m_);
      if (!error_) error_ = e;
      failed_ = true;
    }
    cv_.notify_all();
  }
  void rethrow() {
    const std::lock_guard lock(m_);
    if (error_) std::rethrow_exception(error_);
  }
  [[nodiscard]] bool failed() {
    const std::lock_guard lock(m_);
    return failed_;
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::map<std::size_t, std::string> done_;
  std::size_t frontier_ = 0;
  bool failed_ = false;
  std::exception_ptr error_;
};

}  // namespace

std::size_t run_trade(const TradeSpec& spec, const RunOptions& options, const Formatter& format, const Sink& sink,
                      Transport* transport, const Progress& progress) {
  const std::size_t total = point_count(spec);
  const std::size_t first = std::min(options.first_index, total);
  const std::size_t per = std::max<std::size_t>(1, options.chunk_points);
  const std::size_t chunks = (total - first + per - 1) / per;
  const std::size_t rank = transport ? transport->rank() : 0;
  const std::size_t ranks = transport ? transport->ranks() : 1;
  const bool root = rank == 0;
  // This rank's chunks: rank, rank + K, rank + 2K, ...
  const std::size_t mine = chunks > rank ? (chunks - rank + ranks - 1) / ranks : 0;
  unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, mine)));
  const std::size_t window = 8 * static_cast<std::size_t>(threads) * ranks;

  ChunkBoard board;
  std::atomic<std::size_t> next_local{0};
  auto chunk_range = [&](std::size_t c) {
    const std::size_t lo = first + c * per;
    return std::pair{lo, std::min(total, lo + per)};
  };
  auto worker = [&] {
    try {
      for (;;) {
        const std::size_t j = next_local.fetch_add(1);
        if (j >= mine || board.failed()) return;
        const std::size_t c = rank + j * ranks;
        board.wait_room(root ? c : j, root ? window : 8 * static_cast<std::size_t>(threads));
        const auto [lo, hi] = chunk_range(c);
        std::string text;
        for (std::size_t i = lo; i < hi; ++i) text += format(evaluate_design_point(spec, i));
        board.post(c, std::move(text));
      }
    } catch (...) {
      board.fail(std::current_exception());
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (unsigned t = 0; t < threads && mine > 0; ++t) pool.emplace_back(worker);

  try {
    if (root) {
      for (std::size_t c = 0; c < chunks; ++c) {
        std::optional<std::string> text;
        while (!text) {
          board.rethrow();
          if (transport && c % ranks != 0) {
            // Another rank's chunk: drain the transport into the board until it is there.
            while (auto m = transport->poll()) board.post(m->first, std::move(m->second));
            text = board.take(c, std::chrono::milliseconds(1));
          } else {
            text = board.take(c, std::chrono::milliseconds(50));
          }
        }
        const auto [lo, hi] = chunk_range(c);
        sink(lo, hi, *text);
        board.advance(c + 1);
        if (progress) progress(hi - first, total - first);
      }
    } else {
      for (std::size_t j = 0; j < mine; ++j) {
        const std::size_t c = rank + j * ranks;
        std::optional<std::string> text;
        while (!text) {
          board.rethrow();
          text = board.take(c, std::chrono::milliseconds(50));
        }
        transport->send(c, *text);
        board.advance(j + 1);
      }
    }
  } catch (...) {
    board.fail(std::current_exception());
    for (std::thread& t : pool) t.join();
    throw;
  }
  for (std::thread& t : pool) t.join();
  board.rethrow();
  std::size_t evaluated = 0;
  for (std::size_t j = 0; j < mine; ++j) {
    const auto [lo, hi] = chunk_range(rank + j * ranks);
    evaluated += hi - lo;
  }
  return evaluated;
}

std::size_t chunk_points_for(const TradeSpec& spec) { return spec.season || spec.robust ? 1 : 32; }

}  // namespace sailcone::trade
