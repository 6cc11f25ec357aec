"""Tiltrotor in free flight (issue 16, must-show 3; seed Part II section 1.1): the example
`tiltrotor` (XV-15-like, two gimballed proprotors at the wing tips tilting with
aircraft.nacelle_angle_deg about their nacelle pivots).

Asserted:
- the conversion geometry: at nacelle angle n the thrust axis is (cos n, 0, -sin n) in body axes
  (exact: a rotation of the helicopter-mode shaft about the body's y axis);
- helicopter mode trims in hover and at 30 m/s, and in hover the wing in the rotors' wake
  carries a download (the seed's K and C factors; about 10 % of the weight with the example's
  assumed K = 0.75);
- the conversion: nacelle 90 -> 75 -> 60 deg at 30, 40, 50 m/s trims (a zipped rc.sweep, each
  point warm-started from the last; measured: from a cold start the 60 deg point does not
  converge, the Newton steps cross the wing's stall);
- airplane mode (nacelle 0) at 90 m/s trims with the wing carrying the weight (its lift within
  10 % of W, the rotors' vertical force a few percent) and the rotors' thrust forward;
- bad conversion input names the key.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotorcraft as rc


def tiltrotor(**overrides):
    return rc.load_case(rc.examples.load("tiltrotor"), overrides=overrides)


@pytest.mark.parametrize("nacelle", [90.0, 60.0, 0.0])
def test_thrust_axis_turns_with_the_nacelle(nacelle):
    s = rc.solve(tiltrotor(**{"aircraft.nacelle_angle_deg": nacelle}), progress=False)
    n = math.radians(nacelle)
    for loads in s.rotor_loads().values():
        np.testing.assert_allclose(loads["thrust_axis"], [math.cos(n), 0.0, -math.sin(n)],
                                   atol=1e-12)


@pytest.fixture(scope="module")
def hover():
    return rc.trim(tiltrotor(**{"operating.speed": 1.0}), progress=False)


def test_helicopter_mode_trims_in_hover_with_a_wing_download(hover):
    assert hover.converged, hover.message
    W = hover.summary()["weight_N"]
    download = hover.component_loads()["wing_body"]["force"][2]  # z down
    assert 0.05 * W < download < 0.15 * W
    # The rotors carry the weight and the download.
    lift = -sum(r["force"][2] for r in hover.rotor_loads().values())
    assert lift == pytest.approx(W + download, rel=0.01)


def test_conversion_trims_from_helicopter_mode():
    ds = rc.sweep(rc.examples.load("tiltrotor"),
                  {"aircraft.nacelle_angle_deg": [90.0, 75.0, 60.0],
                   "operating.speed": [30.0, 40.0, 50.0]}, mode="zip", progress=False)
    assert list(ds["status"].values) == ["converged"] * 3
    # The wing takes over the lift as the nacelles tilt and the speed grows: less power than
    # in helicopter mode at 30 m/s.
    power = ds["power_W"].values
    assert power[2] < power[0]


def test_airplane_mode_wing_carries_the_weight():
    s = rc.trim(tiltrotor(**{"aircraft.nacelle_angle_deg": 0.0, "operating.speed": 90.0,
                             "controls.collective_deg": 70.0}), progress=False)
    assert s.converged, s.message
    W = s.summary()["weight_N"]
    wing_lift = -s.component_loads()["wing_body"]["force"][2]
    assert wing_lift == pytest.approx(W, rel=0.10)
    rotors = s.rotor_loads().values()
    assert abs(sum(r["force"][2] for r in rotors)) < 0.05 * W
    assert all(r["force"][0] > 0 for r in rotors)  # propulsive thrust forward


@pytest.mark.parametrize("overrides, key", [
    ({"aircraft.nacelle_angle_deg": 100.0}, "aircraft.nacelle_angle_deg"),
    ({"rotors[0].installation.nacelle_pivot": [0.0, 4.9]}, "rotors[0].installation.nacelle_pivot"),
    ({"rotors[0].installation.shaft_tilt_deg": -10.0, "aircraft.nacelle_angle_deg": 0.0},
     "aircraft.nacelle_angle_deg"),
])
def test_bad_conversion_input_names_the_key(overrides, key):
    with pytest.raises(rc.CaseError) as err:
        rc.trim(tiltrotor(**overrides), progress=False)
    assert key in str(err.value)
