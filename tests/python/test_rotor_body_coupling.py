"""The coupled rotor-body model in free flight (issue 17, must-show 4; seed Part II section
3.3): the rotor's stability analysis with the body's degrees of freedom as a free-flight
support (``support.free_flight``: translations of the c.g. in inertial axes, rotations about
it, the steady thrust turning with the body) and its quasistatic reduction.

The case: the UH-60A-like main rotor (articulated, flap only) on a free body in hover, the body
the airframe's mass and pitch and roll inertias about the c.g. 1.8 m below the hub (the
example's geometry), trimmed to its weight with zero flapping.

Asserted:
- with the rotor and the inflow quasistatic (``inflow_dynamics: uniform``: the inflow a
  uniform-inflow solution re-converges to), the body's longitudinal modes equal those of a
  derivative model built from the nonlinear rotor solved at perturbed hub velocity and pitch
  rate (central differences, X_u, X_q, M_u, M_q about the c.g.) with the thrust tilt T theta and
  the analysis' own inertia (mass, pitch inertia and their coupling by the rotor's mass above
  the c.g.): within 1 % (the two linearisations: blade equations against finite perturbations
  of the periodic solution; measured 0.5 % in M_q);
- with the rotor states retained (flap multiblade coordinates, momentum dynamic inflow) the
  hover oscillations of the quasistatic model are recovered (frequency within 5 %), while the
  roll subsidence becomes a coupled body-roll / regressing-flap oscillation: the high-frequency
  difference the quasistatic reduction hides.
"""

from __future__ import annotations

import copy
import math

import numpy as np

import rotorcraft as rc

R, V, RHO, H = 8.1778, 220.80, 1.225, 1.8


def _case(dofs: list[str], quasistatic: list[str], inflow: str) -> dict:
    ac = rc.examples.load("uh60a")
    main = copy.deepcopy(ac["rotors"][0])
    main.pop("name", None)
    main.pop("installation", None)
    weight = 7257.5 * 9.80665
    sigma = 4 * 0.5273 / (math.pi * R)
    CT = weight / (RHO * math.pi * R**2 * V**2)
    masses = {"x": 6800.0, "y": 6800.0, "roll": 6317.0, "pitch": 52215.0}
    return {"name": "UH-60A-like main rotor on a free body, hover", "rotor": main,
            "environment": ac["environment"],
            "operating": {"advance_ratio": 0.0, "shaft_angle_deg": 0.0},
            "inflow": {"model": "uniform", "vortex_ring": "momentum"},
            "trim": {"type": "wind_tunnel",
                     "targets": {"CT_over_sigma": CT / sigma, "beta1c_deg": 0.0,
                                 "beta1s_deg": 0.0},
                     "variables": ["collective", "cyclic_cos", "cyclic_sin"]},
            "controls": {"collective_deg": 10.0},
            "stability": {"method": "constant", "inflow_dynamics": inflow,
                          "quasistatic": quasistatic},
            "support": {"free_flight": True, "degrees_of_freedom": dofs,
                        "mass": {d: masses[d] for d in dofs}, "pivot_below_hub": H}}


def test_quasistatic_rotor_body_equals_the_derivative_model():
    case = _case(["x", "pitch"], ["rotor"], "uniform")
    r = rc.stability(case)
    assert r.converged, r.message
    A2 = np.asarray(r.matrices["A2"])  # the analysis' inertia, nondimensional (x / R, rad)
    # The derivative model from the nonlinear rotor at the trimmed controls.
    s = rc.trim(rc.load_case(case)).summary()
    fixed = copy.deepcopy(case)
    fixed["trim"] = {"type": "none"}
    fixed["controls"] = {k: s[k] for k in ("collective_deg", "cyclic_cos_deg", "cyclic_sin_deg")}
    Fs = RHO * math.pi * R * R * V * V

    def hub(mu=0.0, q_deg_s=0.0):
        f = copy.deepcopy(fixed)
        f["operating"]["advance_ratio"] = mu
        f["operating"]["pitch_rate_deg_s"] = q_deg_s
        out = rc.solve(f).summary()
        return np.array([out["CH"] * Fs, out["CMy"] * Fs * R])  # shaft x (aft), pitch moment

    def about_cg(F):  # (force along x_S, moment about the c.g.): the hub h above it
        return np.array([F[0], F[1] + H * F[0]])

    du, dq = 0.5, math.radians(0.5)
    # Air from the front at u: mu = u / V (the shaft's x is aft: the body moves along -x_S).
    # A hover rotor's H-force and moment are odd in mu (a rotor flying backwards is the same
    # rotor turned half a revolution), so one side gives the central difference.
    dF_dxdot = -(about_cg(hub(mu=du / V)) - about_cg(hub())) / du  # per m/s of x_S'
    q = (about_cg(hub(q_deg_s=0.5)) - about_cg(hub(q_deg_s=-0.5))) / (2 * dq)
    # The hub's own velocity from the pitch rate: h q along x_S (aft).
    dF_dthetadot = q + H * dF_dxdot
    T = s["CT"] * Fs
    # Nondimensional like the analysis: forces / (rho (Omega R)^2 R^2), moments / ... R^3;
    # x / R, time Omega t.
    Om = V / R
    fF, fM = RHO * V**2 * R**2, RHO * V**2 * R**3
    C = -np.array([[dF_dxdot[0] * V / fF, dF_dthetadot[0] * Om / fF],
                   [dF_dxdot[1] * V / fM, dF_dthetadot[1] * Om / fM]])
    K = np.array([[0.0, -T / fF], [0.0, 0.0]])
    n = 2
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(A2, K), -np.linalg.solve(A2, C)]])
    expected = np.linalg.eigvals(A) * Om
    got = np.asarray(r.eigenvalues)
    for e in expected:
        if abs(e) < 1e-9:
            continue
        d = np.min(np.abs(np.concatenate([got, got.conj()]) - e))
        assert d < 0.01 * abs(e), (e, got)


