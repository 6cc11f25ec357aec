"""Plots of rotor results (matplotlib): performance polars, trim controls and flapping against
advance ratio, disk maps of the airloads and the inflow, the tip-vortex geometry, fan plots,
and of stability results: Coleman diagrams and root loci.

``rc.plots`` is imported on first use, and matplotlib only when a function draws, so
``import rotorcraft`` works without matplotlib. Every function takes its data and an optional
``ax`` (None: a new figure), labels the axes with symbols and units, returns the Axes (a Figure
for the multi-panel plots) and never calls ``plt.show()``.

Sweep results are an ``xarray.Dataset`` as ``rc.sweep`` returns: one dimension per swept dotted
key path (``operating.advance_ratio``, ``trim.targets.CT_over_sigma``, ...) with coordinates of
the same names, data variables named by the numeric ``Solution.summary()`` keys
(``CT_over_sigma``, ``CP_over_sigma``, ``figure_of_merit``, ``collective_deg``, ``beta1s_deg``,
``mu``, ...), and ``converged`` (bool). Points that did not converge are drawn as hollow markers
and left out of the lines (``unconverged="hollow"``), or left out altogether
(``unconverged="omit"``); NaN values are always left out.

Disk maps follow docs/case-format.md: the azimuth psi is 0 with the blade pointing downstream
(aft, drawn at the bottom: the nose points up the page) and increases in the direction of
rotation, counter-clockwise seen from above for a counter-clockwise rotor (the advancing side,
psi = 90 deg, on the right) and clockwise for a clockwise rotor.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

__all__ = [
    "AIRLOAD_QUANTITIES",
    "INFLOW_QUANTITIES",
    "airloads_disk",
    "bode",
    "coleman_diagram",
    "flight_modes_vs_speed",
    "controls_vs_advance_ratio",
    "fan_plot",
    "figure_of_merit",
    "flapping_vs_advance_ratio",
    "aircraft_trim_vs_speed",
    "power_required",
    "inflow_disk",
    "performance",
    "root_locus",
    "time_history",
    "vibration",
    "wake_geometry",
]

ADVANCE_RATIO_KEYS = ("operating.advance_ratio", "operating.speed", "mu")
"""Names searched, in order, for the advance-ratio dimension of a sweep."""

# Axis labels of summary keys and sweep keys (mathtext).
_LABELS = {
    "CT_over_sigma": r"$C_T/\sigma$",
    "CP_over_sigma": r"$C_P/\sigma$",
    "CQ_over_sigma": r"$C_Q/\sigma$",
    "CT": r"$C_T$",
    "CP": r"$C_P$",
    "figure_of_merit": "figure of merit FM",
    "collective_deg": r"collective $\theta_0$ (deg)",
    "cyclic_cos_deg": r"lateral cyclic $\theta_{1c}$ (deg)",
    "cyclic_sin_deg": r"longitudinal cyclic $\theta_{1s}$ (deg)",
    "beta0_deg": r"coning $\beta_0$ (deg)",
    "beta1c_deg": r"longitudinal flapping $\beta_{1c}$ (deg)",
    "beta1s_deg": r"lateral flapping $\beta_{1s}$ (deg)",
    "mu": r"advance ratio $\mu$",
    "operating.advance_ratio": r"advance ratio $\mu = V/\Omega R$",
    "operating.speed": "speed V (m/s)",
    "operating.shaft_angle_deg": r"$\alpha_s$ (deg)",
    "trim.targets.CT_over_sigma": r"$C_T/\sigma$",
    "trim.targets.CT": r"$C_T$",
    "controls.collective_deg": r"$\theta_0$ (deg)",
    "rotor.rpm": "rotor speed (rpm)",
    "rotor.omega": r"rotor speed $\Omega$ (rad/s)",
    "rotor.tip_speed": r"tip speed $\Omega R$ (m/s)",
    "speed_m_s": "speed V (m/s)",
    "power_W": "power (kW)",
    "collective_stick_deg": "collective stick (deg)",
    "lateral_stick_deg": "lateral stick (deg)",
    "longitudinal_stick_deg": "longitudinal stick (deg)",
    "pedal_deg": "pedal (deg)",
    "pitch_attitude_deg": r"pitch attitude $\theta$ (deg)",
    "roll_attitude_deg": r"roll attitude $\phi$ (deg)",
}
# Short symbols for legends ("mu = 0.1").
_SYMBOLS = {
    "operating.advance_ratio": r"$\mu$",
    "mu": r"$\mu$",
    "operating.speed": "V",
    "operating.shaft_angle_deg": r"$\alpha_s$",
    "trim.targets.CT_over_sigma": r"$C_T/\sigma$",
    "trim.targets.CT": r"$C_T$",
    "controls.collective_deg": r"$\theta_0$",
    "collective_deg": r"$\theta_0$",
    "cyclic_cos_deg": r"$\theta_{1c}$",
    "cyclic_sin_deg": r"$\theta_{1s}$",
    "beta0_deg": r"$\beta_0$",
    "beta1c_deg": r"$\beta_{1c}$",
    "beta1s_deg": r"$\beta_{1s}$",
}
_UNITS = {"operating.speed": " m/s", "operating.shaft_angle_deg": " deg",
          "controls.collective_deg": " deg"}

AIRLOAD_QUANTITIES: dict[str, tuple[str, str]] = {
    "normal_force": (r"section normal force $M^2 c_n$", "section normal force, M^2 (c_l cos alpha + c_d sin alpha)"),
    "alpha_deg": (r"angle of attack $\alpha$ (deg)", "Sections.alpha_deg"),
    "mach": ("section Mach number M", "Sections.mach"),
    "cl": (r"lift coefficient $c_l$", "Sections.cl"),
    "cd": (r"drag coefficient $c_d$", "Sections.cd"),
    "cm": (r"moment coefficient $c_m$", "Sections.cm"),
    "lift": (r"lift $L'/\rho(\Omega R)^2R$", "Sections.lift"),
    "drag": (r"drag $D'/\rho(\Omega R)^2R$", "Sections.drag"),
    "moment": (r"pitch moment $M'/\rho(\Omega R)^2R^2$", "Sections.moment"),
    "fz": (r"vertical force $F_z'/\rho(\Omega R)^2R$", "Sections.fz (hub plane normal)"),
    "fx": (r"in-plane force $F_x'/\rho(\Omega R)^2R$", "Sections.fx"),
    "fr": (r"radial force $F_r'/\rho(\Omega R)^2R$", "Sections.fr"),
    "u_T": (r"$u_T/\Omega R$", "Sections.u_T"),
    "u_P": (r"$u_P/\Omega R$", "Sections.u_P"),
    "u_R": (r"$u_R/\Omega R$", "Sections.u_R"),
    "circulation": (r"bound circulation $\Gamma/\Omega R^2$", "Sections.circulation"),
}
"""``airloads_disk`` quantities: name -> (colorbar label, source)."""

INFLOW_QUANTITIES: dict[str, str] = {
    "total": r"inflow ratio $\lambda = \mu_z + \lambda_i$ (positive down)",
    "induced": r"induced inflow ratio $\lambda_i$ (positive down)",
}
"""``inflow_disk`` quantities: name (an ``Inflow`` field) -> colorbar label."""


def _plt() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("rotorcraft.plots needs matplotlib: pip install matplotlib") from exc
    return plt


def _label(name: str) -> str:
    return _LABELS.get(name, name)


def _value_text(name: str, value: Any) -> str:
    symbol = _SYMBOLS.get(name, name)
    if isinstance(value, (float, np.floating)):
        text = f"{float(value):.4g}"
    else:
        text = str(value)
    return f"{symbol} = {text}{_UNITS.get(name, '')}"


# Line data ----------------------------------------------------------------------------------


class _Line:
    """One curve: x, y and the converged flag of each point, and its legend label."""

    def __init__(self, label: str | None, x: np.ndarray, y: dict[str, np.ndarray],
                 converged: np.ndarray) -> None:
        self.label = label
        self.x = x
        self.y = y
        self.converged = converged


def _is_dataset(data: Any) -> bool:
    return hasattr(data, "data_vars") and hasattr(data, "dims")


def _solution_table(solutions: Sequence[Any]) -> dict[str, np.ndarray]:
    rows = [s.summary() for s in solutions]
    keys = [k for k, v in rows[0].items() if isinstance(v, (bool, int, float))]
    return {k: np.array([r.get(k, math.nan) for r in rows]) for k in keys}


def _advance_ratio_dim(ds: Any) -> str | None:
    for name in ADVANCE_RATIO_KEYS:
        if name in ds.dims:
            return name
    return None


def _dataset_lines(ds: Any, x: str, ys: Sequence[str], along: str | None,
                   by: str | None) -> list[_Line]:
    """Lines of a sweep Dataset: ``along`` varies along each line, one line per ``by`` value."""
    import xarray as xr

    for name in (x, *ys):
        if name not in ds.variables:
            raise ValueError(f"data: the Dataset has no variable {name!r}; it has "
                             f"{', '.join(map(str, ds.variables))}")
    dims = [str(d) for d in ds.dims]
    if along is None:
        along = x if x in dims else next((d for d in dims if d != by), None)
    if by is None:
        rest = [d for d in dims if d != along]
        if len(rest) > 1:
            raise ValueError(f"by: the Dataset has dimensions {dims}; name the dimension of "
                             "the lines (by=...) and select the others first (ds.sel / ds.isel)")
        by = rest[0] if rest else None
    for name, value in (("along", along), ("by", by)):
        if value is not None and value not in dims:
            raise ValueError(f"{name}: got {value!r}; expected one of the dimensions {dims}")
    extra = [d for d in dims if d not in (along, by)]
    if extra:
        raise ValueError(f"data: dimensions {extra} are neither along={along!r} nor by={by!r}; "
                         "select them first (ds.sel / ds.isel)")
    names = [x, *ys]
    conv = ds["converged"] if "converged" in ds.variables else xr.full_like(ds[x], True, bool)
    arrays = xr.broadcast(*(ds[n] for n in names), conv)
    order = [d for d in (by, along) if d is not None]
    arrays = [a.transpose(*order).values for a in arrays]
    if by is None:
        arrays = [a[np.newaxis] for a in arrays]
        labels: list[str | None] = [None]
    else:
        labels = [_value_text(by, v) for v in ds[by].values]
    lines = []
    for i, label in enumerate(labels):
        lines.append(_Line(label, np.asarray(arrays[0][i], float),
                           {n: np.asarray(arrays[1 + j][i], float) for j, n in enumerate(ys)},
                           np.asarray(arrays[-1][i], bool)))
    return lines


def _lines(data: Any, x: str, ys: Sequence[str], along: str | None = None,
           by: str | None = None) -> list[_Line]:
    """Lines from a sweep Dataset, a list of Solutions or a mapping label -> list."""
    if _is_dataset(data):
        return _dataset_lines(data, x, ys, along, by)
    groups: Mapping[Any, Sequence[Any]]
    if isinstance(data, Mapping):
        groups = data
    elif isinstance(data, Sequence) and not isinstance(data, str) and len(data):
        groups = {None: data}
    else:
        raise ValueError(f"data: got {type(data).__name__}; expected an xarray.Dataset from "
                         "rc.sweep, a list of rc.Solution, or a dict label -> list of Solution")
    lines = []
    for label, solutions in groups.items():
        if not len(solutions):
            continue
        table = _solution_table(solutions)
        lines.append(_Line(None if label is None else str(label), table[x].astype(float),
                           {n: table[n].astype(float) for n in ys},
                           table.get("converged", np.ones(len(solutions))).astype(bool)))
    return lines


def _check_unconverged(unconverged: str) -> None:
    if unconverged not in ("hollow", "omit"):
        raise ValueError(f"unconverged: got {unconverged!r}; expected 'hollow' or 'omit'")


_UNCONVERGED = "rotorcraft-unconverged"  # gid of the hollow markers


def _draw(ax: Any, x: np.ndarray, y: np.ndarray, converged: np.ndarray, label: str | None,
          unconverged: str, **style: Any) -> None:
    """A line with filled markers through the converged points; hollow markers elsewhere."""
    good = converged & np.isfinite(x) & np.isfinite(y)
    order = np.argsort(x[good], kind="stable") if style.pop("sort", False) else slice(None)
    (line,) = ax.plot(x[good][order], y[good][order], marker=style.pop("marker", "o"),
                      ms=4, label=label, **style)
    bad = ~converged & np.isfinite(x) & np.isfinite(y)
    if unconverged == "hollow" and bad.any():
        # Left out of the view (see _finish): a failed trim's last iterate can lie far off
        # (negative thrust, several times the power) and would squash the converged curves;
        # outside the view it is clipped.
        ax.plot(x[bad], y[bad], ls="none", marker=line.get_marker(), ms=6, mfc="none",
                mec=line.get_color(), gid=_UNCONVERGED)


def _new_axes(ax: Any, figsize: tuple[float, float] = (5.5, 4.2)) -> Any:
    if ax is not None:
        return ax
    _, ax = _plt().subplots(figsize=figsize, layout="constrained")
    return ax


def _finish(ax: Any, legend: bool, unconverged_shown: bool, title: str | None) -> None:
    """Legend (with a 'not converged' entry when hollow markers were drawn), title, grid; the
    view fitted to the converged points only."""
    hollow = [ln for ln in ax.get_lines() if ln.get_gid() == _UNCONVERGED]
    if hollow and len(hollow) < len(ax.get_lines()):
        for ln in hollow:
            ln.set_visible(False)
        ax.relim(visible_only=True)
        ax.autoscale_view()
        for ln in hollow:
            ln.set_visible(True)
        ax.set_autoscale_on(False)
    if unconverged_shown:
        ax.plot([], [], ls="none", marker="o", mfc="none", mec="0.4", label="not converged")
    if legend or unconverged_shown:
        ax.legend(fontsize=8)
    if title:
        ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)


def _hollow(lines: Sequence[_Line], unconverged: str) -> bool:
    return unconverged == "hollow" and any((~line.converged).any() for line in lines)


# Performance --------------------------------------------------------------------------------


def performance(data: Any, ax: Any = None, *, along: str | None = None, by: str | None = None,
                unconverged: str = "hollow", title: str | None = None) -> Any:
    """Rotor performance polar: C_T/sigma (vertical) against C_P/sigma (horizontal).

    Args:
        data: an ``xarray.Dataset`` from ``rc.sweep`` (variables ``CT_over_sigma``,
            ``CP_over_sigma``, ``converged``), a list of ``rc.Solution`` (one line, in the
            order given) or a dict label -> list of ``rc.Solution`` (one line each).
        ax: the Axes to draw on (None: a new figure).
        along: the sweep dimension that varies along each line (default: the first dimension
            that is not the advance ratio, e.g. ``trim.targets.CT_over_sigma``).
        by: the dimension with one line per value (default: the remaining one, e.g.
            ``operating.advance_ratio``; legend). Select any further dimensions first.
        unconverged: ``"hollow"`` (default): non-converged points as hollow markers, not joined
            by the line; ``"omit"``: not drawn.
        title: axes title.

    Returns:
        the Axes.
    """
    return _xy_plot(data, ax, "CP_over_sigma", "CT_over_sigma", along, by, unconverged, title,
                    r"power coefficient / solidity $C_P/\sigma$",
                    r"thrust coefficient / solidity $C_T/\sigma$")


def figure_of_merit(data: Any, ax: Any = None, *, along: str | None = None,
                    by: str | None = None, unconverged: str = "hollow",
                    title: str | None = None) -> Any:
    """Figure of merit FM = C_T^1.5 / (sqrt(2) C_P) against C_T/sigma (a hover measure: at
    mu > 0 it is only the same ratio). Arguments as :func:`performance`. Returns the Axes."""
    return _xy_plot(data, ax, "CT_over_sigma", "figure_of_merit", along, by, unconverged, title,
                    r"thrust coefficient / solidity $C_T/\sigma$",
                    r"figure of merit $FM = C_T^{3/2}/(\sqrt{2}\,C_P)$")


def _xy_plot(data: Any, ax: Any, x: str, y: str, along: str | None, by: str | None,
             unconverged: str, title: str | None, xlabel: str, ylabel: str) -> Any:
    """One sweep variable against another, one line per value of ``by``."""
    _check_unconverged(unconverged)
    along = _default_along(data, along, by)
    lines = _lines(data, x, [y], along, by)
    ax = _new_axes(ax)
    for line in lines:
        _draw(ax, line.x, line.y[y], line.converged, line.label, unconverged)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    _finish(ax, any(line.label for line in lines), _hollow(lines, unconverged), title)
    return ax


def _default_along(data: Any, along: str | None, by: str | None) -> str | None:
    """For the performance plots: the first dimension that is neither ``by`` nor mu."""
    if along is not None or not _is_dataset(data):
        return along
    dims = [str(d) for d in data.dims]
    mu = _advance_ratio_dim(data)
    candidates = [d for d in dims if d != by and d != mu]
    if candidates:
        return candidates[0]
    return next((d for d in dims if d != by), None)


# Trim results against advance ratio ------------------------------------------------------------


def _vs_advance_ratio(data: Any, names: Sequence[str], ax: Any, by: str | None,
                      unconverged: str, title: str | None) -> Any:
    _check_unconverged(unconverged)
    plt = _plt()
    if _is_dataset(data):
        dim = _advance_ratio_dim(data)
        if dim in ("operating.advance_ratio", "mu"):
            x = dim
        else:
            # A zipped sweep (one "point" dimension with the swept keys as coordinates), or a
            # sweep of the speed: the advance-ratio coordinate or the summary's mu along the
            # remaining dimension.
            x = next((n for n in ("operating.advance_ratio", "mu") if n in data.variables), None)
            if x is None:
                raise ValueError(f"data: no advance-ratio dimension or variable "
                                 f"({', '.join(ADVANCE_RATIO_KEYS)}); dimensions "
                                 f"{list(data.dims)}")
            if dim is None:
                dims = [str(d) for d in data.dims if d != by]
                dim = dims[0] if dims else None
        lines = _lines(data, x, names, dim, by)
        xlabel = _label(x)
    else:
        lines = _lines(data, "mu", names)
        xlabel = _label("mu")
    single = ax is not None and not isinstance(ax, (Sequence, np.ndarray))
    if ax is None:
        fig, axes = plt.subplots(1, len(names), figsize=(4.0 * len(names), 3.6), sharex=True,
                                 layout="constrained")
    elif single:
        axes = [ax] * len(names)
        fig = ax.figure
    else:
        axes = list(np.ravel(ax))
        if len(axes) != len(names):
            raise ValueError(f"ax: got {len(axes)} axes; expected one Axes or {len(names)}")
        fig = axes[0].figure
    styles = ("-", "--", ":", "-.")
    markers = ("o", "s", "^", "D", "v")
    for j, (name, a) in enumerate(zip(names, axes)):
        for i, line in enumerate(lines):
            style: dict[str, Any] = {"sort": True}
            label = line.label
            if single:  # colour by quantity, line style by group
                style.update(color=f"C{j}", ls=styles[i % len(styles)],
                             marker=markers[i % len(markers)])
                label = _SYMBOLS.get(name, name) + (f", {line.label}" if line.label else "")
            _draw(a, line.x, line.y[name], line.converged, label, unconverged, **style)
        a.set_xlabel(xlabel)
        a.set_ylabel("angle (deg)" if single else _label(name))
        if not single:
            first = j == 0
            _finish(a, first and any(line.label for line in lines),
                    first and _hollow(lines, unconverged), None)
    if single:
        _finish(axes[0], True, _hollow(lines, unconverged), title)
        return axes[0]
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def controls_vs_advance_ratio(data: Any, ax: Any = None, *, by: str | None = None,
                              unconverged: str = "hollow", title: str | None = None) -> Any:
    """Trim controls against advance ratio: collective theta_0, lateral cyclic theta_1c and
    longitudinal cyclic theta_1s (deg).

    Args:
        data: an ``xarray.Dataset`` from ``rc.sweep`` with an ``operating.advance_ratio``
            dimension (else, along the swept dimension, e.g. ``point`` of a zipped sweep: the
            ``operating.advance_ratio`` coordinate, or the summary's ``mu``), or a list of
            ``rc.Solution`` / dict label -> list (x: the summary's ``mu``). Points are joined
            in order of increasing x.
        ax: None: a new figure of three panels; three Axes: one quantity each; one Axes: all
            three on it (colour by quantity, line style by ``by`` value).
        by: the dimension with one line per value (default: the other dimension; legend).
        unconverged: ``"hollow"`` (default) or ``"omit"``, as :func:`performance`.
        title: figure (or axes) title.

    Returns:
        the Figure (three panels) or the Axes (one Axes given).
    """
    return _vs_advance_ratio(data, ("collective_deg", "cyclic_cos_deg", "cyclic_sin_deg"), ax,
                             by, unconverged, title)


def flapping_vs_advance_ratio(data: Any, ax: Any = None, *, by: str | None = None,
                              unconverged: str = "hollow", title: str | None = None) -> Any:
    """Flapping harmonics against advance ratio: coning beta_0, longitudinal beta_1c and lateral
    beta_1s (deg; beta = beta_0 + beta_1c cos psi + beta_1s sin psi). Arguments and return as
    :func:`controls_vs_advance_ratio`."""
    return _vs_advance_ratio(data, ("beta0_deg", "beta1c_deg", "beta1s_deg"), ax, by,
                             unconverged, title)


# Disk maps ----------------------------------------------------------------------------------


# Aircraft (free-flight trim) against speed -----------------------------------------------------


def _speed_axis(data: Any) -> tuple[str, str | None]:
    """x variable and line dimension of an aircraft sweep: the swept operating.speed, or the
    summary's speed_m_s along the swept dimension (a sweep of operating.advance_ratio)."""
    if _is_dataset(data):
        if "operating.speed" in data.dims:
            return "operating.speed", "operating.speed"
        dims = [str(d) for d in data.dims]
        return "speed_m_s", dims[0] if len(dims) == 1 else None
    return "speed_m_s", None


def _aircraft_rotors(data: Any) -> list[str]:
    """Rotor names of an aircraft result: the prefixes of its '<rotor>.power_W' keys."""
    names = (list(map(str, data.variables)) if _is_dataset(data)
             else list(next(iter(data.values()) if isinstance(data, Mapping) else data)
                       [0].summary()))
    return [n[: -len(".power_W")] for n in names if n.endswith(".power_W")]


def power_required(data: Any, ax: Any = None, *, per_rotor: bool = True, by: str | None = None,
                   unconverged: str = "hollow", title: str | None = None) -> Any:
    """Power required against flight speed (the power bucket) of free-flight trims: the total
    shaft power ``power_W`` and, with ``per_rotor``, each rotor's ``<rotor>.power_W`` (kW).

    Args:
        data: an ``xarray.Dataset`` from ``rc.sweep`` of an aircraft case (trim.type
            free_flight) over ``operating.speed`` (or over ``operating.advance_ratio``: x is
            then the summary's ``speed_m_s``), or a list of aircraft solutions / dict label ->
            list.
        ax: None: a new figure.
        per_rotor: also each rotor's power (dashed).
        by: the dimension with one line per value (e.g. a swept gross weight).
        unconverged: ``"hollow"`` (default) or ``"omit"``, as :func:`performance`.
        title: axes title.

    Returns:
        the Axes.
    """
    _check_unconverged(unconverged)
    x, along = _speed_axis(data)
    rotors = _aircraft_rotors(data) if per_rotor else []
    names = ["power_W"] + [f"{r}.power_W" for r in rotors]
    lines = _lines(data, x, names, along, by)
    ax = _new_axes(ax)
    for i, line in enumerate(lines):
        for j, name in enumerate(names):
            label = "total" if j == 0 else rotors[j - 1]
            if line.label:
                label = f"{label}, {line.label}"
            _draw(ax, line.x, line.y[name] / 1000.0, line.converged, label, unconverged,
                  color=f"C{j}", ls=("-", "--", ":", "-.")[i % 4], sort=True)
    ax.set_xlabel(_label(x))
    ax.set_ylabel(_label("power_W"))
    _finish(ax, True, _hollow(lines, unconverged), title)
    return ax


AIRCRAFT_TRIM_KEYS = ("collective_stick_deg", "longitudinal_stick_deg", "lateral_stick_deg",
                      "pedal_deg", "pitch_attitude_deg", "roll_attitude_deg")
"""The panels of :func:`aircraft_trim_vs_speed`: the pilot controls and the attitudes."""


def aircraft_trim_vs_speed(data: Any, *, by: str | None = None, keys: Sequence[str] =
                           AIRCRAFT_TRIM_KEYS, unconverged: str = "hollow",
                           title: str | None = None) -> Any:
    """Free-flight trim against flight speed: the pilot controls (collective, longitudinal and
    lateral stick, pedal) and the pitch and roll attitudes, one panel each (deg).

    Args:
        data: as :func:`power_required`.
        by: the dimension with one line per value.
        keys: the summary keys, one panel each (default ``AIRCRAFT_TRIM_KEYS``).
        unconverged: ``"hollow"`` (default) or ``"omit"``.
        title: figure title.

    Returns:
        the Figure.
    """
    _check_unconverged(unconverged)
    plt = _plt()
    x, along = _speed_axis(data)
    lines = _lines(data, x, list(keys), along, by)
    cols = min(3, len(keys))
    rows = math.ceil(len(keys) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.0 * cols, 3.2 * rows), sharex=True,
                             layout="constrained", squeeze=False)
    for j, (key, a) in enumerate(zip(keys, axes.ravel())):
        for line in lines:
            _draw(a, line.x, line.y[key], line.converged, line.label, unconverged, sort=True)
        a.set_xlabel(_label(x))
        a.set_ylabel(_label(key))
        _finish(a, j == 0 and any(line.label for line in lines),
                j == 0 and _hollow(lines, unconverged), None)
    for a in axes.ravel()[len(keys):]:
        a.set_visible(False)
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def _rotation_sign(solution: Any) -> int:
    """+1: counter-clockwise seen from above; -1: clockwise (from the case, if known)."""
    case = getattr(solution, "case", None)
    data = getattr(case, "data", None) or {}
    rotation = (data.get("rotor") or {}).get("rotation", "counterclockwise")
    return -1 if rotation == "clockwise" else 1


def _disk(solution: Any, r: np.ndarray, psi_deg: np.ndarray, values: np.ndarray, label: str,
          ax: Any, cmap: str, levels: int, title: str | None,
          vmin: float | None = None, vmax: float | None = None) -> Any:
    """Filled contours of values (len(r), len(psi)) on polar Axes, psi = 0 at the bottom."""
    plt = _plt()
    if ax is None:
        fig = plt.figure(figsize=(5.6, 4.8), layout="constrained")
        ax = fig.add_subplot(projection="polar")
    elif getattr(ax, "name", "") != "polar":
        raise ValueError("ax: expected polar Axes (fig.add_subplot(projection='polar')) or None")
    # Close the revolution (the value at psi = 360 deg is the one at 0) and resample linearly
    # to 1 deg, so that the filled contours follow the circles.
    psi_closed = np.append(psi_deg, psi_deg[0] + 360.0)
    z_closed = np.concatenate([values, values[:, :1]], axis=1)
    fine = np.linspace(psi_closed[0], psi_closed[-1], 361)
    z = np.array([np.interp(fine, psi_closed, row) for row in z_closed])
    psi = np.radians(fine)
    finite = z[np.isfinite(z)]
    lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    lo = lo if vmin is None else float(vmin)
    hi = hi if vmax is None else float(vmax)
    if hi <= lo:
        lo, hi = lo - 0.5 * max(abs(lo), 1e-12), hi + 0.5 * max(abs(hi), 1e-12)
    from matplotlib.ticker import MaxNLocator

    bounds = MaxNLocator(levels).tick_values(lo, hi)
    # Values beyond a given range take the end colours (extend) instead of leaving holes.
    contour = ax.contourf(psi, r, z, levels=bounds, cmap=cmap, extend="both")
    ax.set_theta_zero_location("S")  # psi = 0 aft: the blade over the tail
    ax.set_theta_direction(_rotation_sign(solution))
    ax.set_ylim(0.0, 1.0)
    ax.set_yticks([0.25, 0.5, 0.75, 1.0])
    ax.set_yticklabels(["0.25", "0.5", "0.75", "r/R = 1"], fontsize=7)
    ax.set_rlabel_position(135.0)
    ax.set_xticks(np.radians([0, 90, 180, 270]))
    ax.set_xticklabels([r"$\psi$ = 0° (aft)", "90° (adv.)", "180° (fwd)", "270° (ret.)"],
                       fontsize=8)
    ax.plot(np.linspace(0, 2 * np.pi, 181), np.full(181, float(np.min(r))), color="k", lw=0.6)
    ax.grid(True, alpha=0.4)
    cbar = ax.figure.colorbar(contour, ax=ax, shrink=0.85, pad=0.1)
    cbar.set_label(label)
    if title is None and hasattr(solution, "summary"):
        s = solution.summary()
        title = (f"{s['name']}\n" if s.get("name") else "") + (
            rf"$\mu$ = {s['mu']:.3f}, $C_T/\sigma$ = {s['CT_over_sigma']:.4f}")
    if title:
        ax.set_title(title, fontsize=9)
    return ax


def airloads_disk(solution: Any, quantity: str = "normal_force", ax: Any = None, *,
                  cmap: str = "viridis", levels: int = 24, title: str | None = None,
                  vmin: float | None = None, vmax: float | None = None) -> Any:
    """Disk map of a section quantity over radius r/R and azimuth psi (``Solution.sections``).

    Args:
        solution: an ``rc.Solution``.
        quantity: a key of :data:`AIRLOAD_QUANTITIES`: ``"normal_force"`` (default): the
            section normal force M^2 c_n = M^2 (c_l cos alpha + c_d sin alpha), normal to the
            chord; ``"alpha_deg"``, ``"mach"``, ``"cl"``, ``"cd"``, ``"cm"``; the loads
            ``"lift"``, ``"drag"``, ``"moment"``, ``"fz"``, ``"fx"``, ``"fr"`` (per span, over
            rho (Omega R)^2 R, moments over rho (Omega R)^2 R^2); ``"u_T"``, ``"u_P"``,
            ``"u_R"`` (/ Omega R); ``"circulation"`` (Gamma / Omega R^2).
        ax: polar Axes to draw on (None: a new figure).
        cmap, levels: the colour map and the number of filled contour levels.
        title: axes title (None: the case name, mu and C_T/sigma).
        vmin, vmax: the colour range (None: the data's; e.g. to keep the unloaded tip stations
            outboard of the tip-loss radius from setting it).

    Returns:
        the polar Axes (psi = 0 aft at the bottom, increasing in the direction of rotation;
        the black circle is the innermost aerodynamic station).
    """
    if quantity not in AIRLOAD_QUANTITIES:
        raise ValueError(f"quantity: got {quantity!r}; expected one of "
                         f"{', '.join(AIRLOAD_QUANTITIES)}")
    sec = solution.sections
    if quantity == "normal_force":
        alpha = np.radians(sec.alpha_deg)
        values = sec.mach**2 * (sec.cl * np.cos(alpha) + sec.cd * np.sin(alpha))
    else:
        values = getattr(sec, quantity)
    return _disk(solution, sec.r, sec.psi, np.asarray(values, float),
                 AIRLOAD_QUANTITIES[quantity][0], ax, cmap, levels, title, vmin, vmax)


def inflow_disk(solution: Any, quantity: str = "total", ax: Any = None, *,
                cmap: str = "coolwarm", levels: int = 24, title: str | None = None,
                vmin: float | None = None, vmax: float | None = None) -> Any:
    """Disk map of the inflow ratio (``Solution.inflow``) over r/R and psi.

    Args:
        solution: an ``rc.Solution``.
        quantity: ``"total"`` (default): lambda = mu_z + lambda_i; ``"induced"``: lambda_i
            (both positive down through the disk).
        ax, cmap, levels, title, vmin, vmax: as :func:`airloads_disk`.

    Returns:
        the polar Axes.
    """
    if quantity not in INFLOW_QUANTITIES:
        raise ValueError(f"quantity: got {quantity!r}; expected one of "
                         f"{', '.join(INFLOW_QUANTITIES)}")
    inflow = solution.inflow
    return _disk(solution, inflow.r, inflow.psi, np.asarray(getattr(inflow, quantity), float),
                 INFLOW_QUANTITIES[quantity], ax, cmap, levels, title, vmin, vmax)


# Wake -----------------------------------------------------------------------------------------


def wake_geometry(wake: Any, ax: Any = None, *, psi_deg: float = 0.0,
                  blades: Sequence[int] | None = None, show_blades: bool = True,
                  elev: float = 22.0, azim: float = -60.0, title: str | None = None) -> Any:
    """The tip vortices of a vortex wake in 3D, with equal scales on the three axes.

    Args:
        wake: an ``rc.Solution`` with a vortex wake (``inflow.model: prescribed_wake`` or
            ``free_wake``) or its ``Solution.wake``.
        ax: 3D Axes (``projection="3d"``) to draw on (None: a new figure).
        psi_deg: the reference blade at the stored azimuth nearest to this (as ``Wake.to_vtp``);
            blade m is at psi + m 360 / N.
        blades: the blades to draw (default: all).
        show_blades: also draw the blades (black, from the hub to the tip, at the shaft plane)
            and the tip-path circle.
        elev, azim: the view (deg).
        title: axes title (None: the wake geometry and azimuth).

    Returns:
        the 3D Axes: hub frame in R, x aft (downstream), y toward psi = 90 deg, z up the shaft.
    """
    w = getattr(wake, "wake", wake)
    if w is None or not hasattr(w, "tip_vortex"):
        raise ValueError("wake: expected a Solution with a vortex wake (inflow.model: "
                         "prescribed_wake or free_wake) or its Solution.wake; got no wake")
    plt = _plt()
    if ax is None:
        fig = plt.figure(figsize=(6.4, 5.2), layout="constrained")
        ax = fig.add_subplot(projection="3d")
    elif getattr(ax, "name", "") != "3d":
        raise ValueError("ax: expected 3D Axes (fig.add_subplot(projection='3d')) or None")
    J = len(w.psi_deg)
    N = int(w.blades)
    l = int(np.floor(float(psi_deg) / (360.0 / J) + 0.5)) % J  # as rotorcraft.paraview
    chosen = range(N) if blades is None else [int(m) for m in blades]
    for m in chosen:
        if not 0 <= m < N:
            raise ValueError(f"blades: got blade {m}; expected 0 .. {N - 1}")
        line = w.tip_vortex[(l + m * J // N) % J]
        ax.plot(line[:, 0], line[:, 1], line[:, 2], lw=1.2, color=f"C{m % 10}",
                label=f"blade {m + 1}")
    if show_blades:
        t = np.linspace(0.0, 2.0 * np.pi, 121)
        ax.plot(np.cos(t), np.sin(t), np.zeros_like(t), color="0.6", lw=0.6, ls="--")
        for m in chosen:
            a = math.radians(float(w.psi_deg[l]) + m * 360.0 / N)
            ax.plot([0.0, math.cos(a)], [0.0, math.sin(a)], [0.0, 0.0], color="k", lw=2.0)
    pts = w.tip_vortex.reshape(-1, 3)
    lo = np.minimum(pts.min(axis=0), [-1.0, -1.0, pts[:, 2].min()])
    hi = np.maximum(pts.max(axis=0), [1.0, 1.0, 0.0])
    pad = 0.05 * float(np.max(hi - lo))
    lo, hi = lo - pad, hi + pad
    for set_lim, a, b in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), lo, hi):
        set_lim(a, b)
    ax.set_box_aspect(tuple(hi - lo), zoom=1.1)  # equal scales: the box has the data's shape
    from matplotlib.ticker import MaxNLocator

    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(5))
    ax.tick_params(labelsize=7)
    ax.set_xlabel("x/R (aft)", fontsize=9)
    ax.set_ylabel(r"y/R ($\psi$ = 90°)", fontsize=9)
    ax.set_zlabel("z/R (up)", fontsize=9)
    ax.view_init(elev=elev, azim=azim)
    ax.legend(fontsize=7, loc="upper left")
    if title is None:
        title = f"{w.geometry} wake, tip vortices, " + rf"$\psi$ = {float(w.psi_deg[l]):.0f}°"
    ax.set_title(title, fontsize=9)
    return ax


