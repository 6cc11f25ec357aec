"""Time of a staged vortex-wake trim (uniform, then prescribed wake) of an elastic blade, and
of the same case with the rigid blade: what the architecture change saves by validating the
case once and computing the blade modes once per collective instead of once per stage.

    python perf/bench_staged_trim.py [--repeat 5]

Prints the median wall time per trim (ms) of each case; run it with the previous version's
package and this one on the same machine to compare (the closing note of issue 13 does).
"""

from __future__ import annotations

import argparse
import copy
import statistics
import time

import rotorcraft as rc


def elastic_wake_case() -> dict:
    c = copy.deepcopy(rc.examples.load("model_rotor_prescribed_wake"))
    c["rotor"]["blade"].pop("lock_number", None)
    c["rotor"]["hub"] = {"type": "hingeless", "flap_hinge_over_R": 0.05}
    c["rotor"]["blade"]["structure"] = {
        "r_over_R": [0.0, 1.0], "mass_per_length": [0.176, 0.176], "EI_flap": [200.0, 200.0],
        "EI_lag": [2.0e4, 2.0e4], "GJ": [50.0, 50.0], "polar_inertia": [2e-4, 2e-4]}
    c["rotor"]["blade"]["modes"] = {"bending": 3, "torsion": 1, "basis_functions": 16}
    return c


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    cases = {"rigid blade, prescribed wake": rc.examples.load("model_rotor_prescribed_wake"),
             "elastic blade, prescribed wake": elastic_wake_case()}
    for name, data in cases.items():
        case = rc.load_case(data)
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            s = rc.trim(case, progress=False)
            times.append(time.perf_counter() - t0)
            assert s.converged, s.trim_info.message
        print(f"{name}: {1e3 * statistics.median(times):.1f} ms per staged trim "
              f"(median of {args.repeat}; stages {list(s.trim_info.stages)})")


if __name__ == "__main__":
    main()
