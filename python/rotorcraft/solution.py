"""Results of a rotor solution: a thin wrapper over ``_core.RotorSolution``.

The C++ solution reports angles in radians and loads as rotor coefficients in shaft axes
(``core/solvers/rotor_solution.hpp``). This module only renames, converts radians to degrees and
divides coefficients by the solidity; it does no physics (wake field-point velocities come from
``_core.wake_induced_velocity``). ``summary()`` gives a flat dict of Python scalars with the
contract keys of docs/case-format.md; the properties give NumPy arrays.
"""

from __future__ import annotations

import json
import math
import numbers
import os
from dataclasses import dataclass, field, fields
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _core
from .wake import _vectors  # the shared (n, 3) shape and finiteness checks of point arrays

if TYPE_CHECKING:  # pragma: no cover
    from .case import Case

__all__ = ["HUB_COLUMNS", "Solution", "Wake"]

HUB_COLUMNS = ("CH", "CY", "CT", "CMx", "CMy", "CQ")
"""Column names of ``Solution.hub.history`` and of the hub harmonics."""


def _deg(x: float) -> float:
    return math.degrees(float(x))


def _name(status: Any) -> str:
    """The name of a ``_core.SolverStatus`` (or anything with a ``name``)."""
    return str(getattr(status, "name", status))


def _array(x: Any, dtype: Any = float) -> np.ndarray:
    return np.array(x, dtype=dtype, copy=True)


def _psi_deg(sol: Any) -> np.ndarray:
    return np.degrees(_array(sol.psi))


@dataclass(frozen=True)
class Inflow:
    """Inflow ratio over the disk: arrays ``(len(r), len(psi))``, positive down."""

    r: np.ndarray  # r/R
    psi: np.ndarray  # azimuth, deg
    induced: np.ndarray  # lambda_i(r, psi)
    total: np.ndarray  # lambda(r, psi) = mu_z + lambda_i


@dataclass(frozen=True)
class Sections:
    """Section aerodynamics over (r, psi): arrays ``(len(r), len(psi))``.

    Loads are nondimensional as in the C++ solution: forces per span / (rho (Omega R)^2 R),
    moments per span / (rho (Omega R)^2 R^2); velocities / (Omega R)."""

    r: np.ndarray
    psi: np.ndarray  # deg
    alpha_deg: np.ndarray
    mach: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    cm: np.ndarray
    lift: np.ndarray
    drag: np.ndarray
    moment: np.ndarray
    fz: np.ndarray
    fx: np.ndarray
    fr: np.ndarray
    u_T: np.ndarray
    u_P: np.ndarray
    u_R: np.ndarray
    circulation: np.ndarray  # bound circulation / (Omega R^2)


@dataclass(frozen=True)
class Motion:
    """Blade motion. ``history``: (dof, len(psi)) in deg; ``harmonics``: (dof, L + 1) complex,
    deg, with beta_n = (beta_nc - i beta_ns) / 2 for n >= 1 (as the C++ solution)."""

    dof_names: tuple[str, ...]
    psi: np.ndarray
    history: np.ndarray
    harmonics: np.ndarray


@dataclass(frozen=True)
class Hub:
    """Hub loads (coefficients, shaft axes; ``*_tpp`` in tip-path-plane axes).

    ``history``: (len(psi), 6) with columns HUB_COLUMNS; ``harmonics_cos``/``harmonics_sin``:
    (len(harmonic_numbers), 6), harmonics at multiples of the blade number."""

    CT: float
    CH: float
    CY: float
    CQ: float
    CMx: float
    CMy: float
    CT_tpp: float
    CH_tpp: float
    CY_tpp: float
    CMx_tpp: float
    CMy_tpp: float
    psi: np.ndarray
    columns: tuple[str, ...]
    history: np.ndarray
    harmonic_numbers: np.ndarray
    harmonics_cos: np.ndarray
    harmonics_sin: np.ndarray


