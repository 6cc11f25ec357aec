"""The airframe's vibration coupled with the rotors (issue 16, must-show 5, second part; seed
Part II section 2.1 and Fig. 1): ``airframe.modes`` in the case, the hub motion fed back into the
rotors (``rotors[].installation.vibration_feedback``: none, own, all) and the mast-bending pitch
K_MC, K_MS, solved inside the free-flight trim.

Asserted:
- with the hubs held (feedback none) the trim's vibration is the post-process
  ``rc.airframe_vibration(s, modes)`` of the same loads (1e-9: the same formula, two codes) and
  the trim itself is unchanged by the modes (bitwise: the rotors never see them);
- fed back, the solution is a fixed point: the hub motion each rotor saw is the modes' motion
  at its hub from the final loads (1e-5 relative: the iteration stops at 1e-6 change of the
  modal amplitudes), the trim still converges, and the rotor's N/rev hub loads change by a
  measured amount (printed; the closing note quotes it);
- on the tandem (same speed, front counterclockwise, rear clockwise) the cross-coupling: with
  `all` each hub moves with both rotors' parts, with `own` only with its own; the two differ;
- the mast-bending pitch is -q (K_MC, K_MS) and changes the loads;
- bad modal data and feedback without modes name the key.
The rotor's response to a prescribed hub motion is checked against the linear flap equation in
tests/cpp/rotor/test_hub_vibration.cpp.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import rotorcraft as rc

SPEED = 40.0
MODES = [
    {"name": "vertical bending", "frequency_hz": 19.0, "generalized_mass_kg": 400.0,
     "damping_ratio": 0.02,
     "hub_shapes": [{"rotor": "main", "shape": [0.05, 0.02, 1.0, 0.01, 0.15, 0.0]},
                    {"rotor": "tail", "shape": [0.0, 0.3, -1.4, 0.0, 0.0, 0.0]}],
     "point_shapes": [{"point": "pilot", "shape": [0.0, 0.0, 0.8]}]},
    {"name": "lateral bending", "frequency_hz": 16.0, "generalized_mass_kg": 600.0,
     "damping_ratio": 0.03,
     "hub_shapes": [{"rotor": "main", "shape": [0.0, 1.0, 0.0, 0.2, 0.0, 0.02]}],
     "point_shapes": [{"point": "pilot", "shape": [0.0, 0.5, 0.0]},
                      {"point": "cabin", "shape": [0.0, 0.7, 0.1]}]},
]


def _uh60(feedback=None, modes=MODES, **main_shape):
    d = copy.deepcopy(rc.examples.load("uh60a"))
    d["operating"] = dict(d.get("operating", {}), speed=SPEED)
    d.setdefault("airframe", {})
    if modes is not None:
        d["airframe"]["modes"] = copy.deepcopy(modes)
        for key, value in main_shape.items():
            d["airframe"]["modes"][0]["hub_shapes"][0][key] = value
    if feedback:
        d["rotors"][0]["installation"]["vibration_feedback"] = feedback
    return rc.load_case(d)


@pytest.fixture(scope="module")
def held():
    s = rc.trim(_uh60(), progress=False)
    assert s.converged, s.message
    return s


@pytest.fixture(scope="module")
def fed_back():
    s = rc.trim(_uh60("own"), progress=False)
    assert s.converged, s.message
    return s


def _hub_4p(s, rotor="main"):
    return {r.rotor: np.asarray(r.hub_loads)[0] for r in s._core.vibration}[rotor]


def test_held_hubs_give_the_post_process_and_leave_the_trim_alone(held):
    plain = rc.trim(_uh60(modes=None), progress=False)
    assert plain.converged
    assert held.summary()["power_W"] == plain.summary()["power_W"]
    assert held.summary()["pitch_attitude_deg"] == plain.summary()["pitch_attitude_deg"]
    got = rc.airframe_vibration(held)               # the trim's, from the case's modes
    ref = rc.airframe_vibration(held, MODES)        # the post-process of the same loads
    np.testing.assert_array_equal(got.harmonic_numbers, ref.harmonic_numbers)
    scale = np.abs(ref.modal).max()
    assert scale > 0
    assert np.abs(got.modal - ref.modal).max() < 1e-9 * scale
    for point in ("pilot", "cabin"):
        a, b = got.acceleration[point], ref.acceleration[point]
        assert np.abs(a - b).max() < 1e-9 * np.abs(b).max()
    v = {r.rotor: r for r in held._core.vibration}["main"]
    assert np.abs(np.asarray(v.hub_motion)).max() == 0.0  # held: the rotor saw no motion


def test_fed_back_hub_motion_is_a_fixed_point_and_changes_the_loads(held, fed_back):
    v = {r.rotor: r for r in fed_back._core.vibration}["main"]
    modal = np.asarray(v.modal)                      # harmonics x modes, from the final loads
    shapes = np.array([MODES[0]["hub_shapes"][0]["shape"], MODES[1]["hub_shapes"][0]["shape"]])
    expected = modal @ shapes                        # the modes' motion at the main hub
    seen = np.asarray(v.hub_motion)
    assert np.abs(seen - expected).max() < 1e-5 * np.abs(expected).max()
    assert fed_back._core.vibration_passes >= 2
    a, b = _hub_4p(held), _hub_4p(fed_back)
    change = np.abs(b - a) / np.abs(a).max()
    print("main rotor 4/rev hub loads [Fx Fy Fz Mx My Mz] held:", np.round(np.abs(a), 1))
    print("  fed back:", np.round(np.abs(b), 1), " change / max:", np.round(change, 4))
    assert change.max() > 1e-3  # a 19 Hz mode near 4/rev (17.2 Hz) moves the hub measurably
    g_held = np.abs(rc.airframe_vibration(held).acceleration_g["pilot"][0])
    g_fed = np.abs(rc.airframe_vibration(fed_back).acceleration_g["pilot"][0])
    print("pilot 4/rev g held:", np.round(g_held, 4), " fed back:", np.round(g_fed, 4))
    assert not np.allclose(g_held, g_fed, rtol=1e-3)
    # The trim's equilibrium holds with the coupled loads.
    assert max(abs(r) for r in fed_back.residuals().values()) < 1e-4


def test_mast_bending_pitch(fed_back):
    s = rc.trim(_uh60("own", K_MC=0.02, K_MS=-0.01), progress=False)
    assert s.converged, s.message
    v = {r.rotor: r for r in s._core.vibration}["main"]
    q = np.asarray(v.modal)[:, 0]
    # The pitch the rotor saw is from the modal amplitudes of the motion it was given (the
    # fixed point's last pass): equal to the final amplitudes to the iteration's tolerance.
    np.testing.assert_allclose(np.asarray(v.mast_pitch)[:, 0], -0.02 * q,
                               atol=1e-5 * np.abs(q).max())
    np.testing.assert_allclose(np.asarray(v.mast_pitch)[:, 1], 0.01 * q,
                               atol=1e-5 * np.abs(q).max())
    assert np.abs(_hub_4p(s) - _hub_4p(fed_back)).max() > 1e-3 * np.abs(_hub_4p(fed_back)).max()


TANDEM_MODES = [
    {"name": "fuselage pitch bending", "frequency_hz": 14.0, "generalized_mass_kg": 800.0,
     "damping_ratio": 0.02,
     "hub_shapes": [{"rotor": "front", "shape": [0.0, 0.0, 1.0, 0.0, 0.1, 0.0]},
                    {"rotor": "rear", "shape": [0.0, 0.0, -0.8, 0.0, 0.1, 0.0]}],
     "point_shapes": [{"point": "cockpit", "shape": [0.0, 0.0, 1.2]}]}]


def _tandem(feedback, rear_offset_deg=0.0):
    d = copy.deepcopy(rc.examples.load("tandem"))
    d["rotors"][1]["installation"]["azimuth_offset_deg"] = rear_offset_deg
    d["operating"] = dict(d.get("operating", {}), speed=30.0)
    d.setdefault("airframe", {})["modes"] = copy.deepcopy(TANDEM_MODES)
    for r in d["rotors"]:
        r["installation"]["vibration_feedback"] = feedback
    return rc.trim(rc.load_case(d), progress=False)


def test_tandem_cross_coupling_on_and_off():
    own, both = _tandem("own"), _tandem("all")
    assert own.converged, own.message
    assert both.converged, both.message
    shape = {"front": np.array([0.0, 0.0, 1.0, 0.0, 0.1, 0.0]),
             "rear": np.array([0.0, 0.0, -0.8, 0.0, 0.1, 0.0])}
    for s, cross in ((own, False), (both, True)):
        v = {r.rotor: r for r in s._core.vibration}
        total = sum(np.asarray(v[n].modal)[:, 0] for n in v)
        for name in ("front", "rear"):
            q = total if cross else np.asarray(v[name].modal)[:, 0]
            expected = np.outer(q, shape[name])
            seen = np.asarray(v[name].hub_motion)
            assert np.abs(seen - expected).max() < 1e-5 * np.abs(expected).max(), name
    a = {r.rotor: np.asarray(r.hub_loads)[0] for r in own._core.vibration}
    b = {r.rotor: np.asarray(r.hub_loads)[0] for r in both._core.vibration}
    for name in ("front", "rear"):
        change = np.abs(b[name] - a[name]).max() / np.abs(a[name]).max()
        print(f"tandem {name} 4/rev hub loads, cross-coupling on vs off: {change:.4f}")
        assert change > 1e-4
    g_own = np.abs(rc.airframe_vibration(own).acceleration_g["cockpit"][0, 2])
    g_all = np.abs(rc.airframe_vibration(both).acceleration_g["cockpit"][0, 2])
    print(f"tandem cockpit 4/rev vertical: own {g_own:.4f} g, all {g_all:.4f} g")


def test_azimuth_offset_phases_the_hub_loads():
    # The rear rotor's reference blade 45 deg ahead: with the hubs held its own solution is the
    # same, and its 4/rev loads in the aircraft's time carry e^{i 4 45 deg} = -1 (1e-12); the
    # post-process agrees with the trim's vibration (1e-9).
    zero, shifted = _tandem("none"), _tandem("none", rear_offset_deg=45.0)
    assert zero.converged and shifted.converged
    a = {r.rotor: np.asarray(r.hub_loads) for r in zero._core.vibration}["rear"]
    b = {r.rotor: np.asarray(r.hub_loads) for r in shifted._core.vibration}["rear"]
    n = np.asarray({r.rotor: r for r in zero._core.vibration}["rear"].harmonics)
    expected = a * np.exp(1j * n * math.radians(45.0))[:, None]
    assert np.abs(b - expected).max() < 1e-12 * np.abs(a).max() + 1e-9
    v_case = rc.airframe_vibration(shifted)
    ref = rc.airframe_vibration(shifted, TANDEM_MODES)
    assert np.abs(v_case.acceleration["cockpit"] - ref.acceleration["cockpit"]).max() < (
        1e-9 * np.abs(ref.acceleration["cockpit"]).max())


@pytest.mark.parametrize("edit, key", [
    (lambda m: m[0]["hub_shapes"][0].update(rotor="nose"), "airframe.modes[0].hub_shapes[0].rotor"),
    (lambda m: m[0]["hub_shapes"][0].update(shape=[0.0, 1.0]),
     "airframe.modes[0].hub_shapes[0].shape"),
    (lambda m: m[1]["point_shapes"][0].update(shape=[0.0, 1.0, float("nan")]),
     "airframe.modes[1].point_shapes[0].shape"),
    (lambda m: m[1].update(frequency_hz=-3.0), "airframe.modes[1].frequency_hz"),
])
def test_bad_modal_data_names_the_key(edit, key):
    modes = copy.deepcopy(MODES)
    edit(modes)
    with pytest.raises(Exception, match=key.replace("[", r"\[").replace("]", r"\]").replace(".", r"\.")):
        rc.trim(_uh60(modes=modes), progress=False)


def test_feedback_without_modes_names_the_key():
    with pytest.raises(Exception, match=r"rotors\[0\]\.installation\.vibration_feedback"):
        rc.trim(_uh60("own", modes=None), progress=False)
