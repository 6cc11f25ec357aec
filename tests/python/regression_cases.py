"""The cases of the architecture regression (issue 13, must-show 1): every built-in example
(solved with fixed controls, and trimmed where its case asks for a trim) and the cases of the
validation tests (Caradonna-Tung with momentum, prescribed and free wake; the model rotor with
the free wake in forward flight; elastic blades on articulated, hingeless and gimballed hubs).

`python tests/python/regression_cases.py OUT.json` writes the summaries of all of them; the
file checked in (tests/data/regression/summaries_before.json) was written by the code before
the architecture change, and test_regression_summaries.py compares today's code with it.
"""

from __future__ import annotations

import copy
import json
import math
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import rotorcraft as rc


def _example(name: str, **overrides: Any) -> Callable[[], dict]:
    def make() -> dict:
        data = rc.examples.load(name)
        return rc.load_case(data, overrides=overrides or None).data

    return make


def _elastic(hub: str, modes: int = 3, follow_trim: bool = False) -> Callable[[], dict]:
    """The elastic model rotor of test_elastic_blade_trim.py (mass 0.176 kg/m, EI 200 N m^2)."""

    def make() -> dict:
        c = copy.deepcopy(rc.examples.load("model_rotor"))
        c["rotor"]["blade"].pop("lock_number")
        c["rotor"]["blade"]["mass_per_length"] = 0.176
        c["rotor"]["hub"] = {"type": hub, "flap_hinge_over_R": 0.0 if hub != "hingeless" else 0.05}
        c["rotor"]["blade"]["structure"] = {
            "r_over_R": [0.0, 1.0], "mass_per_length": [0.176, 0.176], "EI_flap": [200.0, 200.0],
            "EI_lag": [2.0e4, 2.0e4], "GJ": [50.0, 50.0], "polar_inertia": [2e-4, 2e-4]}
        c["rotor"]["blade"]["modes"] = {"bending": modes, "torsion": 1,
                                        "follow_trim": follow_trim}
        return c

    return make


# Examples added after the architecture change, for another analysis (no summary before it):
# ground_resonance and seed_ground_resonance are stability cases (tests/python/test_stability.py,
# notebooks/ground_resonance.ipynb).
# uh60a, tandem, coaxial, side_by_side, tiltrotor: aircraft (free flight, AircraftSolution),
# checked by test_aircraft_*.py.
_NOT_IN_REGRESSION = {"ground_resonance", "seed_ground_resonance", "uh60a", "tandem", "coaxial",
                      "side_by_side", "tiltrotor"}

# name -> (case builder, trim?)
CASES: dict[str, tuple[Callable[[], dict], bool]] = {}
for _name in rc.examples.names():
    if _name in _NOT_IN_REGRESSION:
        continue
    CASES[f"{_name}/solve"] = (_example(_name), False)
    CASES[f"{_name}/trim"] = (_example(_name), True)
for _th in (5.0, 8.0, 12.0):
    CASES[f"caradonna_tung/momentum/{_th:g}"] = (
        _example("caradonna_tung", **{"controls.collective_deg": _th}), False)
for _geometry in ("rigid", "landgrebe", "kocurek_tangler"):
    CASES[f"caradonna_tung/prescribed_{_geometry}/8"] = (
        _example("caradonna_tung", **{"inflow.model": "prescribed_wake",
                                       "inflow.wake.geometry": _geometry}), False)
CASES["caradonna_tung/free_wake/8"] = (
    _example("caradonna_tung", **{"inflow.model": "free_wake",
                                   "inflow.wake.tip_vortex_radius": 0.985}), False)
for _solver in ("relaxation", "age_integration"):
    CASES[f"model_rotor/free_wake_{_solver}/mu0.15"] = (
        _example("model_rotor_prescribed_wake", **{"inflow.model": "free_wake",
                                                    "inflow.wake.solver": _solver}), True)
CASES["model_rotor/two_stage_wake/mu0.1"] = (
    _example("model_rotor_prescribed_wake", **{
        "operating.advance_ratio": 0.1, "inflow.wake.geometry": "two_stage",
        "inflow.wake.f1": 0.5, "inflow.wake.f2": 1.0}), True)
CASES["model_rotor/hover_ground_effect"] = (
    _example("model_rotor", **{"operating.advance_ratio": 0.0, "operating.height_over_R": 1.0}),
    True)
CASES["elastic/articulated"] = (_elastic("articulated"), True)
CASES["elastic/hingeless"] = (_elastic("hingeless"), True)
CASES["elastic/hingeless_follow_trim"] = (_elastic("hingeless", follow_trim=True), True)
CASES["elastic/gimballed"] = (_elastic("gimballed", modes=2), True)


# The cases the wake-fidelity issue (15) changes on purpose, and why: every vortex-wake case. (1)
# The blade points outboard of the release radius, which carry no circulation, see the near
# wake's release line with the tip-vortex core instead of the lifting-line trailer's 0.005 R
# core; they had a singular upwash there (about -0.06 at 0.98 R), which entered their profile
# drag (hover C_P fell 20 %) and the disk-mean induced velocity that convects the prescribed
# wake. (2) In edgewise flight the far wake's inboard sheet carries the bound circulation of its
# creation azimuth (inflow.wake.inboard_sheet: auto = loading), not the seed's linear sheet.
# Their reference is summaries_wake_fidelity.json (`--wake-fidelity` writes it and the table
# wake_fidelity_before_after.md); the rest stay on summaries_before.json.
WAKE_FIDELITY_CASES = [name for name in CASES if "wake" in name or "prescribed" in name]

