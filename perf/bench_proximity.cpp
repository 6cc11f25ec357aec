// Proximity queries on tip-vortex geometries (Google Benchmark), issue 5 (wake_kernels/
// proximity.hpp, SegmentBvh). Geometry: a 4-bladed rotor's tip vortices, radius 1 contracting
// to 0.78, descending 0.01 per radian of age, over 4 turns:
//   size 1:  10 deg steps, 4 x 144 segments, query points the 4 x 145 vortex nodes
//   size 10:  1 deg steps, 4 x 1440 segments, 4 x 1441 nodes (10x the elements)
// Figures (counters):
//   BM_Build/size            builds_per_s (a fresh BVH over all segments)
//   BM_Refit/size            refits_per_s (the same segments moved: alternately the wake
//                            above and a more contracted, faster-descending one)
//   BM_Within/size/R/threads queries_per_s (points per second), hits_per_point, for search
//                            radius R (in 1/1000 of the rotor radius) and 1 or 2 threads
//   BM_BruteWithin/size/R    the same answers from a brute-force scan of all segments (scalar
//                            point-segment distances), queries_per_s: the comparison
//   BM_Crossings/size        query_lines_per_s: blade span lines (root 0.2 to tip 1) of the 4
//                            blades at 72 azimuths, against the vortices projected on the
//                            disk plane, crossings_per_line
// Rates are per wall-clock second (UseRealTime), so the 2-thread figures compare directly.
// Run: build with -DROTORCRAFT_BUILD_PERF=ON, then
//     build/perf/rotorcraft_bench_proximity --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <vector>

#include "wake_kernels/proximity.hpp"

