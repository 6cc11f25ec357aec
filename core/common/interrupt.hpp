#pragma once
// Cooperative cancellation and progress for long solves. The Python layer installs a callback
// that runs on the calling thread only (it checks for Ctrl-C); solvers poll it between
// revolutions / iterations, never from worker threads.
#include <functional>

namespace rotorcraft {

struct Monitor {
  // Returns true when the user asked to stop. Empty = never.
  std::function<bool()> should_stop;
  bool stop_requested() const { return should_stop && should_stop(); }
  // Progress of the outer iterations, from the calling thread: the stage ("trim: uniform",
  // "wake"), the iteration and its residual. Empty = not reported.
  std::function<void(const char* stage, int iteration, double residual)> on_progress;
  void report(const char* stage, int iteration, double residual) const {
    if (on_progress) on_progress(stage, iteration, residual);
  }
};

}  // namespace rotorcraft
