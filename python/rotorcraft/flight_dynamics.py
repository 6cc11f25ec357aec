"""Flight dynamics of the trimmed aircraft (seed Part II section 2.3; derivation in
docs/theory/flight-dynamics.md): stability and control derivatives by finite perturbations of
the free-flight trim, the linear rigid-body model, its modes, transfer functions, frequency
response and the ADS-33 bandwidth::

    fd = rc.flight_dynamics(rc.examples.load("uh60a"))
    fd.derivatives            # xarray Dataset: per part (total, each rotor, each component)
    fd.eigen()                # pandas DataFrame: eigenvalue, frequency_hz, damping_ratio, mode
    A, B, C, D = fd.state_space()
    fd.transfer_function("theta", "longitudinal_stick")  # poles, zeros, gain
    fd.bandwidth("pitch")     # ADS-33 bandwidth and phase delay

Each derivative is a central difference about the trim with the quasistatic rotors re-solved
and their inflow iterated at every increment (the C++ ``perturbed_loads``, perturbations in
parallel). Units: SI, body axes at the c.g. (x forward, y right, z down); controls in rad inside
the model (degrees where a name ends in ``_deg``), gusts as the air's velocity in m/s.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _core
from .aircraft import AIRFRAME_CONTROLS, PILOT_CONTROLS

__all__ = ["FlightDynamics", "flight_dynamics", "TrimFailedError", "STATES", "MOTION",
           "GUSTS", "OUTPUTS"]

MOTION = ("u", "v", "w", "p", "q", "r")
STATES = MOTION + ("phi", "theta", "psi")
GUSTS = ("u_gust", "v_gust", "w_gust")
OUTPUTS = ("X", "Y", "Z", "L", "M", "N")
LONGITUDINAL = ("u", "w", "q", "theta")
LATERAL = ("v", "p", "r", "phi", "psi")
PARTITIONS = {"coupled": STATES, "longitudinal": LONGITUDINAL, "lateral": LATERAL}

class TrimFailedError(RuntimeError):
    """The case did not trim: no derivatives are taken about an unconverged state."""


@dataclass
class Steps:
    """Central-difference half-steps: velocities and gusts (m/s), angular rates (rad/s),
    controls (rad)."""
    velocity: float = 0.5
    rate: float = 0.01
    control: float = math.radians(0.1)

    def scaled(self, f: float) -> "Steps":
        return Steps(self.velocity * f, self.rate * f, self.control * f)


def _euler_rates(angles: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """(phi', theta', psi') from the body rates (p, q, r) at Euler angles (phi, theta)."""
    phi, theta = angles[0], angles[1]
    p, q, r = omega
    return np.array([p + (q * math.sin(phi) + r * math.cos(phi)) * math.tan(theta),
                     q * math.cos(phi) - r * math.sin(phi),
                     (q * math.sin(phi) + r * math.cos(phi)) / math.cos(theta)])


def _gravity_direction(phi: float, theta: float) -> np.ndarray:
    """The earth's down axis in body axes (seed k_E) at roll phi, pitch theta."""
    return np.array([-math.sin(theta), math.sin(phi) * math.cos(theta),
                     math.cos(phi) * math.cos(theta)])


@dataclass
class _Perturbations:
    names: list[str]
    velocity: np.ndarray
    angular_velocity: np.ndarray
    gust: np.ndarray
    controls: np.ndarray
    half_step: np.ndarray


def _perturbation_set(inputs: Sequence[str], n_controls: int, control_names: Sequence[str],
                      steps: Steps) -> _Perturbations:
    """Rows +h, -h for every input (motion, individual controls, gusts)."""
    rows = []
    for name in inputs:
        if name in MOTION:
            h = steps.velocity if name in ("u", "v", "w") else steps.rate
        elif name in GUSTS:
            h = steps.velocity
        else:
            h = steps.control
        rows.append((name, h))
    n = 2 * len(rows)
    vel, rate, gust = np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3))
    ctl = np.zeros((n, n_controls))
    half = np.zeros(len(rows))
    for k, (name, h) in enumerate(rows):
        half[k] = h
        for sign, row in ((1.0, 2 * k), (-1.0, 2 * k + 1)):
            if name in MOTION[:3]:
                vel[row, MOTION.index(name)] = sign * h
            elif name in MOTION[3:]:
                rate[row, MOTION.index(name) - 3] = sign * h
            elif name in GUSTS:
                gust[row, GUSTS.index(name)] = sign * h
            else:
                ctl[row, list(control_names).index(name)] = sign * h
    return _Perturbations([r[0] for r in rows], vel, rate, gust, ctl, half)