# Fan plot -------------------------------------------------------------------------------------


def fan_plot(fan: Any, ax: Any = None, *, harmonics: int = 6) -> Any:
    """Blade frequencies against rotor speed with the per-rev lines: draws an ``rc.fan_plot``
    result (``FanPlot.plot``). Returns the Axes."""
    from .modes import FanPlot

    if not isinstance(fan, FanPlot):  # ValueError: the package's convention for user input
        raise ValueError(  # noqa: TRY004
            f"fan: got {type(fan).__name__}; expected the result of "
            "rc.fan_plot(case, rotor_speed_fractions)")
    return fan.plot(ax=ax, harmonics=harmonics)


# Stability ------------------------------------------------------------------------------------

_FRAMES = ("nonrotating", "rotating", "analysis")
_DAMPING = {"real_part": "real part of the eigenvalue (1/s)",
            "damping_ratio": r"damping ratio $\zeta = -\mathrm{Re}\,s/|s|$"}


def _mode_dataset(ds: Any) -> None:
    if not _is_dataset(ds) or "mode" not in ds.dims:
        raise ValueError(  # noqa: TRY004 - the package's convention for user input
            "dataset: expected the xarray.Dataset of rc.sweep(..., analysis='stability') "
            "(with the dimension 'mode')")


def _label_colours(labels: Sequence[str]) -> dict[str, Any]:
    """One colour per mode label, in order of first appearance."""
    plt = _plt()
    names = list(dict.fromkeys(lb for lb in labels if lb))
    cmap = plt.get_cmap("tab10" if len(names) <= 10 else "tab20")
    return {name: cmap(k % cmap.N) for k, name in enumerate(names)}


