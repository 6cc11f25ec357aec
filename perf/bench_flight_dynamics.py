"""Flight-dynamics derivatives (issue 17, must-show 5): wall time of the full derivative set of
the UH-60A-like example at 40 m/s (6 motion, 3 x 2 + 5 individual controls and 3 gusts, central
differences: 40 perturbed evaluations in parallel), the trim excluded.

    python perf/bench_flight_dynamics.py [--repeat 3] [--skip-wake]

Targets on 2 cores: < 1 s with uniform inflow, < 30 s with prescribed wakes on both rotors.
Prints the median time and the perturbations per second; absolute times depend on the machine.
"""

from __future__ import annotations

import argparse
import statistics
import time

import rotorcraft as rc


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--skip-wake", action="store_true")
    args = parser.parse_args()
    cases = {"uniform inflow": {}}
    if not args.skip_wake:
        cases["prescribed wakes on both rotors"] = {"inflow.model": "prescribed_wake"}
    for name, overrides in cases.items():
        case = rc.load_case(rc.examples.load("uh60a"), overrides)
        trim = rc.trim(case, progress=False)
        assert trim.converged, trim.message
        times = []
        for _ in range(args.repeat if not overrides else 1):
            t0 = time.perf_counter()
            fd = rc.flight_dynamics(case, solution=trim)
            times.append(time.perf_counter() - t0)
        n = 2 * len(fd.input_names)
        t = statistics.median(times)
        print(f"flight dynamics, {name}: {t * 1e3:.0f} ms for the derivative set "
              f"({n} perturbed evaluations, {n / t:.0f} per s; median of {len(times)})")


if __name__ == "__main__":
    main()
