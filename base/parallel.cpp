#include "base/parallel.hpp"

#include <map>
#include <memory>
#include <mutex>

#include <tbb/info.h>

#include "base/error.hpp"

namespace rotorcraft {
namespace {
std::mutex control_mutex;
std::unique_ptr<tbb::global_control> control;
int requested_threads = 0;
}  // namespace

void set_thread_count(int threads) {
  require(threads >= 0, "threads", threads, "must be >= 0 (0 = all cores)");
  std::lock_guard<std::mutex> lock(control_mutex);
  control.reset();
  requested_threads = threads;
  if (threads > 0) {
    control = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  }
}

int thread_count() {
  std::lock_guard<std::mutex> lock(control_mutex);
  return requested_threads > 0 ? requested_threads : tbb::info::default_concurrency();
}

void parallel_for(std::size_t n, std::size_t grain,
                  const std::function<void(std::size_t, std::size_t)>& body) {
  if (n == 0) return;
  if (n <= grain) {
    body(0, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
}

namespace detail {
tbb::task_arena& arena_for(int threads) {
  static std::mutex mutex;
  static auto* arenas = new std::map<int, std::unique_ptr<tbb::task_arena>>();
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<tbb::task_arena>& a = (*arenas)[threads];
  if (!a) a = std::make_unique<tbb::task_arena>(threads);
  return *a;
}
}  // namespace detail

}  // namespace rotorcraft