def _rev_hz(frequency_hz: np.ndarray, per_rev: np.ndarray) -> np.ndarray:
    """Omega / 2 pi of each point (rows) from its modes' frequencies in Hz and per rev."""
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = np.where(np.abs(per_rev) > 1e-9, frequency_hz / per_rev, np.nan)
    out = np.full(ratio.shape[0], np.nan)
    for i, row in enumerate(ratio):
        row = row[np.isfinite(row)]
        if row.size:
            out[i] = float(np.median(row))
    return out


def coleman_diagram(dataset: Any, parameter: str | None = None, ax: Any = None, *,
                    frame: str = "nonrotating", units: str = "hz",
                    damping: str = "real_part", title: str | None = None) -> Any:
    """Coleman diagram of a stability sweep: mode frequencies (top) and damping (bottom)
    against the swept parameter, one marker per mode and point, coloured by mode label.

    Args:
        dataset: the ``xarray.Dataset`` of ``rc.sweep(..., analysis="stability")``, swept over
            one key (select one value of any other with ``ds.sel(...)`` first).
        parameter: the swept key for the horizontal axis (default: the only swept dimension; a
            zipped sweep: its first key).
        ax: None (a new figure with two panels), a pair of Axes (frequency, damping) or one
            Axes (the frequency panel only).
        frame: ``"nonrotating"`` (the fixed-frame frequencies, the usual Coleman diagram),
            ``"rotating"``, or ``"analysis"`` (each mode in the frame its ``frame`` variable
            names). Modes whose frequency in that frame is ambiguous (NaN) are left out.
        units: ``"hz"`` or ``"per_rev"``.
        damping: ``"real_part"`` (1/s) or ``"damping_ratio"``.
        title: figure title.

    Returns:
        The Figure (two panels), or the Axes given.
    """
    _mode_dataset(dataset)
    if frame not in _FRAMES:
        raise ValueError(f"frame: got {frame!r}; expected one of: {', '.join(_FRAMES)}")
    if units not in ("hz", "per_rev"):
        raise ValueError(f"units: got {units!r}; expected 'hz' or 'per_rev'")
    if damping not in _DAMPING:
        raise ValueError(f"damping: got {damping!r}; expected one of: {', '.join(_DAMPING)}")
    ds = dataset
    dims = [d for d in ds["frequency_hz"].dims if d != "mode"]
    if len(dims) != 1:
        raise ValueError(f"dataset: got the swept dimensions {dims}; a Coleman diagram needs one "
                         "(select one value of the others with ds.sel(...))")
    dim = dims[0]
    if parameter is None:
        keys = [k for k in str(ds.attrs.get("sweep_keys", "")).split() if k in ds.coords]
        parameter = dim if dim in ds.coords and dim != "point" else (keys[0] if keys else dim)
    if parameter not in ds.coords and parameter not in ds.data_vars:
        raise ValueError(f"parameter: got {parameter!r}; expected a coordinate of the dataset: "
                         f"{', '.join(map(str, ds.coords))}")
    x = np.asarray(ds[parameter].values, dtype=float).reshape(-1)
    hz = np.asarray(ds["frequency_hz"].transpose(dim, "mode").values, dtype=float)
    per_rev = np.asarray(ds["frequency_per_rev"].transpose(dim, "mode").values, dtype=float)
    if frame == "analysis":
        y = hz if units == "hz" else per_rev
    else:
        y = np.asarray(ds[f"frequency_{frame}_per_rev"].transpose(dim, "mode").values,
                       dtype=float)
        if units == "hz":
            y = y * _rev_hz(hz, per_rev)[:, None]
    d = np.asarray(ds[damping].transpose(dim, "mode").values, dtype=float)
    labels = np.asarray(ds["label"].transpose(dim, "mode").values, dtype=str)
    colours = _label_colours(labels.reshape(-1).tolist())

    plt = _plt()
    fig = None
    if ax is None:
        fig, (ax_f, ax_d) = plt.subplots(2, 1, figsize=(6.0, 6.4), sharex=True,
                                         layout="constrained")
    elif isinstance(ax, (list, tuple, np.ndarray)):
        ax_f, ax_d = ax[0], ax[1]
    else:
        ax_f, ax_d = ax, None
    xx = np.broadcast_to(x[:, None], y.shape)
    for name, colour in colours.items():
        mask = labels == name
        ax_f.plot(xx[mask], y[mask], ls="none", marker="o", ms=4, color=colour, label=name)
        if ax_d is not None:
            ax_d.plot(xx[mask], d[mask], ls="none", marker="o", ms=4, color=colour, label=name)
    frame_text = {"nonrotating": "nonrotating frame", "rotating": "rotating frame",
                  "analysis": "frame of each mode"}[frame]
    ax_f.set_ylabel(f"frequency ({'Hz' if units == 'hz' else 'per rev'}), {frame_text}")
    ax_f.grid(True, alpha=0.3)
    if colours:
        ax_f.legend(fontsize=7, ncol=2)
    xlabel = _label(parameter)
    if ax_d is not None:
        ax_d.axhline(0.0, color="0.3", lw=0.8)
        ax_d.set_ylabel(_DAMPING[damping])
        ax_d.set_xlabel(xlabel)
        ax_d.grid(True, alpha=0.3)
    else:
        ax_f.set_xlabel(xlabel)
    if title and fig is not None:
        fig.suptitle(title, fontsize=10)
    elif title:
        ax_f.set_title(title, fontsize=10)
    return fig if fig is not None else ax