def _central(loads: np.ndarray, half: np.ndarray) -> np.ndarray:
    """(outputs, inputs) central differences from rows (+h, -h) per input."""
    plus, minus = loads[0::2], loads[1::2]
    return ((plus - minus) / (2.0 * half[:, None])).T


class FlightDynamics:
    """The linear flight-dynamics model about a free-flight trim. Build with
    :func:`flight_dynamics`."""

    def __init__(self, case: Any, trim: Any, steps: Steps, derivatives: dict[str, np.ndarray],
                 input_names: list[str], part_names: list[str], mixing: np.ndarray,
                 control_names: list[str]) -> None:
        self.case = case
        self.trim = trim
        self.steps = steps
        self._parts = derivatives  # part -> (6, inputs) dimensional
        self.input_names = input_names
        self.part_names = part_names
        self.mixing = mixing          # T_C: individual controls x pilot controls (rad/rad)
        self.control_names = control_names
        core = case.to_core()
        self._core_case = core  # converted once: the normalisation reads it too
        self.mass = float(core.aircraft.mass)
        I = core.aircraft.inertia
        self.inertia = np.array([[I.Ixx, 0.0, -I.Ixz], [0.0, I.Iyy, 0.0],
                                 [-I.Ixz, 0.0, I.Izz]], float)
        if not np.all(np.isfinite(self.inertia)):
            raise ValueError("aircraft.inertia: the flight dynamics needs Ixx, Iyy and Izz "
                             "(kg m^2); got " + str(self.inertia.diagonal().tolist()))
        self.gravity = float(core.environment.gravity)
        c = trim._core
        self.velocity = np.asarray(c.velocity, float)
        self.angular_velocity = np.asarray(c.angular_velocity, float)
        self.attitude = np.array([c.roll, c.pitch])
        self.speed = float(c.flight.speed)
        loads = c.rotor_loads[0]
        self.tip_speed = float(loads.omega * loads.radius)
        self.omega_rotor = float(loads.omega)
        self.radius = float(loads.radius)

    # --- derivatives ----------------------------------------------------------------------
    def derivative_matrix(self, part: str = "total") -> np.ndarray:
        """(6 outputs X, Y, Z, L, M, N) x inputs: dimensional (N per m/s, N m per rad/s, N per
        rad of control, ...)."""
        return self._parts[part]

    @property
    def derivatives(self) -> Any:
        """xarray Dataset: ``dimensional`` (part, output, input) in SI; ``specific`` the forces
        over the mass and the moments through the inverse inertia (X_u in 1/s, L_p in 1/s, ...);
        ``normalised`` the seed's (forces and moments over the characteristic inertia 1/2 N I_b
        Omega^2 with lengths over R, velocities over Omega R and rates over Omega)."""
        import xarray as xr
        parts = list(self._parts)
        dim = np.stack([self._parts[p] for p in parts])
        Iinv = np.linalg.inv(self.inertia)
        spec = dim.copy()
        spec[:, :3] /= self.mass
        spec[:, 3:] = np.einsum("ij,pjk->pik", Iinv, dim[:, 3:])
        norm = dim * self._normalisation()[None]
        ds = xr.Dataset(
            {"dimensional": (("part", "output", "input"), dim),
             "specific": (("part", "output", "input"), spec),
             "normalised": (("part", "output", "input"), norm)},
            coords={"part": parts, "output": list(OUTPUTS), "input": self.input_names})
        ds.attrs.update({
            "velocity_step_m_s": self.steps.velocity, "rate_step_rad_s": self.steps.rate,
            "control_step_rad": self.steps.control,
            "units": "SI body axes at the c.g.: force N, moment N m; inputs m/s, rad/s, rad",
            "note": "central differences about the free-flight trim, quasistatic rotors "
                    "re-solved at every increment (seed Part II section 2.3)"})
        return ds

    def _normalisation(self) -> np.ndarray:
        """Factors that turn the dimensional derivatives into the seed's normalised ones: the
        loads over (1/2 N I_b) Omega^2 (forces times R), the inputs over Omega R (velocities)
        and Omega (rates); controls in rad."""
        core = self._core_case
        rotors = core.rotors if len(core.rotors) else [core.rotor]
        first = rotors[0]
        rho = float(core.environment.density)
        R, W = self.radius, self.omega_rotor
        # I_b = rho a c R^4 / gamma (the Lock number's definition, a = 5.73; the chord's mean
        # over its table); NaN without a Lock number.
        chord = float(np.mean(np.asarray(first.blade.chord.value, float)))
        gamma = float(first.blade.lock_number)
        Ib = rho * 5.73 * chord * R**4 / gamma if math.isfinite(gamma) else float("nan")
        ref = 0.5 * first.blades * Ib * W * W
        out = np.ones((6, len(self.input_names)))
        out[:3] *= R / ref
        out[3:] *= 1.0 / ref
        for k, name in enumerate(self.input_names):
            if name in ("u", "v", "w") or name in GUSTS:
                out[:, k] *= W * R
            elif name in ("p", "q", "r"):
                out[:, k] *= W
        return out

    # --- the linear model -----------------------------------------------------------------
    def _columns(self, names: Sequence[str], part: str = "total") -> np.ndarray:
        D = self._parts[part]
        return np.stack([D[:, self.input_names.index(n)] for n in names], axis=1)

    def system_matrices(self, part: str = "total") -> tuple[np.ndarray, np.ndarray,
                                                            np.ndarray, np.ndarray]:
        """x' = A x + B v + B_p v_p + B_G g over the 9 states (u, v, w, p, q, r, phi, theta,
        psi): individual controls v (rad), pilot controls v_p (rad), gusts g (m/s)."""
        m, I = self.mass, self.inertia
        Iinv = np.linalg.inv(I)
        V0, w0 = self.velocity, self.angular_velocity
        Fx = self._columns(MOTION, part)  # (6, 6): d(F, M) / d(V, omega)
        A = np.zeros((9, 9))
        # m (V' + omega x V) = F + m g k_E: linearised about (V0, omega0, attitude).
        def cross(a):
            return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
        A[0:3, 0:3] = Fx[:3, :3] / m - cross(w0)
        A[0:3, 3:6] = Fx[:3, 3:6] / m + cross(V0)
        phi, theta = self.attitude
        h = 1e-6
        dk_dphi = (_gravity_direction(phi + h, theta) - _gravity_direction(phi - h, theta)) / (2 * h)
        dk_dth = (_gravity_direction(phi, theta + h) - _gravity_direction(phi, theta - h)) / (2 * h)
        A[0:3, 6] = self.gravity * dk_dphi
        A[0:3, 7] = self.gravity * dk_dth
        # I omega' + omega x I omega = M.
        A[3:6, 0:3] = Iinv @ Fx[3:, :3]
        A[3:6, 3:6] = Iinv @ (Fx[3:, 3:6] - cross(w0) @ I + cross(I @ w0))
        # Euler kinematics (with the turn terms), by differences of the exact rates.
        ang = np.array([phi, theta])
        for j in range(3):
            e = np.zeros(3)
            e[j] = h
            A[6:9, 3 + j] = (_euler_rates(ang, w0 + e) - _euler_rates(ang, w0 - e)) / (2 * h)
        for j in range(2):
            e = np.zeros(2)
            e[j] = h
            A[6:9, 6 + j] = (_euler_rates(ang + e, w0) - _euler_rates(ang - e, w0)) / (2 * h)
        def forcing(names):
            F = self._columns(names, part)
            out = np.zeros((9, len(names)))
            out[0:3] = F[:3] / m
            out[3:6] = Iinv @ F[3:]
            return out
        B = forcing(self.control_names)
        Bp = B @ self.mixing
        BG = forcing(GUSTS)
        return A, B, Bp, BG

    def state_space(self, partition: str = "coupled", inputs: str | Sequence[str] = "pilot",
                    part: str = "total") -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                  np.ndarray]:
        """(A, B, C, D) of x' = A x + B u, y = C x + D u: the states of `partition`
        (``coupled`` the 9 states, ``longitudinal`` u, w, q, theta, ``lateral`` v, p, r, phi,
        psi), inputs ``pilot`` (collective, lateral, longitudinal stick, pedal: rad),
        ``individual`` (the controls v), ``gust`` (u, v, w gusts: m/s), or a list of names; y =
        the states."""
        states = self.states(partition)
        idx = [STATES.index(s) for s in states]
        A, B, Bp, BG = self.system_matrices(part)
        cols = self._input_columns(self.input_list(inputs), B, Bp, BG)
        Ap = A[np.ix_(idx, idx)]
        Bs = cols[idx]
        return Ap, Bs, np.eye(len(idx)), np.zeros((len(idx), Bs.shape[1]))

    def states(self, partition: str = "coupled") -> list[str]:
        if partition not in PARTITIONS:
            raise ValueError(f"partition: got {partition!r}; expected one of "
                             f"{sorted(PARTITIONS)}")
        return list(PARTITIONS[partition])

    def input_list(self, inputs: str | Sequence[str] = "pilot") -> list[str]:
        """The input names `inputs` stands for (``pilot``, ``individual``, ``gust`` or names),
        checked. Raises ValueError naming a bad one."""
        if isinstance(inputs, str):
            groups = {"pilot": list(PILOT_CONTROLS), "individual": list(self.control_names),
                      "gust": list(GUSTS)}
            names = groups.get(inputs, [inputs])
        else:
            names = list(inputs)
        valid = list(PILOT_CONTROLS) + ["throttle_stick"] + list(self.control_names) + \
            list(GUSTS)
        for n in names:
            if n not in valid:
                raise ValueError(f"inputs: got {n!r}; expected 'pilot', 'individual', 'gust' "
                                 f"or names from {sorted(valid)}")
        return names

    def _input_columns(self, names: Sequence[str], B: np.ndarray, Bp: np.ndarray,
                       BG: np.ndarray) -> np.ndarray:
        """The forcing columns (9 x len(names)) of checked input names."""
        pilot = list(PILOT_CONTROLS) + ["throttle_stick"]
        table = {**{n: Bp[:, k] for k, n in enumerate(pilot)},
                 **{n: B[:, k] for k, n in enumerate(self.control_names)},
                 **{n: BG[:, k] for k, n in enumerate(GUSTS)}}
        return np.stack([table[n] for n in names], axis=1)

    # --- modes ----------------------------------------------------------------------------
    def eigen(self, partition: str = "coupled") -> Any:
        """pandas DataFrame, one row per mode (one per complex pair, Im >= 0): eigenvalue
        (complex, 1/s), frequency_hz (damped), natural_frequency_rad_s, damping_ratio,
        time_to_half_s / time_to_double_s, mode (the name from the eigenvector's content),
        stable, and the eigenvector's amplitude and phase per state (``amp_<state>``,
        ``phase_deg_<state>``, normalised to the largest angle-like component)."""
        import pandas as pd
        A, _, _, _ = self.state_space(partition)
        states = self.states(partition)
        lam, vec = np.linalg.eig(A)
        names = self._partition_names(partition, lam, vec)
        rows = []
        for k in np.argsort(np.abs(lam)):
            s = lam[k]
            if s.imag < -1e-12 * max(1.0, abs(s)):
                continue
            v = vec[:, k]
            content = self._content(states, v, s)
            j = int(np.argmax(content))
            ref = v[j] if abs(v[j]) > 0 else 1.0
            vn = v / ref
            wn = abs(s)
            row = {"eigenvalue": complex(s), "frequency_hz": abs(s.imag) / (2 * math.pi),
                   "natural_frequency_rad_s": wn,
                   "damping_ratio": -s.real / wn if wn > 0 else float("nan"),
                   "time_to_half_s": math.log(2) / -s.real if s.real < 0 else float("nan"),
                   "time_to_double_s": math.log(2) / s.real if s.real > 0 else float("nan"),
                   "mode": names[k],
                   "stable": bool(s.real < 0)}
            for st, c in zip(states, vn):
                row[f"amp_{st}"] = abs(c)
                row[f"phase_deg_{st}"] = math.degrees(np.angle(c))
            rows.append(row)
        return pd.DataFrame(rows)

    def _partition_names(self, partition: str, lam: np.ndarray, vec: np.ndarray) -> list[str]:
        """Mode names: in the longitudinal and lateral partitions from the content and the
        frequency order (two longitudinal oscillations: the slower the phugoid); in the coupled
        model each mode takes the name of the nearest partition eigenvalue (within 25 % of its
        magnitude), else its content's."""
        states = self.states(partition)
        own = [self._name(states, self._content(states, vec[:, k], lam[k]), lam[k])
               for k in range(len(lam))]
        if partition == "longitudinal" and not self.speed < 0.05 * self.tip_speed:
            osc = [k for k in range(len(lam)) if lam[k].imag > 1e-9 * max(1.0, abs(lam[k]))]
            if len(osc) >= 2:
                slow = min(osc, key=lambda k: abs(lam[k]))
                for k in range(len(lam)):
                    if abs(lam[k].imag) > 1e-9 * max(1.0, abs(lam[k])):
                        fast = abs(lam[k]) > abs(lam[slow]) * (1 + 1e-9)
                        own[k] = "short period" if fast else "phugoid"
        if partition != "coupled":
            return own
        ref: list[tuple[complex, str]] = []
        for part in ("longitudinal", "lateral"):
            A, _, _, _ = self.state_space(part)
            lp, vp = np.linalg.eig(A)
            ref += list(zip(lp, self._partition_names(part, lp, vp)))
        # One to one, nearest pairs first (the partitions have as many modes as the coupled
        # model; complex pairs by their Im >= 0 member, the conjugate follows).
        out = list(own)
        pairs = sorted(((abs(r[0] - lam[k]), k, j) for k in range(len(lam))
                        for j, r in enumerate(ref)), key=lambda t: t[0])
        used_k: set[int] = set()
        used_j: set[int] = set()
        for _, k, j in pairs:
            if k in used_k or j in used_j:
                continue
            used_k.add(k)
            used_j.add(j)
            if abs(lam[k]) > 1e-9:
                out[k] = ref[j][1]
        return out

    def _content(self, states: Sequence[str], v: np.ndarray, s: complex) -> np.ndarray:
        """Each state's share of the mode in angle-like units: velocities over the reference
        speed (the flight speed, at least 10 m/s), rates over |s|, angles as they are."""
        vref = max(self.speed, 10.0)
        srate = max(abs(s), 1e-3)
        out = np.zeros(len(states))
        for i, st in enumerate(states):
            x = abs(v[i])
            if st in ("u", "v", "w"):
                x /= vref
            elif st in ("p", "q", "r"):
                x /= srate
            out[i] = x
        return out

    def _name(self, states: Sequence[str], content: np.ndarray, s: complex) -> str:
        """The mode's name from its content by axis (heave w; pitch u, q, theta; roll v, p,
        phi; yaw r, psi) and its kind (docs/theory/flight-dynamics.md, "mode names")."""
        share = dict(zip(states, content))
        group = {"heave": ("w",), "pitch": ("u", "q", "theta"), "roll": ("v", "p", "phi"),
                 "yaw": ("r", "psi")}
        energy = {g: sum(share.get(k, 0.0) ** 2 for k in ks) for g, ks in group.items()}
        long = energy["heave"] + energy["pitch"]
        lat = energy["roll"] + energy["yaw"]
        hover = self.speed < 0.05 * self.tip_speed
        top = max(share, key=share.get)
        if abs(s) < 1e-9:
            return "heading" if top == "psi" else f"neutral ({top})"
        if abs(s.imag) > 1e-9 * max(1.0, abs(s)):
            if lat > long:
                return "hover roll oscillation" if hover else "Dutch roll"
            if hover:
                return "hover pitch oscillation"
            u = share.get("u", 0.0)
            longitudinal = max(share.get(k, 0.0) for k in ("u", "w", "q", "theta"))
            return "phugoid" if u >= longitudinal else "short period"
        axis = max(energy, key=energy.get)
        kind = "subsidence" if s.real < 0 else "divergence"  # a real root's growth is named
        if not hover and abs(s) < 0.3 and energy["roll"] > 0.05 * lat and \
                energy["yaw"] > 0.05 * lat and axis in ("roll", "yaw"):
            return "spiral"
        return f"{axis} {kind}"

    # --- transfer functions ---------------------------------------------------------------
    def transfer_function(self, output: str, input: str, partition: str = "coupled"
                          ) -> dict[str, Any]:
        """SISO transfer function output / input: ``poles``, ``zeros`` (1/s), ``gain`` (the
        numerator's leading coefficient over the denominator's), ``numerator`` and
        ``denominator`` polynomials (highest power first)."""
        A, B, C, _ = self.state_space(partition, [input])
        states = self.states(partition)
        if output not in states:
            raise ValueError(f"output: got {output!r}; expected one of {states}")
        c = C[[states.index(output)]]
        den = np.real(np.poly(A))
        # C adj(sI - A) B = det(sI - A + B C) - det(sI - A) (SISO, D = 0).
        num = np.real(np.poly(A - B @ c)) - den
        scale = np.max(np.abs(num)) if num.size else 0.0
        k = 0
        while k < len(num) - 1 and abs(num[k]) <= 1e-10 * scale:
            k += 1
        num = num[k:]
        zeros = np.roots(num) if len(num) > 1 else np.array([])
        return {"poles": np.linalg.eigvals(A), "zeros": zeros,
                "gain": float(num[0]) if num.size else 0.0,
                "numerator": num, "denominator": den}

    def frequency_response(self, output: str, input: str, omega: Any = None,
                           partition: str = "coupled") -> dict[str, np.ndarray]:
        """G(i omega) of output / input over omega (rad/s; default 0.01 to 100, 400 points):
        ``omega``, ``response`` (complex), ``magnitude_db``, ``phase_deg`` (unwrapped)."""
        if omega is None:
            omega = np.logspace(-2, 2, 400)
        w = np.atleast_1d(np.asarray(omega, float))
        if not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise ValueError("omega: expected positive finite frequencies in rad/s")
        A, B, C, _ = self.state_space(partition, [input])
        states = self.states(partition)
        if output not in states:
            raise ValueError(f"output: got {output!r}; expected one of {states}")
        c = C[states.index(output)]
        n = A.shape[0]
        G = np.array([c @ np.linalg.solve(1j * wk * np.eye(n) - A, B[:, 0]) for wk in w])
        return {"omega": w, "response": G, "magnitude_db": 20 * np.log10(np.abs(G)),
                "phase_deg": np.degrees(np.unwrap(np.angle(G)))}

    def bandwidth(self, axis: str = "pitch", omega: Any = None) -> dict[str, float]:
        """ADS-33 bandwidth of the attitude response to its stick (pitch: theta /
        longitudinal_stick, roll: phi / lateral_stick): the phase bandwidth (phase 45 deg
        above -180), the gain bandwidth (gain 6 dB above the gain at the -180 deg frequency)
        and the bandwidth, the smaller of the two; the phase delay
        tau_p = -(phase(2 omega_180) + 180) / (57.3 x 2 omega_180). NaN where the phase does
        not reach the level (no -180 crossing: no gain bandwidth and no phase delay)."""
        pairs = {"pitch": ("theta", "longitudinal_stick"), "roll": ("phi", "lateral_stick")}
        if axis not in pairs:
            raise ValueError(f"axis: got {axis!r}; expected 'pitch' or 'roll'")
        out, inp = pairs[axis]
        f = self.frequency_response(out, inp, np.logspace(-2, 2.5, 2000) if omega is None
                                    else omega)
        return bandwidth_from_response(f["omega"], f["magnitude_db"], f["phase_deg"])


