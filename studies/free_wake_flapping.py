"""Lateral flapping of the model rotor with the free wake (seed Part II section 4, Fig. 2).

Run: python3 studies/free_wake_flapping.py           (about 5-10 minutes on 2 cores)
     python3 studies/free_wake_flapping.py --fast    (J = 16 azimuth steps, 3 advance ratios,
                                                      about a minute: a smoke test, not results)

The four-bladed model rotor of seed Part II section 4 (example model_rotor_prescribed_wake)
trimmed to C_T / sigma = 0.08 and beta_1c = 0 with collective and lateral cyclic (shaft 1 deg
aft), with four inflow models: uniform momentum inflow (example model_rotor), the prescribed
rigid wake (inflow.model: prescribed_wake, K1 = K2 = the mean induced inflow) and the free wake
(inflow.model: free_wake) with both geometry solvers, inflow.wake.solver: relaxation and
age_integration (docs/theory/free-wake.md). Prints three Markdown tables:

1. beta_1s vs advance ratio mu = 0.05 .. 0.25 for the four models (the seed's Fig. 2), one row
   per solution with its status, then the same values side by side.
2. The sensitivity of beta_1s to the tip-vortex core radius (inflow.wake.core_radius_over_R =
   0.03, 0.05, 0.08) at mu = 0.10 and 0.20, for the free wake (both solvers) and the
   prescribed rigid wake: the seed reports the free wake sensitive to the core, the undistorted
   wake little. The spread is taken over the converged solutions only.
3. Agreement of the two free-wake solvers: beta_1s, the disk-mean induced inflow lambda_i
   (summary key lambda_i) and their percentage differences, with the rms distance between the
   two tip-vortex geometries over the first wake revolution.

Every solution's convergence (periodic solution and trim) is shown; unconverged solutions are
reported in the tables (marked NO, with the trim's last stage, and side by side with a *),
never dropped. A wake stage that failed in its first solution ("... in 0 iterations") leaves
the untrimmed values of that solution at the uniform-inflow trim's controls (C_T/sigma and
beta_1c off target): they are shown, but are not results. The wall time of
every solution and of the whole run is printed.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
import rotorcraft as rc

EXAMPLES = {"uniform": "model_rotor", "prescribed": "model_rotor_prescribed_wake",
            "free (relaxation)": "model_rotor_prescribed_wake",
            "free (age integration)": "model_rotor_prescribed_wake"}
MODEL_OVERRIDES = {
    "uniform": {},
    "prescribed": {},  # the example's rigid wake
    "free (relaxation)": {"inflow.model": "free_wake", "inflow.wake.solver": "relaxation"},
    "free (age integration)": {"inflow.model": "free_wake",
                               "inflow.wake.solver": "age_integration"},
}
CORE_DEFAULT = 0.05  # inflow.wake.core_radius_over_R default
CORE_MODELS = ("free (relaxation)", "free (age integration)", "prescribed")


class Runs:
    """Trims the model rotor once per (model, mu, core radius) and keeps every result."""

    def __init__(self, extra: dict) -> None:
        self.extra = extra  # e.g. the fast mode's azimuth steps
        self.cache: dict = {}

    def get(self, model: str, mu: float, core: float = CORE_DEFAULT) -> dict:
        key = (model, round(mu, 6), round(core, 6))
        if key not in self.cache:
            overrides = {**self.extra, **MODEL_OVERRIDES[model],
                         "operating.advance_ratio": float(mu)}
            if model != "uniform":
                overrides["inflow.wake.core_radius_over_R"] = float(core)
            case = rc.load_case(rc.examples.load(EXAMPLES[model]), overrides=overrides)
            start = time.perf_counter()
            sol = rc.trim(case)
            seconds = time.perf_counter() - start
            s = sol.summary()
            info = sol.info
            w = sol.wake
            self.cache[key] = {
                "model": model, "mu": mu, "core": core, "seconds": seconds, "summary": s,
                "converged": bool(s["converged"]), "status": s["status"],
                "trim_status": s["trim_status"],
                "sweeps": info.free_wake_iterations if model.startswith("free") else None,
                "last_stage": (sol.trim_info.stages[-1] if sol.trim_info.stages else ""),
                "tip_vortex": None if w is None else w.tip_vortex.copy(),
                "age_deg": None if w is None else w.age_deg.copy(),
            }
        return self.cache[key]


def status(r: dict) -> str:
    """yes, or NO with the solution's and the trim's status and the trim's last stage (a
    stage with 0 iterations: the values are those of the first, untrimmed wake solution at
    the controls of the uniform-inflow trim)."""
    if r["converged"]:
        return "yes"
    stage = f"; trim stage '{r['last_stage']}'" if r["last_stage"] else ""
    return f"NO ({r['status']} / trim {r['trim_status']}{stage})"


def flag(r: dict, value: float, fmt: str = "{:.3f}") -> str:
    """A value, starred when its solution did not converge."""
    return fmt.format(value) + ("" if r["converged"] else " *")


def pct(a: float, b: float) -> str:
    """(a - b) / |b| in percent."""
    return f"{100.0 * (a - b) / abs(b):+.1f} %" if b else "n/a"


def table_flapping(runs: Runs, mus) -> None:
    print("\n### 1. Lateral flapping vs advance ratio (C_T/sigma = 0.08, beta_1c = 0)\n")
    print("| mu | inflow | beta_1s deg | beta_1c deg | CT/sigma | theta_0 deg | lambda_i | "
          "free-wake sweeps | converged | s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for mu in mus:
        for model in MODEL_OVERRIDES:
            r = runs.get(model, mu)
            s = r["summary"]
            sweeps = "" if r["sweeps"] is None else str(r["sweeps"])
            print(f"| {mu:.2f} | {model} | {s['beta1s_deg']:.3f} | {s['beta1c_deg']:.3f} | "
                  f"{s['CT_over_sigma']:.4f} | {s['collective_deg']:.3f} | {s['lambda_i']:.5f} "
                  f"| {sweeps} | {status(r)} | {r['seconds']:.1f} |")
    print("\nbeta_1s (deg) side by side (* = not converged):\n")
    print("| mu | " + " | ".join(MODEL_OVERRIDES) + " | free (relax.) - prescribed |")
    print("|---" * (len(MODEL_OVERRIDES) + 2) + "|")
    for mu in mus:
        rs = [runs.get(model, mu) for model in MODEL_OVERRIDES]
        cells = [flag(r, r["summary"]["beta1s_deg"]) for r in rs]
        d = rs[2]["summary"]["beta1s_deg"] - rs[1]["summary"]["beta1s_deg"]
        d_ok = rs[2]["converged"] and rs[1]["converged"]
        print(f"| {mu:.2f} | " + " | ".join(cells) + f" | {d:+.3f}{'' if d_ok else ' *'} |")


def table_core(runs: Runs, mus, cores) -> None:
    print("\n### 2. Sensitivity of beta_1s to the tip-vortex core radius\n")
    print("| mu | inflow | r_c / R | beta_1s deg | change from r_c = 0.05 R | lambda_i | "
          "converged | s |")
    print("|---|---|---|---|---|---|---|---|")
    for mu in mus:
        for model in CORE_MODELS:
            ref = runs.get(model, mu, CORE_DEFAULT)
            for core in cores:
                r = runs.get(model, mu, core)
                s = r["summary"]
                d = s["beta1s_deg"] - ref["summary"]["beta1s_deg"]
                print(f"| {mu:.2f} | {model} | {core:.2f} | {s['beta1s_deg']:.3f} | {d:+.3f} | "
                      f"{s['lambda_i']:.5f} | {status(r)} | {r['seconds']:.1f} |")
    print(f"\nspread of beta_1s over the core radii {', '.join(f'{c:.2f}' for c in cores)} R "
          "(max - min, deg, of the converged solutions only):\n")
    print("| mu | " + " | ".join(CORE_MODELS) + " |")
    print("|---" * (len(CORE_MODELS) + 1) + "|")
    for mu in mus:
        cells = []
        for model in CORE_MODELS:
            rs = [runs.get(model, mu, c) for c in cores]
            b = [r["summary"]["beta1s_deg"] for r in rs if r["converged"]]
            n = f" ({len(b)} of {len(rs)} converged)" if len(b) < len(rs) else ""
            cells.append((f"{max(b) - min(b):.3f}" if len(b) >= 2 else "n/a") + n)
        print(f"| {mu:.2f} | " + " | ".join(cells) + " |")


def rms_first_turn(a: dict, b: dict) -> float:
    """rms distance / R between two tip-vortex geometries over ages up to 360 deg."""
    if a["tip_vortex"] is None or b["tip_vortex"] is None:
        return math.nan
    if a["tip_vortex"].shape != b["tip_vortex"].shape:
        return math.nan
    k = a["age_deg"] <= 360.0 + 1e-9
    d = a["tip_vortex"][:, k] - b["tip_vortex"][:, k]
    return float(np.sqrt(np.mean(np.sum(d * d, axis=-1))))


def table_solvers(runs: Runs, mus) -> None:
    print("\n### 3. Agreement of the two free-wake solvers (relaxation vs age integration)\n")
    print("| mu | beta_1s relax. deg | beta_1s age int. deg | diff deg | diff | "
          "lambda_i relax. | lambda_i age int. | diff | rms tip-vortex distance, 1st turn, / R | "
          "sweeps relax. / age int. | converged relax. | converged age int. |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for mu in mus:
        a = runs.get("free (relaxation)", mu)
        b = runs.get("free (age integration)", mu)
        sa, sb = a["summary"], b["summary"]
        print(f"| {mu:.2f} | {sa['beta1s_deg']:.3f} | {sb['beta1s_deg']:.3f} | "
              f"{sb['beta1s_deg'] - sa['beta1s_deg']:+.3f} | "
              f"{pct(sb['beta1s_deg'], sa['beta1s_deg'])} | {sa['lambda_i']:.5f} | "
              f"{sb['lambda_i']:.5f} | {pct(sb['lambda_i'], sa['lambda_i'])} | "
              f"{rms_first_turn(a, b):.4f} | {a['sweeps']} / {b['sweeps']} | {status(a)} | "
              f"{status(b)} |")
    print("\n(diff: (age integration - relaxation) / |relaxation|; lambda_i: the disk-mean "
          "induced inflow ratio, summary key lambda_i)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fast", action="store_true",
                        help="J = 16 azimuth steps and mu = 0.05, 0.15, 0.25 (smoke test)")
    args = parser.parse_args()
    start = time.perf_counter()
    if args.fast:
        extra = {"solution.azimuth_steps": 16}
        mus, core_mus = (0.05, 0.15, 0.25), (0.15,)
    else:
        extra = {}
        mus, core_mus = (0.05, 0.10, 0.15, 0.20, 0.25), (0.10, 0.20)
    cores = (0.03, 0.05, 0.08)
    runs = Runs(extra)
    print(f"model rotor, C_T/sigma = 0.08, beta_1c = 0; {'FAST mode: ' if args.fast else ''}"
          f"overrides {extra or 'none (example defaults, J = 24)'}")
    table_flapping(runs, mus)
    table_core(runs, core_mus, cores)
    table_solvers(runs, mus)

    bad = [r for r in runs.cache.values() if not r["converged"]]
    print(f"\n{len(runs.cache)} solutions, {len(bad)} not converged" + (":" if bad else ""))
    for r in bad:
        print(f"  {r['model']}, mu = {r['mu']:.2f}, r_c = {r['core']:.2f} R: {status(r)}")
    solve = sum(r["seconds"] for r in runs.cache.values())
    print(f"\nwall time: {time.perf_counter() - start:.1f} s in all, {solve:.1f} s in the "
          f"{len(runs.cache)} trims (rc.trim)")


if __name__ == "__main__":
    main()
