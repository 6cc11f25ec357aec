"""Parametric sweeps (rc.sweep): backends, zip mode, validation, warm start, failures, NetCDF.

The sweep of the default case over advance ratio and the CT/sigma trim target takes about 5 ms a
point, so every sweep here has a handful of points; the process pool and the Dask cluster are
the slow parts (about a second each to start).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
import rotorcraft as rc

xr = pytest.importorskip("xarray")

MU = "operating.advance_ratio"
CT = "trim.targets.CT_over_sigma"
# CT/sigma = 0.3 is far past the model rotor's stall: its trim cannot converge at any advance
# ratio (it diverges or runs out of iterations, depending on the Newton path), the point that
# cannot trim.
GRID = {MU: [0.1, 0.2, 0.3], CT: [0.06, 0.08, 0.3]}

# Outputs that describe how a point converged rather than the converged state: they legitimately
# change with the starting point of the trim (warm start) and with the machine (wall time).
HISTORY = {"iterations", "trim_iterations", "inflow_iterations", "revolutions",
           "motion_residual", "inflow_residual", "wall_time_s"}

# Trim tolerance of the case (trim.tolerance, C++ default): each trim ends with every target
# residual below it (CT/sigma as is, flapping in radians), so two converged trims of the same
# point differ in a target by less than twice that.
TRIM_TOL = rc.load_case(rc.examples.load("model_rotor")).to_core().trim.tolerance


@pytest.fixture(scope="module")
def base() -> dict:
    return rc.examples.load("model_rotor")


@pytest.fixture(scope="module")
def cold(base) -> xr.Dataset:
    """The serial reference without warm start: each point exactly as rc.trim solves it."""
    return rc.sweep(base, GRID, warm_start=False, progress=False)


def assert_same(a: xr.Dataset, b: xr.Dataset) -> None:
    """Identical numbers: every backend solves the same validated case data with the same
    deterministic C++ code, so nothing but the wall time may differ (bit for bit)."""
    for name in a.data_vars:
        if name != "wall_time_s":
            xr.testing.assert_identical(a[name], b[name])


def assert_close(a: xr.Dataset, b: xr.Dataset) -> None:
    """Equal within the trim tolerance (warm vs cold start), on the points converged in both."""
    both = (a.converged & b.converged).values
    assert both.sum() >= 6
    # Targets: each trim is within TRIM_TOL of the target, so within 2 TRIM_TOL of each other.
    np.testing.assert_allclose(a.CT_over_sigma.values[both], b.CT_over_sigma.values[both],
                               rtol=0, atol=2 * TRIM_TOL)
    np.testing.assert_allclose(a.beta1c_deg.values[both], b.beta1c_deg.values[both],
                               rtol=0, atol=2 * math.degrees(TRIM_TOL))
    # Everything else: the trim residuals are compared in coefficients over sigma and angles in
    # radians, and the outputs move with the controls with sensitivities of order one in those
    # units (the trim Jacobian of this rotor: dCT/sigma / dtheta_0 ~ 0.65 per rad), so a
    # difference of 2 TRIM_TOL in the targets moves them by about as much; allow 10 TRIM_TOL,
    # which still catches a wrong start or a mixed-up grid (errors of order 1e-2 and up).
    # Quantities without a unit of their own (figure of merit, inflow ratio ...) get the same
    # allowance relative to their size.
    sigma = a.sigma.values[both].max()
    for name, var in a.data_vars.items():
        if var.dtype.kind != "f" or name in HISTORY:
            continue
        x, y = var.values[both], b[name].values[both]
        if name.endswith("_over_sigma"):
            atol = 10 * TRIM_TOL
        elif name.startswith("C"):  # coefficients C_T, C_Mx, C_P_induced ...
            atol = 10 * TRIM_TOL * sigma
        elif var.attrs["units"] == "deg":
            atol = 10 * math.degrees(TRIM_TOL)
        else:
            atol = 10 * TRIM_TOL * max(np.abs(x).max(), 1.0)
        np.testing.assert_allclose(x, y, rtol=0, atol=atol, err_msg=name)


def test_layout_units_and_attributes(base, cold):
    assert cold[MU].dims == (MU,) and cold[CT].dims == (CT,)
    assert cold.CT.dims == (MU, CT) and cold.CT.shape == (3, 3)
    np.testing.assert_array_equal(cold[MU].values, GRID[MU])
    for name in list(cold.data_vars) + list(cold.coords):
        assert {"units", "long_name"} <= set(cold[name].attrs), name
    assert cold.collective_deg.attrs["units"] == "deg"
    assert cold.wall_time_s.attrs["units"] == "s"
    assert cold.converged.dtype == bool and cold.status.dtype.kind == "U"
    for key in ("CT", "CQ", "CP", "CT_over_sigma", "CP_over_sigma", "figure_of_merit",
                "collective_deg", "cyclic_cos_deg", "cyclic_sin_deg", "beta0_deg",
                "beta1c_deg", "beta1s_deg", "inflow_ratio", "iterations", "CH", "tip_mach",
                "solve_status", "trim_status", "error"):
        assert key in cold.data_vars
    attrs = cold.attrs
    assert attrs["rotorcraft_version"] == rc.__version__
    assert attrs["sweep_keys"].split() == [MU, CT]
    assert attrs["sweep_mode"] == "product" and attrs["analysis"] == "trim"
    assert attrs["interrupted"] == 0 and attrs["warm_start"] == 0
    assert rc.load_case(json.loads(attrs["case"])).data == rc.load_case(base).data
    # The same point as rc.trim gives it, and the point that cannot trim, with its status.
    one = rc.trim(base, overrides={MU: 0.2, CT: 0.08}).summary()
    point = cold.sel({MU: 0.2, CT: 0.08})
    assert point.CT_over_sigma.item() == one["CT_over_sigma"]
    assert point.collective_deg.item() == one["collective_deg"]
    assert point.status.item() == "converged" and point.converged.item()
    stalled = cold.sel({CT: 0.3})
    assert not stalled.converged.any()
    assert set(stalled.status.values) <= {"diverged", "max_iterations", "singular"}
    assert (stalled.status == stalled.trim_status).all() and (stalled.error == "").all()
    assert np.isfinite(stalled.CT.values).all()  # unconverged: the last iterate is kept
    table = cold.to_dataframe()
    assert len(table) == 9 and "CT_over_sigma" in table.columns


def test_threads_processes_and_dask_give_the_same_numbers(base, cold):
    assert_same(cold, rc.sweep(base, GRID, warm_start=False, workers=2, progress=False))
    assert_same(cold, rc.sweep(base, GRID, warm_start=False, backend="processes", workers=2,
                               progress=False))
    distributed = pytest.importorskip("distributed")
    # In-process workers start in well under a second; the test owns and closes the cluster.
    with distributed.LocalCluster(processes=False, n_workers=1, threads_per_worker=2,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        on_dask = rc.sweep(base, GRID, warm_start=False, executor=client.get_executor(),
                           progress=False)
        warm_dask = rc.sweep(base, GRID, executor=client.get_executor(), progress=False)
    assert_same(cold, on_dask)
    # Warm starts depend on which neighbours finished first: equal within the trim tolerance.
    assert_close(cold, warm_dask)
    assert (warm_dask.status == cold.status).all()


def test_warm_start_matches_cold_start(base, cold):
    starts = []
    warm = rc.sweep(base, GRID, progress=False, callback=starts.append)
    assert warm.attrs["warm_start"] == 1
    assert_close(cold, warm)
    assert (warm.status == cold.status).all()
    # Every converged point but the first started from a converged neighbour's trimmed
    # controls (a stalled point's warm start fails and is retried cold, which is what it
    # reports); the trim's variables are collective and cyclic_sin, cyclic_cos stays fixed.
    converged = [r for r in starts if r.converged]
    started = [r for r in converged if r.warm_start]
    assert starts[0].warm_start == {} and len(started) == len(converged) - 1
    assert all(r.warm_start == {} for r in starts if not r.converged)
    assert set(started[0].warm_start) == {"controls.collective_deg", "controls.cyclic_sin_deg"}
    threaded = rc.sweep(base, GRID, workers=2, progress=False)
    assert_close(cold, threaded)


def test_zip_mode(base, cold):
    pairs = {MU: [0.1, 0.3, 0.2], CT: [0.06, 0.08, 0.3]}
    ds = rc.sweep(base, pairs, mode="zip", warm_start=False, progress=False)
    assert ds.CT.dims == ("point",) and ds.sizes["point"] == 3
    assert ds[MU].dims == ("point",) and list(ds[MU].values) == pairs[MU]
    assert ds.attrs["sweep_mode"] == "zip"
    for i in range(3):
        ref = cold.sel({MU: pairs[MU][i], CT: pairs[CT][i]})
        assert ds.CT.values[i] == ref.CT.item()
        assert ds.status.values[i] == ref.status.item()
    assert len(ds.to_dataframe()) == 3


@pytest.mark.parametrize(
    ("parameters", "mode", "words"),
    [
        ({"operating.advance_ration": [0.1]}, "product",
         ["operating.advance_ration", "advance_ratio"]),  # names the key and the allowed keys
        ({MU: [0.1, 0.2, "fast"]}, "product", [MU, "'fast'", "expected a number"]),
        ({"inflow.model": ["uniform", "vortex"]}, "product", ["inflow.model", "'vortex'",
                                                              "prescribed_wake"]),
        ({MU: 0.2}, "product", [MU, "0.2", "list"]),
        ({MU: []}, "product", [MU, "at least one"]),
        ({MU: [0.1, 0.1]}, "product", [MU, "repeated"]),
        ({MU: [0.1, 0.2], "operating.speed": [10.0, 20.0]}, "product",
         ["operating.speed", MU, "exactly one"]),
        ({"trim.targets": [{"CT_over_sigma": 0.08}], CT: [0.08]}, "product",
         [CT, "trim.targets"]),
        ({MU: [0.1, 0.2], CT: [0.06]}, "zip", ["different lengths", "equal"]),
    ],
)
def test_bad_keys_and_values_raise_before_any_point_runs(base, monkeypatch, parameters, mode,
                                                         words):
    calls = []
    monkeypatch.setattr(rc._core, "solve_rotor", lambda *a: calls.append(a))
    with pytest.raises(rc.CaseError) as info:
        rc.sweep(base, parameters, mode=mode, progress=False)
    for word in words:
        assert word in str(info.value), (word, str(info.value))
    assert calls == []


def test_values_valid_only_together(base):
    """harmonics = 16 needs J >= 33: rejected by the base case (J = 24) but valid with J = 48,
    so the sweep runs and only the point (24, 16) fails, with the loader's message."""
    ds = rc.sweep(base, {"solution.azimuth_steps": [24, 48], "solution.harmonics": [8, 16]},
                  analysis="solve", progress=False)
    status = ds.status.to_series().to_dict()
    assert status == {(24, 8): "converged", (24, 16): "error", (48, 8): "converged",
                      (48, 16): "converged"}
    error = ds.error.sel({"solution.azimuth_steps": 24, "solution.harmonics": 16}).item()
    assert error.startswith("CaseError: solution.harmonics: got 16")
    with pytest.raises(rc.CaseError, match="solution.harmonics: got 16"):
        rc.sweep(base, {"solution.azimuth_steps": [24, 30], "solution.harmonics": [8, 16]})