def _crossing(w: np.ndarray, y: np.ndarray, level: float) -> float:
    """The first frequency where y falls through level (log-linear interpolation), or NaN."""
    below = np.nonzero(y <= level)[0]
    if below.size == 0:
        return float("nan")
    k = int(below[0])
    if k == 0:
        return float(w[0])
    x0, x1 = math.log(w[k - 1]), math.log(w[k])
    t = (level - y[k - 1]) / (y[k] - y[k - 1])
    return math.exp(x0 + t * (x1 - x0))


def bandwidth_from_response(omega: np.ndarray, magnitude_db: np.ndarray,
                            phase_deg: np.ndarray) -> dict[str, float]:
    """ADS-33 bandwidth and phase delay from a frequency response (rad/s, dB, deg unwrapped;
    the phase referred so that it starts within (-360, 0])."""
    w = np.asarray(omega, float)
    ph = np.asarray(phase_deg, float).copy()
    ph -= 360.0 * math.ceil((ph[0] - 0.0) / 360.0) if ph[0] > 0 else 0.0
    mag = np.asarray(magnitude_db, float)
    w180 = _crossing(w, ph, -180.0)
    w_phase = _crossing(w, ph, -135.0)
    w_gain = tau = float("nan")
    if math.isfinite(w180):
        g180 = float(np.interp(math.log(w180), np.log(w), mag))
        w_gain = _crossing(w, mag, g180 + 6.0) if mag[0] > g180 + 6.0 else float("nan")
        p2 = float(np.interp(math.log(2 * w180), np.log(w), ph))
        tau = -(p2 + 180.0) / (57.3 * 2.0 * w180)
    candidates = [x for x in (w_phase, w_gain) if math.isfinite(x)]
    return {"bandwidth_rad_s": min(candidates) if candidates else float("nan"),
            "phase_bandwidth_rad_s": w_phase, "gain_bandwidth_rad_s": w_gain,
            "omega_180_rad_s": w180, "phase_delay_s": tau}


