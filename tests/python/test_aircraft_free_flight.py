"""Free-flight trim of the aircraft (issue 16; seed Part II sections 1.1, 1.2, 2.3).

The UH-60A-like example (python/rotorcraft/examples/uh60a.yaml, sources in
docs/examples/uh60a.md) with uniform inflow. Each test checks a physical identity of the trimmed
state, recomputed here from the reported loads, not from the solver's own residuals:

- equilibrium: the rotors' and components' forces and moments (body axes, about the c.g.) plus
  gravity m g k_E sum to zero within the seed's criterion |F| < eps W, |M| < eps 0.05 W R
  (eps = trim.tolerance = 1e-5), recomputed from the Euler angles;
- a coordinated turn by bank angle: load factor 1 / cos(bank) and turn rate g tan(bank) / V
  (exact relations of a level turn, so the tolerance is the trim tolerance: 1e-4);
- a steady climb: the extra power over level flight is W V_climb within 2 % (the issue's figure;
  the rotor's induced and profile power change a little with the climb, so not exactly), for an
  airframe whose forces do not depend on the attitude (the example's own airframe: see
  CONSTANT_AIRFRAME);
- a power-limited climb: the trim finds the flight-path angle for the available power;
- bad input names its key.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotorcraft as rc

EPS = 1e-5  # trim.tolerance default: the seed's epsilon


def uh60(**overrides):
    base = {"trim.type": "free_flight"}
    base.update(overrides)
    return rc.load_case(rc.examples.load("uh60a"), overrides=base)


def k_earth(pitch: float, roll: float) -> np.ndarray:
    """The earth's down axis in body axes (seed Part II section 1.1)."""
    return np.array([-math.sin(pitch), math.cos(pitch) * math.sin(roll),
                     math.cos(pitch) * math.cos(roll)])


@pytest.fixture(scope="module")
def level():
    return rc.trim(uh60(**{"operating.speed": 40.0}), progress=False)


def test_level_flight_equilibrium_from_the_reported_loads(level):
    s = level
    assert s.converged, s.message
    force = sum(r["force"] for r in s.rotor_loads().values())
    moment = sum(r["moment"] for r in s.rotor_loads().values())
    for c in s.component_loads().values():
        force = force + c["force"]
        moment = moment + c["moment"]
    summary = s.summary()
    W = summary["weight_N"]
    pitch = math.radians(summary["pitch_attitude_deg"])
    roll = math.radians(summary["roll_attitude_deg"])
    force = force + W * k_earth(pitch, roll)
    R = 8.1778  # main rotor radius, the reference length
    assert np.max(np.abs(force)) < EPS * W
    assert np.max(np.abs(moment)) < EPS * 0.05 * W * R
    # The aircraft moves forward, level: its velocity in earth axes is (V, 0, 0).
    C = np.array([[math.cos(pitch), 0, -math.sin(pitch)],
                  [math.sin(roll) * math.sin(pitch), math.cos(roll),
                   math.sin(roll) * math.cos(pitch)],
                  [math.cos(roll) * math.sin(pitch), -math.sin(roll),
                   math.cos(roll) * math.cos(pitch)]])
    np.testing.assert_allclose(C.T @ s.velocity, [40.0, 0.0, 0.0], atol=1e-9)


def test_level_flight_trim_is_that_of_a_single_main_rotor_helicopter(level):
    s = level.summary()
    # The main rotor carries the weight; the tail rotor's thrust balances the main rotor's
    # torque: its power is a few percent of the main rotor's, and the pedal (tail collective)
    # is positive.
    assert s["main.CT_over_sigma"] > 0.05
    assert 0.0 < s["tail.power_W"] < 0.1 * s["main.power_W"]
    assert s["power_W"] == pytest.approx(s["main.power_W"] + s["tail.power_W"])
    tail_moment = level.rotor_loads()["tail"]["moment"][2]
    main_moment = level.rotor_loads()["main"]["moment"][2]
    assert main_moment > 0 > tail_moment  # main rotor torque nose right, tail rotor nose left


def test_coordinated_turn_load_factor_and_turn_rate():
    bank = 30.0
    s = rc.trim(uh60(**{"operating.speed": 40.0, "operating.bank_angle_deg": bank}),
                progress=False)
    assert s.converged, s.message
    summary = s.summary()
    assert summary["load_factor"] == pytest.approx(1.0 / math.cos(math.radians(bank)), rel=1e-4)
    g = 9.80665
    assert math.radians(summary["turn_rate_deg_s"]) == pytest.approx(
        g * math.tan(math.radians(bank)) / 40.0, rel=1e-12)
    # The trimmed roll attitude is near the bank angle (the sideslip and the tail rotor's side
    # force move it by a few degrees).
    assert abs(summary["roll_attitude_deg"] - bank) < 5.0


