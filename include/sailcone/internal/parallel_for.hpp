// sailcone internal — the one parallel loop of the library (oneTBB's parallel_for in an arena of
// the requested size): Monte Carlo runs, trade-study points, their record digests and the
// trade maps all go through it. Not installed: TBB stays an implementation detail.
#pragma once

#include <cstddef>
#include <functional>

namespace sailcone::internal {

/// The thread count a `threads` option means: 0 is every core; never more than `work` items
/// (at least 1).
[[nodiscard]] unsigned resolve_threads(unsigned threads, std::size_t work);

/// What the bodies spend their time on: computing (at most one thread per core), or waiting on
/// child processes (gnuplot), where as many as asked may wait at once.
enum class Work { compute, waits_on_processes };

/// body(i) for every i in [0, n), on at most `threads` threads (and, for Work::compute, no more
/// than the cores; the caller's thread among them), one
/// index per task (the items are coarse: a simulation, a design point, a figure). The first
/// exception a body throws cancels the indices not yet started and is rethrown here, on the
/// caller's thread, after every running body has returned.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body,
                  Work work = Work::compute);

/// body(i) for every i in [0, n), for items too small for an arena of their own (the segments
/// of one shooting evaluation, ~0.1-1 ms each): on the threads of the enclosing parallel_for
/// (its `threads` bound holds inside), or of every core outside one. Exceptions as above.
void parallel_for_nested(std::size_t n, const std::function<void(std::size_t)>& body);

}  // namespace sailcone::internal
