"""Nonuniform-inflow issue, must-show 2: the Caradonna & Tung (1981) hover rotor with the
prescribed vortex wake (lifting line, near wake, far-wake cylinder), against the measured C_T
(NASA TM-81232; copy with provenance in tests/data/validation) and the momentum result.

What holds, and is asserted: every wake solution converges; the Landgrebe wake is closer to
the measured C_T than momentum theory at every collective, the rigid wake at 12 deg and within
1.5 points of momentum at 5 and 8 deg (see below: issue 15); the Kocurek-Tangler tip
vortex passes under the following blade at the measured position when it is built for the
measured thrust. What does not hold, and is recorded as a strict expected failure: the
Kocurek-Tangler thrust within 10 % of measured. As the seed reports (Part II section 4), the
hover prescribed-wake formulas with a lifting line give too little induced power: the far-wake
convection K2 = sqrt(C_T) is too fast, and C_T at fixed collective comes out 25-36 % high (the
seed had to lower K2 by 10 % for a reasonable induced power).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import rotorcraft as rc

COLLECTIVES = (5.0, 8.0, 12.0)



def solve(geometry: str | None, collective: float):
    overrides = {"controls.collective_deg": collective}
    if geometry is not None:
        overrides.update({"inflow.model": "prescribed_wake", "inflow.wake.geometry": geometry})
    return rc.solve(rc.load_case(rc.examples.load("caradonna_tung"), overrides=overrides))


@pytest.fixture(scope="module")
def thrust():
    out = {}
    for geometry in (None, "rigid", "landgrebe", "kocurek_tangler"):
        for th in COLLECTIVES:
            s = solve(geometry, th).summary()
            assert s["converged"], (geometry, th, s)
            out[geometry or "momentum", th] = s["CT"]
    return out


def test_wake_thrust_report(thrust, caradonna_tung_measured):
    ct = caradonna_tung_measured
    lines = []
    for model in ("momentum", "rigid", "landgrebe", "kocurek_tangler"):
        errors = [thrust[model, th] / ct[th]["CT"] - 1 for th in COLLECTIVES]
        lines.append(f"{model:16s}" + "  ".join(f"{e:+6.1%}" for e in errors))
    print("\nC_T error at 5 / 8 / 12 deg:\n" + "\n".join(lines))


def test_landgrebe_wake_beats_momentum(thrust, caradonna_tung_measured):
    ct = caradonna_tung_measured
    for th in COLLECTIVES:
        wake = abs(thrust["landgrebe", th] / ct[th]["CT"] - 1)
        momentum = abs(thrust["momentum", th] / ct[th]["CT"] - 1)
        assert wake < momentum, (th, wake, momentum)


# The rigid wake against momentum theory. Until the wake-fidelity issue (15) the rigid wake was
# closer to the measurement at every collective (+19.2, +12.2, +13.3 % against momentum's +21.7,
# +14.4, +17.7 %), but only because the blade points outboard of the release radius saw a
# singular upwash from the lifting-line trailer there, which lowered the disk-mean inflow that
# convects the rigid wake. With that fixed (docs/theory/wake-fidelity.md) the rigid wake gives
# +23.0, +15.3, +15.8 %: within 1.5 points of momentum at 5 and 8 deg, closer at 12 deg. A rigid
# hover wake convected at the disk-mean inflow is momentum theory with a nonuniform
# distribution (docs/theory/prescribed-wake.md, momentum limit), so its thrust at fixed
# collective is expected near the momentum value; the contracting wakes (Landgrebe, free) are
# the ones that must do better.
def test_rigid_wake_near_momentum_and_closer_at_high_thrust(thrust, caradonna_tung_measured):
    ct = caradonna_tung_measured
    for th in COLLECTIVES:
        wake = abs(thrust["rigid", th] / ct[th]["CT"] - 1)
        momentum = abs(thrust["momentum", th] / ct[th]["CT"] - 1)
        assert wake < momentum + 0.015, (th, wake, momentum)
    assert (abs(thrust["rigid", 12.0] / ct[12.0]["CT"] - 1)
            < abs(thrust["momentum", 12.0] / ct[12.0]["CT"] - 1))


@pytest.mark.xfail(strict=True, reason="issue 15: with the singular tip inflow removed the rigid "
                   "hover wake is 1.3 and 0.9 points further from the measured C_T than momentum "
                   "at 5 and 8 deg (docs/theory/wake-fidelity.md)")
def test_rigid_wake_beats_momentum_at_low_thrust(thrust, caradonna_tung_measured):
    ct = caradonna_tung_measured
    for th in (5.0, 8.0):
        wake = abs(thrust["rigid", th] / ct[th]["CT"] - 1)
        momentum = abs(thrust["momentum", th] / ct[th]["CT"] - 1)
        assert wake < momentum, (th, wake, momentum)


@pytest.mark.xfail(strict=True, reason="Kocurek-Tangler far-wake convection gives too little "
                   "induced power with a lifting line (seed Part II section 4): C_T +25..+36 %")
def test_kocurek_tangler_thrust_within_ten_percent(thrust, caradonna_tung_measured):
    ct = caradonna_tung_measured
    for th in COLLECTIVES:
        assert thrust["kocurek_tangler", th] == pytest.approx(ct[th]["CT"], rel=0.10), th


def test_kocurek_tangler_vortex_at_first_passage(caradonna_tung_measured):
    # Built for the measured thrust (two_stage with the Kocurek-Tangler constants at C_T =
    # 0.00459, 8 deg), the tip vortex at 180 deg of age against Caradonna & Tung's r = 0.905 R,
    # 0.09 R below the rotor. Depth within 0.005 R (the formula was fitted there). Radius: the
    # vortex leaves at the tip-loss radius B = 0.97 and the seed's contraction scales with the
    # release radius, B (K4 + (1 - K4) exp(-K3 pi)) = 0.97 x 0.874 = 0.848 R, 0.057 R inboard of
    # the measurement (the formula alone, released at R, gives 0.874); checked exactly, and the
    # gap to the measurement bounded by 0.06 R.
    CT, N = 0.00459, 2
    K1 = 2.3 * CT**0.75 / math.sqrt(N)
    K2 = math.sqrt(CT)
    K3 = 4 * math.sqrt(CT)
    s = rc.solve(rc.load_case(rc.examples.load("caradonna_tung"), overrides={
        "controls.collective_deg": 8.0,
        "inflow.model": "prescribed_wake",
        "inflow.wake.geometry": "two_stage",
        "inflow.wake.K1": K1, "inflow.wake.K2": K2, "inflow.wake.K3": K3, "inflow.wake.K4": 0.78,
    }))
    assert s.summary()["converged"]
    w = s.wake
    k = int(np.argmin(np.abs(w.age_deg - 180.0)))
    node = w.tip_vortex[0, k]
    # Depth below the rotor (tip-path) plane: below the blade tip's height where it was created
    # (the coned blade, 12 of the 24 steps back).
    J = len(w.psi_deg)
    created = (0 - k) % J
    tip_height = (0.97 - w.flap_hinge) * math.sin(math.radians(w.flap_deg[created]))
    v = caradonna_tung_measured[8.0]
    radius = math.hypot(node[0], node[1])
    assert radius == pytest.approx(0.97 * (0.78 + 0.22 * math.exp(-K3 * math.pi)), abs=1e-9)
    assert radius == pytest.approx(v["r_v"], abs=0.06)
    assert tip_height - node[2] == pytest.approx(v["z_v"], abs=0.005)
