"""Solver behaviour seen from Python: non-convergence is a reported status with residuals (not an
exception), Ctrl-C stops a long solve, and solves release the GIL."""

from __future__ import annotations

import os
import signal
import threading
import time

import pytest
import rotorcraft as rc


def test_impossible_trim_target_is_reported_not_raised():
    case = rc.load_case(rc.examples.load("model_rotor"),
                        overrides={"trim.targets": {"CT_over_sigma": 0.5, "beta1c_deg": 0.0},
                                   "trim.max_iterations": 12})
    s = rc.trim(case).summary()
    assert s["converged"] is False
    assert s["trim_status"] != "converged"
    assert abs(s["CT_over_sigma"] - 0.5) > 0.1  # the shortfall is visible in the result


def _slow_case():
    # A tolerance that cannot be met keeps the harmonic balance iterating for a long time.
    return rc.load_case(rc.examples.load("model_rotor"),
                        overrides={"solution.tolerance": 1e-300,
                                   "solution.max_revolutions": 10_000_000,
                                   "trim.type": "none"})


@pytest.mark.skipif(os.name != "posix", reason="SIGINT delivery")
def test_ctrl_c_interrupts_a_long_solve():
    case = _slow_case()
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        rc.solve(case)
    timer.cancel()
    assert time.monotonic() - start < 10.0


def test_solve_releases_the_gil():
    # One solve of about a second (an unreachable tolerance, a bounded number of revolutions).
    case = rc.load_case(rc.examples.load("model_rotor"),
                        overrides={"solution.tolerance": 1e-300,
                                   "solution.max_revolutions": 20000,
                                   "inflow.max_iterations": 1,
                                   "trim.type": "none"})
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    t = threading.Thread(target=ticker)
    t.start()
    try:
        start = time.monotonic()
        summary = rc.solve(case).summary()
        end = time.monotonic()
    finally:
        stop.set()
        t.join()
    assert summary["converged"] is False  # max_iterations, reported
    during = [x for x in ticks if start < x < end]
    # With the GIL held the ticker could not run at all during the solve; released, it ticks
    # about every millisecond (allow a factor 5 for a loaded machine).
    assert len(during) > (end - start) * 1000 / 5, (len(during), end - start)


@pytest.mark.parametrize("ct_over_sigma", [0.10, 0.12])
def test_damped_newton_trim_from_a_far_start_stays_on_the_attached_branch(ct_over_sigma):
    # Hover from the example's 8 deg start to a high thrust (18.5 / 20.4 deg needed): the full
    # first Newton step, from the Jacobian at 8 deg, overshot into stall (25.7 deg, a failed
    # solution; at 0.12 a trim at 42.6 deg on the deep-stall branch). With steps of at most
    # trim.max_step_deg (3 deg) the trim converges in a few iterations to the attached solution,
    # the same as from a near start.
    def case(collective: float) -> dict:
        c = rc.examples.load("model_rotor")
        c["operating"]["advance_ratio"] = 0.0
        c["trim"]["targets"]["CT_over_sigma"] = ct_over_sigma
        c["controls"]["collective_deg"] = collective
        return c

    far, near = rc.trim(case(8.0)), rc.trim(case(19.0))
    assert far.converged and near.converged
    assert far.summary()["trim_iterations"] <= 10
    assert far.summary()["collective_deg"] == pytest.approx(near.summary()["collective_deg"], abs=1e-3)
    assert far.summary()["collective_deg"] < 22.0


def test_trim_variable_limit_is_a_case_key():
    # trim.max_variable_deg (default 60): the model rotor trims near 8 deg collective, so a
    # 5 deg limit stops the trim as diverged with the limit in the message; 0 is refused.
    case = rc.load_case(rc.examples.load("model_rotor"),
                        overrides={"trim.max_variable_deg": 5.0, "controls.collective_deg": 2.0})
    s = rc.trim(case)
    assert s.trim_info.status == "diverged", s.trim_info
    assert "+-5 deg" in s.trim_info.message
    assert rc.trim(rc.examples.load("model_rotor")).converged
    with pytest.raises(rc.CaseError, match=r"^trim\.max_variable_deg: got 0"):
        rc.load_case(rc.examples.load("model_rotor"), overrides={"trim.max_variable_deg": 0.0})