def _trimmed(case: Any, solution: Any, progress: Any) -> Any:
    from .analysis import trim as rc_trim
    s = solution if solution is not None else rc_trim(case, progress=progress)
    if not getattr(s, "converged", False):
        res = s.residuals() if hasattr(s, "residuals") else {}
        detail = ", ".join(f"{k} {v:.3g}" for k, v in res.items())
        raise TrimFailedError(
            f"the case did not trim ({s.status}: {s.message}); residuals by equation: "
            f"{detail}. No derivatives are taken about an unconverged state: fix the trim "
            "first (rc.trim)")
    return s


def flight_dynamics(case: Any, *, solution: Any = None, steps: Steps | None = None,
                    progress: Any = None) -> FlightDynamics:
    """Stability and control derivatives of the trimmed aircraft and its linear model.

    Args:
        case: an aircraft case (``trim.type: free_flight``): path, dict or Case.
        solution: its converged ``rc.trim`` result (computed when not given).
        steps: the central differences' half-steps (default 0.5 m/s, 0.01 rad/s, 0.1 deg).

    Raises:
        TrimFailedError when the case does not trim (its residuals by equation);
        ValueError naming a missing key (aircraft.inertia).
    """
    from .case import load_case
    c = load_case(case)
    s = _trimmed(c, solution, progress)
    steps = steps or Steps()
    core = s._core
    # The trim variables (pilot controls, pitch, roll) and its flight-path angle (a
    # power-limited trim's seventh variable; the case's own otherwise).
    x = np.concatenate([np.asarray(core.pilot_controls, float),
                        [core.pitch, core.roll, core.flight.flight_path_angle]])
    names_rotor = list(s.rotor_names)
    n_controls = len(np.asarray(core.controls))
    control_names = [f"{r}.{k}" for r in names_rotor for k in
                     ("collective", "cyclic_cos", "cyclic_sin")] + list(AIRFRAME_CONTROLS)
    if n_controls != len(control_names):
        raise RuntimeError("internal: control count mismatch")
    inputs = list(MOTION) + control_names + list(GUSTS)
    derivatives, mixing = _derivatives(c, x, inputs, n_controls, control_names, steps)
    parts = list(derivatives)
    return FlightDynamics(c, s, steps, derivatives, inputs, parts, mixing, control_names)