# An airframe whose forces do not depend on the attitude: the fuselage's parasite drag alone
# (f = 3.255 m^2 at every angle), no lift or pitch moment, the stabilator's minimum drag and no
# lift. The identity (extra power = W V_climb) holds for an airframe like this; with the
# example's airframe the fuselage flies 5.9 deg lower in the climb (pitch 4.1 deg against a
# 7.2 deg flight path), the stabilator's download grows and the rotor's thrust with it (+2.4 %),
# so its induced power rises: measured main rotor +1.022 W V_climb (+0.031 induced, +0.009
# profile, the fuselage drag +0.008 of it), the tail rotor +0.039. That is physics of the
# airframe, reported, not an error of the trim.
CONSTANT_AIRFRAME = {
    "airframe.wing_body.lift_over_q": [0.0] * 17,
    "airframe.wing_body.drag_over_q": [3.255] * 17,
    "airframe.wing_body.pitch_moment_over_q": [0.0] * 17,
    "airframe.horizontal_tail.lift_over_q": [0.0] * 25,
    "airframe.horizontal_tail.drag_over_q": [0.042] * 25,
}


def test_climb_power_is_weight_times_climb_rate():
    # The same speed along the flight path as the level flight (so the same parasite power):
    # a 5 m/s climb at 40 m/s. The main rotor's extra power is the climb work W V_climb within
    # 2 % (the rest: the induced power of the thrust that carries the drag's vertical share,
    # D sin(gamma) = 0.6 % of W); the tail rotor adds the anti-torque power of the larger
    # main-rotor torque, 3-4 % of W V_climb here, which is real extra power of the aircraft
    # and is reported, not hidden.
    climb = 5.0  # m/s
    angle = math.degrees(math.asin(climb / 40.0))
    level = rc.trim(uh60(**{"operating.speed": 40.0, **CONSTANT_AIRFRAME}), progress=False)
    s = rc.trim(uh60(**{"operating.speed": 40.0, "operating.flight_path_angle_deg": angle,
                        **CONSTANT_AIRFRAME}), progress=False)
    assert level.converged, level.message
    assert s.converged, s.message
    a, b = level.summary(), s.summary()
    W = a["weight_N"]
    assert b["main.power_W"] - a["main.power_W"] == pytest.approx(W * climb, rel=0.02)
    tail_share = (b["tail.power_W"] - a["tail.power_W"]) / (W * climb)
    assert 0.0 < tail_share < 0.06
    assert b["power_W"] - a["power_W"] == pytest.approx(W * climb * (1.0 + tail_share), rel=0.02)


def test_power_limited_climb_finds_the_flight_path_angle(level):
    # The available power 3 m/s x W above the level flight's: the trim finds the flight-path
    # angle (the seventh variable) where the power equals it. Checked against an independent
    # trim at that flight-path angle given (six variables): the same power and controls. The
    # climb rate is 3 m/s less what the extra power also buys (the tail rotor's anti-torque
    # share and the induced power of the attitude change, +6.1 % at 5 m/s above): measured
    # 2.85 m/s, bound 3 / 1.08 to 3.
    available = level.summary()["power_W"] + level.summary()["weight_N"] * 3.0
    s = rc.trim(uh60(**{"operating.speed": 40.0, "operating.power_available_W": available}),
                progress=False)
    assert s.converged, s.message
    assert len(s.trim_info.stages) == 2 and "flight-path angle held" in s.trim_info.stages[0]
    summary = s.summary()
    assert summary["power_W"] == pytest.approx(available, rel=1e-4)
    angle = summary["flight_path_angle_deg"]
    climb_rate = 40.0 * math.sin(math.radians(angle))
    assert 3.0 / 1.08 < climb_rate < 3.0
    given = rc.trim(uh60(**{"operating.speed": 40.0, "operating.flight_path_angle_deg": angle}),
                    progress=False).summary()
    assert given["power_W"] == pytest.approx(available, rel=1e-4)
    for key in ("collective_stick_deg", "longitudinal_stick_deg", "pitch_attitude_deg"):
        assert given[key] == pytest.approx(summary[key], abs=1e-3), key


