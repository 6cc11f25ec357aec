"""rc.plots: every helper renders headless (Agg) to a PNG that is not blank, labels its axes, and
follows the sweep Dataset layout of rc.sweep (built here by hand from a loop of rc.trim)."""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")

import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import rotorcraft as rc

MU = "operating.advance_ratio"
CT = "trim.targets.CT_over_sigma"
MUS = (0.0, 0.1, 0.2)
CTS = (0.05, 0.07, 0.09)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def base():
    return rc.examples.load("model_rotor")


@pytest.fixture(scope="module")
def sweep(base):
    """A sweep Dataset in the rc.sweep layout: dims (advance ratio, thrust target), numeric
    summary keys as variables, converged and status."""
    xr = pytest.importorskip("xarray")  # only the Dataset tests need it
    shape = (len(MUS), len(CTS))
    values: dict[str, np.ndarray] = {}
    converged = np.zeros(shape, bool)
    status = np.empty(shape, dtype=object)
    for i, mu in enumerate(MUS):
        for j, ct in enumerate(CTS):
            s = rc.trim(rc.load_case(base, overrides={MU: mu, CT: ct})).summary()
            for key, value in s.items():
                if isinstance(value, (int, float)) and not isinstance(value, bool):
                    values.setdefault(key, np.full(shape, math.nan))[i, j] = value
            converged[i, j] = s["converged"]
            status[i, j] = s["status"]
    dims = (MU, CT)
    data = {k: (dims, v) for k, v in values.items()}
    data["converged"] = (dims, converged)
    data["status"] = (dims, status.astype(str))
    ds = xr.Dataset(data, coords={MU: list(MUS), CT: list(CTS)})
    assert bool(ds["converged"].all()), "the sweep points are expected to trim"
    return ds


@pytest.fixture(scope="module")
def solution(base):
    return rc.trim(rc.load_case(base))


@pytest.fixture(scope="module")
def wake_solution():
    return rc.trim(rc.examples.load("model_rotor_prescribed_wake"))


def _check_png(fig, path, min_kb=8.0):
    """Saved, non-trivial in size, and not a single colour."""
    fig.savefig(path, dpi=80)
    assert path.exists()
    assert path.stat().st_size > min_kb * 1024, path.stat().st_size
    image = mpimg.imread(path)
    assert float(np.var(image[..., :3])) > 1e-3  # 0 for a blank (one-colour) image


def _hollow(ax):
    return [ln for ln in ax.get_lines() if ln.get_markerfacecolor() == "none" and
            len(ln.get_xdata())]


def test_plots_is_lazy():
    """import rotorcraft (and rc.plots itself) does not import matplotlib."""
    code = ("import sys, rotorcraft as rc; assert 'matplotlib' not in sys.modules; "
            "assert rc.plots.__name__ == 'rotorcraft.plots'; "
            "assert 'matplotlib' not in sys.modules; print('ok')")
    out = subprocess.run([sys.executable, "-c", code], check=False, capture_output=True,
                         text=True, env=dict(os.environ), timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_performance_dataset_one_line_per_advance_ratio(sweep, tmp_path):
    ax = rc.plots.performance(sweep)
    assert "C_P/\\sigma" in ax.get_xlabel() and "C_T/\\sigma" in ax.get_ylabel()
    lines = [ln for ln in ax.get_lines() if ln.get_label() and not ln.get_label().startswith("_")]
    assert len(lines) == len(MUS)  # one per advance ratio, along the thrust dimension
    hover = lines[0]
    np.testing.assert_allclose(hover.get_ydata(), sweep["CT_over_sigma"].sel({MU: 0.0}))
    np.testing.assert_allclose(hover.get_xdata(), sweep["CP_over_sigma"].sel({MU: 0.0}))
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        r"$\mu$ = 0", r"$\mu$ = 0.1", r"$\mu$ = 0.2"]
    assert not _hollow(ax)
    _check_png(ax.figure, tmp_path / "performance.png")


