#!/usr/bin/env bash
# Quick start (2): set up, then build and run every test: the C++ GoogleTest suite (ctest), the
# Python suite (pytest, which also executes the notebooks in fast mode), and a smoke run of the
# benchmarks so that they keep compiling. Fails loudly on the first error.
set -euo pipefail
cd "$(dirname "$0")/.."
ROTORCRAFT_EXTRAS="[test]" bash scripts/setup.sh
# Layering before the build (seconds): no include may point up a layer (docs/architecture.md).
.venv/bin/python scripts/check_layers.py --strict

jobs=$(nproc)
cmake -S . -B build/cpp -DCMAKE_BUILD_TYPE=Release -DROTORCRAFT_BUILD_TESTS=ON \
      -DROTORCRAFT_BUILD_PERF=ON
cmake --build build/cpp -j"$jobs"
ctest --test-dir build/cpp --output-on-failure -j"$jobs"

.venv/bin/python -m pytest -q tests/python

# Benchmark smoke run (the full measurements: bash perf/run_benchmarks.sh).
build/cpp/perf/rotorcraft_bench_trim --benchmark_min_time=0.05
build/cpp/perf/rotorcraft_bench_wake_kernels --benchmark_filter='N:1000/|Influence'
build/cpp/perf/rotorcraft_bench_wake_inflow --benchmark_min_time=0.05 --benchmark_filter='threads:1'
build/cpp/perf/rotorcraft_bench_free_wake --benchmark_min_time=0.05 --benchmark_filter='Iteration/solver:1/threads:1'
build/cpp/perf/rotorcraft_bench_modes --benchmark_min_time=0.05 --benchmark_filter='functions:16|bending:3/torsion:1'
.venv/bin/python perf/bench_sweep.py --points-mu 4 --points-ct 4 --repeat 1
