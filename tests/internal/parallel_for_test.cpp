// The one parallel loop (internal/parallel_for): every index once, never more threads than
// asked, the first exception rethrown on the caller's thread with its own type, and the
// callers' results independent of the thread count.
#include "sailcone/internal/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "sailcone/exceptions.hpp"

namespace sailcone::internal {
namespace {

TEST(ParallelFor, EveryIndexOnceOnAtMostTheThreadsAsked) {
  for (const unsigned threads : {1u, 2u, 3u}) {
    std::vector<std::atomic<int>> seen(500);
    std::atomic<int> running{0}, peak{0};
    parallel_for(seen.size(), threads, [&](std::size_t i) {
      const int now = ++running;
      int p = peak.load();
      while (now > p && !peak.compare_exchange_weak(p, now)) {
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      ++seen[i];
      --running;
    });
    for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
    EXPECT_LE(peak.load(), static_cast<int>(threads)) << threads;
  }
}

TEST(ParallelFor, TheFirstExceptionKeepsItsTypeAndStopsTheRest) {
  std::atomic<std::size_t> ran{0};
  EXPECT_THROW(parallel_for(10000, 2,
                            [&](std::size_t i) {
                              ++ran;
                              if (i == 3) throw input_error("index 3: refused");
                              std::this_thread::sleep_for(std::chrono::microseconds(50));
                            }),
               input_error);
  EXPECT_LT(ran.load(), 10000u);  // the indices not yet started were cancelled
}

TEST(ParallelFor, WaitingOnProcessesRunsAsManyAsAskedWhateverTheCores) {
  // The trade maps: five gnuplot processes at once, also on a 2-core machine (the loop's bodies
  // wait; the cores are the children's).
  std::atomic<int> running{0}, peak{0};
  parallel_for(
      5, 5,
      [&](std::size_t) {
        const int now = ++running;
        int p = peak.load();
        while (now > p && !peak.compare_exchange_weak(p, now)) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        --running;
      },
      Work::waits_on_processes);
  EXPECT_EQ(peak.load(), 5);
}

TEST(ParallelFor, ThreadsResolveAgainstTheWork) {
  EXPECT_EQ(resolve_threads(4, 2), 2u);
  EXPECT_EQ(resolve_threads(4, 0), 1u);
  EXPECT_GE(resolve_threads(0, 1000), 1u);
  EXPECT_EQ(resolve_threads(3, 1000), 3u);
  parallel_for(0, 2, [](std::size_t) { FAIL() << "no work, no call"; });
}

}  // namespace
}  // namespace sailcone::internal