def test_unconverged_points_hollow_or_omitted(sweep, tmp_path):
    ds = sweep.copy(deep=True)
    ds["converged"].loc[{MU: 0.1, CT: 0.09}] = False
    ax = rc.plots.performance(ds)
    (hollow,) = _hollow(ax)
    np.testing.assert_allclose(hollow.get_ydata(), [ds["CT_over_sigma"].sel({MU: 0.1, CT: 0.09})])
    mu_line = next(ln for ln in ax.get_lines() if ln.get_label() == r"$\mu$ = 0.1")
    assert len(mu_line.get_xdata()) == len(CTS) - 1  # not joined by the line
    assert "not converged" in [t.get_text() for t in ax.get_legend().get_texts()]
    _check_png(ax.figure, tmp_path / "performance_unconverged.png")
    ax = rc.plots.performance(ds, unconverged="omit")
    assert not _hollow(ax)
    with pytest.raises(ValueError, match="unconverged"):
        rc.plots.performance(ds, unconverged="grey")


def test_far_off_unconverged_points_do_not_rescale_the_axes(sweep):
    # A failed trim's last iterate may be far away (here 10 x the largest power): its hollow
    # marker is drawn but the view stays on the converged curves.
    ds = sweep.copy(deep=True)
    ds["converged"].loc[{MU: 0.1, CT: 0.09}] = False
    ds["CP_over_sigma"].loc[{MU: 0.1, CT: 0.09}] = 10 * float(ds["CP_over_sigma"].max())
    ax = rc.plots.performance(ds)
    assert ax.get_xlim()[1] < 2 * float(ds["CP_over_sigma"].where(ds["converged"]).max())


def test_disk_colour_range(solution):
    ax = rc.plots.airloads_disk(solution, "alpha_deg", vmin=-2.0, vmax=8.0)
    bar = ax.figure.get_axes()[-1]
    lo, hi = bar.get_ylim()
    assert lo == pytest.approx(-2.0, abs=0.5) and hi == pytest.approx(8.0, abs=0.5)


def test_performance_and_figure_of_merit_from_solutions(base, tmp_path):
    sols = [rc.trim(rc.load_case(base, overrides={MU: 0.0, CT: ct})) for ct in CTS]
    ax = rc.plots.performance(sols)
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(),
                               [s.summary()["CT_over_sigma"] for s in sols])
    _check_png(ax.figure, tmp_path / "performance_solutions.png")
    ax = rc.plots.figure_of_merit({"hover": sols})
    fm = [s.summary()["figure_of_merit"] for s in sols]
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), fm)
    assert all(0.3 < f < 0.9 for f in fm)  # a plausible hover figure of merit
    assert "figure of merit" in ax.get_ylabel() and "C_T/\\sigma" in ax.get_xlabel()
    _check_png(ax.figure, tmp_path / "figure_of_merit.png")


def test_figure_of_merit_dataset(sweep, tmp_path):
    fig, ax = plt.subplots()
    out = rc.plots.figure_of_merit(sweep.sel({MU: [0.0]}), ax=ax)
    assert out is ax
    np.testing.assert_allclose(ax.get_lines()[0].get_xdata(), CTS, atol=1e-4)  # trimmed
    _check_png(fig, tmp_path / "figure_of_merit_dataset.png")


@pytest.mark.parametrize(("function", "names"), [
    ("controls_vs_advance_ratio", ("collective_deg", "cyclic_cos_deg", "cyclic_sin_deg")),
    ("flapping_vs_advance_ratio", ("beta0_deg", "beta1c_deg", "beta1s_deg")),
])
def test_vs_advance_ratio_panels(sweep, tmp_path, function, names):
    fig = getattr(rc.plots, function)(sweep)
    axes = fig.get_axes()
    assert len(axes) == 3
    for ax, name in zip(axes, names):
        assert "mu" in ax.get_xlabel() and "(deg)" in ax.get_ylabel()
        lines = [ln for ln in ax.get_lines() if len(ln.get_xdata())]
        assert len(lines) == len(CTS)  # one per thrust, along mu
        np.testing.assert_allclose(lines[1].get_xdata(), MUS)
        np.testing.assert_allclose(lines[1].get_ydata(), sweep[name].sel({CT: CTS[1]}))
    _check_png(fig, tmp_path / f"{function}.png")


