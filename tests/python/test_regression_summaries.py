"""Architecture issue, must-show 1: every built-in example and the validation cases give the
same summary as before the architecture change (the translation boundary, the inflow-model
interface, the generic trim).

The reference is tests/data/regression/summaries_before.json, written by
`python tests/python/regression_cases.py` with the code of main before the change (commit
235ab31). Tolerances:
- untrimmed solutions and trims whose iteration path did not change: 1e-10 relative (plus
  1e-14 absolute for quantities that are zero up to round-off) - the same arithmetic in a
  different order of calls;
- where the iteration path may change (trimmed cases), the trim tolerance: the trim converges
  the targets to 1e-5 on coefficients over sigma and on angles in radians, so the summary
  values agree to about 1e-4 of their size (measured: see before_after.md). Counts of
  iterations may then differ by one.
The table of every value before and after is tests/data/regression/before_after.md
(regenerate: `python tests/python/regression_cases.py --table`).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from regression_cases import CASES, summary

BEFORE = json.loads(
    (Path(__file__).parents[1] / "data" / "regression" / "summaries_before.json").read_text())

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
    trimmed = CASES[name][1]
    assert set(after) >= set(before) - _IGNORED, set(before) - set(after)
    strict = all(
        _close(float(after[k]), float(v), 1e-10, 1e-14)
        for k, v in before.items()
        if isinstance(v, float) and k not in _IGNORED and k not in _INTENDED.get(name, ()))
    for key, value in before.items():
        if key in _IGNORED or key in _INTENDED.get(name, ()):
            continue
        got = after[key]
        if isinstance(value, bool) or isinstance(value, str):
            assert got == value, (name, key, value, got)
        elif isinstance(value, int):
            if strict or not trimmed:
                assert got == value, (name, key, value, got)
            else:
                assert abs(got - value) <= 1, (name, key, value, got)
        else:
            rel, abs_ = (1e-10, 1e-14) if (strict or not trimmed) else (1e-4, 1e-7)
            assert _close(float(got), value, rel, abs_), (name, key, value, got)
