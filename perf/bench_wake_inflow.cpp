// Vortex-wake (prescribed wake) inflow of the rotor solution (Google Benchmark). Figures in
// domain units, all for the seed's 4-bladed model rotor (tests/cpp/support/cases.hpp) with
// solution.azimuth_steps = 24 (15 deg), solution.radial_points = 15 lifting Gauss points (plus
// the solution.tip_points = 2 drag-only points, 17 field points in all) and inflow.wake.turns =
// 4, other inflow.wake values at their defaults (near wake 30 deg, 4 inboard strips, far wake
// automatic: helices to about 10 R in forward flight, the 30-turn cylinder in hover):
//   BM_WakeInfluence/threads:N       the influence coefficients of the wake lattice at
//                                    mu = 0.15: wake::blade_influence (all J = 24 azimuths,
//                                    the blade points as field points) for the converged rigid
//                                    wake of the trimmed solution; time per full set of J
//                                    matrices, segments per azimuth, field points, unknowns and
//                                    Biot-Savart interactions/s (segments x points summed over
//                                    the J azimuths, per second of wall time)
//   BM_PrescribedWakeTrim/threads:N  one trimmed solution (CT/sigma = 0.08, beta1c = 0 with
//                                    collective and cyclic_sin) at mu = 0.15 with
//                                    inflow.model = prescribed_wake, rigid geometry, from a
//                                    cold start (io::solve_case(case, true)); time per
//                                    trim, trim iterations, circulation iterations
//                                    (info.inflow_iterations) and geometry updates of the last
//                                    solve (target: the whole trim < 1 s on 2 cores)
//   BM_PrescribedWakeHover/threads:N one hover trim (mu = 0, CT/sigma = 0.08 with collective)
//                                    with kocurek_tangler geometry; the hover shortcut computes one
//                                    influence set per geometry and rotates it to all azimuths;
//                                    time per solve
// Rate counters use wall time (the kernels run on TBB workers). Thread control through
// rotorcraft::set_thread_count, restored to all cores (0) after each benchmark.
// Run with perf/run_benchmarks.sh wakeinflow (configures build-perf, builds, runs).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include "core/io/case_models.hpp"
#include "base/parallel.hpp"
#include "core/common/status.hpp"
#include "core/io/case_input.hpp"
#include "core/solvers/rotor_solution.hpp"
#include "core/solvers/rotor_solver.hpp"
#include "core/solvers/trim.hpp"
#include "core/wake/vortex_lattice.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

