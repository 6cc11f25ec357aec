"""Input shapes for ``rc.transient`` (functions of time in seconds; amplitudes in the input's
units: degrees for controls, m/s for gusts)::

    rc.inputs.step(1.0, start=0.5)
    rc.inputs.doublet(0.5, start=1.0, width=0.5)      # +a for width, then -a for width
    rc.inputs.ramp(2.0, start=0.0, end=1.0)          # 0 to 2 over [start, end], then held
    rc.inputs.frequency_sweep(0.5, 0.1, 2.0, 20.0)   # amplitude, f0, f1 (Hz), duration
    rc.inputs.one_minus_cosine(3.0, start=1.0, length=2.0)  # a discrete gust, a (1 - cos)/2
"""

from __future__ import annotations

import math
from collections.abc import Callable

__all__ = ["step", "doublet", "ramp", "frequency_sweep", "one_minus_cosine"]


def _finite(**values: float) -> None:
    for name, v in values.items():
        if not (isinstance(v, (int, float)) and math.isfinite(v)):
            raise ValueError(f"{name}: got {v!r}; expected a finite number")


def step(amplitude: float, start: float = 0.0) -> Callable[[float], float]:
    """amplitude from `start` on."""
    _finite(amplitude=amplitude, start=start)
    return lambda t: amplitude if t >= start else 0.0


def doublet(amplitude: float, start: float = 0.0, width: float = 1.0) -> Callable[[float], float]:
    """+amplitude for `width` seconds from `start`, then -amplitude for `width`, then 0."""
    _finite(amplitude=amplitude, start=start, width=width)
    if width <= 0:
        raise ValueError(f"width: got {width!r}; expected a positive number of seconds")

    def f(t: float) -> float:
        if start <= t < start + width:
            return amplitude
        if start + width <= t < start + 2 * width:
            return -amplitude
        return 0.0
    return f


def ramp(amplitude: float, start: float = 0.0, end: float = 1.0) -> Callable[[float], float]:
    """Linear from 0 at `start` to `amplitude` at `end`, then held."""
    _finite(amplitude=amplitude, start=start, end=end)
    if end <= start:
        raise ValueError(f"end: got {end!r}; expected a time after start ({start})")
    return lambda t: 0.0 if t < start else amplitude * min(1.0, (t - start) / (end - start))


def frequency_sweep(amplitude: float, f0: float, f1: float, duration: float,
                    start: float = 0.0) -> Callable[[float], float]:
    """A linear chirp from f0 to f1 Hz over `duration` seconds from `start`."""
    _finite(amplitude=amplitude, f0=f0, f1=f1, duration=duration, start=start)
    if duration <= 0 or f0 <= 0 or f1 <= 0:
        raise ValueError("frequency_sweep: f0, f1 (Hz) and duration (s) must be positive")
    k = (f1 - f0) / duration

    def f(t: float) -> float:
        tau = t - start
        if tau < 0 or tau > duration:
            return 0.0
        return amplitude * math.sin(2 * math.pi * (f0 * tau + 0.5 * k * tau * tau))
    return f


def one_minus_cosine(amplitude: float, start: float = 0.0, length: float = 1.0
                     ) -> Callable[[float], float]:
    """The discrete gust amplitude (1 - cos(2 pi (t - start) / length)) / 2 over `length`
    seconds (peak `amplitude` at mid-length)."""
    _finite(amplitude=amplitude, start=start, length=length)
    if length <= 0:
        raise ValueError(f"length: got {length!r}; expected a positive number of seconds")

    def f(t: float) -> float:
        tau = t - start
        if tau < 0 or tau > length:
            return 0.0
        return amplitude * 0.5 * (1.0 - math.cos(2 * math.pi * tau / length))
    return f