def test_rotor_states_recover_the_body_modes_and_change_the_roll():
    dofs = ["x", "y", "roll", "pitch"]
    quasi = rc.stability(_case(dofs, ["rotor", "inflow"], "quasistatic"))
    full = rc.stability(_case(dofs, [], "momentum"))
    assert quasi.converged and full.converged

    def body(r, low=True):
        return [(lab, s) for lab, s in zip(r.labels, r.eigenvalues)
                if lab.startswith("body") and abs(s) > 1e-6 and (abs(s.imag) < 1.0) == low]
    # The hover oscillations (about 0.36 rad/s): one per axis, the same frequency within 5 %.
    q_osc = sorted(s.imag for _, s in body(quasi) if s.imag > 0.1)
    f_osc = sorted(s.imag for _, s in body(full) if s.imag > 0.1)
    assert len(q_osc) == len(f_osc) == 2
    np.testing.assert_allclose(f_osc, q_osc, rtol=0.05)
    # The roll subsidence of the quasistatic model (real, |s| > 3 1/s) is, with the rotor's
    # flap retained, an oscillation coupled with the regressing flap near 0.7 Hz.
    roll_q = [s for lab, s in zip(quasi.labels, quasi.eigenvalues)
              if abs(s.imag) < 1e-9 and s.real < -3.0]
    assert roll_q
    roll_f = [s for lab, s in zip(full.labels, full.eigenvalues) if lab == "body roll"]
    assert roll_f and all(abs(s.imag) > 2.0 for s in roll_f)


def _air_resonance_case(rpm: float, free: bool) -> dict:
    """The seed's soft-inplane hingeless model rotor (3 blades, lag 0.7/rev region) without
    its lag damper, in hover, on its gimbal body made free (free flight: x, y with an 8 kg
    body, roll and pitch about the pivot, no springs) or on a fixed hub."""
    c = rc.examples.load("seed_ground_resonance")
    c["rotor"]["rpm"] = rpm
    c["rotor"]["hub"]["lag_damper"] = 0.0
    if free:
        c["support"] = {"free_flight": True, "degrees_of_freedom": ["x", "y", "roll", "pitch"],
                        "mass": {"x": 8.0, "y": 8.0, "roll": 0.180, "pitch": 0.633},
                        "pivot_below_hub": 0.2433}
    else:
        c.pop("support")
    return c


def _regressing_lag(c: dict) -> complex:
    r = rc.stability(c)
    assert r.converged, r.message
    (s,) = [s for lab, s in zip(r.labels, r.eigenvalues) if lab == "regressing lag"]
    return s


def test_air_resonance_of_a_soft_inplane_hingeless_rotor():
    # Air resonance: in free flight the regressing lag, its frequency passing the body's
    # roll-flap mode (about 13 rad/s) near 600-700 rpm, is destabilised; on a fixed hub it stays
    # stable (its aerodynamic damping alone). Measured real parts (1/s): fixed hub -0.05 at
    # 640 rpm; free flight -0.03 at 500 rpm, +0.01 at 640 rpm, -0.01 at 740 rpm.
    assert _regressing_lag(_air_resonance_case(640.0, free=False)).real < -0.02
    unstable = _regressing_lag(_air_resonance_case(640.0, free=True))
    assert unstable.real > 0.0 and 12.0 < unstable.imag < 20.0
    assert _regressing_lag(_air_resonance_case(500.0, free=True)).real < 0.0