def _derivatives(case: Any, x: np.ndarray, inputs: list[str], n_controls: int,
                 control_names: list[str], steps: Steps) -> tuple[dict[str, np.ndarray],
                                                                  np.ndarray]:
    P = _perturbation_set(inputs, n_controls, control_names, steps)
    core_case = case.to_core()
    out = _core.aircraft_perturbed_loads(core_case, x, P.velocity, P.angular_velocity, P.gust,
                                         P.controls)
    out = {k: (np.array(v) if k in ("total", "rotors", "components") else list(v))
           for k, v in out.items()}
    half = P.half_step.copy()
    # A perturbed rotor solution that does not converge (a vortex wake's circulation iteration
    # at a large increment) is retried with the pair's step halved, twice at most; the step
    # used is in `half_step` (the derivative stays a central difference).
    for _ in range(2):
        failed = sorted({k // 2 for k, st in enumerate(out["status"]) if st != "converged"})
        if not failed:
            break
        rows = [r for k in failed for r in (2 * k, 2 * k + 1)]
        retry = _core.aircraft_perturbed_loads(core_case, x, 0.5 * P.velocity[rows],
                                               0.5 * P.angular_velocity[rows],
                                               0.5 * P.gust[rows], 0.5 * P.controls[rows])
        for j, r in enumerate(rows):
            for key in ("total", "rotors", "components"):
                out[key][r] = np.asarray(retry[key])[j]
            out["status"][r], out["messages"][r] = retry["status"][j], retry["messages"][j]
        half[failed] *= 0.5
    bad = [m for st, m in zip(out["status"], out["messages"]) if st != "converged"]
    if bad:
        raise TrimFailedError("a perturbed evaluation did not converge (also at a quarter of "
                              "the step): " + bad[0])
    P.half_step = half
    parts = {"total": _central(np.asarray(out["total"]), P.half_step)}
    rotors = np.asarray(out["rotors"])
    names = [r.name for r in (core_case.rotors if len(core_case.rotors) else [core_case.rotor])]
    for i, n in enumerate(names):
        parts[n] = _central(rotors[:, 6 * i:6 * i + 6], P.half_step)
    comps = np.asarray(out["components"])
    for j, n in enumerate(out["component_names"]):
        parts[n] = _central(comps[:, 6 * j:6 * j + 6], P.half_step)
    return parts, np.asarray(out["mixing"], float)