def _passages(rows: np.ndarray, psi_deg: np.ndarray) -> np.ndarray:
    """The C++ passage rows (l, m, age, r, miss, angle) as a NumPy record array in degrees."""
    dtype = [("psi_deg", float), ("blade", int), ("age_deg", float), ("r", float),
             ("miss", float), ("angle_deg", float)]
    out = np.zeros(len(rows), dtype=dtype)
    if len(rows):
        out["psi_deg"] = psi_deg[rows[:, 0].astype(int)]
        out["blade"] = rows[:, 1].astype(int)
        out["age_deg"] = np.degrees(rows[:, 2])
        out["r"] = rows[:, 3]
        out["miss"] = rows[:, 4]
        out["angle_deg"] = np.degrees(rows[:, 5])
    return out


BLADE_LOAD_NAMES = ("shear_radial", "shear_inplane", "shear_vertical", "flap_moment",
                    "lag_moment", "torsion_moment", "beamwise_moment", "chordwise_moment")


@dataclass(frozen=True)
class BladeLoads:
    """Loads of the elastic blade by force integration (reference blade, rotating frame), SI:
    shears in N (radial, in plane toward the rotation, vertical) and moments in N m (flap:
    tip-up bending positive; lag: lead bending positive; torsion: nose-up positive), each
    (len(r_over_R), len(psi_deg)); the same bending moments in the section's principal axes
    (turned by the section pitch): ``beamwise_moment`` (about the chordwise axis) and
    ``chordwise_moment`` (about the normal axis). ``pitch_link_moment`` (N m, len(psi_deg)): the moment about
    the feathering axis the control system reacts, nose-up positive (K_theta p_d + C_theta p_d'
    with rotor.hub.control_stiffness, else by force integration at the pitch bearing); its
    ``pitch_link_mean()`` and ``pitch_link_oscillatory()``. Present only when the case has
    rotor.blade.structure."""

    r_over_R: np.ndarray
    psi_deg: np.ndarray
    shear_radial: np.ndarray
    shear_inplane: np.ndarray
    shear_vertical: np.ndarray
    flap_moment: np.ndarray
    lag_moment: np.ndarray
    torsion_moment: np.ndarray
    beamwise_moment: np.ndarray
    chordwise_moment: np.ndarray
    pitch_link_moment: np.ndarray

    def pitch_link_mean(self) -> float:
        """Mean pitch-link moment over the revolution (N m)."""
        return float(self.pitch_link_moment.mean())

    def pitch_link_oscillatory(self) -> float:
        """Half peak-to-peak pitch-link moment (N m)."""
        x = self.pitch_link_moment
        return float(0.5 * (x.max() - x.min()))

    def _load(self, name: str) -> np.ndarray:
        if name not in BLADE_LOAD_NAMES:
            raise ValueError(f"name: got {name!r}; expected one of {', '.join(BLADE_LOAD_NAMES)}")
        return getattr(self, name)

    def mean(self, name: str) -> np.ndarray:
        """Mean over the revolution at each station."""
        return self._load(name).mean(axis=1)

    def oscillatory(self, name: str) -> np.ndarray:
        """Half peak-to-peak over the revolution at each station (the oscillatory load)."""
        x = self._load(name)
        return 0.5 * (x.max(axis=1) - x.min(axis=1))


