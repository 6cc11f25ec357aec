"""Side-by-side helicopter in free flight (issue 16, configurations; seed Part II section 1.1):
the example `side_by_side` (two counter-rotating UH-60A-like rotors 2.1 R apart on outriggers,
aircraft.mixing: side_by_side).

Asserted:
- it trims in hover and at 40 m/s and the equilibrium holds from the reported loads (the seed's
  criterion 1e-5 W);
- the symmetric aircraft trims symmetrically: equal collectives (to 0.02 deg), the rotors'
  thrusts equal (0.2 %), zero roll (0.05 deg): the counter-rotating rotors' lateral forces
  cancel;
- roll is trimmed by differential collective: with the c.g. 0.3 m to the right, the right rotor
  carries the moment with more collective, and the thrust split is the lever rule
  T_right / T_left = (8.6 + 0.3) / (8.6 - 0.3) to 2 % (the rotors' own hub moments and the
  airframe take the rest).
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

import rotorcraft as rc

EPS = 1e-5


def _case(speed, shift=0.0):
    d = copy.deepcopy(rc.examples.load("side_by_side"))
    d["operating"] = {"speed": speed}
    for r in d["rotors"]:
        r["installation"]["position"][1] -= shift  # the c.g. `shift` m to the right
    return rc.load_case(d)


@pytest.fixture(scope="module", params=[1.0, 40.0], ids=["hover", "40 m/s"])
def trimmed(request):
    s = rc.trim(_case(request.param), progress=False)
    assert s.converged, s.message
    return request.param, s


def _thrust(s, name):
    r = s.rotor_loads()[name]
    return float(r["force"] @ r["thrust_axis"])


def test_side_by_side_trims_symmetrically(trimmed):
    speed, s = trimmed
    summary = s.summary()
    loads = s.rotor_loads()
    force = sum(r["force"] for r in loads.values()) + sum(
        c["force"] for c in s.component_loads().values())
    force = force + s.equilibrium()["gravity_force"]
    assert np.max(np.abs(force)) < EPS * summary["weight_N"]
    assert summary["right.collective_deg"] == pytest.approx(summary["left.collective_deg"],
                                                            abs=0.02)
    assert _thrust(s, "right") == pytest.approx(_thrust(s, "left"), rel=2e-3)
    assert abs(summary["roll_attitude_deg"]) < 0.05


def test_roll_by_differential_collective():
    s = rc.trim(_case(40.0, shift=0.3), progress=False)
    assert s.converged, s.message
    summary = s.summary()
    assert summary["right.collective_deg"] > summary["left.collective_deg"] + 0.05
    ratio = _thrust(s, "right") / _thrust(s, "left")
    print(f"side-by-side, c.g. 0.3 m right: collective right "
          f"{summary['right.collective_deg']:.3f} left {summary['left.collective_deg']:.3f} deg, "
          f"thrust ratio {ratio:.4f} (lever rule {8.9 / 8.3:.4f})")
    assert ratio == pytest.approx(8.9 / 8.3, rel=0.02)