def root_locus(data: Any, ax: Any = None, *, units: str = "hz", title: str | None = None
               ) -> Any:
    """Root locus: each mode's frequency against the real part of its eigenvalue (1/s), one
    marker per mode and point, coloured by label; unstable modes lie right of the line.

    Args:
        data: the Dataset of ``rc.sweep(..., analysis="stability")``, a StabilityResult or a
            list of them.
        ax: None (a new figure) or an Axes.
        units: ``"hz"`` or ``"per_rev"`` (each mode in the frame it is reported in).
        title: axes title.

    Returns:
        The Axes.
    """
    if units not in ("hz", "per_rev"):
        raise ValueError(f"units: got {units!r}; expected 'hz' or 'per_rev'")
    column = "frequency_hz" if units == "hz" else "frequency_per_rev"
    if _is_dataset(data):
        _mode_dataset(data)
        real = np.asarray(data["real_part"].values, dtype=float).reshape(-1)
        freq = np.asarray(data[column].values, dtype=float).reshape(-1)
        labels = np.asarray(data["label"].values, dtype=str).reshape(-1)
    else:
        from .stability import StabilityResult

        results = [data] if isinstance(data, StabilityResult) else list(data)
        if not all(isinstance(r, StabilityResult) for r in results):
            raise ValueError("data: expected a stability sweep Dataset, a StabilityResult or a "
                             "list of them")
        real = np.concatenate([r.real_part for r in results]) if results else np.zeros(0)
        freq = (np.concatenate([getattr(r, column) for r in results]) if results
                else np.zeros(0))
        labels = np.array([lb for r in results for lb in r.labels], dtype=str)
    ax = _new_axes(ax)
    for name, colour in _label_colours(labels.tolist()).items():
        mask = labels == name
        ax.plot(real[mask], freq[mask], ls="none", marker="o", ms=4, color=colour, label=name)
    ax.axvline(0.0, color="0.3", lw=0.8)
    ax.set_xlabel("real part of the eigenvalue (1/s)")
    ax.set_ylabel(f"frequency ({'Hz' if units == 'hz' else 'per rev'})")
    if len(labels):
        ax.legend(fontsize=7, ncol=2)
    if title:
        ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    return ax


