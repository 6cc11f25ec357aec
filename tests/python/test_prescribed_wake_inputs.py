"""The vortex-wake inflow (inflow.model: prescribed_wake) in case files and in Solution.wake.

Inputs: every inflow.wake key reaches the C++ struct, left-out keys take the C++ defaults (and
docs/case-format.md states those same defaults), bad values give a CaseError naming the key
path. Output: a coarse solve of the model_rotor_prescribed_wake example and the geometry the
rigid wake must have (docs/theory/prescribed-wake.md), and Wake.induced_velocity.
"""

from __future__ import annotations

import copy
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
import rotorcraft as rc
from rotorcraft import _core
from rotorcraft.solution import Wake

DOCS = Path(__file__).resolve().parents[2] / "docs" / "case-format.md"
WAKE_KEYS = (
    "geometry", "turns", "far_wake", "far_turns", "core_radius_over_R", "inboard_core_over_R",
    "inboard_strips", "near_wake_deg", "near_core_over_R", "f_nw", "rollup_deg", "r_ru", "f_ru",
    "K1", "K2", "f1", "f2", "K3", "K4", "circulation_lag", "max_iterations",
    "geometry_iterations", "azimuth_step_deg", "sheet_K1", "sheet_K2", "sheet_f1", "sheet_f2",
    "sheet_K3", "sheet_K4",
)


@pytest.fixture
def base() -> dict:
    """The prescribed-wake model rotor as a dict (a fresh copy each test)."""
    return rc.examples.load("model_rotor_prescribed_wake")


def error_of(source, overrides=None) -> rc.CaseError:
    with pytest.raises(rc.CaseError) as info:
        rc.load_case(source, overrides)
    return info.value


def wake_of(case) -> object:
    return rc.load_case(case).to_core().inflow.wake


def same(a, b) -> bool:
    """Equal, with NaN (the C++ 'not given') equal to NaN."""
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


# Examples --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "name, plain, geometry",
    [
        ("model_rotor_prescribed_wake", "model_rotor", "rigid"),
        ("caradonna_tung_wake", "caradonna_tung", "kocurek_tangler"),
    ],
)
def test_wake_examples_are_their_base_case_with_the_wake(name, plain, geometry):
    assert name in rc.examples.names() and rc.examples.description(name)
    data = rc.examples.load(name)
    core = rc.load_case(data).to_core()
    assert core.inflow.model == _core.InflowModel.prescribed_wake
    assert core.inflow.wake.geometry == _core.WakeGeometry.__members__[geometry]
    assert data["inflow"]["wake"] == {"geometry": geometry}  # every other key: the C++ default
    base = rc.examples.load(plain)
    data.pop("inflow")
    base.pop("inflow", None)
    data["name"] = base["name"]
    assert data == base


# Keys and defaults -----------------------------------------------------------------------------


def test_left_out_wake_keys_take_the_cpp_defaults(base):
    base["inflow"]["wake"] = {}
    got, default = wake_of(base), _core.Wake()
    for key in WAKE_KEYS:
        assert same(getattr(got, key), getattr(default, key)), key


def test_every_wake_key_reaches_the_cpp_struct(base):
    values = {
        "geometry": "two_stage", "turns": 3, "far_wake": "helix", "far_turns": 7,
        "core_radius_over_R": 0.04, "inboard_core_over_R": 0.15, "inboard_strips": 3,
        "near_wake_deg": 45.0, "near_core_over_R": 0.01, "f_nw": 0.8, "rollup_deg": 60.0,
        "r_ru": 0.7, "f_ru": 0.6, "f1": 1.0, "f2": 2.0, "K3": 0.2, "K4": 0.8,
        "circulation_lag": 0.5, "max_iterations": 7, "geometry_iterations": 3,
        "sheet_f1": 1.5, "sheet_K2": 0.09, "sheet_K3": 0.1, "sheet_K4": 0.7,
    }
    got = wake_of(rc.load_case(base, {f"inflow.wake.{k}": v for k, v in values.items()}))
    for key, value in values.items():
        expected = {"geometry": _core.WakeGeometry.two_stage,
                    "far_wake": _core.FarWake.helix}.get(key, value)
        assert getattr(got, key) == expected, key
    given_k = wake_of(rc.load_case(base, {"inflow.wake.geometry": "two_stage",
                                          "inflow.wake.K1": 0.02, "inflow.wake.K2": 0.04}))
    assert (given_k.K1, given_k.K2) == (0.02, 0.04)
    assert math.isnan(given_k.f1) and math.isnan(given_k.f2)


