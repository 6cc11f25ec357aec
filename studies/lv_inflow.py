"""The vortex wake against the NASA Langley laser-velocimeter inflow survey (issue 15): rms of the
computed minus the measured time-averaged inflow ratio over the measured points with r/R <= 1,
for every inflow model, against Drees' linear inflow; the error budget by region of the disk; the
sensitivity to each modelling choice; the convergence in the wake discretisation.

Run: python3 studies/lv_inflow.py                 the table and the budget (J = 48, ~2 min)
     python3 studies/lv_inflow.py --fast          J = 24: a smoke test, not results
     python3 studies/lv_inflow.py --sensitivity   one modelling choice at a time (J = 24)
     python3 studies/lv_inflow.py --convergence   rms against azimuth step and turns
     python3 studies/lv_inflow.py --save out.npz  also save the measured and computed inflow

The case (shared/validation/lv_inflow/README.md): four blades, R = 0.8606 m, c = 0.066 m, NACA
0012, -8 deg linear twist, 2113 rpm (tip speed 190.4 m/s), articulated with the flap hinge at
0.06 R and Lock number 6 (assumed), root cut-out 0.2 R, tip loss 0.97 (assumed), mu = 0.15,
shaft 3 deg forward, trimmed to C_T = 0.0064 and beta_1c = beta_1s = 0 with collective and cyclic.
The measurements (studies/data/lv_inflow_mu_015.csv, a copy with its provenance line): psi = 0
downstream, negative = downwash, which is the hub frame's w (x aft, y toward psi = 90, z up).
The rows of psi = 0 are listed twice (as psi = 0 and 360); the rms keeps both, as the issue's
and the validation README's reference figures do.

Computed inflow at a measured point (r, psi):
  - momentum models (uniform, linear): -lambda_i(r, psi) on the blade, interpolated;
  - Drees: the uniform solution's lambda_i with Drees' k_x = 4/3 (1 - cos chi - 1.8 mu^2) /
    sin chi, k_y = -2 mu (the README's reference), evaluated at the points;
  - vortex wakes: the time-averaged field velocity w one chord above the disk
    (Solution.wake.induced_velocity, mean over the J azimuths), and the on-blade
    -lambda_i interpolated, both.
The wall time of every solution is printed, with its trim status (unconverged solutions are
shown, marked NO, not dropped). docs/theory/wake-fidelity.md discusses the results.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np
import rotorcraft as rc

DATA = Path(__file__).resolve().parent / "data" / "lv_inflow_mu_015.csv"
CHORD_OVER_R = 0.066 / 0.8606  # the measurement plane: one chord above the disk


def case(model: str, J: int, wake: dict | None = None) -> dict:
    c = {
        "name": f"LV inflow survey, {model}",
        "rotor": {
            "blades": 4, "radius": 0.8606, "tip_speed": 190.4, "rotation": "counterclockwise",
            "hub": {"type": "articulated", "flap_hinge_over_R": 0.06},
            "blade": {"root_cutout_over_R": 0.2, "chord": 0.066,
                      "twist_deg": {"r_over_R": [0.0, 1.0], "value": [6.0, -2.0]},
                      "airfoils": [{"r_over_R": 0.0, "table": "naca0012"}], "tip_loss": 0.97,
                      "lock_number": 6.0},
        },
        "operating": {"advance_ratio": 0.15, "shaft_angle_deg": -3.0},
        "solution": {"azimuth_steps": J},
        "inflow": {"model": model},
        "trim": {"type": "wind_tunnel", "targets": {"CT": 0.0064, "beta1c_deg": 0.0,
                                                     "beta1s_deg": 0.0},
                 "variables": ["collective", "cyclic_cos", "cyclic_sin"]},
        "controls": {"collective_deg": 8.0},
    }
    if wake:
        c["inflow"]["wake"] = dict(wake)
    return c


def measured() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rows = [line.split(",") for line in DATA.read_text().splitlines()
            if line and not line.startswith("#") and not line.startswith("psi")]
    a = np.array([[float(x) for x in row[:3]] for row in rows])
    keep = a[:, 1] <= 1.0 + 1e-9
    return a[keep, 0], a[keep, 1], a[keep, 2]


def on_blade(sol: rc.Solution, psi_deg: np.ndarray, r: np.ndarray) -> np.ndarray:
    """-lambda_i at the points: linear in r (held outside the stations), periodic in psi."""
    inflow = sol.inflow
    psi_grid = np.append(inflow.psi, 360.0)
    out = np.empty(len(r))
    for i, (p, x) in enumerate(zip(psi_deg, r)):
        column = np.array([np.interp(x, inflow.r, inflow.induced[:, j])
                           for j in range(len(inflow.psi))])
        column = np.append(column, column[0])
        out[i] = -np.interp(p % 360.0, psi_grid, column)
    return out


def field(sol: rc.Solution, psi_deg: np.ndarray, r: np.ndarray,
          height: float = CHORD_OVER_R) -> np.ndarray:
    """Time-averaged w of the wake at the points, `height` / R above the shaft plane."""
    psi = np.radians(psi_deg)
    pts = np.column_stack([r * np.cos(psi), r * np.sin(psi), np.full(len(r), height)])
    return sol.wake.induced_velocity(pts)[:, 2]


def drees(sol: rc.Solution, psi_deg: np.ndarray, r: np.ndarray) -> np.ndarray:
    s = sol.summary()
    mu, li = s["mu"], s["lambda_i"]
    lam = s["mu_z"] + li
    chi = math.atan2(mu, lam)
    kx = 4.0 / 3.0 * (1.0 - math.cos(chi) - 1.8 * mu * mu) / math.sin(chi)
    ky = -2.0 * mu
    psi = np.radians(psi_deg)
    return -li * (1.0 + kx * r * np.cos(psi) + ky * r * np.sin(psi))


def rms(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.sqrt(np.mean((a - b) ** 2)))


# Regions of the disk for the error budget (psi = 0 downstream, 90 advancing).
def regions(psi_deg: np.ndarray, r: np.ndarray) -> dict[str, np.ndarray]:
    c, s = np.cos(np.radians(psi_deg)), np.sin(np.radians(psi_deg))
    return {"rear": c > 1e-9, "front": c < -1e-9, "advancing": s > 1e-9,
            "retreating": s < -1e-9, "inboard r<0.8": r < 0.8 - 1e-9,
            "tip r>=0.8": r >= 0.8 - 1e-9}


def solve(model: str, J: int, wake: dict | None = None) -> tuple[rc.Solution, float, str]:
    t0 = time.perf_counter()
    sol = rc.trim(case(model, J, wake), progress=False)
    return sol, time.perf_counter() - t0, "yes" if sol.summary()["converged"] else "NO"


def budget_row(name: str, values: np.ndarray, psi: np.ndarray, r: np.ndarray,
               w: np.ndarray) -> str:
    cells = [f"{rms(values[m], w[m]):.4f} / {np.mean(values[m] - w[m]):+.4f}"
             for m in regions(psi, r).values()]
    return f"| {name} | " + " | ".join(cells) + " |"


def budget_header(psi: np.ndarray, r: np.ndarray) -> str:
    masks = regions(psi, r)
    return ("| model | " + " | ".join(f"{k} ({int(m.sum())})" for k, m in masks.items()) +
            " |\n|---|" + "---|" * len(masks))


def table(J: int, save: str | None) -> None:
    psi, r, w = measured()
    rows: list[tuple[str, float, str, float]] = []
    computed: dict[str, np.ndarray] = {}
    start = time.perf_counter()
    for model in ("uniform", "linear", "prescribed_wake", "free_wake"):
        sol, dt, ok = solve(model, J)
        computed[f"{model}, on-blade lambda_i"] = on_blade(sol, psi, r)
        if model == "uniform":
            computed["Drees linear inflow (from the uniform solution)"] = drees(sol, psi, r)
        if sol.wake is not None:
            computed[f"{model}, field w one chord above the disk"] = field(sol, psi, r)
        for name in [k for k in computed if not any(k == row[0] for row in rows)]:
            rows.append((name, rms(computed[name], w), ok, dt))
    ref = next(v for name, v, _, _ in rows if name.startswith("Drees"))
    print(f"LV inflow survey, mu = 0.15, {len(w)} points with r/R <= 1, J = {J}\n")
    print("| model | rms | against Drees | trim converged | s |")
    print("|---|---|---|---|---|")
    for name, value, ok, dt in rows:
        print(f"| {name} | {value:.4f} | {value / ref:.2f}x | {ok} | {dt:.1f} |")
    # The error budget by region: rms and mean (computed - measured; > 0: too little downwash).
    print("\nError by region of the disk: rms / mean of computed - measured")
    print(budget_header(psi, r))
    for name, values in computed.items():
        print(budget_row(name, values, psi, r, w))
    if save:
        np.savez(save, psi=psi, r=r, measured=w, names=np.array(list(computed)),
                 computed=np.array(list(computed.values())))
        print(f"\nsaved {save}")
    print(f"\ntotal {time.perf_counter() - start:.0f} s")


# One modelling choice at a time, from the project defaults (docs/theory/wake-fidelity.md).
SENSITIVITY: list[tuple[str, dict]] = [
    ("defaults", {}),
    ("seed's linear inboard sheet", {"inboard_sheet": "linear"}),
    ("tip core 0.01 R", {"core_radius_over_R": 0.01}),
    ("tip core 0.02 R", {"core_radius_over_R": 0.02}),
    ("tip core 0.10 R", {"core_radius_over_R": 0.10}),
    ("core growth at 90 deg to 0.25 R", {"core_growth_deg": 90.0}),
    ("release radius 0.92", {"tip_vortex_radius": 0.92}),
    ("release radius 1.00", {"tip_vortex_radius": 1.0}),
    ("rolling-up wake 60 deg", {"rollup_deg": 60.0}),
    ("rolling-up wake 120 deg", {"rollup_deg": 120.0}),
    ("inboard strips 1", {"inboard_strips": 1}),
    ("inboard strips 16, core 0.05 R", {"inboard_strips": 16, "inboard_core_over_R": 0.05}),
    ("inboard core 0.1 R", {"inboard_core_over_R": 0.1}),
    ("inboard core 0.4 R", {"inboard_core_over_R": 0.4}),
    ("turns 2", {"turns": 2}),
    ("turns 8", {"turns": 8}),
    ("no far wake", {"far_wake": "none"}),
    ("no near wake", {"near_wake_deg": 0.0}),
    ("near wake 90 deg", {"near_wake_deg": 90.0}),
]


def sensitivity(J: int) -> None:
    psi, r, w = measured()
    masks = regions(psi, r)
    for model in ("prescribed_wake", "free_wake"):
        print(f"\n{model}, J = {J}: rms and mean error by region (computed - measured)")
        print("| choice | rms | " + " | ".join(masks) + " | s |")
        print("|---|---|" + "---|" * len(masks) + "---|")
        for label, wake in SENSITIVITY:
            sol, dt, ok = solve(model, J, wake)
            v = field(sol, psi, r)
            cells = " | ".join(f"{np.mean(v[m] - w[m]):+.4f}" for m in masks.values())
            flag = "" if ok == "yes" else " (NO trim)"
            print(f"| {label}{flag} | {rms(v, w):.4f} | {cells} | {dt:.1f} |", flush=True)
        # The measurement plane and the time average, from the defaults' solution.
        sol, _, _ = solve(model, J)
        b0 = math.radians(sol.summary()["beta0_deg"])
        tip_height = (1.0 - 0.06) * math.sin(b0)  # the coned tips: the tip-path plane's height
        print("\nmeasurement plane (height / chord above the shaft plane): rms")
        cells = [f"{h:g} c: {rms(field(sol, psi, r, h * CHORD_OVER_R), w):.4f}"
                 for h in (0.5, 1.0, 1.5, 2.0)]
        cells.append(f"1 c above the tip-path plane ({tip_height:.3f} R higher): "
                     f"{rms(field(sol, psi, r, tip_height + CHORD_OVER_R), w):.4f}")
        print(", ".join(cells))
        # Time average over the J blade positions against a single blade position (psi = 0).
        pts_psi = np.radians(psi)
        pts = np.column_stack([r * np.cos(pts_psi), r * np.sin(pts_psi),
                               np.full(len(r), CHORD_OVER_R)])
        one = sol.wake.induced_velocity(pts, psi_deg=0.0)[:, 2]
        print(f"one blade position (psi = 0) instead of the time average: rms {rms(one, w):.4f}")


def convergence() -> None:
    psi, r, w = measured()
    for model in ("prescribed_wake", "free_wake"):
        print(f"\n{model}: rms against the wake discretisation")
        print("| azimuth steps J (step) | turns | rms | s |")
        print("|---|---|---|---|")
        for J, turns in ((24, 4), (48, 4), (72, 4), (48, 2), (48, 8)):
            sol, dt, ok = solve(model, J, {"turns": turns})
            flag = "" if ok == "yes" else " (NO trim)"
            print(f"| {J} ({360 / J:g} deg) | {turns} | {rms(field(sol, psi, r), w):.4f}{flag} "
                  f"| {dt:.1f} |", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fast", action="store_true", help="J = 24 (a smoke test)")
    ap.add_argument("--sensitivity", action="store_true", help="one modelling choice at a time")
    ap.add_argument("--convergence", action="store_true", help="rms against J and turns")
    ap.add_argument("--save", metavar="NPZ", help="save the measured and computed inflow")
    args = ap.parse_args()
    if args.sensitivity:
        sensitivity(24)
    elif args.convergence:
        convergence()
    else:
        table(24 if args.fast else 48, args.save)


if __name__ == "__main__":
    main()
