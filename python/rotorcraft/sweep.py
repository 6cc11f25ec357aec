"""Parametric sweeps: ``rc.sweep(case, {"operating.advance_ratio": [...], ...})``.

A sweep varies case keys (the dotted key paths of ``load_case`` overrides) over a full-factorial
grid or zipped lists, solves or trims every point and returns an ``xarray.Dataset``
(:mod:`rotorcraft.sweep_results`). Why it is shaped the way it is:

- Checked up front, converted once: the base case is loaded once and every swept value is
  checked against it with ``load_case`` before any point runs, so a bad key or value stops
  the sweep at once with the loader's message (key, value, what is allowed), not after an hour
  of computing. A worker then builds its point with ``apply_overrides`` on a copy of the base
  data (cheap) and converts it once, inside ``rc.trim``, whose validation also catches a
  combination of values that is invalid only together (recorded as that point's error). This
  keeps the Python work per point, done under the GIL and in the serial start-up, small: it is
  what limits the threaded speed-up (validating every point up front cost as much again).
- Warm start: a trim starts from the case's ``controls`` (and, when it trims the shaft angle,
  ``operating.shaft_angle_deg``). Starting each point from the trimmed values of a converged
  grid neighbour (one step away at most) saves Newton iterations (a third fewer trim
  iterations on the default case) and keeps hard points on the branch of their neighbours;
  a warm start that fails is retried cold, so it never loses a point. Points are visited
  along a boustrophedon path of the grid, cut into lanes run in parallel, so that nearly every
  point starts from its predecessor. The trimmed result is the same within the trim
  tolerance; only the iteration counts change.
- Any ``concurrent.futures.Executor`` runs the points: threads (the C++ solve releases the GIL),
  processes, or a Dask / MPI / batch executor. The task function and its argument are plain
  picklable data. Failures are recorded per point (status, error text), never raised.
- Ctrl-C: the C++ solver polls for it on the calling thread only, so a serial sweep (the
  default) stops inside the running solve; with workers, the main thread stops submitting,
  cancels what has not started, and waits for the running solves to finish (a second Ctrl-C
  stops waiting). Completed points are kept, the others marked ``interrupted``, and the
  dataset has ``interrupted = 1``.
"""

from __future__ import annotations

import concurrent.futures as cf
import itertools
import multiprocessing
import numbers
import os
import signal
import time
import warnings
from collections import deque
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from queue import SimpleQueue
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _core, analysis
from .case import (
    SCHEMA,
    Case,
    CaseError,
    CaseSource,
    Node,
    Section,
    _group_of,
    _schema_child,
    _split_path,
    apply_overrides,
    load_case,
)
from .progress import make_bar
from .sweep_results import (
    CONVERGED,
    ERROR,
    PointResult,
    build_dataset,
    coordinate_attrs,
    coordinate_values,
    require_xarray,
)

if TYPE_CHECKING:  # pragma: no cover
    import xarray as xr

__all__ = ["PointResult", "sweep"]

MODES = ("product", "zip")
ANALYSES = ("trim", "solve")
BACKENDS = ("serial", "threads", "processes")

# Trim variable -> (case key holding its initial value, summary key of its trimmed value).
_WARM_START_KEYS = {
    "collective": ("controls.collective_deg", "collective_deg"),
    "cyclic_cos": ("controls.cyclic_cos_deg", "cyclic_cos_deg"),
    "cyclic_sin": ("controls.cyclic_sin_deg", "cyclic_sin_deg"),
    "shaft_angle": ("operating.shaft_angle_deg", "shaft_angle_deg"),
}


# Running one point (in a worker: threads, processes or a cluster) ----------------------------


@dataclass(frozen=True)
class _Task:
    """What a worker needs for one point: plain data only, so that any executor can ship it."""

    index: int
    overrides: dict[str, Any]  # the swept values of the point
    base: dict[str, Any]  # the base case data (shared by all tasks: copied before any change)
    base_dir: str
    analysis: str
    warm_start: dict[str, float]  # initial trim values from a neighbour (empty: cold start)
    cold_retry: bool = True  # a failed warm start is tried again cold


