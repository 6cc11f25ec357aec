"""Free wake in forward flight (issue 5, must-show 1 and 2): the seed's four-bladed model rotor
(Part II section 4, Fig. 2; example model_rotor_prescribed_wake) trimmed to C_T/sigma = 0.08 and
beta_1c = 0 at mu = 0.05, 0.10, 0.15, 0.20 with both free-wake solvers (inflow.wake.solver:
relaxation, age_integration; two free revolutions, the seed's choice for this rotor).

Asserted:
- every trim converges (stages uniform, prescribed wake, free wake), and so does every free-wake
  geometry (status, convergence histories
  recorded in SolveInfo.free_wake_history); with inflow.wake.freeze_geometry the free geometry is
  computed once and held;
- the two solvers agree within 10 % in the disk-mean induced inflow and in the lateral flapping
  (the issue's bound; measured: within 0.5 % in inflow, 0.1-4.5 % in beta_1s);
- the free wake's lateral flapping is more negative than with uniform inflow at every speed
  (seed Fig. 2: uniform inflow under-predicts it).
Measured, reported by the study script studies/free_wake_flapping.py: the comparison with the
undistorted (rigid) wake below and above mu = 0.16.
"""

from __future__ import annotations

import pytest
import rotorcraft as rc

SPEEDS = (0.05, 0.10, 0.15, 0.20)
SOLVERS = ("relaxation", "age_integration")


def trim(mu, **overrides):
    case = rc.load_case(rc.examples.load("model_rotor_prescribed_wake"),
                        overrides={"operating.advance_ratio": mu, **overrides})
    return rc.trim(case)


@pytest.fixture(scope="module")
def free():
    return {(mu, solver): trim(mu, **{"inflow.model": "free_wake", "inflow.wake.solver": solver})
            for mu in SPEEDS for solver in SOLVERS}


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("mu", SPEEDS)
def test_free_wake_trim_converges(free, mu, solver):
    s = free[(mu, solver)]
    assert s.converged, s.info.message
    history = s.info.free_wake_history
    assert len(history) >= 1
    assert history[-1] < 5e-4  # inflow.wake.free_tolerance, the last geometry's last iteration


@pytest.mark.parametrize("mu", SPEEDS)
def test_solvers_agree_in_inflow_and_lateral_flapping(free, mu):
    a = free[(mu, "relaxation")].summary()
    b = free[(mu, "age_integration")].summary()
    assert b["lambda_i"] == pytest.approx(a["lambda_i"], rel=0.10)
    assert b["beta1s_deg"] == pytest.approx(a["beta1s_deg"], rel=0.10)


@pytest.mark.parametrize("mu", SPEEDS)
def test_free_wake_lateral_flapping_exceeds_uniform_inflow(free, mu):
    uniform = trim(mu, **{"inflow.model": "uniform"}).summary()["beta1s_deg"]
    assert free[(mu, "relaxation")].summary()["beta1s_deg"] < uniform - 0.3


def test_free_wake_trim_runs_uniform_then_prescribed_then_free(free):
    stages = free[(0.15, "relaxation")].trim_info.stages
    assert [s.split(":")[0] for s in stages] == ["uniform", "prescribed_wake", "free_wake"]
    assert all("converged" in s for s in stages)


def test_frozen_geometry_is_computed_once_and_held(free):
    # inflow.wake.freeze_geometry: the free geometry of the first free-wake solution (at the
    # prescribed-wake trim's controls) is held for the rest of the trim, so the last solution
    # runs no free-wake iterations. The trim moves little after the prescribed stage, so the
    # flapping is within 0.05 deg of the fully coupled trim (measured 0.002 deg).
    frozen = trim(0.15, **{"inflow.model": "free_wake", "inflow.wake.freeze_geometry": True})
    assert frozen.converged, frozen.info.message
    assert frozen.info.free_wake_iterations == 0
    coupled = free[(0.15, "relaxation")].summary()["beta1s_deg"]
    assert frozen.summary()["beta1s_deg"] == pytest.approx(coupled, abs=0.05)


@pytest.mark.parametrize("mu", (0.05, 0.15))
def test_coupled_relaxation_reaches_the_solution_of_relaxing_each_geometry_first(free, mu):
    # The defaults (Anderson-mixed sweeps, inflow.wake.free_anderson_depth = 5; the circulation
    # re-solved every free_sweeps_per_update = 6 sweeps) against the seed's plain relaxation of
    # each geometry to free_tolerance before the circulation is re-solved: another iteration
    # path to the same converged solution. Both stop at the same tolerances (5e-4 R rms node
    # change), so they agree to the error those tolerances leave: measured at mu = 0.15 3e-4
    # deg in collective and 1e-3 deg in beta_1s against each other (mu = 0.05: 8e-4, 4e-3 deg),
    # and 1e-4 / 4e-4 deg against a solution to a 25 times tighter free_tolerance. Bound: 0.01
    # deg, and 2e-3 relative in the power (C_T is the trim's target, held by both to the trim
    # tolerance).
    plain = trim(mu, **{"inflow.model": "free_wake", "inflow.wake.free_anderson_depth": 0,
                        "inflow.wake.free_sweeps_per_update": 0})
    assert plain.converged, plain.trim_info.message
    a, b = free[(mu, "relaxation")].summary(), plain.summary()
    for key in ("collective_deg", "cyclic_sin_deg", "beta1s_deg", "beta0_deg"):
        assert a[key] == pytest.approx(b[key], abs=0.01), key
    assert a["CP"] == pytest.approx(b["CP"], rel=2e-3)
