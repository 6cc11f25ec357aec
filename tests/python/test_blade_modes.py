"""Blade modes from Python (issue 6, groundwork): rc.modes and rc.fan_plot on a case with a
structural section table (rotor.blade.structure), and the errors for bad tables. The modes
themselves are verified in tests/cpp/structure/test_blade_modes.cpp (uniform rotating beam
against the validation table, pitch coupling against an independent finite-element solution,
rapidly varying blades); here the case-file path to them, against the same closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest
import rotorcraft as rc


def uniform(hub="hingeless", **hub_keys):
    """The model rotor with a uniform elastic blade: m = 1 kg/m, EI_flap = 1 N m^2, R = 1 m, so
    lambda = Omega sqrt(m R^4 / EI) = Omega (rad/s) and omega_bar = omega (rad/s)."""
    case = rc.examples.load("model_rotor")
    case["rotor"].update({"radius": 1.0, "omega": 12.0})
    case["rotor"].pop("tip_speed")
    case["rotor"]["hub"] = {"type": hub, "flap_hinge_over_R": 0.0, **hub_keys}
    case["rotor"]["blade"]["twist_deg"] = 0.0
    # The structure table sets the blade inertia (the model rotor's Lock number would disagree).
    case["rotor"]["blade"].pop("lock_number")
    case["rotor"]["blade"]["structure"] = {
        "r_over_R": [0.0, 1.0], "mass_per_length": [1.0, 1.0], "EI_flap": [1.0, 1.0],
        "EI_lag": [100.0, 100.0], "GJ": [2.0, 2.0], "polar_inertia": [0.5, 0.5]}
    case["controls"]["collective_deg"] = 0.0
    return case


def test_uniform_cantilever_matches_the_rotating_beam_table():
    # lambda = 12: 13.17015, 37.60311, 79.61448 (tests/data/validation, Wright et al. 1982),
    # 0.1 % as the issue asks of the default basis.
    m = rc.modes(uniform(), rotor_speed=12.0)
    flap = [f for f, k in zip(m.frequencies_hz * 2 * math.pi, m.kind) if k == "flap"]
    for got, ref in zip(flap[:2], (13.17015, 37.60311)):  # modes kept: rotor.blade.modes.bending
        assert got == pytest.approx(ref, rel=1e-3)
    assert m.frequencies_per_rev[m.kind.index("flap")] == pytest.approx(13.17015 / 12, rel=1e-3)


def test_articulated_blade_flaps_at_one_per_rev():
    # Hinged at the axis: the first flap mode is the rigid one, exactly 1/rev.
    m = rc.modes(uniform(hub="articulated"), rotor_speed=30.0)
    j = m.kind.index("flap")
    assert m.frequencies_per_rev[j] == pytest.approx(1.0, abs=1e-9)


def test_torsion_and_shapes():
    m = rc.modes(uniform(), rotor_speed=10.0)
    # Uniform fixed-free torsion: omega = pi / 2 sqrt(GJ / I) = pi (rad/s).
    assert m.torsion_frequencies_hz[0] * 2 * math.pi == pytest.approx(math.pi, rel=1e-9)
    assert m.torsion[-1, 0] == pytest.approx(1.0)
    tip = np.maximum(np.abs(m.flap[-1]), np.abs(m.lag[-1]))
    np.testing.assert_allclose(tip, 1.0, rtol=1e-12)  # unit tip deflection
    assert m.r_over_R[0] == 0.0 and m.r_over_R[-1] == pytest.approx(1.0)


def test_fan_plot_sweeps_rotor_speed(tmp_path):
    fan = rc.fan_plot(rc.examples.load("hingeless_blade"), np.linspace(0.0, 1.2, 5))
    assert fan.frequencies_hz.shape == (5, 5)  # 4 bending + 1 torsion
    # Centrifugal stiffening: every bending frequency rises with rotor speed; torsion is the
    # nonrotating mode, constant.
    assert np.all(np.diff(fan.frequencies_hz[:, :4], axis=0) > 0)
    np.testing.assert_allclose(fan.frequencies_hz[:, 4], fan.frequencies_hz[0, 4])
    import matplotlib

    matplotlib.use("Agg")
    ax = fan.plot()
    path = tmp_path / "fan.png"
    ax.figure.savefig(path)
    assert path.stat().st_size > 10_000


@pytest.mark.parametrize(
    "change, text",
    [
        ({"EI_flap": [1.0]}, "rotor.blade.structure.EI_flap: got 1 values; one value per station"),
        ({"GJ": [2.0, -1.0]}, "rotor.blade.structure.GJ[1]: got -1; expected a value > 0"),
        ({"r_over_R": [0.0, 0.9]}, ("rotor.blade.structure.r_over_R[1]: got 0.9; expected the "
                                    "table to reach the tip")),
        ({"r_over_R": [0.5, 0.2]}, ("rotor.blade.structure.r_over_R[1]: got 0.2; expected "
                                    "non-decreasing")),
        ({"polar_inertia": None}, ("rotor.blade.structure.polar_inertia: got (not given); "
                                   "required for rotor.blade.modes.torsion")),
    ],
)
def test_bad_structure_tables_name_the_key(change, text):
    case = uniform()
    for key, value in change.items():
        if value is None:
            case["rotor"]["blade"]["structure"].pop(key)
        else:
            case["rotor"]["blade"]["structure"][key] = value
    with pytest.raises(rc.CaseError) as info:
        rc.load_case(case)
    assert str(info.value).startswith(text)


def test_modes_without_a_structure_table_say_so():
    with pytest.raises(rc.CaseError) as info:
        rc.modes(rc.examples.load("model_rotor"))
    assert str(info.value).startswith("rotor.blade.structure: got (not given)")


def test_modes_collective_key():
    # rotor.blade.modes.collective_deg sets the pitch of the modes (default: the controls'); the
    # argument of rc.modes overrides both. The flap-lag coupling moves the frequencies with it.
    case = rc.examples.load("hingeless_blade")
    default = rc.modes(case)
    case["rotor"]["blade"]["modes"]["collective_deg"] = 30.0
    keyed = rc.modes(case)
    assert keyed.collective_deg == pytest.approx(30.0)
    assert abs(keyed.frequencies_per_rev[0] - default.frequencies_per_rev[0]) > 0.05
    argument = rc.modes(case, collective_deg=8.0)
    np.testing.assert_allclose(argument.frequencies_per_rev, default.frequencies_per_rev)
    case["rotor"]["blade"]["modes"]["collective_deg"] = 120.0
    with pytest.raises(rc.CaseError, match="rotor.blade.modes.collective_deg: got 120"):
        rc.load_case(case)
