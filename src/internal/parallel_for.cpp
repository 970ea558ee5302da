#include "sailcone/internal/parallel_for.hpp"

#include <algorithm>
#include <optional>
#include <thread>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

namespace sailcone::internal {

unsigned resolve_threads(unsigned threads, std::size_t work) {
  const unsigned t = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<std::size_t>(t, std::max<std::size_t>(1, work)));
}

void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body, Work work) {
  if (n == 0) return;
  // Computing: never more slots than the cores (more would only oversubscribe them). Waiting on
  // processes: as many as asked, TBB's limit raised for the loop (else it refuses on stderr).
  const unsigned cores = static_cast<unsigned>(std::max(1, tbb::info::default_concurrency()));
  const unsigned t = work == Work::compute ? std::min(resolve_threads(threads, n), cores) : resolve_threads(threads, n);
  if (t == 1) {
    // In an arena of one slot all the same: the fine-grained loops inside (parallel_for_nested)
    // then run in order too, as `--threads 1` asks.
    tbb::task_arena one(1);
    one.execute([&] {
      for (std::size_t i = 0; i < n; ++i) body(i);
    });
    return;
  }
  std::optional<tbb::global_control> wider;
  if (t > cores) wider.emplace(tbb::global_control::max_allowed_parallelism, t);
  // An arena of t slots: `--threads 1` means one, whatever TBB's global pool holds.
  tbb::task_arena arena(static_cast<int>(t));
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
        },
        tbb::simple_partitioner());
  });
}

void parallel_for_nested(std::size_t n, const std::function<void(std::size_t)>& body) {
  if (n == 0) return;
  // The current arena: one slot (a `--threads 1` job, or a single-core machine) runs in order.
  if (n == 1 || tbb::this_task_arena::max_concurrency() == 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
      },
      tbb::simple_partitioner());
}

}  // namespace sailcone::internal
