"""Free wake (issue 5, must-show 3): the Caradonna & Tung (1981) hover rotor with the free tip
vortex (inflow.model: free_wake, relaxation solver), against the measured C_T and tip-vortex
position at 180 deg of age (NASA TM-81232; copy with provenance in tests/data/validation).

Asserted: every solution converges (relaxation sweeps and geometry updates); the thrust is
within 5 % of the measurement at 5, 8 and 12 deg (measured here: +1.2, +1.4, +4.8 %; the
prescribed Kocurek-Tangler wake is +36, +28, +25 %, test_validation_caradonna_tung_wake.py), so
the free geometry supplies the induced power the prescribed formulas lack; and the vortex depth
at 180 deg within the issue's 0.015 R (+0.003, -0.006, +0.013 R). Not met, recorded as a strict
expected failure: the radius within 0.015 R (computed 0.023-0.030 R inboard; what was tried:
docs/theory/free-wake.md, Status).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import rotorcraft as rc

COLLECTIVES = (5.0, 8.0, 12.0)



@pytest.fixture(scope="module")
def free():
    out = {}
    for th in COLLECTIVES:
        s = rc.solve(rc.load_case(rc.examples.load("caradonna_tung"), overrides={
            "inflow.model": "free_wake", "controls.collective_deg": th}))
        w = s.wake
        k = int(np.argmin(np.abs(w.age_deg - 180.0)))
        J = len(w.psi_deg)
        # Depth below the tip-path plane: below the blade tip where the element was created.
        tip_height = (0.97 - w.flap_hinge) * math.sin(math.radians(w.flap_deg[(-k) % J]))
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


@pytest.mark.xfail(strict=True, reason="free tip vortex at 180 deg 0.023-0.030 R inboard of the "
                   "measurement (issue 5 target 0.015 R)")
def test_free_wake_vortex_radius_within_issue_tolerance(free, caradonna_tung_measured):
    ct = caradonna_tung_measured
    for th, f in free.items():
        assert f["r_v"] == pytest.approx(ct[th]["r_v"], abs=0.015), th
