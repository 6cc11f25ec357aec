"""Architecture issue, must-show 1: every built-in example and the validation cases give the
same summary as before the architecture change (the translation boundary, the inflow-model
interface, the generic trim).

The reference is tests/data/regression/summaries_before.json, written by
`python tests/python/regression_cases.py` with the code of main before the change (commit
235ab31). Tolerance: 1e-10 relative (plus 1e-14 absolute for quantities that are zero up to
round-off), counts and statuses exact, for every case, trimmed or not: the change kept the
arithmetic and the iteration paths, and the values measured equal bit for bit (before_after.md).
A future change that alters an iteration path may widen this to the trim tolerance for the
cases it affects, with the reason. The wake-fidelity issue (15) changed the vortex-wake cases on
purpose (reasons: regression_cases.WAKE_FIDELITY_CASES); they are held to the same tolerance
against tests/data/regression/summaries_wake_fidelity.json (before and after:
wake_fidelity_before_after.md), every other case to summaries_before.json. The coupled
free-wake iteration (relaxation cases: regression_cases.FREE_WAKE_COUPLING_CASES) moved those
within the free-wake tolerance; they are held to summaries_free_wake_coupling.json
(free_wake_coupling_before_after.md).
The table of every value before and after is tests/data/regression/before_after.md
(regenerate: `python tests/python/regression_cases.py --table`).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from regression_cases import CASES, FREE_WAKE_COUPLING_CASES, WAKE_FIDELITY_CASES, summary

_HERE = Path(__file__).parents[1] / "data" / "regression"
BEFORE = json.loads((_HERE / "summaries_before.json").read_text())
_WAKE_FIDELITY = json.loads((_HERE / "summaries_wake_fidelity.json").read_text())
assert set(_WAKE_FIDELITY) == set(WAKE_FIDELITY_CASES), "regenerate: regression_cases.py --wake-fidelity"
BEFORE.update(_WAKE_FIDELITY)
_COUPLING = json.loads((_HERE / "summaries_free_wake_coupling.json").read_text())
assert set(_COUPLING) == set(FREE_WAKE_COUPLING_CASES), \
    "regenerate: regression_cases.py --free-wake-coupling"
BEFORE.update(_COUPLING)

# Keys that are not results of the analysis (or are counts compared separately).
_IGNORED = {"name"}

# Changes the architecture issue asks for. The hingeless_blade example gave a rigid-blade
# mass_per_length of 6 kg/m next to its structural table (15 kg/m inboard of 0.1 R): the two
# disagreed, and the Lock number came from the 6 kg/m. Now the structure table alone sets the
# rigid-blade normalisation (the example no longer gives the duplicate); only the reported
# Lock number changes, and it is checked against the table's inertia below.
_INTENDED = {"hingeless_blade/solve": {"lock_number"}, "hingeless_blade/trim": {"lock_number"}}


def _hingeless_lock_number() -> float:
    """gamma = rho a c R^4 / I_b, I_b = int_e^R m (r - e)^2 dr of the example's table (m = 15
    kg/m to 0.1 R, then 6 kg/m; cantilevered at e = 0.05 R), in closed form."""
    R, e, c, a, rho = 4.9, 0.05 * 4.9, 0.27, 5.73, 1.225
    step = 0.1 * R
    I_b = 15.0 * (step - e) ** 3 / 3.0 + 6.0 * ((R - e) ** 3 - (step - e) ** 3) / 3.0
    return rho * a * c * R**4 / I_b


def test_hingeless_lock_number_comes_from_the_structure_table():
    # The piecewise-constant table is integrated exactly by the Gauss rule on its segments.
    got = summary("hingeless_blade/solve")["lock_number"]
    assert got == pytest.approx(_hingeless_lock_number(), rel=1e-12)


def _close(a: float, b: float, rel: float, abs_: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= rel * max(abs(a), abs(b)) + abs_


@pytest.mark.parametrize("name", list(CASES))
def test_summary_unchanged(name):
    before = BEFORE[name]
    after = summary(name)
    assert set(after) >= set(before) - _IGNORED, set(before) - set(after)
    for key, value in before.items():
        if key in _IGNORED or key in _INTENDED.get(name, ()):
            continue
        got = after[key]
        if isinstance(value, bool) or isinstance(value, str):
            assert got == value, (name, key, value, got)
        elif isinstance(value, int):
            assert got == value, (name, key, value, got)
        else:
            assert _close(float(got), value, 1e-10, 1e-14), (name, key, value, got)