# The cases the coupled free-wake iteration changes (issue 15, the timing target): the relaxation
# solver's sweeps are Anderson-mixed (inflow.wake.free_anderson_depth) and the circulation is
# re-solved every free_sweeps_per_update sweeps instead of on each fully relaxed geometry. The
# converged geometry meets the same tolerances along another iteration path, so the summaries
# move within the free-wake tolerance (free_tolerance 5e-4 R rms node change), not bit for bit.
# Reference summaries_free_wake_coupling.json (`--free-wake-coupling`; table
# free_wake_coupling_before_after.md against summaries_wake_fidelity.json).
FREE_WAKE_COUPLING_CASES = [name for name in CASES
                            if "free_wake" in name and "age_integration" not in name]


def summary(name: str) -> dict[str, Any]:
    make, trim = CASES[name]
    case = rc.load_case(make())
    s = rc.trim(case, progress=False) if trim else rc.solve(case, progress=False)
    return s.summary()


def main(path: str, names: list[str] | None = None) -> None:
    out = {}
    for name in names or CASES:
        out[name] = summary(name)
        print(f"{name}: CT {out[name]['CT']:.8g} converged {out[name]['converged']}",
              flush=True)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(out, f, indent=1, sort_keys=True)


TABLE_KEYS = ("CT", "CP", "collective_deg", "cyclic_sin_deg", "beta1c_deg", "iterations")


ARCHITECTURE_NOTE = [
    "# Summaries before and after the architecture change", "",
    "Written by `python tests/python/regression_cases.py --table`; before: "
    "tests/data/regression/summaries_before.json (main at 235ab31). Every other value is "
    "bitwise equal; the hingeless_blade change is its Lock number alone, now from the "
    "structural table instead of a disagreeing rigid-blade mass (intended; "
    "test_regression_summaries.py checks it in closed form). The vortex-wake cases have "
    "changed since, on purpose: wake_fidelity_before_after.md."]
WAKE_FIDELITY_NOTE = [
    "# Vortex-wake summaries before and after the wake-fidelity issue (15)", "",
    "Written by `python tests/python/regression_cases.py --wake-fidelity`; before: "
    "tests/data/regression/summaries_before.json; after: summaries_wake_fidelity.json. The "
    "reasons are in regression_cases.py (WAKE_FIDELITY_CASES): the blade points outboard of the "
    "release radius no longer see a singular lifting-line trailer, and in edgewise flight the "
    "inboard sheet carries the bound circulation (docs/theory/wake-fidelity.md)."]


FREE_WAKE_COUPLING_NOTE = [
    "# Free-wake (relaxation) summaries before and after the coupled free-wake iteration", "",
    "Written by `python tests/python/regression_cases.py --free-wake-coupling`; before: "
    "tests/data/regression/summaries_wake_fidelity.json; after: "
    "summaries_free_wake_coupling.json. The reason is in regression_cases.py "
    "(FREE_WAKE_COUPLING_CASES): the relaxation sweeps are Anderson-mixed and the circulation "
    "is re-solved every inflow.wake.free_sweeps_per_update sweeps; the solution meets the same "
    "tolerances along another iteration path (docs/theory/free-wake.md, Coupling)."]


def table(before_path: str, out_path: str, names: list[str] | None = None,
          note: list[str] | None = None) -> None:
    """Markdown table: each case's key values before and after, and the largest relative
    change over every numeric summary key."""
    before = json.loads(Path(before_path).read_text())
    lines = (note or ARCHITECTURE_NOTE) + [
        "", "| case | " + " | ".join(f"{k} before / after" for k in TABLE_KEYS)
        + " | max rel. change (all keys) |", "|---" * (len(TABLE_KEYS) + 2) + "|"]
    for name in names or [n for n in CASES if n not in WAKE_FIDELITY_CASES]:
        b, a = before[name], summary(name)
        worst = 0.0
        for k, v in b.items():
            if isinstance(v, float) and not isinstance(v, bool) and math.isfinite(v):
                worst = max(worst, abs(a[k] - v) / max(abs(v), abs(a[k]), 1e-300))
        cells = [f"{b[k]:.10g} / {a[k]:.10g}" for k in TABLE_KEYS]
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {worst:.1e} |")
    Path(out_path).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    here = Path(__file__).parents[1] / "data" / "regression"
    if sys.argv[1] == "--table":
        table(str(here / "summaries_before.json"), str(here / "before_after.md"))
    elif sys.argv[1] == "--free-wake-coupling":
        main(str(here / "summaries_free_wake_coupling.json"), FREE_WAKE_COUPLING_CASES)
        table(str(here / "summaries_wake_fidelity.json"),
              str(here / "free_wake_coupling_before_after.md"), FREE_WAKE_COUPLING_CASES,
              FREE_WAKE_COUPLING_NOTE)
    elif sys.argv[1] == "--wake-fidelity":
        main(str(here / "summaries_wake_fidelity.json"), WAKE_FIDELITY_CASES)
        table(str(here / "summaries_before.json"), str(here / "wake_fidelity_before_after.md"),
              WAKE_FIDELITY_CASES, WAKE_FIDELITY_NOTE)
    else:
        main(sys.argv[1])
