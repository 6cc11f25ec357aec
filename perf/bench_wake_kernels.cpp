// Wake-kernel throughput (Google Benchmark), issue 3 must-show 3. Figures in domain units:
//   BM_Reference/N/threads        the scalar reference kernel (reference.hpp segment_velocity,
//                                 summed per target), Biot-Savart interactions per second; on
//                                 a subset of the targets for large N (it is a rate)
//   BM_NBody/N/threads/precision  the optimised N-body kernel (nbody.hpp), N targets x N
//                                 segments, precision 0 = double, 1 = float arithmetic with
//                                 double accumulation; interactions per second
//   BM_InfluenceRotorWake/threads influence-matrix assembly (influence.hpp) for a typical rotor
//                                 wake: 4 blades, 15 deg steps, 4 revolutions of tip-vortex
//                                 segments (384), 15 radial stations x 24 azimuths (360
//                                 points), 24 unknowns; milliseconds per assembly
// All with the distributed core (the seed's), constant strength for the N-body figures. After
// the Google Benchmark table a summary prints per-core rates, optimised / reference and
// 2-thread / 1-thread ratios (targets on the machine: double >= 1.0e9 /s per core and
// >= 8x the reference, float >= 2.0e9 /s per core, 2-thread scaling >= 1.8x).
// Run: build with -DROTORCRAFT_BUILD_PERF=ON, then
//     build/perf/rotorcraft_bench_wake_kernels --benchmark_repetitions=3
// (the summary takes the best repetition; the N = 1e5 cases are one 1e10-interaction
// evaluation per repetition, ~40 s per repetition in total).
#include <benchmark/benchmark.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "wake_kernels/core_models.hpp"
#include "wake_kernels/influence.hpp"
#include "wake_kernels/nbody.hpp"
#include "wake_kernels/reference.hpp"

namespace rotorcraft::wake_kernels {
namespace {

const CoreParameters kDistributed{CoreModel::distributed, 2.0};

// N random segments (length ~0.02 .. 0.1 of a unit box, core radius 0.01) and N targets.
struct Cloud {
  std::vector<double> px, py, pz, ax, ay, az, bx, by, bz, g, rc;
  std::size_t n = 0;
};

const Cloud& cloud(std::size_t n) {
  static std::map<std::size_t, Cloud> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Cloud c;
  c.n = n;
  std::mt19937_64 rng(n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    c.px.push_back(u(rng));
    c.py.push_back(u(rng));
    c.pz.push_back(u(rng));
    const double x = u(rng), y = u(rng), z = u(rng);
    c.ax.push_back(x);
    c.ay.push_back(y);
    c.az.push_back(z);
    c.bx.push_back(x + 0.05 * u(rng));
    c.by.push_back(y + 0.05 * u(rng));
    c.bz.push_back(z + 0.05 * u(rng));
    c.g.push_back(u(rng));
    c.rc.push_back(0.01);
  }
  return cache.emplace(n, std::move(c)).first->second;
}

// The scalar reference: every target sums segment_velocity over all segments; targets split
// over the threads. Measured on the first min(N, 2e6 / N) targets (>= 2e6 interactions).
void BM_Reference(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const Cloud& c = cloud(n);
  const std::size_t nt = std::max<std::size_t>(16, std::min(n, std::size_t(2000000) / n));
  std::vector<Vec3> out(nt);
  tbb::task_arena arena(threads);
  for (auto _ : state) {
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, nt, 4), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i < r.end(); ++i) {
              const Vec3 p{c.px[i], c.py[i], c.pz[i]};
              Vec3 v{0.0, 0.0, 0.0};
              for (std::size_t j = 0; j < n; ++j) {
                const Vec3 w =
                    segment_velocity(p, {c.ax[j], c.ay[j], c.az[j]}, {c.bx[j], c.by[j], c.bz[j]},
                                     c.g[j], c.rc[j], kDistributed);
                v[0] += w[0];
                v[1] += w[1];
                v[2] += w[2];
              }
              out[i] = v;
            }
          });
    });
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  const double inter = static_cast<double>(nt) * static_cast<double>(n);
  state.counters["interactions_per_s"] = benchmark::Counter(
      inter * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["targets_measured"] = static_cast<double>(nt);
}

