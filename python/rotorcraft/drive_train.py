"""Drive train, engine and rotor-speed governor (seed Part II section 1.3; the equations are
derived in docs/theory/drive-train.md).

The linear perturbation model of the rotors' speed about a trim: the rotor azimuth psi_s, the
twist of an elastic interconnect to a second rotor psi_l and of an elastic engine shaft psi_e,
the engine I_E Omega_E' = Q_E - Q_Omega Omega_E + Q_t theta_t, and a governor
tau_2 dtheta'' + tau_1 dtheta' + dtheta = -/+ (K_p psi_s' + K_I psi_s) on the throttle or the
collective (positive gains oppose an overspeed). ``drive_train(...)`` builds it from
parameters, or from a trimmed aircraft for the rotors' inertia, speed ratio and torque::

    s = rc.trim(rc.load_case(rc.examples.load("uh60a")))
    dt = rc.drive_train(s, engine_inertia=0.35, engine_gear_ratio=77.6, engine_damping=0.02,
                        throttle_torque=300.0,
                        governor={"input": "throttle", "Kp": 2.0, "KI": 1.5, "tau1": 0.1})
    H = dt.frequency_response(np.logspace(-2, 2, 50))  # (frequencies, outputs, inputs)
    dt.steady_state({"Q1_load": 1000.0})["rotor_speed"]  # 0 with integral action

Units SI: inertia kg m^2, torque N m, speed rad/s, stiffness N m/rad, throttle in the units of
``throttle_torque`` (N m per unit throttle).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import _core

__all__ = ["DriveTrainModel", "drive_train"]

_GOVERNOR_KEYS = {"input", "Kp", "KI", "tau1", "tau2"}
_GOVERNOR_INPUTS = ("none", "throttle", "collective")


@dataclass
class DriveTrainModel:
    """x' = A x + B u, y = C x + D u; the names of the states, inputs and outputs."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    parameters: dict[str, Any] = field(default_factory=dict)

    def frequency_response(self, omega: float | Iterable[float]) -> np.ndarray:
        """G(i omega) = C (i omega I - A)^-1 B + D, shape (len(omega), outputs, inputs)
        (omega in rad/s; a scalar gives shape (outputs, inputs))."""
        w = np.atleast_1d(np.asarray(omega, float))
        if not np.all(np.isfinite(w)):
            raise ValueError(f"omega: got {omega!r}; expected finite frequencies in rad/s")
        n = self.A.shape[0]
        out = np.empty((w.size, self.C.shape[0], self.B.shape[1]), complex)
        for k, wk in enumerate(w):
            out[k] = self.C @ np.linalg.solve(1j * wk * np.eye(n) - self.A, self.B) + self.D
        return out[0] if np.ndim(omega) == 0 else out

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of A (1/s): the drive-train and governor modes."""
        return np.linalg.eigvals(self.A)

    def steady_state(self, inputs: Mapping[str, float]) -> dict[str, float]:
        """The outputs once a constant input has settled: x = -A^-1 B u (A must be stable)."""
        u = np.zeros(self.B.shape[1])
        for name, value in inputs.items():
            if name not in self.inputs:
                raise ValueError(f"inputs: got {name!r}; expected one of {self.inputs}")
            u[self.inputs.index(name)] = float(value)
        if np.any(np.linalg.eigvals(self.A).real >= 0):
            raise ValueError("steady_state: the drive train is not stable (an eigenvalue with "
                             "real part >= 0: no speed damping, or an unstable governor)")
        x = -np.linalg.solve(self.A, self.B @ u)
        y = self.C @ x + self.D @ u
        return dict(zip(self.outputs, map(float, y)))


def _rotor_inertia(solution: Any, name: str) -> float:
    """N I_b, I_b = rho a c R^4 / gamma from the rotor's case data (the blades' inertia about
    the shaft: their flap inertia about the hub centre, the usual rigid-blade figure)."""
    case = getattr(solution, "case", None)
    data = getattr(case, "data", None) or {}
    rotors = data.get("rotors") or [data.get("rotor", {})]
    rotor = next((r for r in rotors if r.get("name", name) == name), None)
    if rotor is None or "lock_number" not in rotor.get("blade", {}):
        raise ValueError(f"rotor_inertia: the case gives no blade lock_number for rotor "
                         f"{name!r}; give rotor_inertia in kg m^2")
    blade = rotor["blade"]
    chord = blade["chord"]
    if not isinstance(chord, (int, float)):
        raise ValueError("rotor_inertia: a tapered chord table; give rotor_inertia in kg m^2")
    rho = data.get("environment", {}).get("density", 1.225)
    a = 5.73  # the lift slope of the Lock number's definition (docs/theory, rigid blade)
    R = rotor["radius"]
    return rotor["blades"] * rho * a * chord * R**4 / blade["lock_number"]


def _case_drive_train(solution: Any) -> dict[str, Any]:
    """The case's ``drive_train`` keys (with ``aircraft.engine_gear_ratio`` as the gear ratio's
    fallback), or {} without a solution."""
    case = getattr(solution, "case", None)
    data = getattr(case, "data", None) or {}
    keys = dict(data.get("drive_train") or {})
    ratio = (data.get("aircraft") or {}).get("engine_gear_ratio")
    if "engine_gear_ratio" not in keys and ratio is not None:
        keys["engine_gear_ratio"] = ratio
    return keys


def drive_train(solution: Any = None, *, engine_inertia: float | None = None,
                engine_gear_ratio: float | None = None,
                engine_damping: float | None = None, throttle_torque: float | None = None,
                rotor_inertia: Iterable[float] | None = None,
                speed_ratio: float | None = None, interconnect_stiffness: float = 0.0,
                engine_shaft_stiffness: float | None = None,
                rotor_torque_speed_derivative: Iterable[float] | None = None,
                rotor_torque_collective_derivative: Iterable[float] = (),
                governor: Mapping[str, Any] | None = None) -> DriveTrainModel:
    """The drive train's linear model (one or two rotors; the engine geared to the first).

    The engine's and the governor's arguments not given come from the solution's case section
    ``drive_train`` (the keys of the same names; ``engine_gear_ratio`` also from
    ``aircraft.engine_gear_ratio``); ``engine_inertia`` and ``engine_gear_ratio`` must be
    given one way or the other.

    Args:
        solution: a trimmed ``AircraftSolution`` (or None). From it, unless given: the rotors'
            inertia (N rho a c R^4 / gamma of each, from the case), the speed ratio
            Omega_2 / Omega_1 (the rotors' tip speeds over radii), and the rotors' speed
            damping dQ/dOmega = 2 Q / Omega (C_Q constant at fixed pitch: exact for uniform
            momentum inflow in hover, an estimate in forward flight).
        engine_inertia: I_E, kg m^2 on the engine shaft.
        engine_gear_ratio: r_E, engine speed / rotor 1 speed.
        engine_damping: Q_Omega, N m s/rad on the engine shaft.
        throttle_torque: Q_t, engine torque per unit throttle, N m.
        rotor_inertia: polar inertia of each rotor, kg m^2.
        speed_ratio: Omega_2 / Omega_1 (two rotors).
        interconnect_stiffness: K_L at rotor 2, N m/rad (0: rigid).
        engine_shaft_stiffness: K_E at rotor 1, N m/rad (0: rigid).
        rotor_torque_speed_derivative: dQ/dOmega of each rotor, N m s/rad.
        rotor_torque_collective_derivative: dQ/dtheta_0 of each rotor, N m/rad (needed by a
            collective governor).
        governor: ``{"input": "throttle" | "collective" | "none", "Kp", "KI", "tau1",
            "tau2"}`` (default none).

    Raises:
        ValueError naming the argument for a bad value (non-physical ones from the C++
        model name its parameter).
    """
    keys = _case_drive_train(solution)
    if engine_inertia is None:
        engine_inertia = keys.get("engine_inertia")
    if engine_gear_ratio is None:
        engine_gear_ratio = keys.get("engine_gear_ratio")
    for arg, value in (("engine_inertia", engine_inertia),
                       ("engine_gear_ratio", engine_gear_ratio)):
        if value is None:
            raise ValueError(f"{arg}: not given, and the case has no drive_train.{arg}")
    if engine_damping is None:
        engine_damping = keys.get("engine_damping", 0.0)
    if throttle_torque is None:
        throttle_torque = keys.get("throttle_torque", 0.0)
    if engine_shaft_stiffness is None:
        engine_shaft_stiffness = keys.get("engine_shaft_stiffness", 0.0)
    if governor is None:
        governor = keys.get("governor")
    names = list(getattr(solution, "rotor_names", []) or [])
    summary = solution.summary() if solution is not None else {}
    if rotor_inertia is None:
        if not names:
            raise ValueError("rotor_inertia: give the rotors' polar inertia in kg m^2 (or a "
                             "trimmed aircraft solution)")
        rotor_inertia = [_rotor_inertia(solution, n) for n in names]
    inertia = [float(v) for v in rotor_inertia]
    if len(inertia) not in (1, 2):
        raise ValueError(f"rotor_inertia: got {len(inertia)} values; expected 1 or 2 rotors")
    omegas = []
    if names:
        data = solution.case.data if getattr(solution, "case", None) is not None else {}
        for rotor in (data.get("rotors") or []):
            omegas.append(_omega(rotor))
    if speed_ratio is None:
        speed_ratio = omegas[1] / omegas[0] if len(omegas) >= 2 and len(inertia) == 2 else 1.0
    if rotor_torque_speed_derivative is None:
        if names and len(omegas) == len(names):
            rotor_torque_speed_derivative = [
                2.0 * summary[f"{n}.power_W"] / w / w for n, w in zip(names, omegas)]
        else:
            rotor_torque_speed_derivative = [0.0] * len(inertia)
    dQ = [float(v) for v in rotor_torque_speed_derivative] + [0.0, 0.0]
    dT = [float(v) for v in rotor_torque_collective_derivative] + [0.0, 0.0]
    d = _core.DriveTrain()
    d.rotors = len(inertia)
    d.I1 = inertia[0]
    d.I2 = inertia[1] if len(inertia) == 2 else 0.0
    for attr, value, arg in (("IE", engine_inertia, "engine_inertia"),
                             ("rE", engine_gear_ratio, "engine_gear_ratio"),
                             ("Q_Omega", engine_damping, "engine_damping"),
                             ("Q_t", throttle_torque, "throttle_torque"),
                             ("g", speed_ratio, "speed_ratio"),
                             ("KL", interconnect_stiffness, "interconnect_stiffness"),
                             ("KE", engine_shaft_stiffness, "engine_shaft_stiffness")):
        if not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ValueError(f"{arg}: got {value!r}; expected a finite number")
        setattr(d, attr, float(value))
    d.dQ1_dOmega, d.dQ2_dOmega = dQ[0], dQ[1]
    d.dQ1_dtheta, d.dQ2_dtheta = dT[0], dT[1]
    g = _core.Governor()
    gov = dict(governor or {})
    unknown = set(gov) - _GOVERNOR_KEYS
    if unknown:
        raise ValueError(f"governor: unknown keys {sorted(unknown)}; expected "
                         f"{sorted(_GOVERNOR_KEYS)}")
    kind = gov.get("input", "none" if not gov else "throttle")
    if kind not in _GOVERNOR_INPUTS:
        raise ValueError(f"governor.input: got {kind!r}; expected one of {_GOVERNOR_INPUTS}")
    if kind == "collective" and not any(dT):
        raise ValueError("rotor_torque_collective_derivative: a collective governor needs the "
                         "rotors' torque per collective (N m/rad)")
    g.input = getattr(_core.GovernorInput, kind)
    for key in ("Kp", "KI", "tau1", "tau2"):
        setattr(g, key, float(gov.get(key, 0.0)))
    d.governor = g
    try:
        s = _core.drive_train_state_space(d)
    except ValueError as err:  # InputError: the parameter's name, the value, what is allowed
        raise ValueError(str(err)) from None
    params = {"rotor_inertia": inertia, "speed_ratio": float(speed_ratio),
              "rotor_torque_speed_derivative": dQ[:len(inertia)], "governor": gov}
    return DriveTrainModel(np.array(s.A), np.array(s.B), np.array(s.C), np.array(s.D),
                           list(s.states), list(s.inputs), list(s.outputs), params)


def _omega(rotor: Mapping[str, Any]) -> float:
    """Rotor speed in rad/s from its case keys (tip_speed, rpm or omega)."""
    if "omega" in rotor:
        return float(rotor["omega"])
    if "rpm" in rotor:
        return float(rotor["rpm"]) * 2.0 * math.pi / 60.0
    return float(rotor["tip_speed"]) / float(rotor["radius"])