@dataclass(frozen=True)
class Wake:
    """The vortex wake of a prescribed-wake solution (``inflow.model: prescribed_wake``).

    Hub frame, lengths / R: x aft, y toward psi = 90 deg, z up along the shaft; each element
    leaves from the flapped blade, (r - flap_hinge) sin(flap) above the shaft plane.
    ``tip_vortex[l, k]`` is the tip-vortex node of age ``age_deg[k]`` behind the reference blade
    when that blade is at ``psi_deg[l]``: shape (J, K + 1, 3), K = turns J. ``gamma_max``: the
    far-wake strengths Gamma_j / (Omega R^2), the maximum bound circulation at each azimuth."""

    geometry: str  # rigid | two_stage | landgrebe | kocurek_tangler
    far_wake: str  # the far-wake model used: helix | cylinder (| none)
    K1: float  # tip-vortex constants of the final geometry
    K2: float
    K3: float
    K4: float
    age_deg: np.ndarray  # (K + 1,)
    psi_deg: np.ndarray  # (J,)
    tip_vortex: np.ndarray  # (J, K + 1, 3)
    gamma_max: np.ndarray  # (J,)
    flap_deg: np.ndarray  # (J,) blade flap angle the geometry was built with
    flap_hinge: float  # e / R of that flap angle
    # Age (deg) of the first crossing of the reference blade's tip vortex with a blade, (J,)
    # (NaN: none); and every crossing within 0.2 R: a record array with fields psi_deg, blade,
    # age_deg, r (/ R), miss (/ R, vortex above the blade > 0), angle_deg.
    intersection_age_deg: np.ndarray
    passages: np.ndarray
    circulation_iterations: int
    geometry_updates: int
    blades: int  # N: blade m's vortex at psi is the reference blade's at psi + m 360 / N
    _solution: Any = field(repr=False, compare=False)  # the _core.RotorSolution (not output)

    def to_vtp(self, path: Any, psi_deg: float = 0.0) -> Any:
        """ParaView file of all blades' tip vortices at ``psi_deg`` (rotorcraft.paraview)."""
        from .paraview import write_wake_vtp

        return write_wake_vtp(self, path, psi_deg)

    def passages_to_vtp(self, path: Any) -> Any:
        """ParaView points of every close blade-vortex passage, with miss distance, crossing
        angle and age (rotorcraft.paraview.write_passages_vtp)."""
        from .paraview import write_passages_vtp

        return write_passages_vtp(self, path)

    def to_pvd(self, folder: Any, name: str = "wake") -> Any:
        """ParaView time series over the stored azimuths (rotorcraft.paraview)."""
        from .paraview import write_wake_pvd

        return write_wake_pvd(self, folder, name)

    def induced_velocity(self, points: Any, psi_deg: float | None = None) -> np.ndarray:
        """Velocity / (Omega R) the wake induces at field points off the blade.

        Args:
            points: array-like (P, 3) of x, y, z / R in the hub frame above.
            psi_deg: the reference blade at the nearest stored azimuth (``psi_deg`` of this
                wake); None: the mean over the J azimuths (the time-averaged velocity, as the
                seed uses off the disk).

        Returns:
            (P, 3) array of u, v, w / (Omega R) along x, y, z (w < 0: downward).
        """
        pts = _vectors("points", points)
        J = len(self.psi_deg)
        if psi_deg is None:
            indices = range(J)
        else:
            if isinstance(psi_deg, bool) or not isinstance(psi_deg, numbers.Real) or not (
                math.isfinite(psi_deg)
            ):
                raise ValueError(f"psi_deg: expected a finite number (deg) or None, got "
                                 f"{psi_deg!r}")
            indices = [math.floor(float(psi_deg) / (360.0 / J) + 0.5) % J]  # ties: upward
        if pts.shape[0] == 0:
            return np.zeros((0, 3))
        total = np.zeros((pts.shape[0], 3))
        for j in indices:
            total += np.asarray(_core.wake_induced_velocity(self._solution, pts, j))
        return total / len(indices)


@dataclass(frozen=True)
class TrimInfo:
    """Trim outcome. ``jacobian``: d(target)/d(variable) with variables in radians."""

    status: str
    converged: bool
    iterations: int
    targets: tuple[str, ...]
    variables: tuple[str, ...]
    target_values: np.ndarray
    achieved: np.ndarray
    residuals: np.ndarray
    jacobian: np.ndarray
    residual_history: np.ndarray
    message: str
    stages: tuple[str, ...] = ()  # staged trim (vortex wake): "uniform: converged in 3 ...", ...


@dataclass(frozen=True)
class SolveInfo:
    """Outcome of the periodic solution (harmonic balance and inflow iterations)."""

    status: str
    converged: bool
    inflow_iterations: int
    revolutions: int
    motion_residual: float
    inflow_residual: float
    motion_history: np.ndarray
    inflow_history: np.ndarray
    message: str
    free_wake_iterations: int = 0  # free wake: relaxation sweeps, all geometry updates
    geometry_history: np.ndarray = field(default_factory=lambda: np.zeros(0))  # rms change / R
    # free wake: rms node change / R of every relaxation sweep or age-integration iteration
    free_wake_history: np.ndarray = field(default_factory=lambda: np.zeros(0))
    free_wake_interactions: float = 0.0  # free wake: Biot-Savart segment-point evaluations


