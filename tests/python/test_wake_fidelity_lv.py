"""Wake fidelity (issue 15): the vortex wake against the NASA Langley laser-velocimeter inflow
survey at mu = 0.15 (studies/lv_inflow.py; the measurement is a copy with its provenance in
studies/data/lv_inflow_mu_015.csv), and the on-blade inflow and loads at the tip.

Asserted, at J = 24 (the study shows the rms converged there to 1e-4 in J and turns:
docs/theory/wake-fidelity.md):
  - must-show 1: the prescribed wake's time-averaged field one chord above the disk is at or
    below Drees' linear inflow in rms against the measurement (measured 0.0068 against 0.0101),
    and so is the free wake's (0.0096). The issue's target for the free wake, 0.7 x Drees, is not
    met: a strict expected failure records it.
  - must-show 2: behind the disk (|psi| <= 60 deg), where the survey measures downwash to
    r = 0.98, the on-blade induced inflow is downwash at every blade point from 0.85 R to the
    tip, at 12, 16, 24 and 32 radial points (before the fix it changed sign outboard of the
    release radius: -0.06 at 0.98 R); at psi = 90 and 180, where the survey measures upwash at
    0.98 R, the points outboard of the release radius see upwash too. The tip loads are finite
    and converge with the radial resolution: the peak section lift outboard of 0.85 R and C_P
    change by less than 2 % and 1 % from 24 to 32 points (measured: 0.1 %, 0.3 %; 12 points:
    0.1 %, 1.5 %), the trim
    holding C_T.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
import rotorcraft as rc

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "studies"))
import lv_inflow as lv  # noqa: E402

J = 24


@pytest.fixture(scope="module")
def survey():
    psi, r, w = lv.measured()
    uniform, _, ok = lv.solve("uniform", J)
    assert ok == "yes"
    out = {"drees": lv.rms(lv.drees(uniform, psi, r), w)}
    for model in ("prescribed_wake", "free_wake"):
        sol, _, ok = lv.solve(model, J)
        assert ok == "yes", model
        out[model] = lv.rms(lv.field(sol, psi, r), w)
    return out


def test_prescribed_wake_at_or_below_drees(survey):
    assert survey["drees"] == pytest.approx(0.0101, abs=5e-5)  # the reference figure
    assert survey["prescribed_wake"] <= survey["drees"], survey


def test_free_wake_at_or_below_drees(survey):
    assert survey["free_wake"] <= survey["drees"], survey


@pytest.mark.xfail(strict=True, reason="issue 15 target not met: free wake 0.95 x Drees "
                   "(docs/theory/wake-fidelity.md: the advancing-side tip vortex)")
def test_free_wake_target_below_0_7_drees(survey):
    assert survey["free_wake"] < 0.7 * survey["drees"], survey


def _trimmed(radial_points: int) -> rc.Solution:
    c = lv.case("prescribed_wake", J)
    c["solution"]["radial_points"] = radial_points
    sol = rc.trim(c, progress=False)
    assert sol.summary()["converged"], radial_points
    return sol


@pytest.fixture(scope="module")
def resolutions():
    return {n: _trimmed(n) for n in (12, 16, 24, 32)}


def test_on_blade_inflow_behind_the_disk_is_downwash_to_the_tip(resolutions):
    for n, sol in resolutions.items():
        r, psi = np.asarray(sol.inflow.r), np.asarray(sol.inflow.psi)
        lam = np.asarray(sol.inflow.induced)  # positive down through the disk
        rear = np.abs((psi + 180.0) % 360.0 - 180.0) <= 60.0
        tip = r >= 0.85
        assert np.all(lam[np.ix_(tip, rear)] > 0.0), (n, lam[np.ix_(tip, rear)].min())


def test_outboard_of_release_the_inflow_has_the_measured_upwash_at_the_sides(resolutions):
    for n, sol in resolutions.items():
        r, psi = np.asarray(sol.inflow.r), np.asarray(sol.inflow.psi)
        lam = np.asarray(sol.inflow.induced)
        outboard = r > 0.97  # the release radius of this case (tip loss 0.97)
        for side in (90.0, 180.0):  # measured w at 0.98 R: +0.0195, +0.0135 (upwash)
            j = int(np.argmin(np.abs(psi - side)))
            assert np.all(lam[outboard, j] < 0.0), (n, side, lam[outboard, j])


def test_tip_loads_finite_and_converged_in_radial_points(resolutions):
    peak, cp = {}, {}
    for n, sol in resolutions.items():
        r = np.asarray(sol.inflow.r)
        fz = np.asarray(sol.sections.fz)
        assert np.all(np.isfinite(fz))
        peak[n] = float(np.abs(fz[r >= 0.85]).max())
        cp[n] = sol.summary()["CP"]
    assert peak[24] == pytest.approx(peak[32], rel=0.02), peak
    assert cp[24] == pytest.approx(cp[32], rel=0.01), cp
    # No spike at the tip: outboard of 0.85 R the peak is within 1.5 x the peak inboard of it.
    for n, sol in resolutions.items():
        r = np.asarray(sol.inflow.r)
        fz = np.abs(np.asarray(sol.sections.fz))
        assert fz[r >= 0.85].max() < 1.5 * fz[r < 0.85].max(), n