def _point_status(summary: Mapping[str, Any]) -> str:
    """converged, else the status of what failed: the trim or the periodic solution."""
    if summary["converged"]:
        return CONVERGED
    if summary.get("trimmed") and summary.get("trim_status") != CONVERGED:
        return str(summary["trim_status"])
    status = str(summary.get("status", "not_converged"))
    return status if status != CONVERGED else "not_converged"


def _run_point(task: _Task) -> PointResult:
    """Solves one point; a warm start that does not converge is retried from the case's own
    controls, so that a warm start can only help (a far or unlucky start can send the Newton
    trim out of range where the cold start converges)."""
    start = time.perf_counter()
    result = _attempt(task, task.warm_start)
    if task.warm_start and task.cold_retry and result.status != CONVERGED:
        result = _attempt(task, {})
    return replace(result, wall_time_s=time.perf_counter() - start)


CHAIN_POINTS = 4  # points per task on process pools and clusters (see _Runner.run)


def _run_chain(tasks: list[_Task], warm: dict[str, str]) -> list[PointResult]:
    """Solves consecutive points of a lane in one task (one round trip to a process or a
    cluster worker for several points): each after the first starts from its predecessor
    when that converged (the plan order makes them grid neighbours), as a lane would."""
    results: list[PointResult] = []
    for task in tasks:
        previous = results[-1] if results else None
        if warm and previous is not None and previous.converged and previous.summary:
            task = replace(task, warm_start={k: float(previous.summary[s])
                                             for k, s in warm.items()})
        results.append(_run_point(task))
    return results


def _attempt(task: _Task, warm_start: dict[str, float]) -> PointResult:
    """One solve. Exceptions become an ``error`` result (one bad point must not lose the
    sweep); KeyboardInterrupt is not an Exception and reaches the sweep loop."""
    try:
        # Case() copies the base data, so the point's values go into that copy; the case is
        # then converted (and validated) once, inside trim / solve.
        case = Case(task.base, task.base_dir)
        apply_overrides(case.data, {**task.overrides, **warm_start})
        summary = getattr(analysis, task.analysis)(case, progress=False).summary()
    except Exception as exc:  # noqa: BLE001 - any failure of one point is that point's record
        return PointResult(task.index, task.overrides, ERROR, f"{type(exc).__name__}: {exc}",
                           warm_start=warm_start)
    return PointResult(task.index, task.overrides, _point_status(summary), "", summary,
                       warm_start=warm_start)


