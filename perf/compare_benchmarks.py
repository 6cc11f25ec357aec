"""Runs the Google Benchmark programs of two builds alternately on this machine and prints the
median real time of every benchmark and the ratio after / before (the "no slower" check of a
refactor: compare only figures measured in the same run).

    python perf/compare_benchmarks.py BEFORE_DIR AFTER_DIR [--rounds 3] [--min-time 0.2]
        [--programs trim,wake_inflow,...] [--filter REGEX]

BEFORE_DIR and AFTER_DIR hold rotorcraft_bench_<program> executables (e.g. build/cpp/perf of
two checkouts). Rounds alternate before, after, before, after ... so that a change of machine
load affects both.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import tempfile
from pathlib import Path

PROGRAMS = ("trim", "wake_inflow", "free_wake", "modes", "proximity", "wake_kernels")


def run(exe: Path, min_time: float, pattern: str | None) -> dict[str, float]:
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        cmd = [str(exe), f"--benchmark_min_time={min_time}", "--benchmark_out_format=json",
               f"--benchmark_out={out.name}"]
        if pattern:
            cmd.append(f"--benchmark_filter={pattern}")
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        data = json.loads(Path(out.name).read_text())
    unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    return {b["name"]: b["real_time"] * unit[b["time_unit"]] for b in data["benchmarks"]
            if b.get("run_type", "iteration") == "iteration"}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("before", type=Path)
    p.add_argument("after", type=Path)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--min-time", type=float, default=0.2)
    p.add_argument("--programs", default=",".join(PROGRAMS))
    p.add_argument("--filter", default=None)
    a = p.parse_args()
    print("| benchmark | before (ms) | after (ms) | after / before |\n|---|---|---|---|")
    for prog in a.programs.split(","):
        exe = f"rotorcraft_bench_{prog}"
        times: dict[str, dict[str, list[float]]] = {}
        for _ in range(a.rounds):
            for side, folder in (("before", a.before), ("after", a.after)):
                for name, t in run(folder / exe, a.min_time, a.filter).items():
                    times.setdefault(name, {"before": [], "after": []})[side].append(t)
        for name, t in times.items():
            if not t["before"] or not t["after"]:
                continue
            b, f = statistics.median(t["before"]), statistics.median(t["after"])
            print(f"| {prog}: {name} | {1e3 * b:.3f} | {1e3 * f:.3f} | {f / b:.3f} |", flush=True)


if __name__ == "__main__":
    main()
