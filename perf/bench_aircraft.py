"""Free-flight trim of the aircraft (issue 16, must-show 6): wall time per trim of the
UH-60A-like example (main and tail rotor, airframe) at 40 m/s, level flight, cold start.

    python perf/bench_aircraft.py [--repeat 5]

Cases: uniform inflow on both rotors (target < 50 ms on 2 cores), and prescribed wakes on both
rotors (inflow.model: prescribed_wake, staged: uniform, then the wakes; target < 3 s on 2
cores). Prints the median wall time of each, its Newton iterations, the power and the stages.
Absolute times depend on the machine: name it with the figures.
"""

from __future__ import annotations

import argparse
import statistics
import time

import rotorcraft as rc


def timed(case: rc.Case, repeat: int) -> tuple[float, object]:
    times, s = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        s = rc.trim(case, progress=False)
        times.append(time.perf_counter() - t0)
        assert s.converged, s.message
    return statistics.median(times), s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    base = rc.examples.load("uh60a")
    cases = {
        "aircraft, uniform inflow": {},
        "aircraft, prescribed wakes on both rotors": {"inflow.model": "prescribed_wake"},
    }
    for name, overrides in cases.items():
        case = rc.load_case(base, overrides={"operating.speed": 40.0, **overrides})
        repeat = args.repeat if not overrides else max(1, args.repeat // 2)
        t, s = timed(case, repeat)
        summary = s.summary()
        print(f"{name}: {1e3 * t:.1f} ms per trim (median of {repeat}); "
              f"{summary['iterations']} Newton iterations; power {summary['power_W'] / 1e3:.1f} kW; "
              f"stages {list(s.trim_info.stages)}", flush=True)


if __name__ == "__main__":
    main()
