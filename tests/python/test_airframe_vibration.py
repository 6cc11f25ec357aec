"""Airframe vibration from the rotors' N/rev hub loads (issue 16, must-show 5, first part; seed
Part II section 2.1, Fig. 1): ``rc.airframe_vibration`` on the trimmed UH-60A-like example.

Asserted:
- one elastic mode: the vibratory acceleration at a point equals the response of the modal
  equation M (q'' + 2 zeta omega_k q' + omega_k^2 q) = Q(t) integrated in time (RK4, from rest
  until periodic), forced by the main rotor's hub-load time history over azimuth (not its
  harmonics), turned to body axes here, and its 4/rev component taken by a discrete Fourier
  transform of the last revolution (1e-4 relative: the integration's error at 96 steps per
  period of the 4/rev response, and the decay of the start transient);
- only the harmonics the hub transmits (multiples of the blade number) appear;
- two modes superpose;
- bad modal data names the key.
The hub motion fed back into the rotors (cross-coupling) is test_airframe_vibration_coupling.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotorcraft as rc

MODE = {"name": "vertical bending", "frequency_hz": 15.0, "generalized_mass_kg": 500.0,
        "damping_ratio": 0.03, "hub_shapes": {"main": [0.1, 0.05, 1.0, 0.02, 0.3, 0.01]},
        "point_shapes": {"pilot": [0.0, 0.1, 0.8]}}


@pytest.fixture(scope="module")
def trimmed():
    s = rc.trim(rc.load_case(rc.examples.load("uh60a"), overrides={"operating.speed": 40.0}),
                progress=False)
    assert s.converged, s.message
    return s


def _hub_load_history(s):
    """The main rotor's hub loads on the airframe over one revolution, body axes, SI,
    (J, 6), from the solution's time history."""
    data = rc.examples.load("uh60a")["rotors"][0]
    R, tip = data["radius"], data["tip_speed"]
    Fs = 1.225 * math.pi * R * R * tip * tip
    tilt = math.radians(data["installation"]["shaft_tilt_deg"])
    ct, st = math.cos(tilt), math.sin(tilt)
    S = np.array([[-ct, 0.0, st], [0.0, 1.0, 0.0], [-st, 0.0, -ct]])  # body -> shaft
    h = np.asarray(s.rotors["main"].hub.history)  # CH, CY, CT, CMx, CMy, CQ (counterclockwise)
    F = Fs * h[:, 0:3]
    M = Fs * R * np.stack([h[:, 3], h[:, 4], -h[:, 5]], axis=1)
    return np.concatenate([F @ S, M @ S], axis=1), tip / R


def test_one_mode_matches_the_time_integrated_modal_equation(trimmed):
    v = rc.airframe_vibration(trimmed, [MODE])
    loads, omega = _hub_load_history(trimmed)
    assert v.omega == pytest.approx(omega, rel=1e-12)
    J = loads.shape[0]
    phi = np.array(MODE["hub_shapes"]["main"])
    Q_samples = loads @ phi
    # Q(psi) as the trigonometric interpolant of the J samples (all harmonics the history has).
    Qhat = np.fft.rfft(Q_samples) / J

    def Q(psi):
        k = np.arange(len(Qhat))
        weights = np.where((k == 0) | ((J % 2 == 0) & (k == J // 2)), 1.0, 2.0)
        return float(np.real(np.sum(weights * Qhat * np.exp(1j * k * psi))))

    wk = 2 * math.pi * MODE["frequency_hz"]
    M, zeta = MODE["generalized_mass_kg"], MODE["damping_ratio"]

    def f(t, y):
        return np.array([y[1], Q(omega * t) / M - 2 * zeta * wk * y[1] - wk * wk * y[0]])

    steps = 384  # per revolution: 96 per 4/rev period
    dt = 2 * math.pi / omega / steps
    y = np.zeros(2)
    t = 0.0
    revolutions = 60  # the transient decays as exp(-zeta omega_k t): e^-60 after 60 revs
    accel = []
    for r in range(revolutions):
        for _ in range(steps):
            k1 = f(t, y)
            k2 = f(t + dt / 2, y + dt / 2 * k1)
            k3 = f(t + dt / 2, y + dt / 2 * k2)
            k4 = f(t + dt, y + dt * k3)
            y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            t += dt
            if r == revolutions - 1:
                accel.append(f(t, y)[1])
    accel = np.array(accel)  # q'' over the last revolution, psi = omega t from 0 (mod 2 pi)
    psi = omega * (np.arange(1, steps + 1) * dt)
    q4 = 2.0 / steps * np.sum(accel * np.exp(-1j * 4 * psi))  # Re(q4 e^{4 i psi})
    point = np.array(MODE["point_shapes"]["pilot"])
    j = list(v.harmonic_numbers).index(4)
    np.testing.assert_allclose(v.acceleration["pilot"][j], q4 * point, rtol=1e-4,
                               atol=1e-6 * abs(q4))
    assert list(v.harmonic_numbers) == [n for n in v.harmonic_numbers if n % 4 == 0]


def test_modes_superpose(trimmed):
    other = {**MODE, "frequency_hz": 25.0, "point_shapes": {"pilot": [0.2, 0.0, -0.3]}}
    both = rc.airframe_vibration(trimmed, [MODE, other]).acceleration["pilot"]
    a = rc.airframe_vibration(trimmed, [MODE]).acceleration["pilot"]
    b = rc.airframe_vibration(trimmed, [other]).acceleration["pilot"]
    np.testing.assert_allclose(both, a + b, rtol=1e-12)


@pytest.mark.parametrize("change, key", [
    ({"frequency_hz": -1.0}, "modes[0].frequency_hz"),
    ({"generalized_mass_kg": 0.0}, "modes[0].generalized_mass_kg"),
    ({"damping_ratio": 1.5}, "modes[0].damping_ratio"),
    ({"hub_shapes": {"main": [1.0, 2.0]}}, "modes[0].hub_shapes.main"),
    ({"hub_shapes": {"nose": [0.0] * 6}}, "modes[0].hub_shapes"),
])
def test_bad_modal_data_names_the_key(trimmed, change, key):
    with pytest.raises(ValueError) as err:
        rc.airframe_vibration(trimmed, [{**MODE, **change}])
    assert key in str(err.value)
