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
        if isinstance(v, float) and k not in _IGNORED)
    for key, value in before.items():
        if key in _IGNORED:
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
