"""Rotor-on-rotor interference through the vortex wakes (issue 16; seed Part II section 1.2):
when rotor j has a vortex wake and rotor i gives it a K factor (rotors[i].installation
.interference), rotor j's wake induces inflow at rotor i's blades (the wake kernels, not the
momentum estimate at the hub): K times the velocity of j's wake, time-averaged over its period,
at i's radial points and J azimuths in i's disk plane, down i's shaft.

Asserted on the tandem example at 30 m/s with prescribed wakes on both rotors and K = 1 both
ways (each rotor in the other's wake):
- the trim converges;
- the inflow table each rotor was solved with (Solution.core.inflow_interference) equals the
  other rotor's wake velocity recomputed here with Solution.wake.induced_velocity (the mean over
  its J azimuths) at the blade points built here from the installation (1e-9: the same
  Biot-Savart sums by another path, and an independent frame transformation);
- the rear rotor, in the front rotor's wake, pays interference power and the aircraft more
  power than without the interference; the figures against the momentum estimate (K = 0.32 at
  the rear hub) are printed for the closing note.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import rotorcraft as rc

SPEED = 30.0


def shaft_from_body(tilt: float, cant: float) -> np.ndarray:
    ct, st, cc, sc = math.cos(tilt), math.sin(tilt), math.cos(cant), math.sin(cant)
    return np.array([[-ct, -sc * st, cc * st], [0.0, cc, sc], [-st, sc * ct, -cc * ct]])


def _tandem(front_K, rear_K, model="prescribed_wake"):
    d = copy.deepcopy(rc.examples.load("tandem"))
    d["operating"] = {"speed": SPEED}
    d["inflow"] = {"model": model}
    d["rotors"][0]["installation"]["interference"] = front_K
    d["rotors"][1]["installation"]["interference"] = rear_K
    return d


@pytest.fixture(scope="module")
def coupled():
    d = _tandem([0.0, 1.0], [1.0, 0.0])
    s = rc.trim(rc.load_case(d), progress=False)
    assert s.converged, s.message
    return d, s


def _frame(rotor):
    inst = rotor["installation"]
    S = shaft_from_body(math.radians(inst.get("shaft_tilt_deg", 0.0)),
                        math.radians(inst.get("shaft_cant_deg", 0.0)))
    mirror = -1.0 if rotor.get("rotation") == "clockwise" else 1.0
    return np.array(inst["position"], float), S, np.diag([1.0, mirror, 1.0])


def test_inflow_at_the_blades_is_the_other_wake_recomputed(coupled):
    d, s = coupled
    rotors = {r["name"]: r for r in d["rotors"]}
    for target, source in (("rear", "front"), ("front", "rear")):
        ti, si = rotors[target], rotors[source]
        hub_t, S_t, M_t = _frame(ti)
        hub_s, S_s, M_s = _frame(si)
        sol_t = s.rotors[target]
        table = np.asarray(sol_t.core.inflow_interference)
        r = np.asarray(sol_t.core.r) if np.size(sol_t.core.r) == table.shape[0] else None
        assert r is not None, "the solution's radial points index the table's rows"
        psi = np.asarray(sol_t.core.psi)
        R_t, R_s = ti["radius"], si["radius"]
        pts = []
        for l in range(len(psi)):
            for k in range(len(r)):
                local = np.array([r[k] * math.cos(psi[l]), r[k] * math.sin(psi[l]), 0.0]) * R_t
                body = hub_t + S_t.T @ (M_t @ local)
                pts.append(M_s @ S_s @ (body - hub_s) / R_s)
        v = s.rotors[source].wake.induced_velocity(np.array(pts))  # / (Omega R)_source, frame s
        up_t = S_t[2]
        down_in_s = M_s @ S_s @ (-up_t)
        lam = (v @ down_in_s) * si["tip_speed"] / ti["tip_speed"]
        expected = lam.reshape(len(psi), len(r)).T
        assert np.abs(expected).max() > 1e-4
        assert np.abs(table - expected).max() < 1e-9 * np.abs(expected).max() + 1e-13, target


def test_interference_power_against_momentum(coupled):
    d, s = coupled
    none = rc.trim(rc.load_case(_tandem([0.0, 0.0], [0.0, 0.0])), progress=False)
    momentum = rc.trim(rc.load_case(_tandem([0.0, 0.0], [0.32, 0.0], model="uniform")),
                       progress=False)
    momentum_none = rc.trim(rc.load_case(_tandem([0.0, 0.0], [0.0, 0.0], model="uniform")),
                            progress=False)
    for x in (none, momentum, momentum_none):
        assert x.converged, x.message
    sm, sn = s.summary(), none.summary()
    extra = sm["power_W"] - sn["power_W"]
    mean = {n: float(np.mean(s.rotors[n].core.inflow_interference)) for n in ("front", "rear")}
    print(f"tandem {SPEED} m/s, prescribed wakes: power {sm['power_W'] / 1e3:.1f} kW with the "
          f"wakes' interference, {sn['power_W'] / 1e3:.1f} kW without (+{extra / 1e3:.1f} kW); "
          f"interference power front {sm['front.interference_power_W'] / 1e3:.1f} kW, rear "
          f"{sm['rear.interference_power_W'] / 1e3:.1f} kW; mean inflow at the blades front "
          f"{mean['front']:.4f}, rear {mean['rear']:.4f}")
    mm, mn = momentum.summary(), momentum_none.summary()
    print(f"  momentum (uniform inflow, K = 0.32 at the rear hub): +"
          f"{(mm['power_W'] - mn['power_W']) / 1e3:.1f} kW, rear interference power "
          f"{mm['rear.interference_power_W'] / 1e3:.1f} kW")
    # The power split still closes: the wake interference counted once (as interference, not
    # also as the rotor's induced power). 0.1-0.3 % without the wakes' interference.
    print(f"  power split residual {sm['power_split_residual_W'] / 1e3:.1f} kW of "
          f"{sm['power_W'] / 1e3:.1f}")
    assert abs(sm["power_split_residual_W"]) < 0.01 * sm["power_W"]
    assert mean["rear"] > 0.0                       # down through the rear disk
    assert sm["rear.interference_power_W"] > 0.0
    assert extra > 0.0
