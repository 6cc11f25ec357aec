"""Tandem helicopter in free flight (issue 16, must-show 3; seed Part II section 1.2): the
example `tandem` (two counter-rotating UH-60A-like rotors, the rear one raised and in the front
rotor's wake, rotors[1].installation.interference = [0.32, 0]).

Asserted:
- it trims in hover and at 40 m/s, pitch by differential collective (aircraft.mixing: tandem):
  the collectives differ, the roll attitude stays near zero (the torques cancel) and the
  equilibrium holds from the reported loads;
- the rotor-rotor interference velocity at the rear hub equals K C v_front along the front
  rotor's thrust axis, with C = 1 / max(1, 1 + l) recomputed here from the hub positions, the
  flight velocity and the front rotor's reported induced velocity (the seed's wake-boundary
  factor), and the interference power is T_rear times its component along the rear thrust axis
  (both to 1e-9: the same arithmetic, recomputed independently);
- the interference costs power as momentum theory says: the extra power of the re-trimmed
  aircraft against the reported split T v_int is the closed form of a rotor in a uniform
  downflow in hover (about 1/2), and 1 in edgewise flight.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotorcraft as rc

EPS = 1e-5


def tandem(**overrides):
    return rc.load_case(rc.examples.load("tandem"), overrides=overrides)


@pytest.fixture(scope="module", params=[1.0, 40.0], ids=["hover", "40 m/s"])
def trimmed(request):
    return request.param, rc.trim(tandem(**{"operating.speed": request.param}), progress=False)


def test_tandem_trims_with_differential_collective(trimmed):
    speed, s = trimmed
    assert s.converged, s.message
    summary = s.summary()
    assert abs(summary["front.collective_deg"] - summary["rear.collective_deg"]) > 0.1
    assert abs(summary["roll_attitude_deg"]) < 0.5
    loads = s.rotor_loads()
    force = sum(r["force"] for r in loads.values()) + sum(
        c["force"] for c in s.component_loads().values())
    force = force + s.equilibrium()["gravity_force"]
    assert np.max(np.abs(force)) < EPS * summary["weight_N"]


def _wake_factor(point, hub, wake, radius):
    d = wake / np.linalg.norm(wake)
    p = point - hub
    along = float(p @ d)
    if along < 0:
        return 0.0
    l = (np.linalg.norm(p - along * d) - radius) / radius
    return 1.0 / max(1.0, 1.0 + l)


def test_interference_velocity_and_power_from_the_front_rotor_wake(trimmed):
    _, s = trimmed
    data = rc.examples.load("tandem")
    front_hub = np.array(data["rotors"][0]["installation"]["position"])
    rear_hub = np.array(data["rotors"][1]["installation"]["position"])
    K = data["rotors"][1]["installation"]["interference"][0]
    radius = data["rotors"][0]["radius"]
    loads = s.rotor_loads()
    front, rear = loads["front"], loads["rear"]
    # Hover and level flight: no angular velocity, so the air at the front hub is -V.
    wake = -np.asarray(s.velocity) - front["induced_velocity"] * front["thrust_axis"]
    C = _wake_factor(rear_hub, front_hub, wake, radius)
    assert C > 0.0
    expected = -K * C * front["induced_velocity"] * front["thrust_axis"]
    np.testing.assert_allclose(rear["interference_velocity"], expected, rtol=1e-9, atol=1e-12)
    thrust = float(rear["force"] @ rear["thrust_axis"])
    assert rear["interference_power"] == pytest.approx(
        thrust * float(-expected @ rear["thrust_axis"]), rel=1e-9)
    assert front["interference_power"] == 0.0
    assert s.summary()["interference_power_W"] == pytest.approx(rear["interference_power"])


def test_interference_costs_power_as_momentum_theory_says(trimmed):
    # The reported interference power is the split T v_int (the induced power of the other
    # rotor's downflow). The rotor's own induced velocity falls in that downflow, so the actual
    # extra power of the re-trimmed aircraft is less: in hover, momentum theory of a rotor in
    # a uniform downflow V (as in a climb) gives dP / (T V) = 1/2 + (sqrt(V^2/4 + v_h^2) - v_h)
    # / V with v_h the rear rotor's own induced velocity without interference; in edgewise
    # flight the induced velocity hardly depends on V, so dP = T V. Measured: hover 0.536
    # (closed form within 10 %), 40 m/s 0.997 (bound 5 %).
    speed, s = trimmed
    isolated = rc.trim(tandem(**{"operating.speed": speed,
                                 "rotors[1].installation.interference": [0.0, 0.0]}),
                       progress=False)
    assert isolated.converged, isolated.message
    extra = s.summary()["power_W"] - isolated.summary()["power_W"]
    reported = s.summary()["interference_power_W"]
    assert reported > 0.0
    ratio = extra / reported
    if speed < 5.0:
        rear = s.rotor_loads()["rear"]
        V = float(-rear["interference_velocity"] @ rear["thrust_axis"])
        v_h = isolated.rotor_loads()["rear"]["induced_velocity"]
        closed = 0.5 + (math.sqrt(V * V / 4.0 + v_h * v_h) - v_h) / V
        assert ratio == pytest.approx(closed, rel=0.10)
    else:
        assert ratio == pytest.approx(1.0, rel=0.05)


@pytest.mark.parametrize("value, message", [
    ([0.32], "one K per rotor"), ([0.32, 0.5], "own"), ([3.0, 0.0], "0 <= K <= 2.5")])
def test_bad_interference_names_the_key(value, message):
    with pytest.raises(rc.CaseError) as err:
        rc.trim(tandem(**{"rotors[1].installation.interference": value}), progress=False)
    assert "rotors[1].installation.interference" in str(err.value)
    assert message in str(err.value)


@pytest.mark.parametrize("speed", [1.0, 40.0], ids=["hover", "40 m/s"])
def test_coaxial_example_trims(speed):
    # The built-in coaxial example (the configuration of `coaxial` below as a case file): it
    # trims, the equilibrium holds from the reported loads, the lower rotor pays the
    # interference power of the upper rotor's downflow and the upper rotor none.
    s = rc.trim(rc.load_case(rc.examples.load("coaxial"), overrides={"operating.speed": speed}),
                progress=False)
    assert s.converged, s.message
    summary = s.summary()
    force = sum(r["force"] for r in s.rotor_loads().values()) + sum(
        c["force"] for c in s.component_loads().values()) + s.equilibrium()["gravity_force"]
    assert np.max(np.abs(force)) < EPS * summary["weight_N"]
    assert summary["upper.interference_power_W"] == 0.0
    assert summary["lower.interference_power_W"] > 0.0


def coaxial(**overrides):
    """The tandem example's rotors stacked on one shaft line, 1.5 m (0.18 R) apart, the lower in
    the upper's wake (K = 1: its induced velocity as at the upper disk; the upper sees none: the
    lower is downstream, C = 0), yaw by differential collective (aircraft.mixing: coaxial)."""
    data = rc.examples.load("tandem")
    upper, lower = data["rotors"]
    upper["installation"] = {"position": [0.0, 0.0, -2.5], "shaft_tilt_deg": -3.0,
                             "interference": [0.0, 1.0]}
    lower["installation"] = {"position": [0.0, 0.0, -1.0], "shaft_tilt_deg": -3.0,
                             "interference": [1.0, 0.0]}
    data["aircraft"]["mixing"] = "coaxial"
    data["name"] = "coaxial (test)"
    return rc.load_case(data, overrides=overrides)


def test_coaxial_hover_lower_rotor_in_the_upper_wake_as_momentum_theory_says():
    # Hover: the upper rotor is isolated (the lower rotor's wake goes down, away from it); the
    # lower rotor sees the upper's induced velocity v_u as a uniform downflow. Momentum theory
    # of the lower rotor in that flow: its own induced velocity v_l solves
    # v_l (v_l + v_u) = v_hl^2 with v_hl^2 = kappa T_l / (2 rho A) its isolated value (the
    # uniform model's kappa: the same relation the isolated upper rotor satisfies,
    # v_u^2 = kappa T_u / (2 rho A)). The trim balances the torques by differential collective.
    s = rc.trim(coaxial(**{"operating.speed": 1.0}), progress=False)
    assert s.converged, s.message
    loads = s.rotor_loads()
    up, low = loads["front"], loads["rear"]
    assert np.linalg.norm(up["interference_velocity"]) == 0.0
    T_u = float(up["force"] @ up["thrust_axis"])
    T_l = float(low["force"] @ low["thrust_axis"])
    v_u, v_l = up["induced_velocity"], low["induced_velocity"]
    v_int = float(-low["interference_velocity"] @ low["thrust_axis"])
    assert v_int == pytest.approx(v_u, rel=1e-3)  # K = 1, C = 1 on the axis (shaft tilts alike)
    # The isolated relation of the upper rotor fixes kappa / (2 rho A); the lower must satisfy
    # the same momentum relation with the downflow (hover: the 1 m/s flight speed is 1 % of
    # v_u, neglected; tolerance 2 %).
    k = v_u * v_u / T_u
    assert v_l * (v_l + v_int) == pytest.approx(k * T_l, rel=0.02)
    # Torque balance (yaw trim): the main-rotor torques cancel to the airframe's small yaw
    # moment, so the lower rotor, working in the downflow, carries less thrust.
    assert T_l < T_u
    summary = s.summary()
    assert abs(summary["front.collective_deg"] - summary["rear.collective_deg"]) > 0.1