def vibration(results: Any, ax: Any = None, *, harmonic: int | None = None,
              component: str = "magnitude", title: str | None = None) -> Any:
    """The airframe's vibration at its points as grouped bars: one group per point, one bar per
    result (e.g. the hub motion fed back or not), the acceleration in g at one harmonic.

    Args:
        results: an ``AirframeVibration`` (``rc.airframe_vibration``) or a mapping
            label -> ``AirframeVibration``.
        harmonic: the harmonic number (per rev; default: the first the results have, N/rev).
        component: ``"magnitude"`` (the amplitude of the acceleration vector), or ``"x"``,
            ``"y"``, ``"z"`` (body axes: forward, right, down).
        title: the axes title (default: the harmonic).

    Returns:
        The matplotlib Axes.
    """
    items = dict(results) if isinstance(results, Mapping) else {"": results}
    if not items:
        raise ValueError("results: give at least one AirframeVibration")
    axes = {"x": 0, "y": 1, "z": 2}
    if component != "magnitude" and component not in axes:
        raise ValueError(f"component: got {component!r}; expected 'magnitude', 'x', 'y' or 'z'")
    first = next(iter(items.values()))
    numbers = [int(n) for n in np.asarray(first.harmonic_numbers)]
    if not numbers:
        raise ValueError("results: the vibration has no harmonics")
    n = numbers[0] if harmonic is None else int(harmonic)
    points: list[str] = []
    for v in items.values():
        points += [p for p in v.acceleration_g if p not in points]
    ax = _new_axes(ax, (max(4.5, 1.2 * len(points) * len(items)), 4.0))
    width = 0.8 / len(items)
    x = np.arange(len(points))
    for k, (label, v) in enumerate(items.items()):
        row = [int(m) for m in np.asarray(v.harmonic_numbers)]
        if n not in row:
            raise ValueError(f"harmonic: got {n}; {label or 'the result'} has {row}")
        values = []
        for p in points:
            a = v.acceleration_g.get(p)
            if a is None:
                values.append(np.nan)
                continue
            a = np.asarray(a)[row.index(n)]
            values.append(float(np.linalg.norm(np.abs(a))) if component == "magnitude"
                          else float(np.abs(a[axes[component]])))
        ax.bar(x + (k - (len(items) - 1) / 2) * width, values, width, label=label or None)
    ax.set_xticks(x, points)
    ax.set_ylabel(f"{n}/rev acceleration" + ("" if component == "magnitude" else
                                              f" {component}") + " (g)")
    _finish(ax, legend=len(items) > 1, unconverged_shown=False,
            title=title if title is not None else f"airframe vibration, {n}/rev")
    return ax


