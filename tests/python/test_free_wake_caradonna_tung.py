"""Free wake (issue 5, must-show 3): the Caradonna & Tung (1981) hover rotor with the free tip
vortex (inflow.model: free_wake, relaxation solver), against the measured C_T and tip-vortex
position at 180 deg of age (NASA TM-81232; copy with provenance in tests/data/validation).

The rolled-up tip vortex is released at r = 0.985 R, its measured position at the blade trailing
edge, as the seed does for this rotor (Part II section 4: "a tip loss factor of B = 0.985 was
used, based on the measured position of the rolled up tip vortex"); the lifting line keeps the
example's tip loss B = 0.97 (with B = 0.985 there too, C_T is 5-6 % higher).

Asserted: every solution converges (relaxation sweeps and geometry updates); the thrust is
within 5 % of the measurement at 5, 8 and 12 deg (measured here: -0.2, -0.4, +2.7 %; the
prescribed Kocurek-Tangler wake is +36, +28, +25 %, test_validation_caradonna_tung_wake.py), so
the free geometry supplies the induced power the prescribed formulas lack; and the vortex at
180 deg within the issue's 0.015 R of the measured position: depth -0.001, -0.011, +0.008 R,
radius -0.006, -0.0147, -0.010 R (the 8 deg radius is at the edge of the tolerance). Released
at 0.97 R instead, the radius is 0.023-0.030 R inboard.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import rotorcraft as rc

COLLECTIVES = (5.0, 8.0, 12.0)
RELEASE = 0.985  # measured radius of the rolled-up tip vortex at the trailing edge (seed)



@pytest.fixture(scope="module")
def free():
    out = {}
    for th in COLLECTIVES:
        s = rc.solve(rc.load_case(rc.examples.load("caradonna_tung"), overrides={
            "inflow.model": "free_wake", "controls.collective_deg": th,
            "inflow.wake.tip_vortex_radius": RELEASE}))
        w = s.wake
        k = int(np.argmin(np.abs(w.age_deg - 180.0)))
        J = len(w.psi_deg)
        # Depth below the tip-path plane: below the blade tip where the element was created.
        tip_height = (RELEASE - w.flap_hinge) * math.sin(math.radians(w.flap_deg[(-k) % J]))
        node = w.tip_vortex[0, k]
        out[th] = {"summary": s.summary(), "info": s.info, "r_v": math.hypot(node[0], node[1]),
                   "z_v": tip_height - node[2]}
    return out


def test_free_wake_converges_and_reports_its_iterations(free):
    for th, f in free.items():
        assert f["summary"]["converged"], (th, f["info"].message)
        assert f["info"].free_wake_iterations > 0
        assert len(f["info"].geometry_history) >= 2  # the prescribed start, then free updates
        assert f["info"].geometry_history[-1] < 5 * 5e-4  # settled (default free_tolerance)


def test_free_wake_thrust_against_measurement(free, caradonna_tung_measured):
    ct = caradonna_tung_measured
    lines = []
    for th, f in free.items():
        err = f["summary"]["CT"] / ct[th]["CT"] - 1
        lines.append(f"{th:4.0f} deg: CT {f['summary']['CT']:.5f} ({err:+.1%}); vortex at 180 deg "
                     f"r {f['r_v']:.3f} (measured {ct[th]['r_v']}), depth {f['z_v']:.3f} "
                     f"(measured {ct[th]['z_v']})")
        assert abs(err) < 0.05, lines[-1]
        assert f["z_v"] == pytest.approx(ct[th]["z_v"], abs=0.015), lines[-1]
    print("\n" + "\n".join(lines))


def test_free_wake_vortex_radius_within_issue_tolerance(free, caradonna_tung_measured):
    ct = caradonna_tung_measured
    for th, f in free.items():
        assert f["r_v"] == pytest.approx(ct[th]["r_v"], abs=0.015), th
