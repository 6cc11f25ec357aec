"""rotorcraft.Solution: summary keys and types, array views, JSON output, solve/trim plumbing.

The wrapper is checked first on a stand-in for _core.RotorSolution with known values (so it is
tested without the solver), then on real solutions.
"""

from __future__ import annotations

import json
import math
from types import SimpleNamespace

import numpy as np
import pytest
import rotorcraft as rc
from conftest import CONTRACT_KEYS
from rotorcraft import _core

MORE_KEYS = (
    "CH",
    "CY",
    "CMx",
    "CMy",
    "CH_over_sigma",
    "CMy_over_sigma",
    "CT_tpp",
    "CH_tpp",
    "CX",
    "CP_induced",
    "CP_profile",
    "CP_parasite",
    "CP_climb",
    "lambda_i",
    "kappa_x",
    "kappa_y",
    "mu",
    "mu_z",
    "shaft_angle_deg",
    "status",
    "trim_status",
    "tip_mach",
    "sigma",
)


def fake_solution(lag: bool = False, trim_status: str = "converged", nan: bool = False):
    """A stand-in for _core.RotorSolution: 3 radial points, 8 azimuth steps, L = 2."""
    nr, nj = 3, 8
    grid = np.arange(nr * nj, dtype=float).reshape(nr, nj)
    dofs = ["flap", "lag"] if lag else ["flap"]
    status = SimpleNamespace(name="converged")
    hub = SimpleNamespace(
        CT=0.008,
        CH=1e-4,
        CY=-2e-4,
        CQ=5e-4,
        CMx=1e-5,
        CMy=-1e-5,
        CT_tpp=0.0079,
        CH_tpp=2e-4,
        CY_tpp=-1e-4,
        CMx_tpp=0.0,
        CMy_tpp=0.0,
        history=np.ones((nj, 6)),
        harmonic_numbers=np.array([0, 4]),
        harmonics_cos=np.zeros((2, 6)),
        harmonics_sin=np.zeros((2, 6)),
    )
    return SimpleNamespace(
        r=np.linspace(0.3, 0.99, nr),
        psi=np.arange(nj) * 2 * math.pi / nj,
        blades=4,
        sigma=0.1,
        lock_number=6.0,
        tip_mach=0.6,
        mu=0.2,
        mu_z=-0.01,
        collective=math.radians(8),
        cyclic_cos=math.radians(1),
        cyclic_sin=math.radians(-2),
        shaft_angle=math.radians(-3),
        dof_names=dofs,
        dof_harmonics=np.full((len(dofs), 3), 0.01 - 0.02j),
        dof_history=np.full((len(dofs), nj), math.radians(2)),
        beta0=math.radians(3),
        beta1c=math.radians(0.5),
        beta1s=math.radians(-0.4),
        zeta0=math.radians(-1),
        zeta1c=0.0,
        zeta1s=0.0,
        lambda_i_mean=0.04,
        lambda_mean=math.nan if nan else 0.03,
        kappa_x=0.0,
        kappa_y=0.0,
        inflow_induced=grid,
        inflow_total=grid + 1,
        alpha=grid * 0.01,
        mach=grid,
        cl=grid,
        cd=grid,
        cm=grid,
        lift=grid,
        drag=grid,
        moment=grid,
        fz=grid,
        fx=grid,
        fr=grid,
        u_T=grid,
        u_P=grid,
        u_R=grid,
        circulation=grid,
        hub=hub,
        power=SimpleNamespace(total=5e-4, induced=3e-4, profile=2e-4, parasite=1e-5, climb=0.0),
        CP=5e-4,
        figure_of_merit=0.7,
        CX=-1e-4,
        info=SimpleNamespace(
            status=status,
            inflow_iterations=7,
            revolutions=20,
            motion_residual=1e-8,
            inflow_residual=1e-7,
            motion_history=[1, 0.1],
            inflow_history=[0.5],
            message="",
        ),
        trim=SimpleNamespace(
            status=SimpleNamespace(name=trim_status),
            iterations=4,
            targets=["CT_over_sigma"],
            variables=["collective"],
            target_values=np.array([0.08]),
            achieved=np.array([0.08]),
            residuals=np.array([0.0]),
            jacobian=np.eye(1),
            residual_history=[0.1, 0.0],
            message="",
        ),
    )


def test_summary_keys_and_values():
    s = rc.Solution(fake_solution(), trimmed=True).summary()
    for key in CONTRACT_KEYS + MORE_KEYS:
        assert key in s, key
    for value in s.values():
        assert type(value) in (float, int, bool, str)
    assert s["CT_over_sigma"] == pytest.approx(0.08)
    assert s["CP_over_sigma"] == pytest.approx(5e-3)
    assert s["collective_deg"] == pytest.approx(8.0)
    assert s["cyclic_sin_deg"] == pytest.approx(-2.0)
    assert s["beta1s_deg"] == pytest.approx(-0.4)
    assert s["shaft_angle_deg"] == pytest.approx(-3.0)
    assert s["inflow_ratio"] == 0.03 and s["lambda_i"] == 0.04
    assert s["converged"] is True and s["iterations"] == 4
    assert s["status"] == "converged" and s["trim_status"] == "converged"
    assert "zeta0_deg" not in s
    json.dumps(s)


