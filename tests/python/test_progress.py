"""Progress of long solves (issue 7: "progress bar (tqdm) for sweeps and long solves"): the
trim and wake iterations reported to a callback or a tqdm bar, and a callback that raises
stops the solve."""

from __future__ import annotations

import pytest
import rotorcraft as rc


def wake_case() -> dict:
    c = rc.examples.load("model_rotor_prescribed_wake")
    c["operating"]["advance_ratio"] = 0.15
    return c


def test_callback_sees_every_stage_of_a_wake_trim():
    calls: list[tuple[str, int, float]] = []
    s = rc.trim(wake_case(), progress=lambda stage, it, res: calls.append((stage, it, res)))
    assert s.converged
    stages = {stage for stage, _, _ in calls}
    # The staged trim (uniform inflow, then the prescribed wake) and the wake's circulation
    # iterations inside each solve.
    assert {"trim: uniform", "trim: prescribed_wake", "wake circulation"} <= stages
    trim_residuals = [res for stage, _, res in calls if stage == "trim: prescribed_wake"]
    assert trim_residuals[-1] < trim_residuals[0]
    assert trim_residuals[-1] < 1e-5  # the trim tolerance: the last report is the converged one


class Stop(Exception):
    pass


def test_raising_from_the_callback_stops_the_solve():
    seen = []

    def report(stage, it, res):
        seen.append(stage)
        if stage == "wake circulation":
            raise Stop("enough")

    with pytest.raises(Stop, match="enough"):
        rc.solve(wake_case(), progress=report)
    assert seen.count("wake circulation") == 1  # stopped at the first report


def test_progress_bar_on_stderr(capsys):
    pytest.importorskip("tqdm")
    rc.trim(rc.examples.load("model_rotor"), progress=True)
    err = capsys.readouterr().err
    assert "trim: uniform" in err and "residual" in err


def test_no_bar_when_not_watched(capsys):
    # progress=None, stderr captured: not a terminal; importing ipykernel (as the notebook tests
    # do in this process) does not make it a Jupyter kernel.
    pytest.importorskip("ipykernel")
    import ipykernel  # noqa: F401

    rc.trim(rc.examples.load("model_rotor"))
    assert capsys.readouterr().err == ""