namespace rotorcraft::wake_kernels {
namespace {

constexpr double kPi = std::numbers::pi;

struct Wake {
  std::vector<double> ax, ay, az, bx, by, bz;  // segments
  std::vector<double> px, py, pz;              // nodes (query points)
  SegmentsView segments() const {
    return segments_geometry(ax.data(), ay.data(), az.data(), bx.data(), by.data(), bz.data(),
                             ax.size());
  }
  PointsView points() const { return {px.data(), py.data(), pz.data(), px.size()}; }
};

Wake make_wake(int size, double r_inf, double decay, double descent) {
  const int blades = 4, turns = 4;
  const int steps = turns * 36 * size;
  const double dw = 2.0 * kPi * turns / steps;
  Wake w;
  for (int b = 0; b < blades; ++b) {
    const double th0 = 2.0 * kPi * b / blades;
    double x0 = 0, y0 = 0, z0 = 0;
    for (int k = 0; k <= steps; ++k) {
      const double age = k * dw;
      const double r = r_inf + (1.0 - r_inf) * std::exp(-decay * age);
      const double x = r * std::cos(th0 - age), y = r * std::sin(th0 - age), z = -descent * age;
      w.px.push_back(x);
      w.py.push_back(y);
      w.pz.push_back(z);
      if (k > 0) {
        w.ax.push_back(x0);
        w.ay.push_back(y0);
        w.az.push_back(z0);
        w.bx.push_back(x);
        w.by.push_back(y);
        w.bz.push_back(z);
      }
      x0 = x;
      y0 = y;
      z0 = z;
    }
  }
  return w;
}

const Wake& wake(int size, int variant = 0) {
  static std::map<std::pair<int, int>, Wake> cache;
  auto it = cache.find({size, variant});
  if (it != cache.end()) return it->second;
  Wake w = variant == 0 ? make_wake(size, 0.78, 0.145, 0.01) : make_wake(size, 0.65, 0.3, 0.03);
  return cache.emplace(std::make_pair(size, variant), std::move(w)).first->second;
}

void set_sizes(benchmark::State& state, const Wake& w) {
  state.counters["segments"] = static_cast<double>(w.ax.size());
  state.counters["points"] = static_cast<double>(w.px.size());
}

void BM_Build(benchmark::State& state) {
  const Wake& w = wake(static_cast<int>(state.range(0)));
  SegmentBvh bvh;
  for (auto _ : state) {
    bvh.build(w.segments());
    benchmark::ClobberMemory();
  }
  set_sizes(state, w);
  state.counters["builds_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Refit(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const Wake& a = wake(size, 0);
  const Wake& b = wake(size, 1);
  SegmentBvh bvh;
  bvh.build(a.segments());
  bool flip = false;
  for (auto _ : state) {
    bvh.refit((flip ? a : b).segments());
    flip = !flip;
    benchmark::ClobberMemory();
  }
  set_sizes(state, a);
  state.counters["refits_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Within(benchmark::State& state) {
  const Wake& w = wake(static_cast<int>(state.range(0)));
  const double R = 1e-3 * static_cast<double>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  SegmentBvh bvh;
  bvh.build(w.segments());
  std::vector<Proximity> out;
  for (auto _ : state) {
    bvh.within(w.points(), R, out, threads);
    benchmark::DoNotOptimize(out.data());
  }
  set_sizes(state, w);
  state.counters["hits_per_point"] =
      static_cast<double>(out.size()) / static_cast<double>(w.px.size());
  state.counters["queries_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * w.px.size()), benchmark::Counter::kIsRate);
}

// The brute-force scan the BVH replaces (the same distance formula, every segment).
void BM_BruteWithin(benchmark::State& state) {
  const Wake& w = wake(static_cast<int>(state.range(0)));
  const double R = 1e-3 * static_cast<double>(state.range(1));
  const std::size_t ns = w.ax.size(), np = w.px.size();
  std::vector<Proximity> out;
  for (auto _ : state) {
    out.clear();
    for (std::size_t i = 0; i < np; ++i) {
      for (std::size_t j = 0; j < ns; ++j) {
        const double dx = w.bx[j] - w.ax[j], dy = w.by[j] - w.ay[j], dz = w.bz[j] - w.az[j];
        const double qx = w.px[i] - w.ax[j], qy = w.py[i] - w.ay[j], qz = w.pz[i] - w.az[j];
        const double l2 = dx * dx + dy * dy + dz * dz;
        double t = l2 > 0.0 ? (qx * dx + qy * dy + qz * dz) / l2 : 0.0;
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        const double ex = qx - t * dx, ey = qy - t * dy, ez = qz - t * dz;
        const double d2 = ex * ex + ey * ey + ez * ez;
        if (d2 <= R * R) out.push_back({i, j, std::sqrt(d2), t});
      }
    }
    benchmark::DoNotOptimize(out.data());
  }
  set_sizes(state, w);
  state.counters["hits_per_point"] = static_cast<double>(out.size()) / static_cast<double>(np);
  state.counters["queries_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * np), benchmark::Counter::kIsRate);
}

void BM_Crossings(benchmark::State& state) {
  const Wake& w = wake(static_cast<int>(state.range(0)));
  SegmentBvh bvh;
  bvh.build(w.segments());
  std::vector<double> cx, cy, cz, dx, dy, dz;
  for (int a = 0; a < 72; ++a) {
    for (int b = 0; b < 4; ++b) {
      const double psi = (a * 5.0 + 0.5) * kPi / 180.0 + b * kPi / 2.0;
      cx.push_back(0.2 * std::cos(psi));
      cy.push_back(0.2 * std::sin(psi));
      cz.push_back(0.0);
      dx.push_back(std::cos(psi));
      dy.push_back(std::sin(psi));
      dz.push_back(0.0);
    }
  }
  const SegmentsView lines = segments_geometry(cx.data(), cy.data(), cz.data(), dx.data(),
                                               dy.data(), dz.data(), cx.size());
  const double n[3] = {0.0, 0.0, 1.0};
  std::vector<Crossing> out;
  for (auto _ : state) {
    bvh.crossings(lines, n, out, std::numeric_limits<double>::infinity(), 1);
    benchmark::DoNotOptimize(out.data());
  }
  set_sizes(state, w);
  state.counters["lines"] = static_cast<double>(lines.n);
  state.counters["crossings_per_line"] =
      static_cast<double>(out.size()) / static_cast<double>(lines.n);
  state.counters["query_lines_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * lines.n), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_Build)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Refit)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond)->UseRealTime();
// R = 0.02, 0.1 (near-wake economy radii in rotor radii), 1 and 2 threads.
BENCHMARK(BM_Within)
    ->ArgsProduct({{1, 10}, {20, 100}, {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK(BM_BruteWithin)
    ->ArgsProduct({{1, 10}, {20, 100}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK(BM_Crossings)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace rotorcraft::wake_kernels

BENCHMARK_MAIN();
