"""Airframe vibration from the rotors' N/rev hub loads (seed Part II section 2.1 and Fig. 1: the
hub reactions at the harmonics the hub transmits excite the airframe's elastic modes).

``airframe_vibration(solution, modes, points)`` takes a trimmed aircraft (or a rotor) solution
and the airframe's elastic modes as modal data (frequency, generalised mass, damping ratio, and
the mode shapes at the hubs and at the points of interest) and returns the vibratory
acceleration at each point by harmonic. The rotors are not re-solved with the hub motion here
(the response is that of the airframe to the rotors' loads with the hubs fixed: no
cross-coupling; docs/theory/airframe-vibration.md)::

    modes = [{"name": "1st vertical bending", "frequency_hz": 7.0,
              "generalized_mass_kg": 2000.0, "damping_ratio": 0.02,
              "hub_shapes": {"main": [0, 0, 1.0, 0, 0.05, 0], "tail": [0, 0, -1.4, 0, 0, 0]},
              "point_shapes": {"pilot seat": [0, 0, 0.6]}}]
    v = rc.airframe_vibration(s, modes)
    v.acceleration_g["pilot seat"]   # (harmonics, 3) complex, g, body axes x, y, z

Conventions: body axes (x forward, y right, z down); a hub shape is the hub's modal
displacement [x, y, z (m), roll, pitch, yaw (rad)] per unit of the modal coordinate, a point
shape its displacement [x, y, z] (m); the hub loads are the rotor's force and moment on the
airframe at the hub. Harmonic n has the time dependence Re(a e^{i n Omega t}) with Omega the
rotor's speed and t the aircraft's time; the reference blade's azimuth is Omega t plus the
rotor's ``installation.azimuth_offset_deg`` (psi = 0 aft).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["AirframeVibration", "airframe_vibration", "hub_load_harmonics"]

G0 = 9.80665


@dataclass
class AirframeVibration:
    """The response by harmonic: ``harmonic_numbers`` (per rev of ``rotor``), ``modal``
    (harmonics x modes, complex modal coordinates), ``acceleration`` (point -> (harmonics, 3)
    complex, m/s^2) and ``acceleration_g`` (the same in g)."""

    rotor: str
    harmonic_numbers: np.ndarray
    omega: float
    modal: np.ndarray
    acceleration: dict[str, np.ndarray]

    @property
    def acceleration_g(self) -> dict[str, np.ndarray]:
        return {k: v / G0 for k, v in self.acceleration.items()}


def hub_load_harmonics(solution: Any, rotor: str) -> tuple[np.ndarray, np.ndarray]:
    """The rotor's hub loads on the airframe at its transmitted harmonics, body axes, SI:
    (harmonic numbers, complex (harmonics, 6) array [Fx, Fy, Fz, Mx, My, Mz] about the hub),
    the loads Re(F e^{i n Omega t}) (the rotor's azimuth psi = Omega t + its
    installation.azimuth_offset_deg)."""
    loads = {r.name: r for r in solution._core.rotor_loads}
    if rotor not in loads:
        raise ValueError(f"rotor: got {rotor!r}; expected one of {sorted(loads)}")
    rl = loads[rotor]
    hub = solution.rotors[rotor].hub
    S = np.asarray(rl.shaft_from_body)
    m, Fs, R = float(rl.mirror), float(rl.force_scale), float(rl.radius)
    cols = list(hub.columns)  # CH, CY, CT, CMx, CMy, CQ in the rotor's analysis frame
    # e^{i n psi} form: c cos + s sin = Re((c - i s) e^{i n psi}); psi = Omega t + the rotor's
    # azimuth offset, so in the aircraft's time the amplitude carries e^{i n offset}.
    numbers = np.asarray(hub.harmonic_numbers)
    coeff = (np.asarray(hub.harmonics_cos) - 1j * np.asarray(hub.harmonics_sin)) * np.exp(
        1j * numbers * float(rl.azimuth_offset))[:, None]
    col = {name: coeff[:, cols.index(name)] for name in ("CH", "CY", "CT", "CMx", "CMy", "CQ")}
    # The hub history is in the aircraft's shaft axes already (y to the right for either sense
    # of rotation); CQ is the torque, about -z for a counterclockwise rotor, +z for clockwise.
    F_shaft = np.stack([Fs * col["CH"], Fs * col["CY"], Fs * col["CT"]], axis=1)
    M_shaft = np.stack([Fs * R * col["CMx"], Fs * R * col["CMy"], -m * Fs * R * col["CQ"]],
                       axis=1)
    out = np.concatenate([F_shaft @ S, M_shaft @ S], axis=1)  # S^T v per row: v @ S
    return np.asarray(hub.harmonic_numbers), out


def _vector(value: Any, n: int, what: str) -> np.ndarray:
    a = np.asarray(value, float)
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{what}: got {value!r}; expected {n} finite numbers")
    return a


def _case_form(mode: Mapping[str, Any]) -> dict[str, Any]:
    """A mode given with the case file's lists (``hub_shapes: [{rotor, shape}]``,
    ``point_shapes: [{point, shape}]``) in the mapping form used here."""
    out = dict(mode)
    for key, name in (("hub_shapes", "rotor"), ("point_shapes", "point")):
        value = mode.get(key, {})
        if isinstance(value, Sequence) and not isinstance(value, (str, bytes)):
            out[key] = {e[name]: e["shape"] for e in value}
    return out


def _from_solution(solution: Any, rotor: str, harmonics: Sequence[int] | None
                   ) -> AirframeVibration:
    """The vibration the aircraft's periodic solution computed with the case's
    ``airframe.modes`` (consistent with the hub motion fed back into the rotors): the parts of
    every rotor turning at ``rotor``'s speed, summed at ``rotor``'s harmonic numbers."""
    responses = {r.rotor: r for r in solution._core.vibration}
    ref = responses[rotor]
    numbers = np.asarray([int(n) for n in np.asarray(ref.harmonics)
                          if harmonics is None or n in harmonics], int)
    modal = np.zeros((len(numbers), np.asarray(ref.modal).shape[1]), complex)
    acceleration: dict[str, np.ndarray] = {}
    for r in responses.values():
        if abs(r.omega - ref.omega) > 1e-9 * ref.omega:
            continue
        row = {int(n): i for i, n in enumerate(np.asarray(r.harmonics))}
        pick = [(j, row[int(n)]) for j, n in enumerate(numbers) if int(n) in row]
        r_modal = np.asarray(r.modal)
        for j, i in pick:
            modal[j] += r_modal[i]
        for point, acc in zip(r.points, r.point_acceleration):
            a = acceleration.setdefault(point, np.zeros((len(numbers), 3), complex))
            acc = np.asarray(acc)
            for j, i in pick:
                a[j] += acc[i]
    return AirframeVibration(rotor, numbers, float(ref.omega), modal, acceleration)


def airframe_vibration(solution: Any, modes: Sequence[Mapping[str, Any]] | None = None, *,
                       rotor: str | None = None, omega: float | None = None,
                       harmonics: Sequence[int] | None = None) -> AirframeVibration:
    """The airframe's vibratory response to the rotors' hub loads at the harmonics of
    ``rotor`` (default: the first rotor; the other rotors' loads enter at the same harmonic
    numbers of their own speed only if it equals this one's, so give ``rotor`` per source).

    Args:
        solution: a trimmed ``AircraftSolution``.
        modes: the elastic modes, each ``{"frequency_hz", "generalized_mass_kg",
            "damping_ratio", "hub_shapes": {rotor: [6]}, "point_shapes": {point: [3]}}`` (a
            rotor not in ``hub_shapes`` does not excite the mode; ``name`` optional; the case
            file's list form ``hub_shapes: [{rotor, shape}]`` is accepted too). None: the
            case's ``airframe.modes`` as the trim solved them, with the hub motion fed back
            into the rotors that ask for it (``installation.vibration_feedback``).
        rotor: the rotor whose harmonics (multiples of its blade number) are computed; its
            loads and those of every rotor with the same speed excite the modes.
        omega: the rotor speed in rad/s (default: from the solution).
        harmonics: the harmonic numbers to keep (default: all the solution has, 0 left out).

    Returns:
        AirframeVibration.
    """
    names = list(solution.rotor_names)
    rotor = rotor or names[0]
    if rotor not in names:
        raise ValueError(f"rotor: got {rotor!r}; expected one of {names}")
    if modes is None:
        if not list(solution._core.vibration):
            raise ValueError("modes: the case has no airframe.modes; give the elastic modes")
        return _from_solution(solution, rotor, harmonics)
    if not modes:
        raise ValueError("modes: give at least one elastic mode")
    modes = [_case_form(m) for m in modes]
    n_ref, _ = hub_load_harmonics(solution, rotor)
    if omega is None:
        omega = _rotor_speed(solution, rotor)
    if not (isinstance(omega, (int, float)) and math.isfinite(omega) and omega > 0):
        raise ValueError(f"omega: got {omega!r}; expected the rotor speed > 0 in rad/s")
    keep = [i for i, n in enumerate(n_ref) if n > 0 and (harmonics is None or n in harmonics)]
    numbers = np.asarray([int(n_ref[i]) for i in keep])
    # Rotors with the same speed and the same transmitted harmonics add their loads.
    sources = {}
    for name in names:
        if name != rotor and abs(_rotor_speed(solution, name) - omega) > 1e-9 * omega:
            continue
        n, F = hub_load_harmonics(solution, name)
        sources[name] = {int(k): F[i] for i, k in enumerate(n)}
    K = len(modes)
    modal = np.zeros((len(numbers), K), complex)
    acceleration: dict[str, np.ndarray] = {}
    for k, mode in enumerate(modes):
        label = f"modes[{k}]"
        f = float(mode.get("frequency_hz", math.nan))
        M = float(mode.get("generalized_mass_kg", math.nan))
        zeta = float(mode.get("damping_ratio", 0.0))
        if not (math.isfinite(f) and f > 0):
            raise ValueError(f"{label}.frequency_hz: got {mode.get('frequency_hz')!r}; "
                             "expected > 0 (Hz)")
        if not (math.isfinite(M) and M > 0):
            raise ValueError(f"{label}.generalized_mass_kg: got "
                             f"{mode.get('generalized_mass_kg')!r}; expected > 0 (kg)")
        if not (math.isfinite(zeta) and 0 <= zeta < 1):
            raise ValueError(f"{label}.damping_ratio: got {zeta!r}; expected 0 <= value < 1")
        wk = 2 * math.pi * f
        hub_shapes = mode.get("hub_shapes", {})
        for name in hub_shapes:
            if name not in names:
                raise ValueError(f"{label}.hub_shapes: got rotor {name!r}; expected one of "
                                 f"{names}")
        for j, n in enumerate(numbers):
            Q = 0.0 + 0.0j
            for name, shape in hub_shapes.items():
                if name in sources and n in sources[name]:
                    Q += _vector(shape, 6, f"{label}.hub_shapes.{name}") @ sources[name][n]
            w = n * omega
            modal[j, k] = Q / (M * (wk * wk - w * w + 2j * zeta * wk * w))
        for point, shape in mode.get("point_shapes", {}).items():
            phi = _vector(shape, 3, f"{label}.point_shapes.{point}")
            acc = acceleration.setdefault(point, np.zeros((len(numbers), 3), complex))
            acc += (-(numbers * omega) ** 2 * modal[:, k])[:, None] * phi[None, :]
    return AirframeVibration(rotor, numbers, float(omega), modal, acceleration)


def _rotor_speed(solution: Any, name: str) -> float:
    return float({r.name: r for r in solution._core.rotor_loads}[name].omega)
