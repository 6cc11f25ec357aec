// Rotor trim and harmonic-balance throughput (Google Benchmark). Figures in domain units:
//   BM_TrimDefaultCase           time per trimmed solution of the seed's model rotor at mu = 0.15
//                                (target: < 10 ms on one core)
//   BM_TrimBatch/threads:N       trims per second for a batch of 16 cases, mu = 0.05 .. 0.35,
//                                spread over N threads with rotorcraft::parallel_for
//   BM_HarmonicBalanceRevolution one revolution of the harmonic balance from a converged state:
//                                section evaluations per second (J x radial points per rev)
// Run with perf/run_benchmarks.sh (configures build-perf, builds, runs).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <string>
#include <vector>

#include "core/io/case_models.hpp"
#include "base/parallel.hpp"
#include "core/common/status.hpp"
#include "core/io/case_input.hpp"
#include "core/rotor/rigid_blade.hpp"
#include "core/rotor/rotor_model.hpp"
#include "core/solvers/harmonic_balance.hpp"
#include "core/solvers/rotor_solution.hpp"
#include "core/solvers/rotor_solver.hpp"
#include "core/solvers/trim.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

// Rate counters use real (wall) time: the batch runs on TBB workers, whose CPU time the
// calling thread's clock would not see. kIsRate | kInvert turns a count into seconds per unit;
// the console prints it with an SI prefix ("5.1ms"), JSON output in seconds.
void set_time_per(benchmark::State& state, const char* name, double count) {
  state.counters[name] =
      benchmark::Counter(count, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

bool trimmed(const solvers::RotorSolution& s) {
  return s.trim.status == SolverStatus::converged && s.info.status == SolverStatus::converged;
}

// (a) One trimmed solution of the model rotor per iteration, from a cold start (the solver is
// built from the case each time: validation, rotor model, harmonic balance, trim Jacobian).
void BM_TrimDefaultCase(benchmark::State& state) {
  set_thread_count(1);
  const io::Case c = testing::model_rotor(0.15);
  int trim_iterations = 0, revolutions = 0;
  for (auto _ : state) {
    solvers::RotorSolution s = io::solve_case(c, true);
    if (!trimmed(s)) {
      state.SkipWithError(("trim did not converge: " + s.trim.message).c_str());
      break;
    }
    trim_iterations = s.trim.iterations;
    revolutions = s.info.revolutions;
    benchmark::DoNotOptimize(s.CP);
  }
  set_thread_count(0);
  set_time_per(state, "time_per_trim", static_cast<double>(state.iterations()));
  state.counters["trims_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["trim_iterations"] = trim_iterations;
  state.counters["hb_revolutions_last_solve"] = revolutions;
}
BENCHMARK(BM_TrimDefaultCase)->Unit(benchmark::kMillisecond)->UseRealTime();

// (b) A batch of 16 independent trims, mu = 0.05, 0.07, ..., 0.35, over N threads.
void BM_TrimBatch(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  constexpr std::size_t kBatch = 16;
  std::vector<io::Case> cases;
  for (std::size_t k = 0; k < kBatch; ++k) cases.push_back(testing::model_rotor(0.05 + 0.02 * k));
  std::vector<int> converged(kBatch, 0);
  set_thread_count(threads);
  for (auto _ : state) {
    parallel_for(kBatch, 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) {
        converged[k] = trimmed(io::solve_case(cases[k], true)) ? 1 : 0;
      }
    });
    benchmark::ClobberMemory();
  }
  set_thread_count(0);
  int n_converged = 0;
  for (int v : converged) n_converged += v;
  state.counters["trims_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * kBatch), benchmark::Counter::kIsRate);
  set_time_per(state, "time_per_trim", static_cast<double>(state.iterations() * kBatch));
  state.counters["converged_of_16"] = n_converged;
}
BENCHMARK(BM_TrimBatch)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// (c) One revolution of the harmonic balance (J forcing evaluations, each evaluating every
// radial point, plus the harmonic update), warm-started from the trimmed state so that the
// motion is the converged periodic one.
void BM_HarmonicBalanceRevolution(benchmark::State& state) {
  set_thread_count(1);
  const io::Case c = testing::model_rotor(0.15);
  const io::CaseModels models = io::case_models(c);
  solvers::RotorSolver solver(models.rotors.front());
  const solvers::RotorSolution s = solvers::trim_rotor(solver, models.trim);
  if (!trimmed(s)) {
    state.SkipWithError("trim of the reference case did not converge");
    set_thread_count(0);
    return;
  }
  const solvers::RotorSolver::State converged = solver.state();
  const rotor::RotorModel model = solver.model();
  rotor::RigidBladeComponent blade(model);
  rotor::FlightCondition flight;
  flight.mu_x = s.mu;
  flight.mu_z = s.mu_z;
  rotor::ControlAngles controls;
  controls.theta0 = s.collective;
  controls.theta1c = s.cyclic_cos;
  controls.theta1s = s.cyclic_sin;
  blade.set_condition(flight, controls, converged.inflow);

  solvers::HarmonicBalanceOptions options;
  options.azimuth_steps = c.solution.azimuth_steps;
  options.harmonics = c.solution.harmonics;
  options.max_revolutions = 1;  // exactly one revolution per solve()
  options.tolerance = 1e-300;   // never "converged" early
  solvers::HarmonicBalance hb(blade, options);
  hb.set_state(converged.beta, converged.last_forcing);

  const int J = hb.azimuth_steps();
  const auto points = static_cast<int>(model.points.size());
  for (auto _ : state) {
    const solvers::HarmonicBalanceResult r = hb.solve();
    benchmark::DoNotOptimize(r.residual);
  }
  set_thread_count(0);
  const double revs = static_cast<double>(state.iterations());
  state.counters["section_evals_per_s"] =
      benchmark::Counter(revs * J * points, benchmark::Counter::kIsRate);
  state.counters["revs_per_s"] = benchmark::Counter(revs, benchmark::Counter::kIsRate);
  state.counters["J"] = J;
  state.counters["radial_points"] = points;
}
BENCHMARK(BM_HarmonicBalanceRevolution)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace rotorcraft

BENCHMARK_MAIN();
