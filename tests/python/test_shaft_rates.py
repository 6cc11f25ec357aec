"""Steady shaft angular rates (a steady pitching or rolling manoeuvre; seed Part I section 2.2,
shaft motion): the gyroscopic and aerodynamic flap moments of the rotating shaft, for the rigid
and the elastic blade.

Closed form, hover, central hinge, linear lift, no tip loss or cut-out, shaft rates w_x, w_y
(/ Omega, shaft axes x aft, y toward psi = 90 deg): the flap equation gains the gyroscopic
-2 (w_x cos psi + w_y sin psi) and, from the blade's velocity r (w_x sin psi - w_y cos psi) up,
the aerodynamic (gamma / 8)(w_y cos psi - w_x sin psi). With beta'' + beta = 0 at 1/rev:
    pitch rate q (w_y = q):   beta_1c = 16 q / gamma,   beta_1s = q;
    roll rate p (w_x = -p):   beta_1c = -p,             beta_1s = 16 p / gamma.
(The disk lags the shaft: a nose-up rate leaves it tilted forward relative to the shaft.)
"""

from __future__ import annotations

import copy
import math

import pytest
import rotorcraft as rc
from conftest import classical_case

OMEGA = 100.0  # rad/s: classical_case has R = 1 m, tip speed 100 m/s


def flapping(c: dict) -> tuple[float, float]:
    s = rc.solve(c)
    assert s.converged, s.info.message
    return s.summary()["beta1c_deg"], s.summary()["beta1s_deg"]


@pytest.mark.parametrize("gamma", [4.0, 8.0])
def test_rigid_blade_follows_the_closed_form(gamma):
    base = classical_case(0.0, gamma=gamma, cyclic_cos_deg=0.0, cyclic_sin_deg=0.0)
    b1c0, b1s0 = flapping(base)
    rate = 10.0  # deg/s
    w = math.radians(rate) / OMEGA
    pitch = copy.deepcopy(base)
    pitch["operating"]["pitch_rate_deg_s"] = rate
    b1c, b1s = flapping(pitch)
    # 1e-4 relative: the harmonic balance of a linear equation (the inflow stays uniform: the
    # 1/rev flapping does not change the thrust).
    assert math.radians(b1c - b1c0) == pytest.approx(16 * w / gamma, rel=1e-4)
    assert math.radians(b1s - b1s0) == pytest.approx(w, rel=1e-4)
    roll = copy.deepcopy(base)
    roll["operating"]["roll_rate_deg_s"] = rate
    b1c, b1s = flapping(roll)
    assert math.radians(b1c - b1c0) == pytest.approx(-w, rel=1e-4)
    assert math.radians(b1s - b1s0) == pytest.approx(16 * w / gamma, rel=1e-4)


def test_elastic_rigid_flap_mode_matches_the_rigid_blade_in_a_manoeuvre():
    # The model rotor's centrally hinged blade at mu = 0.2 with pitch and roll rates: one rigid
    # flap mode (elastic blade) and the rigid blade give the same flapping and hub moments
    # (the gyroscopic force is in both blades' root loads).
    def case(elastic: bool) -> dict:
        c = rc.examples.load("model_rotor")
        c["rotor"]["blade"].pop("lock_number")
        c["rotor"]["blade"]["mass_per_length"] = 0.176
        c["rotor"]["hub"] = {"type": "articulated", "flap_hinge_over_R": 0.0}
        c["operating"].update(advance_ratio=0.2, pitch_rate_deg_s=20.0, roll_rate_deg_s=-15.0)
        if elastic:
            c["rotor"]["blade"]["structure"] = {
                "r_over_R": [0.0, 1.0], "mass_per_length": [0.176, 0.176],
                "EI_flap": [200.0, 200.0], "EI_lag": [2e4, 2e4], "GJ": [50.0, 50.0]}
            c["rotor"]["blade"]["modes"] = {"bending": 1, "torsion": 0, "gravity": False}
        return c

    # Fixed controls: the flapping agrees to 2e-5 deg (measured 9e-6; without the rates 1e-7:
    # the structural grid's quadrature of the gyroscopic moment, Simpson on 101 points, against
    # the rigid blade's exact integral).
    fa, fb = rc.solve(case(False)).summary(), rc.solve(case(True)).summary()
    for key in ("beta0_deg", "beta1c_deg", "beta1s_deg"):
        assert fb[key] == pytest.approx(fa[key], abs=2e-5), key
    # Trimmed: 5e-4 deg (measured 2.5e-4 deg in the collective, against 2e-5 without the
    # rates): the two blades' root loads differ at second order in the flapping (the elastic
    # blade's foreshortened grid against the rigid blade's exact kinematics), and the trimmed
    # thrust carries that into the controls. Power to 1e-4 (measured 3e-5).
    a, b = rc.trim(case(False)), rc.trim(case(True))
    assert a.converged and b.converged
    sa, sb = a.summary(), b.summary()
    for key in ("collective_deg", "cyclic_sin_deg", "beta0_deg", "beta1c_deg", "beta1s_deg"):
        assert sb[key] == pytest.approx(sa[key], abs=5e-4), key
    assert sb["CP_over_sigma"] == pytest.approx(sa["CP_over_sigma"], rel=1e-4)
    # The manoeuvre acts: 20 deg/s is 0.15 % of the rotor speed, beta_1s moves by ~0.1 deg.
    still = rc.trim({**case(False), "operating": {"advance_ratio": 0.2, "shaft_angle_deg": 1.0}})
    assert abs(still.summary()["beta1s_deg"] - sa["beta1s_deg"]) > 0.02


def test_rates_are_validated():
    c = classical_case(0.0)
    c["operating"]["pitch_rate_deg_s"] = 1000.0
    with pytest.raises(ValueError, match=r"operating\.pitch_rate_deg_s"):
        rc.solve(c)