# --- flight dynamics (rotorcraft/flight_dynamics.py, rotorcraft/transient.py) ----------------


def flight_modes_vs_speed(models: Sequence[Any], ax: Any = None, *,
                          partition: str = "coupled", title: str | None = None) -> Any:
    """Root locus of the rigid-body modes against flight speed: imaginary against real part
    (1/s) of each mode of each ``FlightDynamics`` in `models` (one per speed), coloured by
    mode name, each point annotated with its speed at the mode's first appearance; unstable
    modes lie right of the line.

    Returns: the Axes."""
    if not models:
        raise ValueError("models: expected one FlightDynamics per speed (got none)")
    ax = _new_axes(ax, (6.0, 4.6))
    colours: dict[str, Any] = {}
    cycle = _plt().rcParams["axes.prop_cycle"].by_key()["color"]
    for fd in models:
        e = fd.eigen(partition)
        for mode, ev in zip(e["mode"], e["eigenvalue"]):
            if abs(ev) < 1e-9:
                continue
            new = mode not in colours
            colours.setdefault(mode, cycle[len(colours) % len(cycle)])
            ax.plot(ev.real, ev.imag, "o", ms=4, color=colours[mode], label=mode if new else None)
            ax.annotate(f"{fd.speed:.0f}", (ev.real, ev.imag), fontsize=6, alpha=0.6,
                        xytext=(2, 2), textcoords="offset points")
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("real part (1/s)")
    ax.set_ylabel("imaginary part (rad/s)")
    _finish(ax, True, False, title or "flight modes against speed (m/s)")
    return ax


