"""Planning a sweep (rotorcraft.sweep): the swept keys and values checked against the case
schema and the base case before any point runs, the grid and its boustrophedon order, and the
keys a warm start sets."""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _core
from .case import (
    SCHEMA,
    Case,
    CaseError,
    Node,
    Section,
    _group_of,
    _schema_child,
    _split_path,
    load_case,
)
from .sweep_results import (
    coordinate_attrs,
    coordinate_values,
)

__all__: list[str] = []  # internal to rotorcraft.sweep

# Trim variable -> (case key holding its initial value, summary key of its trimmed value).
_WARM_START_KEYS = {
    "collective": ("controls.collective_deg", "collective_deg"),
    "cyclic_cos": ("controls.cyclic_cos_deg", "cyclic_cos_deg"),
    "cyclic_sin": ("controls.cyclic_sin_deg", "cyclic_sin_deg"),
    "shaft_angle": ("operating.shaft_angle_deg", "shaft_angle_deg"),
}


# Trim variable -> (case key holding its initial value, summary key of its trimmed value).
_WARM_START_KEYS = {
    "collective": ("controls.collective_deg", "collective_deg"),
    "cyclic_cos": ("controls.cyclic_cos_deg", "cyclic_cos_deg"),
    "cyclic_sin": ("controls.cyclic_sin_deg", "cyclic_sin_deg"),
    "shaft_angle": ("operating.shaft_angle_deg", "shaft_angle_deg"),
}


# Checking the sweep --------------------------------------------------------------------------


def _values_of(key: str, values: Any) -> list[Any]:
    if isinstance(values, (str, bytes, Mapping)) or not isinstance(values, Iterable):
        raise CaseError(
            f"{key}: got {values!r} as the sweep values; expected a list (or array) of values",
            key,
        )
    out = list(values.tolist() if isinstance(values, np.ndarray) else values)
    if not out:
        raise CaseError(f"{key}: got no sweep values; expected at least one", key)
    return out


def _parent_node(key: str) -> tuple[str, Node] | None:
    """(parent path, parent schema node) of a dotted key; None for a path the schema rejects
    (the first point's load_case then reports it with the loader's message)."""
    try:
        segments = _split_path(key)
        node: Node | None = SCHEMA
        parent: Node = SCHEMA
        for seg in segments:
            if node is None:
                return None
            parent = node
            node = _schema_child(node, seg, "", key, None)
    except CaseError:
        return None
    return ".".join(str(s) for s in segments[:-1]), parent


def _check_keys(keys: Sequence[str]) -> None:
    """Keys that would overwrite each other: one inside another, or two of an exactly-one
    group (tip_speed | rpm | omega, advance_ratio | speed ...), where the last would win."""
    for key in keys:
        if not isinstance(key, str):
            raise CaseError(f"{key!r}: sweep keys are dotted key paths (strings)", str(key))
    for a, b in itertools.permutations(keys, 2):
        if b.startswith((a + ".", a + "[")):
            raise CaseError(f"{b}: got it swept together with {a}, which contains it; sweep one "
                            "of them", b)
    groups: dict[tuple[str, tuple[str, ...]], str] = {}
    for key in keys:
        parent = _parent_node(key)
        group = _group_of(parent[1], key.rsplit(".", 1)[-1]) if parent else None
        if group is None:
            continue
        slot = (parent[0], group.keys)
        if slot in groups:
            names = ", ".join(f"{parent[0]}.{k}" for k in group.keys)
            raise CaseError(f"{key}: got it swept together with {groups[slot]}; a case gives "
                            f"exactly one of {names}, so sweep only one of them", key)
        groups[slot] = key


def _schema_attrs(key: str, values: np.ndarray) -> dict[str, str]:
    """Coordinate attributes of a swept key from the schema node (unit and doc)."""
    node: Any = None
    parent = _parent_node(key)
    if parent is not None and isinstance(parent[1], Section):
        node = parent[1].fields.get(key.rsplit(".", 1)[-1])
    return coordinate_attrs(key, getattr(node, "unit", ""), getattr(node, "doc", ""),
                            text=values.dtype.kind == "U")


@dataclass
class _Plan:
    """The points of a sweep: overrides, visiting order and the grid indices that say which
    points are neighbours (for the warm start)."""

    keys: list[str]
    coordinates: list[np.ndarray]  # per key: distinct values (product) or values per point (zip)
    overrides: list[dict[str, Any]]
    order: list[int]
    grid: np.ndarray  # (points, dimensions): index along each key (product) or the position


