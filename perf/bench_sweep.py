"""Sweep throughput: trimmed points per second of rc.sweep on 1 and 2 workers, threads and
processes, and the speed-up (target >= 1.7 on 2 cores).

The sweep is the default case (model rotor, uniform inflow, about 5 ms a trim) over advance
ratio and the CT/sigma trim target, all points trimmable. Each C++ solve runs on one thread
(``_core.set_threads(1)``), so the figures measure the sweep's parallelism, not the solver's.
The process pools are started and warmed up before timing and passed as ``executor=`` (their
start-up, spawned interpreters importing rotorcraft, is printed separately): that is the cost a
long sweep pays once. "threads, 1 worker" is the serial sweep in the calling thread. Each figure is the best of ``--repeat`` interleaved runs, which filters
out other load on a shared machine.

Usage: python perf/bench_sweep.py [--points-mu 12] [--points-ct 8] [--repeat 5] [--cold]
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import multiprocessing
import time

import numpy as np
import rotorcraft as rc

MU = "operating.advance_ratio"
CT = "trim.targets.CT_over_sigma"


def process_pool(workers: int) -> tuple[cf.ProcessPoolExecutor, float]:
    """A spawned pool whose workers solve on one C++ thread each, started and warmed up."""
    start = time.perf_counter()
    pool = cf.ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"),
                                  initializer=rc._core.set_threads, initargs=(1,))
    list(pool.map(abs, range(4 * workers)))  # every worker started (the initializer imports)
    return pool, time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--points-mu", type=int, default=12)
    parser.add_argument("--points-ct", type=int, default=8)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--cold", action="store_true", help="no warm start")
    args = parser.parse_args()

    rc._core.set_threads(1)
    case = rc.load_case(rc.examples.load("model_rotor"))
    grid = {MU: np.linspace(0.1, 0.4, args.points_mu).round(6).tolist(),
            CT: np.linspace(0.04, 0.09, args.points_ct).round(6).tolist()}
    points = args.points_mu * args.points_ct
    options = {"progress": False, "warm_start": not args.cold}

    def sweep(**kw):
        return lambda: rc.sweep(case, grid, **options, **kw)

    def serial_all_cores():  # for context: the solver's own threads instead of the sweep's
        rc._core.set_threads(0)
        try:
            return rc.sweep(case, grid, **options)
        finally:
            rc._core.set_threads(1)

    pools = {n: process_pool(n) for n in (1, 2)}
    runs = {
        ("threads", 1): sweep(),  # serial, in the calling thread
        ("threads", 2): sweep(workers=2),
        ("processes", 1): sweep(executor=pools[1][0], workers=1),
        ("processes", 2): sweep(executor=pools[2][0], workers=2),
        ("serial, C++ on all cores", 1): serial_all_cores,
    }
    for run in runs.values():  # warm up: imports, the airfoil table, the worker processes
        run()
    # Interleaved repeats, best of each: a burst of other load on a shared machine then slows
    # one repeat of every configuration instead of all repeats of one.
    best = dict.fromkeys(runs, float("inf"))
    for _ in range(args.repeat):
        for key, run in runs.items():
            start = time.perf_counter()
            ds = run()
            best[key] = min(best[key], time.perf_counter() - start)
            assert int(ds.converged.sum()) == points, "every benchmark point should trim"
    for n, (pool, startup) in pools.items():
        pool.shutdown()
        print(f"process pool of {n}: started in {startup:.2f} s")
    rates = {name: {n: points / best[(name, n)] for n in (1, 2)}
             for name in ("threads", "processes")}

    print(f"\nsweep of {points} trims of the default case ({args.points_mu} advance ratios x "
          f"{args.points_ct} CT/sigma), warm start {'off' if args.cold else 'on'}, best of "
          f"{args.repeat}, one C++ thread per solve, {multiprocessing.cpu_count()} cores")
    print(f"{'backend':<10} {'1 worker':>12} {'2 workers':>12} {'speed-up':>9}")
    for name, r in rates.items():
        print(f"{name:<10} {r[1]:>8.1f} pt/s {r[2]:>8.1f} pt/s {r[2] / r[1]:>8.2f}x")
    key = ("serial, C++ on all cores", 1)
    print(f"for context, serial with each solve threaded on all cores: "
          f"{points / best[key]:.1f} pt/s")


if __name__ == "__main__":
    main()
