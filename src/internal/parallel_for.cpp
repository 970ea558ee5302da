#include "sailcone/internal/parallel_for.hpp"

#include <algorithm>
#include <thread>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

namespace sailcone::internal {

unsigned resolve_threads(unsigned threads, std::size_t work) {
  const unsigned t = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<std::size_t>(t, std::max<std::size_t>(1, work)));
}

void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body) {
  if (n == 0) return;
  // Never more slots than the cores TBB may use: more would only oversubscribe them (and TBB
  // says so on stderr).
  const unsigned t =
      std::min(resolve_threads(threads, n), static_cast<unsigned>(std::max(1, tbb::info::default_concurrency())));
  if (t == 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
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

}  // namespace sailcone::internal