def _snake(shape: Sequence[int]) -> list[tuple[int, ...]]:
    """Grid indices along a boustrophedon path: consecutive points differ in one index by one."""
    if not shape:
        return [()]
    inner = _snake(shape[1:])
    return [(i, *t) for i in range(shape[0]) for t in (inner if i % 2 == 0 else inner[::-1])]


def _plan(base: Case, parameters: Mapping[str, Any], mode: str) -> _Plan:
    if not isinstance(parameters, Mapping) or not parameters:
        raise CaseError(f"sweep: got {parameters!r}; expected a mapping {{'key.path': [values]}}",
                        "sweep")
    keys = list(parameters)
    _check_keys(keys)
    lists = [_values_of(k, v) for k, v in parameters.items()]
    if mode == "zip":
        lengths = {k: len(v) for k, v in zip(keys, lists)}
        if len(set(lengths.values())) > 1:
            raise CaseError(f"sweep: got lists of different lengths {lengths}; mode='zip' pairs "
                            "the i-th values of every key, so give equal lengths", "sweep")
        points = [tuple(v[i] for v in lists) for i in range(len(lists[0]))]
        order = list(range(len(points)))
        coordinates = [coordinate_values(v) for v in lists]
        grid = np.arange(len(points))[:, None]
    else:
        coordinates = [coordinate_values(v) for v in lists]
        for key, c in zip(keys, coordinates):
            if len(set(c.tolist())) < len(c):
                raise CaseError(f"{key}: got repeated sweep values {c.tolist()}; each value at "
                                "most once in a full-factorial sweep", key)
        shape = tuple(len(v) for v in lists)
        points = list(itertools.product(*lists))
        order = [int(np.ravel_multi_index(t, shape)) for t in _snake(shape)]
        grid = np.indices(shape).reshape(len(shape), -1).T
    overrides = [dict(zip(keys, p)) for p in points]
    _check_values(base, keys, lists if mode == "product" else None, overrides)
    return _Plan(keys, coordinates, overrides, order, grid)


def _check_values(base: Case, keys: Sequence[str], distinct: Sequence[list] | None,
                  overrides: Sequence[dict[str, Any]]) -> None:
    """Checks every swept value against the base case: each value of each key of a
    full-factorial sweep (``distinct``), or each point of a zipped one (``distinct`` None).

    A value the base case rejects is still accepted when some point of the sweep holds it with
    values of the other keys that make it valid (keys that must change together, such as the
    azimuth steps and the harmonics): only the points where it stays invalid fail, with the
    loader's message as their error. Otherwise the loader's error is raised."""
    def valid(point: dict[str, Any]) -> bool:
        try:
            load_case(base, point)
        except CaseError:
            return False
        return True

    if distinct is None:
        for i, point in enumerate(overrides):
            try:
                load_case(base, point)
            except CaseError as exc:
                raise CaseError(f"{exc} (sweep point {i}: {point})", exc.key) from None
        return
    for key, values in zip(keys, distinct):
        for value in values:
            try:
                load_case(base, {key: value})
            except CaseError as exc:
                if len(keys) == 1 or not any(valid(p) for p in overrides if p[key] == value):
                    raise CaseError(f"{exc} (sweep value {key} = {value!r})", exc.key) from None


def _warm_start_keys(base: Case, keys: Sequence[str], analysis_name: str) -> dict[str, str]:
    """Case key -> summary key of every trim variable to start from a neighbour's result.

    None for a solve (the controls are then fixed inputs), a case without trim targets, or a
    sweep of the trim definition itself (the variables would differ between points); a swept
    initial value is left as the user gave it."""
    if analysis_name != "trim":
        return {}
    trim = base.to_core().trim
    if trim.type == _core.TrimType.none or len(trim.targets) == 0:
        return {}
    if any(k in ("trim", "trim.targets") or k.startswith(("trim.type", "trim.variables"))
           for k in keys):
        return {}
    out = {}
    for variable in trim.variables:
        case_key, summary_key = _WARM_START_KEYS[variable.name]
        if case_key not in keys:
            out[case_key] = summary_key
    return out


# Scheduling ----------------------------------------------------------------------------------


