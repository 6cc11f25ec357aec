// Free-wake geometry (issue 5; Google Benchmark). The seed's 4-bladed model rotor
// (tests/cpp/support/cases.hpp) with 36 azimuth steps (10 deg) and 4 wake turns, at mu = 0.15
// (C_T / sigma = 0.08, beta_1c = 0):
//   BM_FreeWakeIteration/solver:S/threads:N  one free-wake iteration on the converged
//       prescribed wake of the trimmed rotor: S = 0 a relaxation sweep (velocities at every
//       free node, then the march along the characteristics), S = 1 an age-integration
//       iteration (the seed's march in age with the near / far economy and the updates).
//       Printed: time per iteration, Biot-Savart segment-point interactions per iteration and
//       per second of kernel time, and the kernels' share of the thread time
//       (kernel_share = kernel thread-seconds / (wall time x threads)).
//   BM_FreeWakeTrim/solver:S/threads:N/coupled:C  one trimmed free-wake solution from a cold
//       start (uniform, then prescribed, then free wake; target: under 10 s on 2 cores): time
//       per trim and free-wake iterations of the last solution (the kernel share over the trim's
//       free-wake solves is not separated from the rest: the trim also runs the blade). C = 1
//       the defaults (relaxation: Anderson-mixed sweeps, the circulation re-solved every
//       inflow.wake.free_sweeps_per_update sweeps); C = 0 the plain relaxation converged on each
//       geometry (free_anderson_depth = free_sweeps_per_update = 0), the baseline of the same run.
// Run with perf/run_benchmarks.sh freewake.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

#include "core/io/case_models.hpp"
#include "base/parallel.hpp"
#include "core/common/status.hpp"
#include "core/solvers/trim.hpp"
#include "core/wake/free_wake.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

io::Case free_wake_case(int solver) {
  io::Case c = testing::model_rotor(0.15);
  c.solution.azimuth_steps = 36;  // 10 deg steps, as the benchmark asks
  c.inflow.wake.turns = 4;
  c.inflow.wake.solver =
      solver == 0 ? io::FreeWakeSolver::relaxation : io::FreeWakeSolver::age_integration;
  return c;
}

void BM_FreeWakeIteration(benchmark::State& state) {
  const int solver = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  io::Case c = free_wake_case(solver);
  c.inflow.model = io::InflowModel::prescribed_wake;
  const solvers::RotorSolution s = io::solve_case(c, true);
  if (s.trim.status != SolverStatus::converged || !s.wake.lattice) {
    state.SkipWithError(("prescribed-wake trim did not converge: " + s.trim.message).c_str());
    return;
  }
  set_thread_count(threads);
  const wake::LatticeOptions& o = *s.wake.lattice;
  const int J = o.azimuth_steps;
  const std::vector<double> gamma(s.wake.gamma_max.data(), s.wake.gamma_max.data() + J);
  double interactions = 0, kernel = 0, wall = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    wake::FreeWakeResult r;
    if (solver == 0) {
      wake::FreeWakeOptions one;
      one.max_iterations = 1;
      r = wake::relax_tip_vortex(o, gamma, one);
    } else {
      wake::AgeIntegrationOptions one;
      one.max_iterations = 1;
      r = wake::integrate_tip_vortex_age(o, gamma, one);
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    interactions += r.interactions;
    kernel += r.kernel_seconds;
    benchmark::DoNotOptimize(r.nodes);
  }
  set_thread_count(0);
  const double n = static_cast<double>(state.iterations());
  state.counters["interactions"] = interactions / n;
  state.counters["kernel_interactions_per_s"] = kernel > 0 ? interactions / kernel : 0.0;
  state.counters["kernel_share"] = wall > 0 ? kernel / (wall * threads) : 0.0;
}
BENCHMARK(BM_FreeWakeIteration)->ArgNames({"solver", "threads"})
    ->Args({0, 1})->Args({0, 2})->Args({1, 1})->Args({1, 2})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FreeWakeTrim(benchmark::State& state) {
  const int solver = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  io::Case c = free_wake_case(solver);
  c.inflow.model = io::InflowModel::free_wake;
  if (state.range(2) == 0)
    c.inflow.wake.free_anderson_depth = c.inflow.wake.free_sweeps_per_update = 0;
  set_thread_count(threads);
  int iterations = 0;
  double interactions = 0;
  for (auto _ : state) {
    const solvers::RotorSolution s = io::solve_case(c, true);
    if (s.trim.status != SolverStatus::converged) {
      state.SkipWithError(("free-wake trim did not converge: " + s.trim.message).c_str());
      break;
    }
    iterations = s.info.free_wake_iterations;
    interactions = s.info.free_wake_interactions;
    benchmark::DoNotOptimize(s.CP);
  }
  set_thread_count(0);
  state.counters["free_iterations_last_solve"] = iterations;
  state.counters["interactions_last_solve"] = interactions;
}
BENCHMARK(BM_FreeWakeTrim)->ArgNames({"solver", "threads", "coupled"})
    ->Args({0, 1, 1})->Args({0, 2, 1})->Args({0, 2, 0})->Args({1, 1, 1})->Args({1, 2, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace rotorcraft

BENCHMARK_MAIN();