def test_far_wake_auto_is_the_case_spelling_of_automatic():
    assert list(_core.FarWake.__members__) == ["auto", "helix", "cylinder", "none"]
    assert list(_core.WakeGeometry.__members__) == [
        "rigid", "two_stage", "landgrebe", "kocurek_tangler"
    ]


def _docs_wake_defaults() -> dict[str, str]:
    """key -> default cell of the inflow.wake table of docs/case-format.md."""
    text = DOCS.read_text(encoding="utf-8").split("### `inflow.wake`", 1)[1].split("\n### ", 1)[0]
    out = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 5 or not cells[0].startswith("`"):
            continue
        for key in re.findall(r"`([A-Za-z0-9_]+)`", cells[0]):
            out[key] = cells[3]
    return out


def test_docs_state_the_cpp_defaults():
    # The defaults live once, in case_input.hpp; the docs table repeats them for readers.
    docs, default = _docs_wake_defaults(), _core.Wake()
    assert set(WAKE_KEYS) <= set(docs), set(WAKE_KEYS) - set(docs)
    for key in WAKE_KEYS:
        value, cell = getattr(default, key), docs[key]
        if hasattr(value, "name"):
            assert cell == f"`{value.name}`", key
        elif isinstance(value, float) and math.isnan(value):
            assert cell == "not given", key
        else:
            assert float(cell) == value, key


# Bad inputs: CaseError naming the key path, the value and what is allowed ----------------------


