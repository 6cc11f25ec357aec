"""Drive train, engine and governor (issue 16, must-show 4; seed Part II section 1.3, derivation
docs/theory/drive-train.md), from Python: ``rc.drive_train`` on the trimmed UH-60A-like example.

Asserted:
- the rotors' inertia and speed ratio come from the case (N rho a c R^4 / gamma: 4 x 2050.8
  kg m^2 for the main rotor, the source's flap inertia; Omega_TR / Omega = 4.6156);
- the transfer function from each rotor's load torque to the rotor speed equals the closed form
  of the rigid drive train J psi'' + D psi' = -Q_1 - g Q_2 + r_E Q_t dtheta with the governor
  (tau_1 s + 1) dtheta = -(K_p s + K_I) psi, J = I_1 + g^2 I_2 + r_E^2 I_E, D = r_E^2 Q_Omega +
  dQ_1/dOmega + g^2 dQ_2/dOmega (round-off: 1e-10);
- with the governor's integral action the steady rotor speed stays at its reference after a
  load step (0 to round-off), and the throttle carries the load; without it the speed droops
  by the closed form;
- bad arguments name themselves.
"""

from __future__ import annotations

import numpy as np
import pytest

import rotorcraft as rc

ENGINE = dict(engine_inertia=0.35, engine_gear_ratio=77.6, engine_damping=0.02,
              throttle_torque=300.0)
GOVERNOR = {"input": "throttle", "Kp": 2.0, "KI": 1.5, "tau1": 0.1}


@pytest.fixture(scope="module")
def trimmed():
    s = rc.trim(rc.load_case(rc.examples.load("uh60a")), progress=False)
    assert s.converged, s.message
    return s


def test_rotor_data_come_from_the_trimmed_aircraft(trimmed):
    dt = rc.drive_train(trimmed, **ENGINE)
    assert dt.parameters["rotor_inertia"][0] == pytest.approx(4 * 2050.8, rel=1e-3)
    assert dt.parameters["speed_ratio"] == pytest.approx(4.6156, rel=1e-4)
    # 2 Q / Omega from the trimmed main-rotor power: Q = P / Omega.
    omega = 220.80 / 8.1778
    P = trimmed.summary()["main.power_W"]
    assert dt.parameters["rotor_torque_speed_derivative"][0] == pytest.approx(2 * P / omega**2)


def test_transfer_function_is_the_closed_form(trimmed):
    dt = rc.drive_train(trimmed, **ENGINE, governor=GOVERNOR)
    I1, I2 = dt.parameters["rotor_inertia"]
    dQ1, dQ2 = dt.parameters["rotor_torque_speed_derivative"]
    g, rE = dt.parameters["speed_ratio"], ENGINE["engine_gear_ratio"]
    J = I1 + g * g * I2 + rE**2 * ENGINE["engine_inertia"]
    D = rE**2 * ENGINE["engine_damping"] + dQ1 + g * g * dQ2
    w = np.logspace(-3, 2, 12)
    s = 1j * w
    lag = GOVERNOR["tau1"] * s + 1.0
    H1 = -s * lag / ((J * s * s + D * s) * lag
                     + rE * ENGINE["throttle_torque"] * (GOVERNOR["Kp"] * s + GOVERNOR["KI"]))
    got = dt.frequency_response(w)
    speed = dt.outputs.index("rotor_speed")
    np.testing.assert_allclose(got[:, speed, dt.inputs.index("Q1_load")], H1, rtol=1e-10)
    np.testing.assert_allclose(got[:, speed, dt.inputs.index("Q2_load")], g * H1, rtol=1e-10)


def test_governor_holds_the_rotor_speed(trimmed):
    dt = rc.drive_train(trimmed, **ENGINE, governor=GOVERNOR)
    assert np.all(dt.eigenvalues().real < 0)
    steady = dt.steady_state({"Q1_load": 1000.0})
    assert abs(steady["rotor_speed"]) < 1e-12
    assert steady["governor"] == pytest.approx(1000.0 / (77.6 * 300.0), rel=1e-9)
    proportional = rc.drive_train(trimmed, **ENGINE, governor={**GOVERNOR, "KI": 0.0})
    dQ1, dQ2 = proportional.parameters["rotor_torque_speed_derivative"]
    g = proportional.parameters["speed_ratio"]
    D = 77.6**2 * 0.02 + dQ1 + g * g * dQ2
    droop = proportional.steady_state({"Q1_load": 1000.0})["rotor_speed"]
    assert droop == pytest.approx(-1000.0 / (D + 77.6 * 300.0 * GOVERNOR["Kp"]), rel=1e-9)


@pytest.mark.parametrize("kwargs, name", [
    ({"engine_inertia": -1.0}, "engine_inertia"),
    ({"governor": {"input": "fuel"}}, "governor.input"),
    ({"governor": {"input": "throttle", "gain": 1.0}}, "governor"),
    ({"governor": {"input": "collective", "Kp": 0.1}}, "rotor_torque_collective_derivative"),
    ({"engine_gear_ratio": float("nan")}, "engine_gear_ratio"),
])
def test_bad_arguments_name_themselves(trimmed, kwargs, name):
    args = {**ENGINE, **kwargs}
    with pytest.raises(ValueError) as err:
        rc.drive_train(trimmed, **args)
    assert name in str(err.value)