def test_bad_options(base):
    with pytest.raises(ValueError, match="mode"):
        rc.sweep(base, {MU: [0.1]}, mode="grid")
    with pytest.raises(ValueError, match="analysis"):
        rc.sweep(base, {MU: [0.1]}, analysis="fly")
    with pytest.raises(ValueError, match="workers"):
        rc.sweep(base, {MU: [0.1]}, workers=0)


@pytest.mark.parametrize("workers", [None, 2])
def test_an_exception_in_one_point_is_recorded_not_raised(base, monkeypatch, workers):
    real = rc._core.solve_rotor

    def flaky(core, trim=True, progress=None):
        if core.operating.advance_ratio == 0.2:
            raise RuntimeError("boom at mu = 0.2")
        return real(core, trim, progress)

    monkeypatch.setattr(rc._core, "solve_rotor", flaky)
    ds = rc.sweep(base, {MU: [0.1, 0.2, 0.3]}, workers=workers, progress=False)
    bad = ds.sel({MU: 0.2})
    assert bad.status.item() == "error"
    assert bad.error.item() == "RuntimeError: boom at mu = 0.2"
    assert math.isnan(bad.CT.item()) and not bad.converged.item()
    good = ds.sel({MU: [0.1, 0.3]})
    assert (good.status == "converged").all() and (good.error == "").all()