void BM_NBody(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const bool single = state.range(2) != 0;
  const Cloud& c = cloud(n);
  std::vector<double> vx(n), vy(n), vz(n);
  SegmentsView s{c.ax.data(), c.ay.data(), c.az.data(), c.bx.data(), c.by.data(),
                 c.bz.data(), c.g.data(),  nullptr,     c.rc.data(), n};
  NBodyOptions opt;
  opt.core = kDistributed;
  opt.threads = threads;
  opt.precision = single ? Precision::float32 : Precision::float64;
  for (auto _ : state) {
    induced_velocity(PointsView{c.px.data(), c.py.data(), c.pz.data(), n}, s,
                     VelocityView{vx.data(), vy.data(), vz.data(), n}, opt);
    benchmark::DoNotOptimize(vx.data());
    benchmark::ClobberMemory();
  }
  const double inter = static_cast<double>(n) * static_cast<double>(n);
  state.counters["interactions_per_s"] = benchmark::Counter(
      inter * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Helical tip vortices of a 4-bladed rotor (radius 1): wake age phi = 0 .. 4 revolutions in
// 15 deg steps behind each blade, a contracting, descending helix; field points at 15 radial
// stations x 24 azimuths on the disk; unknowns Gamma_j at the 24 azimuths (the tip vortex
// shed at wake age phi behind the blade at azimuth psi_b carries Gamma(psi_b - phi)).
struct RotorWake {
  std::vector<double> pts, a, b, rc;
  std::vector<std::int64_t> ia, ib;
  std::size_t n_points = 0, n_segments = 0, n_unknowns = 24;
};

RotorWake rotor_wake() {
  RotorWake w;
  constexpr int blades = 4, steps = 24, revs = 4, radial = 15;
  const double dpsi = 2.0 * std::numbers::pi / steps;
  auto node = [&](int blade, int k, double* x) {
    const double phi = k * dpsi;
    const double psi = blade * 2.0 * std::numbers::pi / blades - phi;
    const double r = 0.78 + 0.22 * std::exp(-phi / 1.5);
    x[0] = r * std::cos(psi);
    x[1] = r * std::sin(psi);
    x[2] = -0.01 * phi - 0.03 * phi * phi / (1.0 + phi);
  };
  for (int bl = 0; bl < blades; ++bl) {
    for (int k = 0; k < steps * revs; ++k) {
      double p0[3], p1[3];
      node(bl, k, p0);
      node(bl, k + 1, p1);
      w.a.insert(w.a.end(), p0, p0 + 3);
      w.b.insert(w.b.end(), p1, p1 + 3);
      w.rc.push_back(0.05);
      const int psi_index = bl * steps / blades;
      w.ia.push_back(((psi_index - k) % steps + steps) % steps);
      w.ib.push_back(((psi_index - k - 1) % steps + steps) % steps);
    }
  }
  for (int j = 0; j < steps; ++j) {
    for (int i = 0; i < radial; ++i) {
      const double r = 0.2 + 0.8 * (i + 0.5) / radial;
      w.pts.push_back(r * std::cos(j * dpsi));
      w.pts.push_back(r * std::sin(j * dpsi));
      w.pts.push_back(0.0);
    }
  }
  w.n_points = w.pts.size() / 3;
  w.n_segments = w.rc.size();
  return w;
}

void BM_InfluenceRotorWake(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  static const RotorWake w = rotor_wake();
  std::vector<double> c(3 * w.n_points * w.n_unknowns);
  PointsView t{{w.pts.data(), 3}, {w.pts.data() + 1, 3}, {w.pts.data() + 2, 3}, w.n_points};
  SegmentsView s;
  SegmentUnknowns u;
  s.ax = {w.a.data(), 3};
  s.ay = {w.a.data() + 1, 3};
  s.az = {w.a.data() + 2, 3};
  s.bx = {w.b.data(), 3};
  s.by = {w.b.data() + 1, 3};
  s.bz = {w.b.data() + 2, 3};
  s.core_radius = {w.rc.data(), 1};
  u.start_index = w.ia.data();
  u.end_index = w.ib.data();
  s.n = w.n_segments;
  InfluenceOptions opt;
  opt.core = kDistributed;
  opt.threads = threads;
  for (auto _ : state) {
    influence_matrix(t, s, u, w.n_unknowns, c.data(), opt);
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
  }
  state.counters["points"] = static_cast<double>(w.n_points);
  state.counters["segments"] = static_cast<double>(w.n_segments);
  state.counters["unknowns"] = static_cast<double>(w.n_unknowns);
  // Seconds per assembly (Google Benchmark prints it with its unit, e.g. 0.21ms).
  state.counters["time_per_assembly"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void nbody_args(benchmark::internal::Benchmark* b) {
  for (std::int64_t n : {1000, 10000, 100000}) {
    for (std::int64_t p : {0, 1}) {
      for (std::int64_t t : {1, 2}) b->Args({n, t, p});
    }
  }
}

void reference_args(benchmark::internal::Benchmark* b) {
  for (std::int64_t n : {1000, 10000, 100000}) {
    for (std::int64_t t : {1, 2}) b->Args({n, t});
  }
}

BENCHMARK(BM_Reference)
    ->ArgNames({"N", "threads"})
    ->Apply(reference_args)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5);
BENCHMARK(BM_NBody)
    ->ArgNames({"N", "threads", "float"})
    ->Apply(nbody_args)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5);
BENCHMARK(BM_InfluenceRotorWake)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Collects the figures for the summary: with --benchmark_repetitions=k, the best of the k
// (highest rate, shortest assembly; the machine is shared, slower repetitions are noise).
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  SummaryReporter() : benchmark::ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      const std::string name = r.run_name.str();
      auto it = r.counters.find("interactions_per_s");
      if (it != r.counters.end()) {
        double& v = rates[name];
        v = std::max(v, it->second.value);
      }
      auto ms = r.counters.find("time_per_assembly");
      if (ms != r.counters.end()) {
        auto [pos, inserted] = rates.emplace(name, 1e3 * ms->second.value);  // ms
        if (!inserted) pos->second = std::min(pos->second, ms->second.value);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> rates;
};

double find(const std::map<std::string, double>& m, const std::string& prefix) {
  for (const auto& [name, v] : m) {
    if (name.rfind(prefix, 0) == 0) return v;
  }
  return 0.0;
}

void print_summary(const std::map<std::string, double>& m) {
  std::printf("\nSummary (distributed core; rates in interactions/s, wall clock)\n");
  std::printf("%-8s %-9s %12s %12s %10s %14s %10s\n", "N", "kernel", "1 thread", "2 threads",
              "2T/1T", "per core (2T)", "vs ref 1T");
  for (int n : {1000, 10000, 100000}) {
    const std::string ns = std::to_string(n);
    const double r1 = find(m, "BM_Reference/N:" + ns + "/threads:1");
    const double r2 = find(m, "BM_Reference/N:" + ns + "/threads:2");
    if (r1 == 0.0 && r2 == 0.0 && find(m, "BM_NBody/N:" + ns + "/threads:1/float:0") == 0.0)
      continue;  // not run (filtered out)
    std::printf("%-8s %-9s %12.3g %12.3g %10.2f %14.3g %10s\n", ns.c_str(), "reference", r1, r2,
                r1 > 0 ? r2 / r1 : 0.0, r2 / 2, "1.00");
    for (int p : {0, 1}) {
      const std::string ps = std::to_string(p);
      const double o1 = find(m, "BM_NBody/N:" + ns + "/threads:1/float:" + ps);
      const double o2 = find(m, "BM_NBody/N:" + ns + "/threads:2/float:" + ps);
      char ratio[32];
      std::snprintf(ratio, sizeof ratio, "%.1f", r1 > 0 ? o1 / r1 : 0.0);
      std::printf("%-8s %-9s %12.3g %12.3g %10.2f %14.3g %10s\n", ns.c_str(),
                  p ? "float" : "double", o1, o2, o1 > 0 ? o2 / o1 : 0.0, o2 / 2, ratio);
    }
  }
  std::printf(
      "influence matrix, rotor wake (360 points x 384 segments, 24 unknowns): "
      "%.3f ms (1 thread), %.3f ms (2 threads)\n",
      find(m, "BM_InfluenceRotorWake/threads:1"), find(m, "BM_InfluenceRotorWake/threads:2"));
}

}  // namespace
}  // namespace rotorcraft::wake_kernels

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  rotorcraft::wake_kernels::SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  rotorcraft::wake_kernels::print_summary(reporter.rates);
  benchmark::Shutdown();
  return 0;
}