@pytest.mark.parametrize(
    "overrides, start, allowed",
    [
        ({"inflow.wake.turns": 0}, "inflow.wake.turns: got 0; ", "1 <= value <= 100"),
        ({"inflow.wake.turns": 2.0}, "inflow.wake.turns: got 2.0 (float); ", "an integer"),
        ({"inflow.wake.core_radius_over_R": -1}, "inflow.wake.core_radius_over_R: got -1; ",
         "> 0"),
        ({"inflow.wake.geometry": "foo"}, "inflow.wake.geometry: got 'foo'; ",
         "rigid, two_stage, landgrebe, kocurek_tangler"),
        ({"inflow.wake.far_wake": "bar"}, "inflow.wake.far_wake: got 'bar'; ",
         "auto, helix, cylinder, none"),
        ({"inflow.wake.far_wake": "automatic"}, "inflow.wake.far_wake: got 'automatic'; ",
         "auto, helix"),
        ({"inflow.wake.geometry": "two_stage"}, "inflow.wake.geometry: got two_stage; ",
         "K1 and K2 or f1 and f2"),
        ({"inflow.wake.geometry": "two_stage", "inflow.wake.K1": 0.02},
         "inflow.wake.geometry: got two_stage; ", "K1 and K2 or f1 and f2"),
        ({"inflow.wake.geometry": "two_stage", "inflow.wake.K1": 0.02, "inflow.wake.K2": 0.04,
          "inflow.wake.f1": 1.0, "inflow.wake.f2": 2.0},
         "inflow.wake.geometry: got two_stage; ", "not both"),
        ({"inflow.wake.geometry": "two_stage", "inflow.wake.f1": 1, "inflow.wake.f2": 2,
          "inflow.wake.K4": 0}, "inflow.wake.K4: got 0; ", "0 < value <= 1"),
        ({"inflow.wake.far_turns": -1}, "inflow.wake.far_turns: got -1; ", "0 <= value"),
        ({"inflow.wake.inboard_strips": 0}, "inflow.wake.inboard_strips: got 0; ", "1 <= value"),
        ({"inflow.wake.near_wake_deg": 400}, "inflow.wake.near_wake_deg: got 400; ", "<= 360"),
        ({"inflow.wake.near_core_over_R": 0}, "inflow.wake.near_core_over_R: got 0; ", "> 0"),
        ({"inflow.wake.f_nw": 1.5}, "inflow.wake.f_nw: got 1.5; ", "<= 1"),
        ({"inflow.wake.rollup_deg": -1}, "inflow.wake.rollup_deg: got -1; ", "0 <= value"),
        ({"inflow.wake.r_ru": 1.0}, "inflow.wake.r_ru: got 1; ", "0 < value < 1"),
        ({"inflow.wake.f_ru": -0.1}, "inflow.wake.f_ru: got -0.1; ", "0 <= value"),
        ({"inflow.wake.circulation_lag": 0}, "inflow.wake.circulation_lag: got 0; ", "0 < value"),
        ({"inflow.wake.max_iterations": 0}, "inflow.wake.max_iterations: got 0; ", ">= 1"),
        ({"inflow.wake.geometry_iterations": 0}, "inflow.wake.geometry_iterations: got 0; ",
         ">= 1"),
        ({"inflow.wake.K1": "big"}, "inflow.wake.K1: got 'big' (str); ", "a number or null"),
        ({"inflow.wake.tunrs": 4}, "inflow.wake.tunrs: got 4; unknown key path", "turns"),
        ({"inflow.wake.solver": "scully"}, "inflow.wake.solver: got 'scully'; ",
         "relaxation, age_integration"),
        ({"inflow.wake.tip_vortex_radius": 0}, "inflow.wake.tip_vortex_radius: got 0; ",
         "0 < value <= 1.2"),
        ({"inflow.model": "free_wake", "inflow.wake.free_turns": 9},
         "inflow.wake.free_turns: got 9; ", "at most inflow.wake.turns"),
        ({"inflow.model": "free_wake", "inflow.wake.side_update_deg": 0},
         "inflow.wake.side_update_deg: got 0; ", "age interval"),
        ({"inflow.model": "free_wake", "inflow.wake.near_radius_over_R": -1},
         "inflow.wake.near_radius_over_R: got -1; ", "near-element radius"),
        ({"inflow.model": "free_wake", "inflow.wake.core_growth_rate": -0.5},
         "inflow.wake.core_growth_rate: got -0.5; ", "V_b"),
        ({"inflow.model": "free_wake", "inflow.wake.free_relaxation": 0},
         "inflow.wake.free_relaxation: got 0; ", "0 < value"),
        # Separate sheet constants exist only for the two-stage geometry.
        ({"inflow.wake.sheet_K2": 0.1}, "inflow.wake.sheet_K2: got 0.1; ", "two_stage"),
        ({"inflow.wake.geometry": "two_stage", "inflow.wake.K1": 0.02, "inflow.wake.K2": 0.04,
          "inflow.wake.sheet_K1": 0.03, "inflow.wake.sheet_f1": 1.0},
         "inflow.wake.sheet_f1: got 1; ", "not both"),
        # The wake's step is the solution's (24 points: 15 deg).
        ({"inflow.wake.azimuth_step_deg": 10}, "inflow.wake.azimuth_step_deg: got 10; ",
         "solution.azimuth_steps"),
        # J = 18 is not a multiple of the 4 blades: a blade would sit between azimuth points.
        ({"solution.azimuth_steps": 18}, "solution.azimuth_steps: got 18; ", "multiple"),
    ],
)
def test_bad_wake_input_names_the_key(base, overrides, start, allowed):
    error = error_of(base, overrides)
    message = str(error)
    assert message.startswith(start), message
    assert allowed in message, message
    assert error.key == start.split(":", 1)[0]


def test_unknown_and_malformed_wake_sections_in_the_file(base):
    data = copy.deepcopy(base)
    data["inflow"]["wake"]["tunrs"] = 4
    message = str(error_of(data))
    assert message.startswith("inflow.wake.tunrs: got 4 (unknown key); allowed keys in "
                              "inflow.wake: geometry, turns"), message
    data["inflow"]["wake"] = 5
    assert str(error_of(data)).startswith("inflow.wake: got 5 (int); expected a mapping")


def test_uniform_inflow_keeps_any_azimuth_count(base):
    # The multiple-of-blades rule belongs to the wake: uniform inflow still accepts J = 18.
    base["inflow"]["model"] = "uniform"
    assert rc.load_case(base, {"solution.azimuth_steps": 18}).to_core().solution.azimuth_steps == 18


def test_free_wake_age_integration_is_available(base):
    case = rc.load_case(base, {"inflow.model": "free_wake", "inflow.wake.solver": "age_integration",
                               "inflow.wake.free_turns": 1})
    wake = case.to_core().inflow.wake
    assert str(wake.solver).endswith("age_integration") and wake.free_turns == 1


# A coarse solve (needs the C++ wake output) ----------------------------------------------------

# 2 detailed and 5 far-wake turns instead of 4 and 30: the same lattice at a fraction of the cost.
COARSE = {"inflow.wake.turns": 2, "inflow.wake.far_turns": 5}


