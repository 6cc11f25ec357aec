#pragma once
// The one door to TBB (ARCHITECTURE.md), used by core/ and wake_kernels/ alike: the process-wide
// thread-count setting reachable from Python, and two loops over an index range with a serial
// fallback. In both, every index is processed by exactly one task, in full, so a loop whose
// indices own disjoint outputs (and sum their own terms in a fixed order) gives bitwise the
// same results for any thread count.
//   parallel_for(n, grain, body)          TBB's automatic partitioning into chunks of >= grain
//                                         indices, in the process-wide arena (set_thread_count)
//   parallel_tiles(n_tiles, threads, body) one index per task (tiles of work), with an explicit
//                                         thread count: the `threads` argument of the kernels
#include <algorithm>
#include <cstddef>
#include <functional>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

namespace rotorcraft {

// 0 = use all hardware threads. Throws InputError for negative values. Limits every TBB loop of
// the process (tbb::global_control), including the kernels' explicit arenas.
void set_thread_count(int threads);
int thread_count();

// Calls body(begin, end) on disjoint sub-ranges of [0, n). grain = minimum chunk size.
void parallel_for(std::size_t n, std::size_t grain,
                  const std::function<void(std::size_t, std::size_t)>& body);

namespace detail {
// A task_arena of `threads` threads, created on first use and kept (creating one per call
// costs more than a small kernel). Arenas may be used from several threads at once. Never
// destroyed (no static-destruction-order dependence on TBB's own shutdown).
tbb::task_arena& arena_for(int threads);
}  // namespace detail

// body(first_tile, last_tile) over disjoint ranges covering [0, n_tiles). threads = 0: the
// default arena (all cores, or what set_thread_count allows); threads = 1: the calling thread,
// no TBB; threads > 1: an arena of that many threads (at most what the process may use). The
// body must not throw (kernels validate at entry). A template, so that a kernel's tile loop
// inlines (no std::function call per task).
template <class Body>
void parallel_tiles(std::size_t n_tiles, int threads, const Body& body) {
  if (n_tiles == 0) return;
  if (threads == 1 || n_tiles == 1) {
    body(std::size_t{0}, n_tiles);
    return;
  }
  auto run = [&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n_tiles, 1),
        [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); },
        tbb::simple_partitioner());
  };
  if (threads > 1) {
    // No more than the process may use (else TBB warns and ignores the excess anyway).
    const int allowed = static_cast<int>(
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    detail::arena_for(std::min(threads, std::max(allowed, 1))).execute(run);
  } else {
    run();
  }
}

}  // namespace rotorcraft
