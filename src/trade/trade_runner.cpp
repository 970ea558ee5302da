#include "sailcone/trade/trade_runner.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <thread>
#include <utility>

#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_pipeline.h>
#include <oneapi/tbb/task_arena.h>

#include "sailcone/internal/parallel_for.hpp"

namespace sailcone::trade {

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
  const unsigned threads = std::min(internal::resolve_threads(options.threads, mine),
                                    static_cast<unsigned>(std::max(1, tbb::info::default_concurrency())));
  auto chunk_range = [&](std::size_t c) {
    const std::size_t lo = first + c * per;
    return std::pair{lo, std::min(total, lo + per)};
  };

  // The root emits every chunk in order: its own as the pipeline finishes them, the other
  // ranks' as they arrive (held here until their turn).
  std::map<std::size_t, std::string> arrived;
  std::size_t emitted = 0;
  auto emit = [&](std::size_t c, const std::string& text) {
    const auto [lo, hi] = chunk_range(c);
    sink(lo, hi, text);
    emitted = c + 1;
    if (progress) progress(hi - first, total - first);
  };
  auto emit_others_before = [&](std::size_t end) {
    while (emitted < end) {
      while (auto m = transport->poll()) arrived.emplace(m->first, std::move(m->second));
      const auto it = arrived.find(emitted);
      if (it == arrived.end()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      const std::string text = std::move(it->second);
      arrived.erase(it);
      emit(emitted, text);
    }
  };

  // Read chunk numbers in order, evaluate them in parallel, write them in order: at most
  // 8 chunks per thread are in flight, so memory does not grow with the study.
  std::size_t next = 0;
  if (mine > 0) {
    tbb::task_arena arena(static_cast<int>(threads));
    arena.execute([&] {
      tbb::parallel_pipeline(
          8 * static_cast<std::size_t>(threads),
          tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                              [&](tbb::flow_control& fc) -> std::size_t {
                                                if (next >= mine) {
                                                  fc.stop();
                                                  return 0;
                                                }
                                                return rank + (next++) * ranks;
                                              }) &
              tbb::make_filter<std::size_t, std::pair<std::size_t, std::string>>(
                  tbb::filter_mode::parallel,
                  [&](std::size_t c) {
                    const auto [lo, hi] = chunk_range(c);
                    std::string text;
                    for (std::size_t i = lo; i < hi; ++i) text += format(evaluate_design_point(spec, i));
                    return std::pair{c, std::move(text)};
                  }) &
              tbb::make_filter<std::pair<std::size_t, std::string>, void>(
                  tbb::filter_mode::serial_in_order, [&](const std::pair<std::size_t, std::string>& chunk) {
                    if (!root) {
                      transport->send(chunk.first, chunk.second);
                      return;
                    }
                    if (transport) emit_others_before(chunk.first);
                    emit(chunk.first, chunk.second);
                  }));
    });
  }
  if (root && transport) emit_others_before(chunks);
  std::size_t evaluated = 0;
  for (std::size_t j = 0; j < mine; ++j) {
    const auto [lo, hi] = chunk_range(rank + j * ranks);
    evaluated += hi - lo;
  }
  return evaluated;
}

std::size_t chunk_points_for(const TradeSpec& spec) {
  return spec.season || spec.robust ? 1 : 32;
}

}  // namespace sailcone::trade