def test_lag_keys_only_with_lag():
    s = rc.Solution(fake_solution(lag=True)).summary()
    assert s["zeta0_deg"] == pytest.approx(-1.0) and "zeta1s_deg" in s


def test_converged_and_iterations_follow_the_trim():
    trimmed = rc.Solution(fake_solution(trim_status="max_iterations"), trimmed=True)
    assert trimmed.converged is False and trimmed.summary()["iterations"] == 4
    untrimmed = rc.Solution(fake_solution(trim_status="max_iterations"), trimmed=False)
    assert untrimmed.converged is True
    assert untrimmed.summary()["iterations"] == 7  # inflow iterations
    assert untrimmed.summary()["trim_status"] == "none"


def test_array_views():
    sol = rc.Solution(fake_solution(lag=True))
    assert sol.inflow.induced.shape == (len(sol.inflow.r), len(sol.inflow.psi)) == (3, 8)
    assert sol.inflow.psi[2] == pytest.approx(90.0)
    sections = sol.sections
    assert sections.alpha_deg[0, 1] == pytest.approx(math.degrees(0.01))
    assert sections.u_P.shape == (3, 8)
    motion = sol.motion
    assert motion.dof_names == ("flap", "lag")
    assert motion.history.shape == (2, 8) and motion.history[0, 0] == pytest.approx(2.0)
    assert motion.harmonics.dtype == complex
    assert motion.harmonics[0, 1] == pytest.approx(math.degrees(0.01) - 1j * math.degrees(0.02))
    hub = sol.hub
    assert hub.columns == ("CH", "CY", "CT", "CMx", "CMy", "CQ")
    assert hub.history.shape == (8, 6) and hub.CT == 0.008
    assert list(hub.harmonic_numbers) == [0, 4]
    assert sol.trim_info.targets == ("CT_over_sigma",) and sol.trim_info.converged
    assert sol.info.inflow_iterations == 7 and sol.info.motion_history.shape == (2,)


def test_to_dict_is_strict_json(tmp_path):
    sol = rc.Solution(fake_solution(nan=True))
    data = sol.to_dict()
    text = json.dumps(data, allow_nan=False)  # NaN became null
    assert json.loads(text)["inflow_ratio"] is None
    assert data["arrays"]["motion"]["harmonics"]["imag"][0][1] == pytest.approx(-math.degrees(0.02))
    file = tmp_path / "s.json"
    sol.save_json(file)
    assert json.loads(file.read_text())["CT"] == 0.008
    assert "arrays" not in sol.to_dict(arrays=False)


# With the solver ---------------------------------------------------------------------------------


def test_trim_default_case():
    sol = rc.trim(rc.examples.load("model_rotor"))
    s = sol.summary()
    for key in CONTRACT_KEYS + MORE_KEYS:
        assert key in s, key
    json.dumps(s, allow_nan=False)
    assert sol.trimmed
    if s["converged"]:
        assert s["CT_over_sigma"] == pytest.approx(0.08, abs=1e-4)
        assert s["beta1c_deg"] == pytest.approx(0.0, abs=1e-3)
    nr, nj = len(sol.inflow.r), len(sol.inflow.psi)
    assert nj == _core.SolutionOptions().azimuth_steps
    for name in ("alpha_deg", "mach", "cl", "cd", "cm", "lift", "fz", "u_T", "u_P", "u_R"):
        assert getattr(sol.sections, name).shape == (nr, nj)
    assert sol.inflow.total.shape == (nr, nj)
    assert sol.hub.history.shape == (nj, 6)
    assert sol.motion.dof_names[0] == "flap"


def test_solve_keeps_fixed_controls_and_accepts_overrides():
    case = rc.load_case(rc.examples.load("model_rotor"))
    sol = rc.solve(case, overrides={"controls.collective_deg": 6.0})
    s = sol.summary()
    assert not sol.trimmed and s["trim_status"] == "none"
    assert s["collective_deg"] == pytest.approx(6.0)
    assert s["cyclic_sin_deg"] == pytest.approx(0.0)
    assert case.data["controls"]["collective_deg"] == 8.0  # the case is not changed
    path_sol = rc.solve(rc.examples.path("caradonna_tung"))
    assert path_sol.summary()["mu"] == pytest.approx(0.0)


def test_bound_circulation_obeys_kutta_joukowski():
    """Section lift L = rho U Gamma: in the nondimensional arrays lift = U * circulation, with
    U the section speed in its plane (sqrt(u_T^2 + u_P^2))."""
    s = rc.trim(rc.load_case(rc.examples.load("model_rotor"))).sections
    U = np.hypot(s.u_T, s.u_P)
    np.testing.assert_allclose(s.lift, U * s.circulation, rtol=1e-12, atol=1e-15)
    assert s.circulation.shape == (len(s.r), len(s.psi))
    assert s.circulation.max() > 0