@pytest.fixture(scope="module")
def solved():
    case = rc.load_case(rc.examples.load("model_rotor_prescribed_wake"), COARSE)
    return rc.solve(case)


def test_coarse_wake_solve_converges_with_a_wake(solved):
    assert solved.summary()["status"] == "converged", solved.info.message
    w = solved.wake
    assert w is not None
    J = len(solved.inflow.psi)
    K = COARSE["inflow.wake.turns"] * J
    assert w.tip_vortex.shape == (J, K + 1, 3)
    assert w.age_deg.shape == (K + 1,) and w.psi_deg.shape == (J,) and w.gamma_max.shape == (J,)
    # phi_k = k 360 / J exactly (rounding only).
    np.testing.assert_allclose(w.age_deg, np.arange(K + 1) * 360.0 / J, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(w.psi_deg, solved.inflow.psi)
    assert w.geometry == "rigid" and w.far_wake == "helix"  # auto: helix at mu = 0.15
    assert w.circulation_iterations >= 1 and isinstance(w.geometry_updates, int)
    assert np.all(w.gamma_max > 0)  # a lifting rotor (CT > 0) has positive bound circulation


def test_rigid_tip_vortex_starts_at_the_tip_and_descends(solved):
    w, s = solved.wake, solved.summary()
    B = 0.97  # rotor.blade.tip_loss of the example: the tip vortex leaves at r = B R
    psi = np.radians(w.psi_deg)
    first = w.tip_vortex[:, 0, :]
    # The flapped blade tip is (B - e) sin(beta) above the shaft plane (articulated, e = 0 here).
    # The flapping is the solution's: its azimuthal mean is the coning beta_0, to the 1e-4 rad
    # (0.0057 deg) by which the flapping may move before the geometry is rebuilt.
    J = len(psi)
    tip_height = (B - w.flap_hinge) * np.sin(np.radians(w.flap_deg))
    assert w.flap_deg.shape == (J,)
    assert w.flap_deg.mean() == pytest.approx(s["beta0_deg"], abs=np.degrees(1e-4))
    # Age 0 is the blade tip itself: (B cos psi, B sin psi, tip height); exact up to rounding.
    np.testing.assert_allclose(first[:, 0], B * np.cos(psi), rtol=0, atol=1e-9)
    np.testing.assert_allclose(first[:, 1], B * np.sin(psi), rtol=0, atol=1e-9)
    np.testing.assert_allclose(first[:, 2], tip_height, rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.hypot(first[:, 0], first[:, 1]), B, rtol=0, atol=1e-9)
    z = w.tip_vortex[:, :, 2]
    created = (np.arange(J)[:, None] - np.arange(z.shape[1])[None, :]) % J
    # Below the point where it left the blade, and further with age (the cyclic flapping moves
    # the starting height from one element to the next, so z itself need not be monotonic).
    assert np.all(np.diff(z - tip_height[created], axis=1) < 0), "the tip vortex must descend"
    # Rigid wake (docs/theory/prescribed-wake.md): K1 = K2, K3 = 0, K4 = 1, so
    # z = h(psi - phi) - (mu_z + K1) phi, x = B cos(psi - phi) + mu_x phi,
    # y = B sin(psi - phi) - mu_y phi, h the tip height at the creation azimuth, with mu_y = 0
    # here; closed form, so only rounding (1e-9 on coordinates of order 1-10).
    assert w.K1 == pytest.approx(w.K2, rel=1e-12) and w.K3 == 0.0 and w.K4 == 1.0
    assert w.K1 > 0  # convected with the mean induced inflow, positive down
    phi = np.radians(w.age_deg)[None, :]
    np.testing.assert_allclose(z, tip_height[created] - (s["mu_z"] + w.K1) * phi, rtol=0,
                               atol=1e-9)
    np.testing.assert_allclose(w.tip_vortex[:, :, 0],
                               B * np.cos(psi[:, None] - phi) + s["mu"] * phi, rtol=0, atol=1e-9)
    np.testing.assert_allclose(w.tip_vortex[:, :, 1], B * np.sin(psi[:, None] - phi), rtol=0,
                               atol=1e-9)


def test_induced_velocity_below_the_rotor_is_downward(solved):
    w = solved.wake
    on_axis = [[0.0, 0.0, -0.5]]  # 0.5 R below the hub
    mean = w.induced_velocity(on_axis)
    assert mean.shape == (1, 3) and mean[0, 2] < 0
    # None is the mean over the J stored azimuths (same sums: rounding only).
    each = np.array([w.induced_velocity(on_axis, psi_deg=p)[0] for p in w.psi_deg])
    np.testing.assert_allclose(mean[0], each.mean(axis=0), rtol=1e-12, atol=1e-15)
    # psi_deg picks the nearest stored azimuth (step 15 deg), modulo 360: the same computation.
    step = 360.0 / len(w.psi_deg)
    np.testing.assert_array_equal(w.induced_velocity(on_axis, 0.49 * step), each[[0]])
    np.testing.assert_array_equal(w.induced_velocity(on_axis, 360.0 + 0.51 * step), each[[1]])


@pytest.fixture
def unsolved_wake() -> Wake:
    """A Wake with no C++ solution behind it: the argument checks come before any C++ call."""
    J, K = 4, 8
    return Wake(
        geometry="rigid", far_wake="helix", K1=0.0, K2=0.0, K3=0.0, K4=1.0,
        age_deg=np.arange(K + 1) * 90.0, psi_deg=np.arange(J) * 90.0,
        tip_vortex=np.zeros((J, K + 1, 3)), gamma_max=np.zeros(J), flap_deg=np.zeros(J), flap_hinge=0.0,
        intersection_age_deg=np.zeros(J), passages=np.zeros(0),
        circulation_iterations=0,
        geometry_updates=0, blades=2, _solution=None,
    )


@pytest.mark.parametrize(
    "points, text",
    [
        ([0.0, 0.0, -0.5], "points: expected an array of shape (n, 3), got shape (3,)"),
        ([[0.0, 0.0]], "points: expected an array of shape (n, 3), got shape (1, 2)"),
        ([[0.0, 0.0, math.nan]], "points: non-finite value"),
        ([["a", "b", "c"]], "points: expected an array of numbers"),
    ],
)
def test_bad_points_are_value_errors_naming_points(unsolved_wake, points, text):
    with pytest.raises(ValueError) as info:
        unsolved_wake.induced_velocity(points)
    assert str(info.value).startswith(text), str(info.value)


@pytest.mark.parametrize("psi", ["a", math.inf, True])
def test_bad_psi_deg_is_a_value_error(unsolved_wake, psi):
    with pytest.raises(ValueError, match="psi_deg"):
        unsolved_wake.induced_velocity([[0.0, 0.0, -0.5]], psi_deg=psi)


def test_no_points_give_an_empty_result(unsolved_wake):
    assert unsolved_wake.induced_velocity(np.zeros((0, 3))).shape == (0, 3)


def test_wake_in_summary_and_json(solved, tmp_path):
    s = solved.summary()
    w = solved.wake
    assert s["wake_K1"] == w.K1 and s["wake_K4"] == w.K4
    assert s["wake_circulation_iterations"] == w.circulation_iterations
    file = tmp_path / "out.json"
    solved.save_json(file)
    data = json.loads(file.read_text())
    arrays = data["arrays"]["wake"]
    assert "_solution" not in arrays
    assert np.array(arrays["tip_vortex"]).shape == w.tip_vortex.shape
    assert arrays["geometry"] == "rigid" and arrays["age_deg"] == pytest.approx(list(w.age_deg))


def test_no_wake_without_the_wake_model():
    sol = rc.solve(rc.examples.load("caradonna_tung"))
    assert sol.wake is None
    assert "wake" not in sol.to_dict()["arrays"]
    assert not any(k.startswith("wake_") for k in sol.summary())


def test_wake_azimuth_step_equal_to_the_solution_step_is_accepted(base):
    case = rc.load_case(base, overrides={"inflow.wake.azimuth_step_deg": 15.0})
    assert case is not None
    case = rc.load_case(base, overrides={"inflow.wake.azimuth_step_deg": 10.0,
                                         "solution.azimuth_steps": 36})
    assert case is not None


def test_inboard_sheet_constants_move_only_the_sheet():
    # Caradonna-Tung at 8 deg with the Kocurek-Tangler constants at the measured thrust. Sheet
    # constants equal to the tip's change nothing (bitwise); a faster-descending inboard sheet
    # (its opposite-sign trailed vorticity further from the disk) raises the inboard inflow and
    # lowers the thrust, the trend of Landgrebe's faster inner sheet.
    ov = {"inflow.model": "prescribed_wake", "inflow.wake.geometry": "two_stage",
          "inflow.wake.K1": 0.0287, "inflow.wake.K2": 0.0677, "inflow.wake.K3": 0.271,
          "inflow.wake.K4": 0.78}
    base = rc.examples.load("caradonna_tung")
    plain = rc.solve(rc.load_case(base, overrides=ov))
    same_sheet = rc.solve(rc.load_case(base, overrides={
        **ov, "inflow.wake.sheet_K1": 0.0287, "inflow.wake.sheet_K2": 0.0677}))
    fast_sheet = rc.solve(rc.load_case(base, overrides={
        **ov, "inflow.wake.sheet_K1": 0.06, "inflow.wake.sheet_K2": 0.12}))
    assert np.array_equal(plain.inflow.induced, same_sheet.inflow.induced)
    i = int(np.argmin(np.abs(plain.inflow.r - 0.5)))
    assert fast_sheet.inflow.induced[i, 0] > 1.1 * plain.inflow.induced[i, 0]
    assert fast_sheet.summary()["CT"] < plain.summary()["CT"]


def test_blade_vortex_passages_are_reported(solved):
    # The crossings themselves are checked against a closed form and brute force in
    # tests/cpp/wake/test_blade_vortex.cpp; here the Python view: shapes, fields, ranges.
    w = solved.wake
    J = len(w.psi_deg)
    assert w.intersection_age_deg.shape == (J,)
    finite = w.intersection_age_deg[np.isfinite(w.intersection_age_deg)]
    assert finite.size > 0 and np.all(finite > 0) and np.all(finite <= w.age_deg[-1])
    assert set(w.passages.dtype.names) == {"psi_deg", "blade", "age_deg", "r", "miss", "angle_deg"}
    assert np.all(np.abs(w.passages["miss"]) <= 0.2)
    assert np.all((w.passages["r"] >= 0.2 - 1e-12) & (w.passages["r"] <= 0.97 + 1e-12))


def test_paraview_export_of_the_tip_vortices(solved, tmp_path):
    import xml.etree.ElementTree as ET

    w = solved.wake
    J, K1 = w.tip_vortex.shape[:2]
    N = w.blades
    vtp = w.to_vtp(tmp_path / "wake.vtp", psi_deg=30.0)
    piece = ET.parse(vtp).getroot().find("PolyData/Piece")
    assert int(piece.get("NumberOfPoints")) == N * K1 and int(piece.get("NumberOfLines")) == N
    points = np.array(piece.find("Points/DataArray").text.split(), float).reshape(-1, 3)
    # Blade 0's line is the reference blade's vortex at psi = 30 deg (index 2), exactly.
    np.testing.assert_array_equal(points[:K1], w.tip_vortex[2])
    # Blade m's line starts at its own tip: blade m sits at psi + m 360 / N.
    np.testing.assert_array_equal(points[K1], w.tip_vortex[(2 + J // N) % J][0])
    offsets = piece.find("Lines/DataArray[@Name='offsets']").text.split()
    assert [int(o) for o in offsets] == [(m + 1) * K1 for m in range(N)]
    pvd = w.to_pvd(tmp_path / "series")
    entries = ET.parse(pvd).getroot().findall("Collection/DataSet")
    assert len(entries) == J
    assert all((tmp_path / "series" / e.get("file")).stat().st_size > 1000 for e in entries)


def test_paraview_export_of_the_passages(solved, tmp_path):
    import xml.etree.ElementTree as ET

    w = solved.wake
    p = w.passages
    assert len(p) > 0
    piece = ET.parse(w.passages_to_vtp(tmp_path / "passages.vtp")).getroot().find("PolyData/Piece")
    assert int(piece.get("NumberOfVerts")) == len(p)
    points = np.array(piece.find("Points/DataArray").text.split(), float).reshape(-1, 3)
    # Each point is on its blade's line at the crossing radius, in the disk-plane projection.
    azimuth = np.radians(p["psi_deg"] + p["blade"] * 360.0 / w.blades)
    np.testing.assert_allclose(points[:, 0], p["r"] * np.cos(azimuth), atol=1e-12)
    np.testing.assert_allclose(points[:, 1], p["r"] * np.sin(azimuth), atol=1e-12)
    miss = np.array(piece.find("PointData/DataArray[@Name='miss']").text.split(), float)
    np.testing.assert_array_equal(miss, p["miss"])