def test_solve_keeps_the_controls_fixed(base):
    ds = rc.sweep(base, {"controls.collective_deg": [6.0, 8.0]}, analysis="solve",
                  progress=False)
    # Degrees to radians in the case and back in the summary: round-off only.
    np.testing.assert_allclose(ds.collective_deg.values, [6.0, 8.0], rtol=1e-14)
    assert ds.attrs["warm_start"] == 0 and (ds.trim_status == "none").all()
    assert ds.CT.values[1] > ds.CT.values[0]


def test_netcdf_round_trip(tmp_path, cold):
    pytest.importorskip("netCDF4")
    path = tmp_path / "sweep.nc"
    rc.save_sweep(cold, path)
    back = rc.load_sweep(path)
    # Values, dtypes (bool and string variables included), units, long names and attributes.
    xr.testing.assert_identical(back, cold)
    assert back.converged.dtype == bool and back.status.dtype.kind == "U"
    assert back.attrs["interrupted"] == 0
    # The plain xarray round trip reads the same file the same way.
    cold.to_netcdf(tmp_path / "plain.nc")
    with xr.open_dataset(tmp_path / "plain.nc") as plain:
        xr.testing.assert_identical(plain.load(), cold)


def test_progress_bar(base, capsys):
    pytest.importorskip("tqdm")
    rc.sweep(base, {MU: [0.1, 0.2]}, progress=True)
    assert "2/2" in capsys.readouterr().err