def test_vs_advance_ratio_single_axes_and_mu_variable(sweep, tmp_path):
    fig, ax = plt.subplots()
    out = rc.plots.flapping_vs_advance_ratio(sweep.sel({CT: [0.07]}), ax=ax)
    assert out is ax
    assert len([ln for ln in ax.get_lines() if len(ln.get_xdata())]) == 3
    _check_png(fig, tmp_path / "flapping_one_axes.png")
    # A zipped sweep: one "point" dimension, the swept keys as coordinates along it.
    ds = sweep.sel({CT: 0.07}).rename({MU: "point"}).assign_coords(point=np.arange(len(MUS)))
    zipped = ds.assign_coords({MU: ("point", [0.3, 0.2, 0.1])})  # not the summary's mu
    fig = rc.plots.controls_vs_advance_ratio(zipped)
    np.testing.assert_allclose(fig.get_axes()[0].get_lines()[0].get_xdata(), [0.1, 0.2, 0.3])
    # No advance-ratio coordinate: the summary's mu along the swept dimension is x.
    fig = rc.plots.controls_vs_advance_ratio(ds)
    np.testing.assert_allclose(fig.get_axes()[0].get_lines()[0].get_xdata(), ds["mu"])
    with pytest.raises(ValueError, match="advance-ratio"):
        rc.plots.controls_vs_advance_ratio(ds.drop_vars("mu"))


@pytest.mark.parametrize("quantity", ["normal_force", "alpha_deg", "lift"])
def test_airloads_disk(solution, tmp_path, quantity):
    ax = rc.plots.airloads_disk(solution, quantity)
    assert ax.name == "polar"
    # psi = 0 aft at the bottom, increasing counter-clockwise (the model rotor's rotation).
    assert ax.get_theta_offset() % (2 * math.pi) == pytest.approx(1.5 * math.pi)
    assert ax.get_theta_direction() == 1
    colorbar_label = ax.figure.get_axes()[-1].get_ylabel()
    assert colorbar_label == rc.plots.AIRLOAD_QUANTITIES[quantity][0]
    _check_png(ax.figure, tmp_path / f"airloads_{quantity}.png")


def test_airloads_disk_normal_force_and_errors(solution):
    sec = solution.sections
    cn = sec.mach**2 * (sec.cl * np.cos(np.radians(sec.alpha_deg)) +
                        sec.cd * np.sin(np.radians(sec.alpha_deg)))
    assert 0.03 < float(np.max(cn)) < 0.2  # M^2 c_n of a model rotor at C_T/sigma = 0.08
    with pytest.raises(ValueError, match="quantity"):
        rc.plots.airloads_disk(solution, "pressure")
    _, ax = plt.subplots()
    with pytest.raises(ValueError, match="polar"):
        rc.plots.airloads_disk(solution, ax=ax)


def test_disk_clockwise_rotor(base):
    sol = rc.trim(rc.load_case(base, overrides={"rotor.rotation": "clockwise"}))
    assert rc.plots.inflow_disk(sol).get_theta_direction() == -1


@pytest.mark.parametrize("quantity", ["total", "induced"])
def test_inflow_disk(wake_solution, tmp_path, quantity):
    ax = rc.plots.inflow_disk(wake_solution, quantity)
    assert "lambda" in ax.figure.get_axes()[-1].get_ylabel()
    _check_png(ax.figure, tmp_path / f"inflow_{quantity}.png")


def test_wake_geometry(wake_solution, tmp_path):
    w = wake_solution.wake
    ax = rc.plots.wake_geometry(wake_solution)
    assert ax.name == "3d"
    vortices = [ln for ln in ax.get_lines() if ln.get_label().startswith("blade")]
    assert len(vortices) == w.blades
    x, y, z = vortices[0].get_data_3d()
    np.testing.assert_allclose(np.column_stack([x, y, z]), w.tip_vortex[0])  # ref. blade psi=0
    # Equal scales: the box's proportions are the axis ranges'.
    ranges = np.array([np.ptp(ax.get_xlim()), np.ptp(ax.get_ylim()), np.ptp(ax.get_zlim())])
    box = np.array(ax.get_box_aspect())
    np.testing.assert_allclose(box / box[0], ranges / ranges[0], rtol=1e-6)
    _check_png(ax.figure, tmp_path / "wake.png")
    ax = rc.plots.wake_geometry(w, psi_deg=90.0, blades=[0], show_blades=False)
    assert len(ax.get_lines()) == 1
    with pytest.raises(ValueError, match="vortex wake"):
        rc.plots.wake_geometry(rc.trim(rc.examples.load("model_rotor")))