def _jsonable(value: Any) -> Any:
    """Plain JSON types: arrays to lists, complex to {real, imag}, non-finite floats to None."""
    if isinstance(value, np.ndarray):
        if np.iscomplexobj(value):
            return {"real": _jsonable(value.real), "imag": _jsonable(value.imag)}
        return _jsonable(value.tolist())
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        x = float(value)
        return x if math.isfinite(x) else None
    return value


def _record(obj: Any) -> dict[str, Any]:
    """The public fields of a dataclass (``_``-prefixed ones hold C++ objects, not output)."""
    return {f.name: getattr(obj, f.name) for f in fields(obj) if not f.name.startswith("_")}


class Solution:
    """A rotor solution (``_core.RotorSolution``) with summary and array views.

    Args:
        core: the ``_core.RotorSolution``.
        case: the Case it solved (kept for output), if known.
        trimmed: whether a trim was asked for and the case has one; ``None``: inferred from
            the trim report (a trim with targets).
    """

    def __init__(self, core: Any, case: Case | None = None, trimmed: bool | None = None) -> None:
        self.core = core
        self.case = case
        self.trimmed = bool(len(core.trim.targets)) if trimmed is None else bool(trimmed)

    # Scalars ---------------------------------------------------------------------------------

    @property
    def converged(self) -> bool:
        """The periodic solution converged and, when trimmed, the trim converged."""
        ok = _name(self.core.info.status) == "converged"
        if self.trimmed:
            ok = ok and _name(self.core.trim.status) == "converged"
        return ok

    @property
    def name(self) -> str:
        """The case name."""
        return self.case.name if self.case is not None else ""

    def summary(self) -> dict[str, Any]:
        """A flat dict of Python floats, ints, bools and strings (JSON-serialisable).

        Contract keys (docs/case-format.md): CT, CQ, CP, CT_over_sigma, CP_over_sigma,
        figure_of_merit, collective_deg, cyclic_cos_deg, cyclic_sin_deg, beta0_deg, beta1c_deg,
        beta1s_deg, inflow_ratio, converged, iterations; and more (see the docs)."""
        s = self.core
        hub, power, info, trim = s.hub, s.power, s.info, s.trim
        sigma = float(s.sigma)

        def over_sigma(x: float) -> float:
            return float(x) / sigma if sigma else math.nan

        out: dict[str, Any] = {
            "name": self.name,
            "CT": float(hub.CT),
            "CQ": float(hub.CQ),
            "CP": float(s.CP),
            "CT_over_sigma": over_sigma(hub.CT),
            "CP_over_sigma": over_sigma(s.CP),
            "figure_of_merit": float(s.figure_of_merit),
            "collective_deg": _deg(s.collective),
            "cyclic_cos_deg": _deg(s.cyclic_cos),
            "cyclic_sin_deg": _deg(s.cyclic_sin),
            "beta0_deg": _deg(s.beta0),
            "beta1c_deg": _deg(s.beta1c),
            "beta1s_deg": _deg(s.beta1s),
            "inflow_ratio": float(s.lambda_mean),
            "converged": self.converged,
            "iterations": int(trim.iterations if self.trimmed else info.inflow_iterations),
        }
        for key in ("CH", "CY", "CMx", "CMy"):
            out[key] = float(getattr(hub, key))
        for key in ("CQ", "CH", "CY", "CMx", "CMy"):
            out[f"{key}_over_sigma"] = over_sigma(getattr(hub, key))
        for key in ("CT", "CH", "CY", "CMx", "CMy"):
            out[f"{key}_tpp"] = float(getattr(hub, f"{key}_tpp"))
            out[f"{key}_tpp_over_sigma"] = over_sigma(getattr(hub, f"{key}_tpp"))
        out["CX"] = float(s.CX)
        out["CX_over_sigma"] = over_sigma(s.CX)
        for part in ("induced", "profile", "parasite", "climb"):
            out[f"CP_{part}"] = float(getattr(power, part))
            out[f"CP_{part}_over_sigma"] = over_sigma(getattr(power, part))
        out.update(
            {
                "lambda_i": float(s.lambda_i_mean),
                "kappa_x": float(s.kappa_x),
                "kappa_y": float(s.kappa_y),
                "mu": float(s.mu),
                "mu_z": float(s.mu_z),
                "shaft_angle_deg": _deg(s.shaft_angle),
                # Tip-path-plane angle of attack, positive aft: the shaft tilt less the forward
                # tilt of the tip-path plane relative to the shaft (beta_1c).
                "tpp_angle_deg": _deg(s.shaft_angle - s.beta1c),
                "status": _name(info.status),
                "trim_status": _name(trim.status) if self.trimmed else "none",
                "trimmed": self.trimmed,
                "trim_iterations": int(trim.iterations),
                "inflow_iterations": int(info.inflow_iterations),
                "revolutions": int(info.revolutions),
                "motion_residual": float(info.motion_residual),
                "inflow_residual": float(info.inflow_residual),
                "tip_mach": float(s.tip_mach),
                "sigma": sigma,
                "blades": int(s.blades),
                "lock_number": float(s.lock_number),
            }
        )
        if "lag" in list(s.dof_names):
            out["zeta0_deg"] = _deg(s.zeta0)
            out["zeta1c_deg"] = _deg(s.zeta1c)
            out["zeta1s_deg"] = _deg(s.zeta1s)
        wake = getattr(s, "wake", None)  # only with a vortex wake, like the lag keys above
        if wake is not None and wake.present:
            for key in ("K1", "K2", "K3", "K4"):
                out[f"wake_{key}"] = float(getattr(wake, key))
            out["wake_circulation_iterations"] = int(wake.circulation_iterations)
            out["wake_geometry_updates"] = int(wake.geometry_updates)
        return out

    # Arrays ----------------------------------------------------------------------------------

    @property
    def inflow(self) -> Inflow:
        """Induced and total inflow ratio over (r, psi)."""
        s = self.core
        return Inflow(
            r=_array(s.r),
            psi=_psi_deg(s),
            induced=_array(s.inflow_induced),
            total=_array(s.inflow_total),
        )

    @property
    def sections(self) -> Sections:
        """Section angle of attack, Mach number, coefficients, loads and velocities."""
        s = self.core
        names = (
            "mach",
            "cl",
            "cd",
            "cm",
            "lift",
            "drag",
            "moment",
            "fz",
            "fx",
            "fr",
            "u_T",
            "u_P",
            "u_R",
            "circulation",
        )
        return Sections(
            r=_array(s.r),
            psi=_psi_deg(s),
            alpha_deg=np.degrees(_array(s.alpha)),
            **{n: _array(getattr(s, n)) for n in names},
        )

    @property
    def motion(self) -> Motion:
        """Degrees of freedom, their histories over azimuth and harmonics, in degrees."""
        s = self.core
        return Motion(
            dof_names=tuple(s.dof_names),
            psi=_psi_deg(s),
            history=np.degrees(_array(s.dof_history)),
            harmonics=_array(s.dof_harmonics, complex) * (180.0 / math.pi),
        )

    @property
    def blade_loads(self) -> BladeLoads | None:
        """Elastic-blade loads at radial stations over azimuth (None for a rigid blade)."""
        b = self.core.blade_loads
        if not b.present:
            return None
        return BladeLoads(r_over_R=_array(b.r), psi_deg=_psi_deg(self.core),
                          pitch_link_moment=_array(b.pitch_link_moment),
                          **{k: _array(getattr(b, k)) for k in BLADE_LOAD_NAMES})

    @property
    def hub(self) -> Hub:
        """Mean hub loads, their histories over azimuth and their harmonics."""
        h = self.core.hub
        means = {
            k: float(getattr(h, k))
            for k in (
                "CT",
                "CH",
                "CY",
                "CQ",
                "CMx",
                "CMy",
                "CT_tpp",
                "CH_tpp",
                "CY_tpp",
                "CMx_tpp",
                "CMy_tpp",
            )
        }
        return Hub(
            **means,
            psi=_psi_deg(self.core),
            columns=HUB_COLUMNS,
            history=_array(h.history),
            harmonic_numbers=_array(h.harmonic_numbers, int),
            harmonics_cos=_array(h.harmonics_cos),
            harmonics_sin=_array(h.harmonics_sin),
        )

    @property
    def wake(self) -> Wake | None:
        """The vortex wake (prescribed-wake inflow), or None for the other inflow models."""
        w = getattr(self.core, "wake", None)  # None from a _core built before the wake output
        if w is None or not w.present:
            return None
        age = _array(w.age)
        psi = _psi_deg(self.core)
        return Wake(
            geometry=str(w.geometry),
            far_wake=str(w.far_wake),
            K1=float(w.K1),
            K2=float(w.K2),
            K3=float(w.K3),
            K4=float(w.K4),
            age_deg=np.degrees(age),
            psi_deg=psi,
            # Row l (K + 1) + k of the C++ matrix is node k behind the blade at psi_l.
            tip_vortex=_array(w.tip_vortex).reshape(len(psi), len(age), 3),
            gamma_max=_array(w.gamma_max),
            flap_deg=np.degrees(_array(w.flap)),
            flap_hinge=float(w.flap_hinge),
            intersection_age_deg=np.degrees(_array(getattr(w, "intersection_age", []))),
            passages=_passages(_array(getattr(w, "passages", np.zeros((0, 6)))), psi),
            circulation_iterations=int(w.circulation_iterations),
            geometry_updates=int(w.geometry_updates),
            blades=int(self.core.blades),
            _solution=self.core,
        )

    @property
    def trim_info(self) -> TrimInfo:
        """The trim report (converged with 0 iterations when not trimmed)."""
        t = self.core.trim
        return TrimInfo(
            status=_name(t.status),
            converged=_name(t.status) == "converged",
            iterations=int(t.iterations),
            targets=tuple(t.targets),
            variables=tuple(t.variables),
            target_values=_array(t.target_values),
            achieved=_array(t.achieved),
            residuals=_array(t.residuals),
            jacobian=_array(t.jacobian),
            residual_history=_array(t.residual_history),
            message=str(t.message),
            stages=tuple(getattr(t, "stages", ())),
        )

    @property
    def info(self) -> SolveInfo:
        """The periodic-solution report: status, iteration counts and residual histories."""
        i = self.core.info
        return SolveInfo(
            status=_name(i.status),
            converged=_name(i.status) == "converged",
            inflow_iterations=int(i.inflow_iterations),
            revolutions=int(i.revolutions),
            motion_residual=float(i.motion_residual),
            inflow_residual=float(i.inflow_residual),
            motion_history=_array(i.motion_history),
            inflow_history=_array(i.inflow_history),
            message=str(i.message),
            free_wake_iterations=int(getattr(i, "free_wake_iterations", 0)),
            geometry_history=_array(getattr(i, "geometry_history", [])),
            free_wake_history=_array(getattr(i, "free_wake_history", [])),
            free_wake_interactions=float(getattr(i, "free_wake_interactions", 0.0)),
        )

    # Output ----------------------------------------------------------------------------------

    def to_dict(self, arrays: bool = True) -> dict[str, Any]:
        """JSON-ready dict: the summary keys at the top level, ``case`` (the case data, when
        known) and, with ``arrays``, ``arrays`` holding inflow, sections, motion, hub, trim,
        info and (with a vortex wake) wake as lists. Non-finite numbers become null."""
        out: dict[str, Any] = _jsonable(self.summary())
        if self.case is not None:
            out["case"] = _jsonable(self.case.data)
        if arrays:
            out["arrays"] = _jsonable(
                {
                    "inflow": _record(self.inflow),
                    "sections": _record(self.sections),
                    "motion": _record(self.motion),
                    "hub": _record(self.hub),
                    "trim": _record(self.trim_info),
                    "info": _record(self.info),
                }
            )
            wake = self.wake
            if wake is not None:  # only with a vortex wake, like the lag keys of the summary
                out["arrays"]["wake"] = _jsonable(_record(wake))
        return out

    def save_json(self, path: str | os.PathLike[str], arrays: bool = True) -> None:
        """Writes :meth:`to_dict` as JSON."""
        text = json.dumps(self.to_dict(arrays=arrays), indent=1, allow_nan=False)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text + "\n")

    def __repr__(self) -> str:
        s = self.summary()
        return (
            f"Solution({s['name']!r}, status={s['status']}, CT/sigma={s['CT_over_sigma']:.5f}"
            f", converged={s['converged']})"
        )
