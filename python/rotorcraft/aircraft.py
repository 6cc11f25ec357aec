"""The aircraft in free flight (seed Part II sections 1 and 2.3): what ``rc.trim`` returns for a
case with ``trim.type: free_flight``.

:class:`AircraftSolution` holds the trim (attitudes, pilot and individual controls, the
equilibrium residuals by equation), each rotor's :class:`~rotorcraft.solution.Solution`, the
loads of every rotor and airframe component in body axes at the c.g. (x forward, y right,
z down; N and N m) and the power. ``summary()`` gives the aircraft keys and per-rotor keys
``<rotor name>.<key>`` (docs/theory/aircraft.md).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .solution import Solution

__all__ = ["AircraftSolution"]

PILOT_CONTROLS = ("collective_stick", "lateral_stick", "longitudinal_stick", "pedal")
AIRFRAME_CONTROLS = ("flaperon", "elevator", "aileron", "rudder", "throttle")


class AircraftSolution:
    """The trimmed (or evaluated) aircraft. Attributes are NumPy arrays in SI units and
    radians unless named ``_deg``."""

    def __init__(self, core: Any, case: Any = None, trimmed: bool = True) -> None:
        self._core = core
        self.case = case
        self.trimmed = trimmed
        self.rotor_names = [r.name for r in core.rotor_loads]
        self.rotors = {name: Solution(r, case=None, trimmed=trimmed)
                       for name, r in zip(self.rotor_names, core.rotors)}

    # --- trim ---------------------------------------------------------------------------
    @property
    def status(self) -> str:
        return str(self._core.status.name)

    @property
    def converged(self) -> bool:
        return self.status == "converged"

    @property
    def message(self) -> str:
        return self._core.message

    @property
    def trim_info(self) -> Any:
        """The Newton iteration: targets (the six equations), residuals by equation, stages."""
        return self._core.trim

    def residuals(self) -> dict[str, float]:
        """Scaled equilibrium residuals by equation (F / W, M / (0.05 W R)): zero at trim."""
        t = self._core.trim
        return {name: float(v) for name, v in zip(t.targets, np.asarray(t.residuals))}

    # --- loads --------------------------------------------------------------------------
    def rotor_loads(self) -> dict[str, dict[str, np.ndarray]]:
        """Each rotor's force (N) and moment about the c.g. (N m) in body axes, power (W), its
        disk-mean induced velocity (m/s, down the shaft), thrust axis (body axes), and the other
        rotors' induced velocity at its hub (the air's, m/s) with the interference power (W)."""
        return {r.name: {"force": np.asarray(r.loads.force), "moment": np.asarray(r.loads.moment),
                         "power": float(r.power),
                         "induced_velocity": float(r.induced_velocity),
                         "thrust_axis": np.asarray(r.up),
                         "interference_velocity": np.asarray(r.interference_velocity),
                         "interference_power": float(r.interference_power)}
                for r in self._core.rotor_loads}

    def component_loads(self) -> dict[str, dict[str, Any]]:
        """Each airframe component's force and moment (body axes, about the c.g.), its local
        angle of attack and sideslip (deg), dynamic pressure (Pa; with a vortex wake it includes
        1/2 rho sigma^2 of the wake's velocity fluctuation) and that sigma^2 (m^2/s^2)."""
        return {c.name: {"force": np.asarray(c.loads.force),
                         "moment": np.asarray(c.loads.moment),
                         "alpha_deg": math.degrees(c.flow.alpha),
                         "beta_deg": math.degrees(c.flow.beta), "q": float(c.flow.q),
                         "wake_mean_square": float(c.flow.wake_mean_square)}
                for c in self._core.components}

    def equilibrium(self) -> dict[str, np.ndarray]:
        """The terms of the equilibrium: gravity, the turn's inertial force and moment, and the
        residual sums (zero at trim)."""
        c = self._core
        return {"gravity_force": np.asarray(c.gravity_force),
                "inertial_force": np.asarray(c.inertial_force),
                "inertial_moment": np.asarray(c.inertial_moment),
                "residual_force": np.asarray(c.residual_force),
                "residual_moment": np.asarray(c.residual_moment)}

    @property
    def velocity(self) -> np.ndarray:
        return np.asarray(self._core.velocity)

    @property
    def angular_velocity(self) -> np.ndarray:
        return np.asarray(self._core.angular_velocity)

    # --- summary ------------------------------------------------------------------------
    def summary(self) -> dict[str, Any]:
        """Aircraft keys and per-rotor keys ``<name>.<rotor summary key>``."""
        c = self._core
        f = c.flight
        out: dict[str, Any] = {
            "converged": self.converged,
            "status": self.status,
            "iterations": int(c.trim.iterations),
            "power_W": float(c.power),
            "engine_power_W": float(c.engine_power),
            "pitch_attitude_deg": math.degrees(c.pitch),
            "roll_attitude_deg": math.degrees(c.roll),
            "speed_m_s": float(f.speed),
            "flight_path_angle_deg": math.degrees(f.flight_path_angle),
            "sideslip_deg": math.degrees(f.sideslip),
            "turn_rate_deg_s": math.degrees(f.turn_rate),
            "load_factor": float(c.load_factor),
            "weight_N": float(c.weight),
        }
        pilot = np.asarray(c.pilot_controls)
        for name, value in zip(PILOT_CONTROLS, pilot):
            out[f"{name}_deg"] = math.degrees(float(value))
        controls = np.asarray(c.controls)
        n = len(self.rotor_names)
        for name, value in zip(AIRFRAME_CONTROLS[:4], controls[3 * n:3 * n + 4]):
            out[f"{name}_deg"] = math.degrees(float(value))
        drag = 0.0
        for comp in c.components:
            v = np.asarray(comp.flow.velocity)
            speed = float(np.linalg.norm(v))
            if speed > 0:
                drag += -float(np.dot(np.asarray(comp.loads.force), v)) / speed
        out["airframe_drag_N"] = drag
        # The engine's torque on its shaft (aircraft.engine_gear_ratio given).
        gear = (self.case.to_core(validate=False).aircraft.engine_gear_ratio
                if self.case is not None else None)
        if gear is not None and math.isfinite(gear) and c.rotor_loads:
            out["engine_torque_Nm"] = float(c.engine_power) / (gear * float(c.rotor_loads[0].omega))
        # Rotor-rotor interference power: the induced power the other rotors' wakes cost each
        # rotor at its thrust, T (-v_int . thrust axis) (rotors[].installation.interference).
        out["interference_power_W"] = float(sum(rl.interference_power for rl in c.rotor_loads))
        for rl in c.rotor_loads:
            out[f"{rl.name}.power_W"] = float(rl.power)
            out[f"{rl.name}.shaft_torque_Nm"] = float(rl.power) / float(rl.omega)
            out[f"{rl.name}.interference_power_W"] = float(rl.interference_power)
        for name, sol in self.rotors.items():
            for key, value in sol.summary().items():
                if key in ("converged",):
                    continue
                out[f"{name}.{key}"] = value
        out.update(self._power_split(out))
        return out

    def _power_split(self, summary: dict[str, Any]) -> dict[str, float]:
        """The aircraft's power by where it goes (W): the rotors' own induced and profile power
        (each rotor's C_P split times its power scale), the interference split, the parasite
        power of the airframe (-sum F_c . V: the work of the components' forces against the
        flight velocity) and the climb power W V sin(gamma). By the energy balance of steady
        flight (the rotors' propulsive work equals the parasite and climb work) they sum to the
        shaft power; ``power_split_residual_W`` is what they leave (0.1-0.3 % measured)."""
        c = self._core
        induced = profile = 0.0
        for rl in c.rotor_loads:
            cp = summary.get(f"{rl.name}.CP", 0.0)
            if cp:
                scale = float(rl.power) / cp
                induced += summary[f"{rl.name}.CP_induced"] * scale
                profile += summary[f"{rl.name}.CP_profile"] * scale
            # Another rotor's vortex wake at this rotor's blades is in its own induced power
            # and in the interference power: counted once, as interference.
            induced -= float(rl.wake_interference_power)
        V = np.asarray(c.velocity)
        parasite = -sum(float(np.dot(np.asarray(comp.loads.force), V)) for comp in c.components)
        f = c.flight
        climb = float(c.weight) * float(f.speed) * math.sin(float(f.flight_path_angle))
        interference = summary["interference_power_W"]
        total = summary["power_W"]
        return {"induced_power_W": induced, "profile_power_W": profile,
                "parasite_power_W": parasite, "climb_power_W": climb,
                "power_split_residual_W": total - (induced + profile + interference + parasite
                                                   + climb)}

    def __repr__(self) -> str:
        s = self.summary()
        return (f"<AircraftSolution {self._core.name!r}: {s['status']}, "
                f"power {s['power_W'] / 1e3:.1f} kW, pitch {s['pitch_attitude_deg']:.2f} deg, "
                f"roll {s['roll_attitude_deg']:.2f} deg>")