// As in bench_trim.cpp: kIsRate | kInvert turns a count into seconds per unit.
void set_time_per(benchmark::State& state, const char* name, double count) {
  state.counters[name] =
      benchmark::Counter(count, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

bool converged(const solvers::RotorSolution& s) {
  return s.trim.status == SolverStatus::converged && s.info.status == SolverStatus::converged;
}

std::string failure(const solvers::RotorSolution& s) {
  return std::string("trim status ") + to_string(s.trim.status) + " (" + s.trim.message +
         "), solve status " + to_string(s.info.status) + " (" + s.info.message + ")";
}

// The discretisation of all three benchmarks.
io::Case wake_case(double mu) {
  io::Case c = testing::model_rotor(mu);
  c.solution.azimuth_steps = 24;  // 15 deg
  c.solution.radial_points = 15;  // Gauss points on the lifting span (root cut-out to B)
  c.inflow.model = io::InflowModel::prescribed_wake;
  c.inflow.wake.geometry = io::WakeGeometry::rigid;
  c.inflow.wake.turns = 4;
  return c;
}

// (1) Influence coefficients: J matrices (3P x U) for the blade points at each azimuth, for the
// converged wake of a trimmed solution (its lattice, exactly as the solver built it).
void BM_WakeInfluence(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  set_thread_count(threads);
  const solvers::RotorSolution s0 = io::solve_case(wake_case(0.15), true);
  if (!converged(s0) || !s0.wake.lattice) {
    state.SkipWithError(("prescribed-wake trim did not converge: " + failure(s0)).c_str());
    set_thread_count(0);
    return;
  }
  const wake::LatticeOptions& o = *s0.wake.lattice;
  const std::vector<double> r(s0.r.data(), s0.r.data() + s0.r.size());
  const int J = o.azimuth_steps;
  const auto P = static_cast<double>(r.size());
  double segment_point_pairs = 0.0;  // sum over the J lattices of segments x points
  for (int l = 0; l < J; ++l)
    segment_point_pairs += static_cast<double>(wake::build_lattice(o, l).size()) * P;
  std::vector<std::vector<double>> C;
  for (auto _ : state) {
    C = wake::blade_influence(o, r);
    benchmark::DoNotOptimize(C.data());
    benchmark::ClobberMemory();
  }
  set_thread_count(0);
  const double sets = static_cast<double>(state.iterations());
  set_time_per(state, "time_per_J_matrices", sets);
  state.counters["interactions_per_s"] =
      benchmark::Counter(sets * segment_point_pairs, benchmark::Counter::kIsRate);
  state.counters["segments_per_azimuth"] = static_cast<double>(wake::build_lattice(o, 0).size());
  state.counters["field_points"] = P;
  state.counters["unknowns"] = o.unknowns();
  state.counters["J"] = J;
}
BENCHMARK(BM_WakeInfluence)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// (2) One trimmed prescribed-wake solution from a cold start.
void BM_PrescribedWakeTrim(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const io::Case c = wake_case(0.15);
  int trim_iterations = 0, circulation_iterations = 0, geometry_updates = 0;
  set_thread_count(threads);
  for (auto _ : state) {
    solvers::RotorSolution s = io::solve_case(c, true);
    if (!converged(s)) {
      state.SkipWithError(("prescribed-wake trim did not converge: " + failure(s)).c_str());
      break;
    }
    trim_iterations = s.trim.iterations;
    circulation_iterations = s.info.inflow_iterations;
    geometry_updates = s.wake.geometry_updates;
    benchmark::DoNotOptimize(s.CP);
  }
  set_thread_count(0);
  set_time_per(state, "time_per_trim", static_cast<double>(state.iterations()));
  state.counters["trim_iterations"] = trim_iterations;
  state.counters["circulation_iterations"] = circulation_iterations;
  state.counters["geometry_updates"] = geometry_updates;
}
BENCHMARK(BM_PrescribedWakeTrim)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// (3) One hover trim with the Kocurek-Tangler geometry (the axisymmetric shortcut).
void BM_PrescribedWakeHover(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  io::Case c = wake_case(0.0);
  c.operating.shaft_angle_deg = 0.0;
  c.trim.targets = {{io::TrimTarget::CT_over_sigma, 0.08}};
  c.trim.variables = {io::TrimVariable::collective};
  c.inflow.wake.geometry = io::WakeGeometry::kocurek_tangler;
  int circulation_iterations = 0, geometry_updates = 0;
  double CT_over_sigma = 0.0;
  set_thread_count(threads);
  for (auto _ : state) {
    solvers::RotorSolution s = io::solve_case(c, true);
    if (!converged(s)) {
      state.SkipWithError(("hover trim did not converge: " + failure(s)).c_str());
      break;
    }
    circulation_iterations = s.info.inflow_iterations;
    geometry_updates = s.wake.geometry_updates;
    CT_over_sigma = s.hub.CT / s.sigma;
    benchmark::DoNotOptimize(s.CP);
  }
  set_thread_count(0);
  set_time_per(state, "time_per_trim", static_cast<double>(state.iterations()));
  state.counters["circulation_iterations"] = circulation_iterations;
  state.counters["geometry_updates"] = geometry_updates;
  state.counters["CT_over_sigma"] = CT_over_sigma;
}
BENCHMARK(BM_PrescribedWakeHover)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace rotorcraft

BENCHMARK_MAIN();