def bode(fd: Any, output: str, input: str, omega: Any = None, axes: Any = None, *,
         partition: str = "coupled", bandwidth: bool = True, title: str | None = None) -> Any:
    """Bode plot of output / input of a ``FlightDynamics`` (magnitude dB and phase deg against
    omega rad/s); with `bandwidth`, the ADS-33 phase and gain bandwidths of an attitude
    response marked. Returns the pair of Axes (magnitude, phase)."""
    f = fd.frequency_response(output, input, omega, partition)
    if axes is None:
        _, axes = _plt().subplots(2, 1, figsize=(5.5, 5.2), sharex=True, layout="constrained")
    am, ap = axes
    am.semilogx(f["omega"], f["magnitude_db"])
    ap.semilogx(f["omega"], f["phase_deg"])
    am.set_ylabel(f"|{output} / {input}| (dB)")
    ap.set_ylabel("phase (deg)")
    ap.set_xlabel("frequency (rad/s)")
    pairs = {("theta", "longitudinal_stick"): "pitch", ("phi", "lateral_stick"): "roll"}
    if bandwidth and (output, input) in pairs:
        bw = fd.bandwidth(pairs[(output, input)])
        for key, style in (("phase_bandwidth_rad_s", "--"), ("gain_bandwidth_rad_s", ":")):
            if np.isfinite(bw[key]):
                for a in axes:
                    a.axvline(bw[key], ls=style, color="0.4", lw=0.8,
                              label=key.replace("_rad_s", "").replace("_", " ")
                              if a is am else None)
        ap.axhline(-135.0, color="0.7", lw=0.6)
        ap.axhline(-180.0, color="0.7", lw=0.6)
    _finish(am, bandwidth and (output, input) in pairs, False, title or f"{output} / {input}")
    _finish(ap, False, False, None)
    return axes