def test_engine_power_and_torques(level):
    # The transmission's efficiency and the engine's gear ratio (seed Part II section 1.3): the
    # engine delivers power / efficiency; its torque is that over r_E Omega_1; each rotor's
    # shaft torque is its power over its speed. A power-limited trim takes the available power
    # as the engine's: at the level flight's engine power it stays level (the flight-path angle
    # within 0.01 deg).
    eta, r_E = 0.95, 80.0
    s = rc.trim(uh60(**{"operating.speed": 40.0, "aircraft.transmission_efficiency": eta,
                        "aircraft.engine_gear_ratio": r_E}), progress=False)
    assert s.converged, s.message
    summary = s.summary()
    assert summary["power_W"] == pytest.approx(level.summary()["power_W"], rel=1e-12)
    assert summary["engine_power_W"] == pytest.approx(summary["power_W"] / eta, rel=1e-12)
    omega = {r.name: r.omega for r in s._core.rotor_loads}
    assert summary["engine_torque_Nm"] == pytest.approx(
        summary["engine_power_W"] / (r_E * omega["main"]), rel=1e-12)
    for name in ("main", "tail"):
        assert summary[f"{name}.shaft_torque_Nm"] == pytest.approx(
            summary[f"{name}.power_W"] / omega[name], rel=1e-12)
    assert "engine_torque_Nm" not in level.summary()  # no gear ratio given
    limited = rc.trim(uh60(**{"operating.speed": 40.0, "aircraft.transmission_efficiency": eta,
                              "operating.power_available_W": summary["engine_power_W"]}),
                      progress=False)
    assert limited.converged, limited.message
    assert abs(limited.summary()["flight_path_angle_deg"]) < 0.01


def test_sideslip_trims_with_a_lateral_velocity():
    s = rc.trim(uh60(**{"operating.speed": 30.0, "operating.sideslip_deg": 5.0}), progress=False)
    assert s.converged, s.message
    v = s.velocity
    assert math.degrees(math.asin(v[1] / np.linalg.norm(v))) == pytest.approx(5.0, abs=0.5)


def test_untrimmed_evaluation_reports_the_residuals_by_equation():
    s = rc.solve(uh60(**{"operating.speed": 40.0}), progress=False)
    r = s.residuals()
    assert set(r) == {"Fx/W", "Fy/W", "Fz/W", "Mx/(0.05 W R)", "My/(0.05 W R)",
                      "Mz/(0.05 W R)"}
    assert max(abs(v) for v in r.values()) > 1e-3  # the initial controls are not a trim


@pytest.mark.parametrize("overrides, key", [
    ({"aircraft.mixing": "matrix", "aircraft.mixing_matrix": [1.0, 0.0, 0.0]},
     "aircraft.mixing_matrix"),
    ({"airframe.wing_body.alpha_deg": [0, -10, 10, 20, 30, 40, 50, 60, 70, 80, 85, 86, 87, 88,
                                       89, 90, 91]}, "airframe.wing_body.alpha_deg"),
    ({"trim.targets": {"CT_over_sigma": 0.08}, "trim.variables": ["collective"]},
     "trim.targets"),
    ({"rotors[1].installation.position": [2.0, 1.0, -1.7], "rotors[1].installation.shaft_cant_deg": 0.0},
     "rotors[1].installation.position"),
    ({"aircraft.mass": None}, "aircraft.mass"),
    ({"aircraft.mass": -1.0}, "aircraft.mass"),
])
def test_bad_configuration_names_the_key(overrides, key):
    with pytest.raises(rc.CaseError) as e:
        rc.trim(uh60(**{"operating.speed": 40.0, **overrides}), progress=False)
    assert key in str(e.value)


@pytest.mark.parametrize("example, overrides", [
    ("uh60a", {"operating.speed": 5.0}),
    ("uh60a", {"operating.speed": 70.0}),
    ("uh60a", {"operating.speed": 40.0, "operating.flight_path_angle_deg": 7.18}),
    ("tandem", {"operating.speed": 40.0}),
    ("tiltrotor", {"aircraft.nacelle_angle_deg": 0.0, "operating.speed": 90.0,
                   "controls.collective_deg": 70.0}),
])
def test_power_split_closes_the_energy_balance(example, overrides):
    # Steady flight: the rotors' propulsive work equals the airframe's parasite work plus the
    # climb work, so the shaft power is the rotors' induced, profile and interference power
    # plus the parasite (-sum F_c . V) and climb (W V sin gamma) power. The rotors' own split
    # and the airframe's forces are computed independently, so this is a check of both: it
    # closes to 0.1-0.3 % measured (the rotors' small in-plane work the split does not name);
    # bound 1 %.
    s = rc.trim(rc.load_case(rc.examples.load(example), overrides=overrides), progress=False)
    assert s.converged, s.message
    summary = s.summary()
    parts = ("induced_power_W", "profile_power_W", "interference_power_W", "parasite_power_W",
             "climb_power_W")
    assert sum(summary[k] for k in parts) == pytest.approx(summary["power_W"], rel=0.01)
    assert abs(summary["power_split_residual_W"]) < 0.01 * summary["power_W"]
    if "flight_path_angle_deg" in overrides:
        assert summary["climb_power_W"] == pytest.approx(
            summary["weight_N"] * 40.0 * math.sin(math.radians(7.18)), rel=1e-9)
