"""Blade modes of an elastic blade (seed Part I section 2.3): ``modes`` for one rotor speed and
collective, ``fan_plot`` for a sweep of rotor speed.

The case needs ``rotor.blade.structure`` (the section table) and may set ``rotor.blade.modes``
(how many modes) and the hub's root restraint (``rotor.hub``). Frequencies come from the C++
modified-Galerkin solution (``core/structure/modes.hpp``); see docs/theory/blade-modes.md.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _core
from .analysis import _as_case
from .case import CaseError, CaseSource

__all__ = ["BladeModes", "FanPlot", "fan_plot", "modes"]


@dataclass(frozen=True)
class BladeModes:
    """Modes at one rotor speed and collective. Bending: coupled flap-lag, ascending frequency,
    each normalised to unit tip deflection (the larger tip component is +1); ``flap`` is the
    out-of-plane deflection w (up), ``lag`` the in-plane v (lead), both (points, modes) over
    ``r_over_R``. ``kind`` says which component dominates each mode at the tip. Torsion:
    nonrotating, unit tip rotation."""

    rotor_speed: float  # rad/s
    collective_deg: float
    frequencies_per_rev: np.ndarray  # bending, omega / Omega (NaN at Omega = 0)
    frequencies_hz: np.ndarray  # bending
    kind: tuple[str, ...]  # "flap" or "lag" per bending mode
    r_over_R: np.ndarray
    flap: np.ndarray
    lag: np.ndarray
    torsion_frequencies_per_rev: np.ndarray
    torsion_frequencies_hz: np.ndarray
    torsion_r_over_R: np.ndarray
    torsion: np.ndarray  # (points, modes)


def _modes(core: Any, radius: float, rotor_speed: float, collective_deg: float) -> BladeModes:
    try:
        m = _core.case_modes(core, rotor_speed, math.radians(collective_deg))
    except ValueError as exc:
        message = str(exc)
        raise CaseError(message, message.split(":", 1)[0]) from None
    b, t = m.bending, m.torsion
    flap, lag = np.array(b.flap), np.array(b.lag)
    kind = tuple("flap" if abs(flap[-1, j]) >= abs(lag[-1, j]) else "lag"
                 for j in range(flap.shape[1]))
    omega = np.array(b.omega)
    t_omega = np.array(t.omega)
    per_rev = omega / m.rotor_speed if m.rotor_speed > 0 else np.full_like(omega, np.nan)
    t_per_rev = t_omega / m.rotor_speed if m.rotor_speed > 0 else np.full_like(t_omega, np.nan)
    return BladeModes(
        rotor_speed=m.rotor_speed, collective_deg=math.degrees(m.collective),
        frequencies_per_rev=per_rev, frequencies_hz=omega / (2 * math.pi), kind=kind,
        r_over_R=np.array(b.r) / radius, flap=flap, lag=lag,
        torsion_frequencies_per_rev=t_per_rev, torsion_frequencies_hz=t_omega / (2 * math.pi),
        torsion_r_over_R=np.array(t.r) / radius if t.r.size else np.zeros(0),
        torsion=np.array(t.theta))


def _modes_collective(core: Any) -> float:
    """rotor.blade.modes.collective_deg, else controls.collective_deg."""
    value = core.rotor.blade.modes.collective_deg
    return core.controls.collective_deg if math.isnan(value) else value


def modes(case: CaseSource, rotor_speed: float | None = None,
          collective_deg: float | None = None) -> BladeModes:
    """The blade modes of ``case`` at ``rotor_speed`` (rad/s; None: the case's) and
    ``collective_deg`` (None: ``controls.collective_deg``)."""
    c = _as_case(case, None)
    core = c.to_core()
    speed = core_speed = _core.case_rotor_speed(core)
    if rotor_speed is not None:
        speed = float(rotor_speed)
        if not (math.isfinite(speed) and speed >= 0):
            raise CaseError(f"rotor_speed: got {rotor_speed!r}; expected a rotor speed >= 0 "
                            "rad/s", "rotor_speed")
    theta = _modes_collective(core) if collective_deg is None else float(collective_deg)
    del core_speed
    return _modes(core, core.rotor.radius, speed, theta)


def _labels(kind: tuple[str, ...]) -> tuple[str, ...]:
    """'flap 1', 'lag 1', 'flap 2', ...: each mode numbered within its kind."""
    seen: dict[str, int] = {}
    out = []
    for k in kind:
        seen[k] = seen.get(k, 0) + 1
        out.append(f"{k} {seen[k]}")
    return tuple(out)


@dataclass(frozen=True)
class FanPlot:
    """Frequencies against rotor speed: ``rotor_speed_fraction`` (of the case's speed),
    ``frequencies_per_rev_nominal`` (omega / Omega_nominal: the usual fan-plot axis, with the
    per-rev lines n Omega / Omega_nominal), ``frequencies_hz``, and ``kind`` per mode at the
    nominal speed (sorted by frequency at each speed: where two modes veer, a curve changes
    kind along the sweep). Bending modes first, then torsion."""

    nominal_rotor_speed: float
    rotor_speed_fraction: np.ndarray  # (S,)
    frequencies_hz: np.ndarray  # (S, modes)
    frequencies_per_rev_nominal: np.ndarray  # (S, modes)
    labels: tuple[str, ...]

    def plot(self, ax: Any = None, harmonics: int = 6) -> Any:
        """Draws the fan plot (matplotlib): modes vs rotor speed with the 1..harmonics per-rev
        lines. Returns the axes."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6, 5))
        x = self.rotor_speed_fraction
        for n in range(1, harmonics + 1):
            ax.plot(x, n * x, color="0.8", lw=0.8)
            ax.annotate(f"{n}/rev", (x[-1], n * x[-1]), fontsize=7, color="0.5")
        for j, label in enumerate(self.labels):
            ax.plot(x, self.frequencies_per_rev_nominal[:, j], lw=1.6, label=label)
        ax.set_xlabel("rotor speed / nominal")
        ax.set_ylabel("frequency / nominal rotor speed (per rev)")
        ax.legend(fontsize=7)
        return ax


def fan_plot(case: CaseSource, rotor_speed_fractions: Sequence[float] = tuple(np.linspace(0, 1.2, 13)),
             collective_deg: float | None = None) -> FanPlot:
    """Sweeps the rotor speed (fractions of the case's) and returns the frequencies."""
    c = _as_case(case, None)
    core = c.to_core()
    nominal = _core.case_rotor_speed(core)
    theta = _modes_collective(core) if collective_deg is None else float(collective_deg)
    fractions = np.asarray(rotor_speed_fractions, dtype=float)
    if fractions.ndim != 1 or fractions.size < 1 or np.any(fractions < 0) or \
            not np.all(np.isfinite(fractions)):
        raise CaseError(f"rotor_speed_fractions: got {rotor_speed_fractions!r}; expected a list "
                        "of fractions >= 0 of the case's rotor speed", "rotor_speed_fractions")
    rows = []
    for f in fractions:
        m = _modes(core, core.rotor.radius, f * nominal, theta)
        rows.append(np.concatenate([m.frequencies_hz, m.torsion_frequencies_hz]))
    # Labels from the modes at the nominal speed (the kind of a mode can change along the sweep
    # where two modes veer).
    at_nominal = _modes(core, core.rotor.radius, nominal, theta)
    labels = _labels(at_nominal.kind) + tuple(
        f"torsion {i + 1}" for i in range(at_nominal.torsion_frequencies_hz.size))
    hz = np.array(rows)
    return FanPlot(nominal_rotor_speed=nominal, rotor_speed_fraction=fractions,
                   frequencies_hz=hz, frequencies_per_rev_nominal=hz * 2 * math.pi / nominal,
                   labels=labels)