def test_import_needs_neither_xarray_nor_tqdm_nor_dask():
    code = (
        "import sys\n"
        "import rotorcraft as rc\n"
        "assert not {'xarray', 'tqdm', 'dask', 'distributed', 'netCDF4'} & set(sys.modules)\n"
        "sys.modules['xarray'] = None  # as if it were not installed\n"
        "try:\n"
        "    rc.sweep(rc.examples.load('model_rotor'), {'operating.advance_ratio': [0.1]})\n"
        "except ImportError as exc:\n"
        "    assert 'pip install' in str(exc), exc\n"
        "else:\n"
        "    raise SystemExit('no ImportError')\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True, timeout=60)


def test_a_failed_point_is_retried_from_a_neighbour_that_converged_later(base, monkeypatch):
    # On 2 threads every point of this short sweep starts its own lane, cold. Here a cold start
    # at mu = 0.3 is made to fail (one trim iteration allowed when the collective is the case's
    # initial 8 deg); after the sweep the point is retried from its converged neighbour
    # (mu = 0.2) and converges there, as it would have in a serial warm-started sweep.
    real = rc._core.solve_rotor

    def cold_fails(core, trim=True, progress=None):
        if core.operating.advance_ratio == 0.3 and core.controls.collective_deg == 8.0:
            core.trim.max_iterations = 1
        return real(core, trim, progress)

    monkeypatch.setattr(rc._core, "solve_rotor", cold_fails)
    ds = rc.sweep(base, {MU: [0.1, 0.2, 0.3]}, workers=2, progress=False)
    assert bool(ds.converged.all()), ds.status.values
    without = rc.sweep(base, {MU: [0.1, 0.2, 0.3]}, workers=2, warm_start=False, progress=False)
    assert not bool(without.converged.sel({MU: 0.3}))  # the cold start alone fails