def time_history(results: Any, states: Sequence[str] = ("theta", "q", "phi", "w"),
                 axes: Any = None, *, labels: Sequence[str] | None = None,
                 title: str | None = None) -> Any:
    """Time histories of ``rc.transient`` results (one Dataset or a list, e.g. linear and
    full), one panel per state. Returns the Axes array."""
    runs = results if isinstance(results, (list, tuple)) else [results]
    if not runs:
        raise ValueError("results: expected rc.transient datasets (got none)")
    for name in states:
        if name not in runs[0]:
            raise ValueError(f"states: got {name!r}; expected names from "
                             f"{[v for v in runs[0].data_vars]}")
    if axes is None:
        _, axes = _plt().subplots(len(states), 1, figsize=(5.5, 1.6 * len(states) + 0.8),
                                  sharex=True, layout="constrained", squeeze=False)
        axes = axes[:, 0]
    for k, ds in enumerate(runs):
        label = labels[k] if labels else ds.attrs.get("model", f"run {k + 1}")
        for ax, name in zip(axes, states):
            ax.plot(ds["time"], ds[name], label=label)
            ax.set_ylabel(f"{name} ({ds[name].attrs.get('units', '')})")
    axes[-1].set_xlabel("time (s)")
    for i, ax in enumerate(axes):
        _finish(ax, i == 0 and len(runs) > 1, False, title if i == 0 else None)
    return axes
