"""Transient response of the aircraft (seed Part II section 2.3): increments from the free-flight
trim integrated by fourth-order Runge-Kutta, for control and gust inputs given as functions of
time, with any rigid-body degree of freedom held::

    fd = rc.flight_dynamics(rc.load_case(rc.examples.load("uh60a"), {"operating.speed": 60.0}))
    r = rc.transient(fd, {"longitudinal_stick": rc.inputs.doublet(0.5, start=1.0, width=0.5)},
                     duration=5.0, dt=0.02)
    r["theta"].plot()

``model="linear"`` integrates the flight-dynamics model x' = A x + B u; ``model="full"``
integrates the nonlinear rigid-body equations with the quasistatic rotors re-solved at every
Runge-Kutta stage (the seed's slowly varying motion: the rotors' and airframe's aerodynamic
loads from the aircraft itself, gravity and the inertial terms exact), so that nonlinear rotor
effects appear for large inputs. Controls in degrees (pilot controls, or individual controls
``<rotor>.collective``, ..., ``elevator``), gusts as the air's velocity in m/s (body axes at
the trim attitude: ``u_gust``, ``v_gust``, ``w_gust``). States in the result: u, v, w (m/s),
p, q, r (rad/s), phi, theta, psi (deg), increments from trim.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from . import _core
from .flight_dynamics import GUSTS, STATES, FlightDynamics, _euler_rates, _gravity_direction

__all__ = ["transient"]

InputFunction = Callable[[float], float]


def _input_columns(fd: FlightDynamics, names: Sequence[str]) -> np.ndarray:
    """The B columns (9 x inputs) of the named inputs, rad for controls, m/s for gusts."""
    return fd.state_space("coupled", list(names))[1]


def _rk4(f: Callable[[float, np.ndarray], np.ndarray], x0: np.ndarray, t: np.ndarray
         ) -> np.ndarray:
    out = np.empty((t.size, x0.size))
    x = x0.copy()
    out[0] = x
    for k in range(t.size - 1):
        h = t[k + 1] - t[k]
        k1 = f(t[k], x)
        k2 = f(t[k] + h / 2, x + h / 2 * k1)
        k3 = f(t[k] + h / 2, x + h / 2 * k2)
        k4 = f(t[k] + h, x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out[k + 1] = x
    return out


def transient(source: Any, inputs: Mapping[str, InputFunction], duration: float,
              dt: float = 0.02, *, hold: Sequence[str] = (), model: str = "linear",
              progress: Any = None) -> Any:
    """Time histories of the aircraft's response to `inputs` (an xarray Dataset over time).

    Args:
        source: a :class:`FlightDynamics` (``rc.flight_dynamics(case)``) or an aircraft case.
        inputs: input name -> function of time (s): controls in degrees, gusts in m/s.
        duration, dt: seconds (fixed step).
        hold: degrees of freedom held at their trim values (names from u, v, w, p, q, r, phi,
            theta, psi: a held rate also holds its angle's rate).
        model: ``linear`` (the derivatives' model) or ``full`` (the rotors re-solved).

    Raises:
        ValueError naming the argument for a bad input name, step, duration or model.
    """
    from .flight_dynamics import flight_dynamics
    fd = source if isinstance(source, FlightDynamics) else flight_dynamics(source)
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration: got {duration!r}; expected a positive number of seconds")
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and 0 < dt <= duration):
        raise ValueError(f"dt: got {dt!r}; expected a step in (0, duration] seconds")
    if model not in ("linear", "full"):
        raise ValueError(f"model: got {model!r}; expected 'linear' or 'full'")
    for name in hold:
        if name not in STATES:
            raise ValueError(f"hold: got {name!r}; expected names from {list(STATES)}")
    names = list(inputs)
    valid = fd.input_list("pilot") + list(fd.control_names) + list(GUSTS)
    for name in names:
        if name not in valid:
            raise ValueError(f"inputs: got {name!r}; expected names from {valid}")
        if not callable(inputs[name]):
            raise ValueError(f"inputs[{name!r}]: expected a function of time (s)")
    scale = np.array([1.0 if n in GUSTS else math.pi / 180.0 for n in names])
    t = np.arange(0.0, duration + 0.5 * dt, dt)
    u_of = (lambda tk: scale * np.array([float(inputs[n](tk)) for n in names])) if names \
        else (lambda tk: np.zeros(0))
    free = np.array([s not in hold for s in STATES], float)
    # A held rate holds its angle too (the angle's rate follows the rates).
    for rate, angle in (("p", "phi"), ("q", "theta"), ("r", "psi")):
        if rate in hold:
            free[STATES.index(angle)] = 0.0
    if model == "linear":
        A = fd.state_space("coupled")[0]
        B = _input_columns(fd, names) if names else np.zeros((9, 0))

        def f(tk: float, x: np.ndarray) -> np.ndarray:
            return free * (A @ x + B @ u_of(tk))
        x = _rk4(f, np.zeros(9), t)
    else:
        x = _full(fd, names, u_of, free, t)
    return _dataset(fd, t, x, names, np.array([u_of(tk) / scale for tk in t]) if names
                    else np.zeros((t.size, 0)), model)


def _control_increments(fd: FlightDynamics, names: Sequence[str], u: np.ndarray
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Individual control increments (rad) and the gust (m/s) from the named inputs."""
    pilot = fd.input_list("pilot") + ["throttle_stick"]
    dv = np.zeros(len(fd.control_names))
    gust = np.zeros(3)
    for n, value in zip(names, u):
        if n in GUSTS:
            gust[GUSTS.index(n)] = value
        elif n in fd.control_names:
            dv[fd.control_names.index(n)] += value
        else:
            dv += fd.mixing[:, pilot.index(n)] * value
    return dv, gust


def _full(fd: FlightDynamics, names: Sequence[str], u_of: Callable[[float], np.ndarray],
          free: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The nonlinear rigid-body equations about the trim with the rotors re-solved."""
    core = fd.trim._core
    x_trim = np.concatenate([np.asarray(core.pilot_controls, float),
                             [core.pitch, core.roll, core.flight.flight_path_angle]])
    evaluator = _core.PerturbationEvaluator(fd.case.to_core(), x_trim)
    m, I, g = fd.mass, fd.inertia, fd.gravity
    Iinv = np.linalg.inv(I)
    V0, w0 = fd.velocity, fd.angular_velocity
    phi0, theta0 = fd.attitude
    base, status, message = evaluator.evaluate(np.zeros(3), np.zeros(3), np.zeros(3),
                                               np.zeros(len(fd.control_names)))
    if status != "converged":
        raise RuntimeError(f"full transient: the trim evaluation did not converge: {message}")
    # Increments from trim: the trim's small residual is not a forcing (seed section 2.3).
    base = np.asarray(base)
    k0 = _gravity_direction(phi0, theta0)
    residual_F = base[:3] + m * g * k0 - m * np.cross(w0, V0)
    residual_M = base[3:] - np.cross(w0, I @ w0)

    def f(tk: float, x: np.ndarray) -> np.ndarray:
        dV, dw, ang = x[0:3], x[3:6], x[6:9]
        dv, gust = _control_increments(fd, names, u_of(tk))
        # The aerodynamics sees the motion at the perturbed attitude only through the body-axis
        # velocity and rates (gravity and the inertial terms are exact below).
        loads, status, message = evaluator.evaluate(dV, dw, gust, dv)
        if status != "converged":
            raise RuntimeError(f"full transient at t = {tk:.3f} s: {message}")
        loads = np.asarray(loads)
        V, w = V0 + dV, w0 + dw
        phi, theta = phi0 + ang[0], theta0 + ang[1]
        F = loads[:3] + m * g * _gravity_direction(phi, theta) - residual_F
        M = loads[3:] - residual_M
        dVdt = F / m - np.cross(w, V)
        dwdt = Iinv @ (M - np.cross(w, I @ w))
        rates = _euler_rates(np.array([phi, theta]), w) - _euler_rates(np.array([phi0, theta0]),
                                                                      w0)
        return free * np.concatenate([dVdt, dwdt, rates])
    return _rk4(f, np.zeros(9), t)


def _dataset(fd: FlightDynamics, t: np.ndarray, x: np.ndarray, names: Sequence[str],
             u: np.ndarray, model: str) -> Any:
    import xarray as xr
    data = {}
    units = {"u": "m/s", "v": "m/s", "w": "m/s", "p": "rad/s", "q": "rad/s", "r": "rad/s",
             "phi": "deg", "theta": "deg", "psi": "deg"}
    for k, s in enumerate(STATES):
        values = x[:, k] * (180.0 / math.pi if s in ("phi", "theta", "psi") else 1.0)
        data[s] = ("time", values, {"units": units[s], "long_name": f"{s} from trim"})
    for k, n in enumerate(names):
        data[n] = ("time", u[:, k], {"units": "m/s" if n in GUSTS else "deg",
                                     "long_name": f"{n} input from trim"})
    ds = xr.Dataset(data, coords={"time": ("time", t, {"units": "s"})})
    ds.attrs.update({"model": model, "speed_m_s": fd.speed,
                     "note": "increments from the free-flight trim (seed Part II section 2.3)"})
    return ds