def _init_process_worker(threads: int) -> None:
    """Process-pool initializer: Ctrl-C is the parent's to handle (it reaches the whole process
    group from a terminal), and the C++ threads share the cores with the other workers."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _core.set_threads(threads)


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


def _progress_bar(progress: bool | None, total: int) -> Any:
    """A tqdm bar over the points, or None (see rotorcraft.progress)."""
    return make_bar(progress, total=total, desc="sweep", unit="point")


def _capacity(executor: cf.Executor, workers: int | None) -> int:
    """How many points the executor runs at once (the warm-start lanes are sized by it)."""
    if workers:
        return workers
    n = getattr(executor, "_max_workers", None)  # ThreadPoolExecutor, ProcessPoolExecutor
    if isinstance(n, int) and n > 0:
        return n
    client = getattr(executor, "_client", None)  # distributed's ClientExecutor
    try:
        return max(1, sum(client.nthreads().values()))
    except Exception:  # noqa: BLE001 - any other executor: assume one task per core
        return os.cpu_count() or 1


class _Runner:
    """Submits the points in plan order, warm-starts each from a converged grid neighbour
    done so far, and records results as they arrive (in the calling thread)."""

    def __init__(self, plan: _Plan, base: Case, analysis_name: str, warm: dict[str, str],
                 bar: Any, callback: Callable[[PointResult], None] | None) -> None:
        self.plan, self.base_data, self.base_dir = plan, base.data, str(base.base_dir)
        self.analysis = analysis_name
        self.warm, self.bar, self.callback = warm, bar, callback
        self.results: list[PointResult | None] = [None] * len(plan.overrides)
        self.converged: list[int] = []  # in the order they finished
        self.converged_grid = np.empty_like(plan.grid)  # their grid indices, same order
        self.interrupted = False
        self.tried: dict[int, set[tuple]] = {}  # warm starts given to each point

    def task(self, i: int, cold: bool = False) -> _Task:
        """The task of point i, with the trimmed values of its nearest converged neighbour (one
        step along each key at most, an axis neighbour before a diagonal one) as the start.
        Farther points are not used: they may lie on another branch of the solution. cold: no
        start (a chained point: _run_chain starts it from its predecessor)."""
        start: dict[str, float] = {}
        if self.warm and self.converged and not cold:
            steps = np.abs(self.converged_grid[: len(self.converged)] - self.plan.grid[i])
            distance = np.where(steps.max(axis=1) <= 1, steps.sum(axis=1), np.iinfo(int).max)
            nearest = len(distance) - 1 - int(np.argmin(distance[::-1]))  # ties: the latest
            if distance[nearest] <= steps.shape[1]:
                summary = self.results[self.converged[nearest]].summary
                start = {k: float(summary[s]) for k, s in self.warm.items()}
        if start:
            self.tried.setdefault(i, set()).add(tuple(sorted(start.items())))
        return _Task(i, self.plan.overrides[i], self.base_data, self.base_dir, self.analysis,
                     start)

    def record(self, result: PointResult) -> None:
        first = self.results[result.index] is None
        self.results[result.index] = result
        if first and result.converged and result.summary is not None:
            self.converged_grid[len(self.converged)] = self.plan.grid[result.index]
            self.converged.append(result.index)
        if first and self.bar is not None:
            self.bar.update()
        if first and self.callback is not None:
            self.callback(result)

    def retry_failed(self) -> None:
        """A second chance, in the calling thread, for points that did not converge: started
        from a grid neighbour that converged after them (in another lane, or a retried point),
        when that start differs from the one they had. The retry's result replaces the first
        only if it converges; repeated while retries succeed (each success may enable
        another)."""
        if not self.warm:
            return
        try:
            changed = True
            while changed:
                changed = False
                for i in self.plan.order:
                    first = self.results[i]
                    if first is None or first.converged or first.status == ERROR:
                        continue
                    tried = set(self.tried.get(i, ()))
                    task = self.task(i)
                    if not task.warm_start or tuple(sorted(task.warm_start.items())) in tried:
                        continue
                    retry = _run_point(replace(task, cold_retry=False))  # cold failed already
                    if retry.converged:
                        self.results[i] = replace(
                            retry, wall_time_s=first.wall_time_s + retry.wall_time_s)
                        self.converged_grid[len(self.converged)] = self.plan.grid[i]
                        self.converged.append(i)
                        changed = True
        except KeyboardInterrupt:
            self.interrupted = True

    def run_serial(self) -> None:
        """In the calling thread, where the C++ solver sees Ctrl-C."""
        try:
            for i in self.plan.order:
                self.record(_run_point(self.task(i)))
        except KeyboardInterrupt:
            self.interrupted = True

    def run(self, executor: cf.Executor, lanes: int) -> None:
        """Runs the points on the executor in `lanes` chains, one point of each in flight.

        Each lane is a stretch of the plan order, run in sequence, so every point but a lane's
        first starts from its predecessor, just finished: with one queue shared by all
        workers the predecessor would still be running and the start would come from a
        farther neighbour or none (about 20% more trim work measured on two threads). A lane
        that runs dry takes the back half of the longest one, which keeps the workers busy to
        the end. With ``lanes = points`` (no warm start) everything is submitted at once.

        Finished futures arrive through a queue fed by their done-callbacks: one blocking get
        per point, which Ctrl-C interrupts (``cf.wait`` would re-register on every pending
        future each time, O(points^2) work under the GIL)."""
        order = self.plan.order
        size = -(-len(order) // max(1, lanes))
        pending = [deque(order[k:k + size]) for k in range(0, len(order), size)]
        flight: dict[cf.Future, tuple[list[int], int]] = {}  # future -> (points, lane)
        finished: SimpleQueue[cf.Future] = SimpleQueue()
        # Points per task: one in threads (no transfer cost); several elsewhere, where each
        # task is a round trip to another process (measured on the process pool: 1.64 x on two
        # workers with one point a task, against 1.76 x for threads).
        chunk = 1 if isinstance(executor, cf.ThreadPoolExecutor) else CHAIN_POINTS

        def submit_next(lane: int) -> None:
            if not pending[lane] and size > 1:  # one point a lane: nothing to take
                longest = max(range(len(pending)), key=lambda k: len(pending[k]))
                half = len(pending[longest]) // 2
                pending[lane].extend(pending[longest].pop() for _ in range(half))
                pending[lane].reverse()
            while pending[lane]:
                points = [pending[lane].popleft() for _ in range(min(chunk, len(pending[lane])))]
                try:
                    if len(points) == 1:
                        future = executor.submit(_run_point, self.task(points[0]))
                    else:
                        tasks = [self.task(points[0])] + [self.task(i, cold=True)
                                                          for i in points[1:]]
                        future = executor.submit(_run_chain, tasks, self.warm)
                except Exception as exc:  # noqa: BLE001 - a broken pool, an unpicklable task
                    for i in points:
                        self.record(self._failed(i, exc))
                    continue
                flight[future] = (points, lane)
                future.add_done_callback(finished.put)
                return

        try:
            for lane in range(len(pending)):
                submit_next(lane)
            while flight:
                future = finished.get()
                points, lane = flight[future]
                for result in self._outcome(future, points):
                    self.record(result)
                del flight[future]
                submit_next(lane)
        except KeyboardInterrupt:
            self.interrupted = True
            self._finish_running({f: p for f, (p, _) in flight.items()}, finished, executor)

    def _finish_running(self, flight: dict[cf.Future, list[int]], finished: SimpleQueue,
                        executor: cf.Executor) -> None:
        """After Ctrl-C: cancels what has not started and waits for the running solves; a
        second Ctrl-C stops waiting.

        Ctrl-C may have come between taking a future from the queue and recording it, so the
        futures already done are recorded here (recording twice is harmless), not awaited.
        Solves running in this process's threads (any executor but a process pool; harmless
        for a remote one) are asked to stop at their next poll (``_core.request_stop``); those
        points stay ``interrupted``."""
        threaded = not isinstance(executor, cf.ProcessPoolExecutor)
        if threaded:
            _core.request_stop()
        try:
            running = set()
            for future, points in list(flight.items()):
                if future.cancel() or future.cancelled():
                    continue
                if future.done():
                    for result in self._outcome(future, points):
                        self.record(result)
                else:
                    running.add(future)
            while running:
                future = finished.get()
                if future in running:
                    running.discard(future)
                    if not future.cancelled():
                        for result in self._outcome(future, flight[future]):
                            self.record(result)
        except KeyboardInterrupt:
            pass
        finally:
            if threaded:
                _core.clear_stop()

    def _outcome(self, future: cf.Future, points: list[int]) -> list[PointResult]:
        """The points' results, or error results when the executor itself failed. A solve
        stopped by request_stop (KeyboardInterrupt in the worker thread) leaves its points
        unrecorded, so they stay ``interrupted``."""
        try:
            result = future.result()
        except KeyboardInterrupt:
            return []
        except Exception as exc:  # noqa: BLE001 - a lost worker, a serialisation error ...
            return [self._failed(i, exc) for i in points]
        return result if isinstance(result, list) else [result]

    def _failed(self, i: int, exc: BaseException) -> PointResult:
        return PointResult(i, self.plan.overrides[i], ERROR, f"{type(exc).__name__}: {exc}")


def _own_executor(backend: str, workers: int | None) -> cf.Executor:
    n = workers or os.cpu_count() or 1
    if backend == "threads":
        return cf.ThreadPoolExecutor(max_workers=n, thread_name_prefix="rotorcraft-sweep")
    # spawn, not fork: forking a process whose TBB / solver threads may be running is unsafe.
    threads = max(1, (os.cpu_count() or 1) // n)
    return cf.ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context("spawn"),
                                  initializer=_init_process_worker, initargs=(threads,))


# The public function -------------------------------------------------------------------------


def sweep(
    case: CaseSource,
    parameters: Mapping[str, Iterable[Any]],
    *,
    mode: str = "product",
    analysis: str = "trim",
    warm_start: bool = True,
    workers: int | None = None,
    backend: str | None = None,
    executor: cf.Executor | None = None,
    progress: bool | None = None,
    callback: Callable[[PointResult], None] | None = None,
) -> xr.Dataset:
    """Solves or trims a case over a set of parameter values.

    Args:
        case: a path, a dict or a Case (the base point; its keys not swept stay as they are).
        parameters: dotted key paths (as in ``load_case`` overrides) and their values, e.g.
            ``{"operating.advance_ratio": [0.1, 0.2], "trim.targets.CT_over_sigma": [0.06,
            0.08]}``. Every key and value is checked against the base case before any point
            runs: a bad one raises CaseError naming it (a value valid only together with
            other swept values is accepted, and the points where it is not fail with status
            ``error``).
        mode: ``"product"`` (full factorial: every combination) or ``"zip"`` (the i-th values of
            every key together; equal lengths).
        analysis: ``"trim"`` (as the case's trim section says) or ``"solve"`` (fixed controls).
        warm_start: start each trim from the trimmed controls of the nearest converged point
            (fewer iterations, neighbours stay on one branch); results agree with a cold start
            within the trim tolerance.
        workers: points run at once. None or 1 without a backend: serially in the calling
            thread; N: N threads (the C++ solve releases the GIL).
        backend: ``"serial"``, ``"threads"`` or ``"processes"`` (spawned worker processes,
            default one per core). With ``"processes"`` the calling script needs the usual
            ``if __name__ == "__main__":`` guard.
        executor: any ``concurrent.futures.Executor`` to run the points on instead (e.g. Dask's
            ``client.get_executor()``); it is not shut down. ``workers`` then sets how many
            points are in flight for the warm start (default: the executor's worker count).
        progress: show a tqdm progress bar (default: when stderr is a terminal or in Jupyter).
        callback: called in the calling thread with each :class:`PointResult` as it completes.

    Returns:
        An ``xarray.Dataset`` (layout in :mod:`rotorcraft.sweep_results`): every summary key,
        ``converged``, ``status``, ``error`` and ``wall_time_s`` over the sweep dimensions.
        Points that failed are NaN with ``status`` ``error`` and the message in ``error``;
        unconverged points keep their last iterate with the solver status. After Ctrl-C the
        points not done have status ``interrupted`` and ``attrs["interrupted"] == 1``.
    """
    require_xarray()  # before any work: the result needs it
    if mode not in MODES:
        raise ValueError(f"mode: got {mode!r}; expected one of: {', '.join(MODES)}")
    if analysis not in ANALYSES:
        raise ValueError(f"analysis: got {analysis!r}; expected one of: {', '.join(ANALYSES)}")
    if backend is not None and backend not in BACKENDS:
        raise ValueError(f"backend: got {backend!r}; expected one of: {', '.join(BACKENDS)}")
    if executor is not None and backend is not None:
        raise ValueError("backend: give a backend or an executor, not both")
    if workers is not None and (not isinstance(workers, numbers.Integral) or workers < 1):
        raise ValueError(f"workers: got {workers!r}; expected a positive integer or None")
    if executor is None and backend is None:
        backend = "serial" if workers in (None, 1) else "threads"

    base = load_case(case)
    plan = _plan(base, parameters, mode)
    warm = _warm_start_keys(base, plan.keys, analysis) if warm_start else {}
    bar = _progress_bar(progress, len(plan.order))
    runner = _Runner(plan, base, analysis, warm, bar, callback)
    own = _own_executor(backend, workers) if executor is None and backend != "serial" else None
    try:
        if executor is None and own is None:
            runner.run_serial()
        else:
            pool = executor or own
            # Two lanes a worker: each worker has a queued point while it runs one.
            runner.run(pool, 2 * _capacity(pool, workers) if warm else len(plan.order))
        if not runner.interrupted:
            runner.retry_failed()
    finally:
        if own is not None:
            own.shutdown(wait=not runner.interrupted, cancel_futures=True)
        if bar is not None:
            bar.close()
    if runner.interrupted:
        done = sum(r is not None for r in runner.results)
        warnings.warn(f"sweep interrupted: {done} of {len(plan.order)} points done; the others "
                      "have status 'interrupted'", stacklevel=2)

    from . import __version__

    attrs = {
        "title": f"rotorcraft sweep of {base.name}",
        "rotorcraft_version": __version__,
        "case": base.to_json(indent=None),
        "case_name": base.name,
        "sweep_keys": " ".join(plan.keys),
        "sweep_mode": mode,
        "analysis": analysis,
        "warm_start": int(bool(warm)),
        "interrupted": int(runner.interrupted),
    }
    return build_dataset(plan.keys, plan.coordinates, mode, runner.results,
                         [_schema_attrs(k, c) for k, c in zip(plan.keys, plan.coordinates)],
                         attrs)
