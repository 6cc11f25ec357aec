// Blade modes (issue 6; Google Benchmark): the modified-Galerkin coupled flap-lag bending modes
// and the torsion modes of a rotating blade, on one thread (the target for the mode
// calculation and one trimmed elastic solution together: under 100 ms on one core).
//   BM_BendingModes/functions:n  coupled flap-lag modes of a blade with step changes in mass and
//                                stiffness (a stiff root, a tip mass band), 15 deg collective,
//                                -10 deg twist, n functions per direction: time per calculation
//   BM_TorsionModes/functions:n  nonrotating torsion modes of the same blade
//   BM_FanPlot                   the bending modes at 13 rotor speeds (a fan plot)
//   BM_ElasticTrim/bending:n/torsion:t  one trimmed solution of the model rotor with an elastic
//                                blade in n bending and t torsion modes (hingeless, mu = 0.15,
//                                C_T/sigma = 0.08,
//                                beta_1c = 0; 36 azimuth steps, 10 harmonics), the modes
//                                included (target: under 100 ms on one core)
// Run with perf/run_benchmarks.sh modes.
#include <benchmark/benchmark.h>

#include "core/io/case_models.hpp"
#include "base/parallel.hpp"
#include "core/solvers/trim.hpp"
#include "core/structure/modes.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft::structure {
namespace {
using namespace rotorcraft;

BladeStructure stepped_blade() {
  // R = 5 m; 0 - 0.5 m: 10 x EI, 3 x mass; 4.5 - 5 m: 4 x mass; EI step at 3 m.
  BladeStructure b;
  b.radius = 5.0;
  auto& t = b.sections;
  t.r = {0.0, 0.5, 0.5, 3.0, 3.0, 4.5, 4.5, 5.0};
  t.mass = {18, 18, 6, 6, 6, 6, 24, 24};
  t.EI_flap = {1.2e5, 1.2e5, 1.2e4, 1.2e4, 8e3, 8e3, 8e3, 8e3};
  t.EI_lag = {2e6, 2e6, 2e5, 2e5, 1.5e5, 1.5e5, 1.5e5, 1.5e5};
  t.GJ = {2e5, 2e5, 2.5e4, 2.5e4, 2e4, 2e4, 2e4, 2e4};
  t.I_theta = {0.3, 0.3, 0.1, 0.1, 0.1, 0.1, 0.15, 0.15};
  for (double r : t.r) t.twist.push_back(-0.1745 * r / 5.0);
  return b;
}

void BM_BendingModes(benchmark::State& state) {
  const BladeStructure b = stepped_blade();
  BendingModeOptions o;
  o.basis_functions = static_cast<int>(state.range(0));
  o.collective = 0.26;
  o.flap_offset = o.lag_offset = 0.25;
  for (auto _ : state) benchmark::DoNotOptimize(bending_modes(b, 44.5, o).omega);
}
BENCHMARK(BM_BendingModes)->ArgName("functions")->Arg(8)->Arg(16)->Arg(24)
    ->Unit(benchmark::kMillisecond);

void BM_TorsionModes(benchmark::State& state) {
  const BladeStructure b = stepped_blade();
  TorsionModeOptions o;
  o.basis_functions = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(torsion_modes(b, o).omega);
}
BENCHMARK(BM_TorsionModes)->ArgName("functions")->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_FanPlot(benchmark::State& state) {
  const BladeStructure b = stepped_blade();
  BendingModeOptions o;
  for (auto _ : state)
    for (int s = 0; s <= 12; ++s) benchmark::DoNotOptimize(bending_modes(b, 44.5 * s / 10, o).omega);
}
BENCHMARK(BM_FanPlot)->Unit(benchmark::kMillisecond);

void BM_ElasticTrim(benchmark::State& state) {
  set_thread_count(1);
  io::Case c = testing::model_rotor(0.15);
  c.rotor.hub.type = io::HubType::hingeless;
  c.rotor.blade.lock_number = io::unset;
  c.rotor.blade.mass_per_length = io::RadialTable::constant(0.176);
  auto& t = c.rotor.blade.structure;
  t.r_over_R = {0.0, 1.0};
  t.mass_per_length = {0.176, 0.176};
  t.EI_flap = {200.0, 200.0};
  t.EI_lag = {2e4, 2e4};
  t.GJ = {50.0, 50.0};
  t.polar_inertia = {2e-4, 2e-4};
  c.solution.azimuth_steps = 36;  // the issue: 10 harmonics
  c.solution.harmonics = 10;
  c.rotor.blade.modes.bending = static_cast<int>(state.range(0));
  c.rotor.blade.modes.torsion = static_cast<int>(state.range(1));
  int iterations = 0;
  for (auto _ : state) {
    const auto s = io::solve_case(c, true);
    if (s.trim.status != SolverStatus::converged) {
      state.SkipWithError("elastic trim did not converge");
      break;
    }
    iterations = s.trim.iterations;
    benchmark::DoNotOptimize(s.CP);
  }
  set_thread_count(0);
  state.counters["trim_iterations"] = iterations;
}
BENCHMARK(BM_ElasticTrim)->ArgNames({"bending", "torsion"})->Args({1, 0})->Args({3, 0})
    ->Args({3, 1})->Args({5, 2})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rotorcraft::structure

BENCHMARK_MAIN();