# The drive train in the stability analysis (case section drive_train, enabled) -------------
#
# The model rotor in hover at fixed controls, rotor and inflow quasistatic: the analysis' states
# are the rotor azimuth and the governor's. Its eigenvalues must equal those of rc.drive_train
# built with the same engine and governor, the rotor inertia the analysis uses (its A2, blades
# and the case's rotor_inertia) and the rotor's speed damping dQ/dOmega from two solved rotors
# at +-0.01 % speed (central differences): the blade equations' rotor-speed terms against the
# nonlinear periodic solution, and the two user-level models against each other. Tolerance
# 1e-5 relative: the difference's truncation and the solutions' tolerance (C++:
# tests/cpp/stability/test_drive_system.cpp measures 1e-8 to 1e-6).

DRIVE = {"enabled": True, "rotor_inertia": 0.1, "engine_inertia": 1e-3,
         "engine_gear_ratio": 10.0, "engine_damping": 2e-3, "throttle_torque": 5.0,
         "governor": {"input": "throttle", "Kp": 0.02, "KI": 0.05, "tau1": 0.1}}


def _hover_case(**drive) -> rc.Case:
    c = rc.examples.load("model_rotor")
    c["operating"] = {"advance_ratio": 0.0, "shaft_angle_deg": 0.0}
    c["inflow"] = {"model": "uniform", "kappa_hover": 1.0}
    c["trim"] = {"type": "none"}
    c["stability"] = {"inflow_dynamics": "quasistatic", "quasistatic": ["rotor"],
                      "method": "constant"}
    c["drive_train"] = {**DRIVE, **drive}
    return rc.load_case(c)


def _torque(case: rc.Case, factor: float) -> float:
    # Q = C_Q rho pi R^2 (Omega R)^2 R (rho 1.225 kg/m^3, R 0.832 m: the example's).
    V = 137.0 * factor
    s = rc.solve(rc.load_case(case, {"rotor.tip_speed": V}))
    return s.summary()["CQ"] * 1.225 * np.pi * 0.832**3 * V * V


def test_case_keys_reach_the_core_case():
    core = _hover_case().to_core()
    d = core.drive_train
    assert d.enabled and d.engine_gear_ratio == 10.0 and d.throttle_torque == 5.0
    assert d.governor.input == rc._core.GovernorInput.throttle and d.governor.tau1 == 0.1


def test_stability_drive_train_matches_rc_drive_train():
    case = _hover_case()
    r = rc.stability(case)
    assert r.converged, r.message
    assert r.state_names == ["rotor azimuth", "governor"]
    rho, R, W = 1.225, 0.832, 137.0 / 0.832
    J = r.matrices["A2"][0, 0] * rho * R**5
    h = 1e-4
    dQ = (_torque(case, 1 + h) - _torque(case, 1 - h)) / (2 * h * W)
    dt = rc.drive_train(None, rotor_inertia=[J - 100.0 * DRIVE["engine_inertia"]],
                        rotor_torque_speed_derivative=[dQ],
                        **{k: DRIVE[k] for k in ("engine_inertia", "engine_gear_ratio",
                                                 "engine_damping", "throttle_torque",
                                                 "governor")})
    expected = sorted(dt.eigenvalues(), key=lambda s: (s.real, s.imag))
    got = np.asarray(r.eigenvalues)
    for s in expected:
        nearest = np.min(np.abs(np.concatenate([got, got.conj()]) - s))
        assert nearest < 1e-5 * abs(s), (s, got)
    # The governor's integral action: no neutral azimuth mode is left.
    assert np.all(got.real < 0)


def test_drive_train_defaults_come_from_the_case():
    # rc.drive_train takes the engine and governor from the case's drive_train section.
    class Solved:
        case = _hover_case()
        rotor_names: list[str] = []

        def summary(self):
            return {}

    dt = rc.drive_train(Solved(), rotor_inertia=[0.3])
    explicit = rc.drive_train(None, rotor_inertia=[0.3],
                              **{k: DRIVE[k] for k in ("engine_inertia", "engine_gear_ratio",
                                                       "engine_damping", "throttle_torque",
                                                       "governor")})
    np.testing.assert_allclose(dt.A, explicit.A, rtol=0, atol=0)


@pytest.mark.parametrize("override, key", [
    ({"drive_train.governor.input": "fuel"}, "drive_train.governor.input"),
    ({"drive_train.throttle_torque": 0.0}, "drive_train.throttle_torque"),
    ({"drive_train.engine_shaft_stiffness": 1e3, "drive_train.engine_inertia": 0.0},
     "drive_train.engine_inertia"),
    ({"drive_train.governor.tau1": -1.0}, "drive_train.governor.tau1"),
    ({"support": {"degrees_of_freedom": ["yaw"], "mass": {"yaw": 1.0}}},
     "drive_train.enabled"),
])
def test_bad_drive_train_keys_are_named(override, key):
    with pytest.raises((ValueError, KeyError)) as err:
        rc.stability(rc.load_case(_hover_case(), override))
    assert key in str(err.value)