def test_fan_plot(tmp_path):
    fan = rc.fan_plot(rc.examples.load("hingeless_blade"), [0.0, 0.3, 0.6, 0.9, 1.2])
    ax = rc.plots.fan_plot(fan)
    assert "per rev" in ax.get_ylabel()
    _check_png(ax.figure, tmp_path / "fan.png")
    with pytest.raises(ValueError, match="rc.fan_plot"):
        rc.plots.fan_plot([1, 2, 3])


@pytest.fixture(scope="module")
def aircraft_sweep():
    pytest.importorskip("xarray")
    return rc.sweep(rc.examples.load("uh60a"), {"operating.speed": [5.0, 25.0, 45.0, 65.0]},
                    progress=False)


def test_power_required_draws_the_total_and_each_rotor(aircraft_sweep, tmp_path):
    ax = rc.plots.power_required(aircraft_sweep)
    labels = [ln.get_label() for ln in ax.get_lines()]
    assert labels[:3] == ["total", "main", "tail"]
    total = ax.get_lines()[0]
    # Plotted in kW, in order of speed, equal to the sweep's values.
    np.testing.assert_allclose(total.get_xdata(), [5.0, 25.0, 45.0, 65.0])
    np.testing.assert_allclose(total.get_ydata(), aircraft_sweep["power_W"].values / 1000.0)
    # The power bucket: the least power is between hover and the highest speed.
    assert 0 < int(np.argmin(total.get_ydata())) < 3
    _check_png(ax.figure, tmp_path / "power.png")


def test_aircraft_trim_vs_speed_panels(aircraft_sweep, tmp_path):
    fig = rc.plots.aircraft_trim_vs_speed(aircraft_sweep)
    axes = [a for a in fig.axes if a.get_visible()]
    assert [a.get_ylabel() for a in axes] == [
        "collective stick (deg)", "longitudinal stick (deg)", "lateral stick (deg)",
        "pedal (deg)", r"pitch attitude $\theta$ (deg)", r"roll attitude $\phi$ (deg)"]
    np.testing.assert_allclose(axes[4].get_lines()[0].get_ydata(),
                               aircraft_sweep["pitch_attitude_deg"].values)
    _check_png(fig, tmp_path / "trim.png")


def test_vibration_bars_are_the_accelerations(tmp_path):
    # Grouped bars: one group per point, one bar per result, the height |a| in g at the chosen
    # harmonic (the vector's amplitude, or one body-axis component).
    modes = [{"name": "m", "frequency_hz": 15.0, "generalized_mass_kg": 500.0,
              "damping_ratio": 0.03, "hub_shapes": {"main": [0.1, 0.05, 1.0, 0.02, 0.3, 0.01]},
              "point_shapes": {"pilot": [0.0, 0.1, 0.8], "tail": [0.0, 0.0, -1.0]}}]
    s = rc.trim(rc.load_case(rc.examples.load("uh60a"), overrides={"operating.speed": 40.0}),
                progress=False)
    v = rc.airframe_vibration(s, modes)
    ax = rc.plots.vibration({"a": v, "b": v}, harmonic=4)
    heights = [p.get_height() for p in ax.patches]
    expected = [float(np.linalg.norm(np.abs(v.acceleration_g[p][0]))) for p in ("pilot", "tail")]
    np.testing.assert_allclose(heights, expected * 2, rtol=1e-12)
    ax = rc.plots.vibration(v, component="z")
    np.testing.assert_allclose([p.get_height() for p in ax.patches],
                               [abs(v.acceleration_g[p][0][2]) for p in ("pilot", "tail")])
    with pytest.raises(ValueError, match="harmonic"):
        rc.plots.vibration(v, harmonic=3)
    with pytest.raises(ValueError, match="component"):
        rc.plots.vibration(v, component="w")
    _check_png(ax.figure, tmp_path / "vibration.png")
