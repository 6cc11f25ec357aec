"""Elastic blade: rigid pitch and control-system flexibility, kinematic pitch-bending coupling,
precone, gravity and the pitch-link moment (issue 6; seed Part I section 2.2, Part II 2.2;
docs/theory/elastic-blade-pitch.md).

Cases: the embedded hingeless rotor (R = 4.9 m, so that a missing factor of R in a
normalisation shows) at mu = 0.2, fixed controls, and the model rotor's centrally hinged blade.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import rotorcraft as rc


def hingeless(**hub) -> dict:
    c = rc.examples.load("hingeless_blade")
    c["operating"]["advance_ratio"] = 0.2
    c["rotor"]["hub"].update(hub)
    return c


def hinged_model_rotor() -> dict:
    """The model rotor's centrally hinged blade as an elastic blade in its one rigid flap mode."""
    c = rc.examples.load("model_rotor")
    c["rotor"]["blade"].pop("lock_number")
    c["rotor"]["blade"]["mass_per_length"] = 0.176
    c["rotor"]["hub"] = {"type": "articulated", "flap_hinge_over_R": 0.0}
    c["rotor"]["blade"]["structure"] = {
        "r_over_R": [0.0, 1.0], "mass_per_length": [0.176, 0.176], "EI_flap": [200.0, 200.0],
        "EI_lag": [2e4, 2e4], "GJ": [50.0, 50.0]}
    c["rotor"]["blade"]["modes"] = {"bending": 1, "torsion": 0}
    return c


def solve(c: dict) -> rc.Solution:
    s = rc.solve(c)
    assert s.converged, s.info.message
    return s


@pytest.fixture(scope="module")
def rigid_control():
    return solve(hingeless())


def test_stiff_control_system_is_the_rigid_limit(rigid_control):
    # p0 = p_r + p_d with K_theta -> infinity: p_d -> 0 and the solution is the rigid control
    # system's (seed: "for a rigid control system the rigid pitch equation reduces to p0 = p_r").
    # K_theta = 1e9 N m/rad against a propeller stiffness I_f Omega^2 ~ 1e3: 1e-6 relative.
    s = solve(hingeless(control_stiffness=1e9))
    a, b = rigid_control.summary(), s.summary()
    for key in ("CT_over_sigma", "CP_over_sigma", "beta0_deg", "beta1c_deg", "beta1s_deg"):
        assert b[key] == pytest.approx(a[key], rel=1e-5, abs=1e-6), key
    # The pitch-link moment: restoring moment K p_d against the force integration about the
    # feathering axis of the rigid case. Measured 0.02 % apart in the mean and 0.7 % in the
    # oscillatory part: the rigid pitch's generalised force omits the deflected-section tilts
    # and the bent blade's inertial terms of second order (docs/theory/elastic-blade-pitch.md);
    # 0.1 % and 2 % allowed.
    la, lb = rigid_control.blade_loads, s.blade_loads
    assert lb.pitch_link_mean() == pytest.approx(la.pitch_link_mean(), rel=1e-3)
    assert lb.pitch_link_oscillatory() == pytest.approx(la.pitch_link_oscillatory(), rel=0.02)
    # Rigid control: the pitch-link moment is the station torsion moment at the bearing.
    np.testing.assert_allclose(la.pitch_link_moment, la.torsion_moment[0], rtol=1e-12)


def test_pitch_link_moment_in_hover_balances_the_propeller_moment():
    # Hover, rigid pitch only (no elastic torsion): the static equilibrium about the feathering
    # axis. The restoring moment K_theta p_d (from the solved dof) equals the moment of every
    # force on the blade about the axis by force integration (the station torsion moment at the
    # bearing, evaluated with the same motion): the modal pitch equation is checked against an
    # independent sum of the forces in N m. Measured 5e-7 (the same forces on the same grid,
    # the section tilts second order in hover); 1e-5 allowed.
    c = hingeless(control_stiffness=2.0e4)
    c["operating"]["advance_ratio"] = 0.0
    c["rotor"]["blade"]["modes"]["torsion"] = 0
    s = solve(c)
    b = s.blade_loads
    restoring = b.pitch_link_mean()
    by_forces = b.mean("torsion_moment")[0]
    assert restoring == pytest.approx(by_forces, rel=1e-5)
    # Its size: the nose-down propeller moment of the pitched blade, -Omega^2 int I_theta
    # sin(theta) cos(theta) dr, is the largest part; the pitch deflection is p_d = M / K_theta.
    R, omega = 4.9, 425.0 * 2 * math.pi / 60
    r = np.linspace(0.05, 1.0, 2001) * R
    inertia = np.where(r < 0.1 * R, 0.25, 0.1)
    theta = np.radians(8.0 - 8.0 * r / R) + restoring / 2.0e4
    propeller = -omega**2 * np.trapezoid(inertia * np.sin(theta) * np.cos(theta), r)
    assert restoring == pytest.approx(propeller, rel=0.15)
    assert restoring < 0


def test_flexible_control_system_reduces_the_pitch_and_the_thrust(rigid_control):
    # The nose-down propeller moment twists a soft control system nose down: less thrust.
    s = solve(hingeless(control_stiffness=2.0e4, control_damping=20.0))
    assert s.summary()["CT_over_sigma"] < 0.95 * rigid_control.summary()["CT_over_sigma"]
    assert s.blade_loads.pitch_link_mean() < 0


def test_precone_is_absorbed_by_a_hinged_blade():
    # A centrally hinged blade (one rigid flap mode) finds its own coning: the precone only moves
    # the reference of the mode, beta = beta_p + q. Same flapping and power to round-off
    # (measured 2e-15): Simpson's rule on the structural grid integrates the precone's
    # centrifugal moment int m r^2 dr exactly, as the modes' Gauss quadrature does the stiffness.
    c = hinged_model_rotor()
    coned = copy.deepcopy(c)
    coned["rotor"]["hub"]["precone_deg"] = 3.0
    a, b = rc.trim(c).summary(), rc.trim(coned).summary()
    for key in ("collective_deg", "cyclic_sin_deg", "beta0_deg", "beta1c_deg", "beta1s_deg"):
        assert b[key] == pytest.approx(a[key], abs=1e-9), key
    assert b["CP_over_sigma"] == pytest.approx(a["CP_over_sigma"], rel=1e-10)


def test_precone_relieves_the_hingeless_root_moment(rigid_control):
    # Coned to the blade's own mean tip slope, the centrifugal moment balances most of the
    # thrust moment at the root (the remainder: the elastic curvature of the blade; measured
    # 0.40 of the unconed moment).
    beta0 = rigid_control.summary()["beta0_deg"]
    s = solve(hingeless(precone_deg=beta0))
    m0 = rigid_control.blade_loads.mean("flap_moment")[0]
    assert abs(s.blade_loads.mean("flap_moment")[0]) < 0.5 * abs(m0)


def test_gravity_loads_the_blade_but_not_the_rotor_thrust():
    # Hover, trimmed to the same thrust with and without the weight. The hub loads exclude the
    # blades' weight (a static load of the aircraft's mass); the blade's root shear carries the
    # weight outboard of the root: 6 kg/m g (R - e) with the hingeless blade's uniform
    # outboard part and the 15 kg/m root section (0.05-0.1 R). Thrust to 1e-6 (the same trim
    # target); the shear to 1 %: the 101-point grid's trapezoid across the mass step at 0.1 R
    # (up to 9 kg/m x h/2 x g = 2 N of 295 N); the mean inertial vertical force vanishes.
    def case(gravity: bool) -> dict:
        c = rc.examples.load("hingeless_blade")
        c["rotor"]["blade"]["modes"]["gravity"] = gravity
        c["trim"] = {"type": "wind_tunnel", "targets": {"CT_over_sigma": 0.06},
                     "variables": ["collective"]}
        return c

    with_g, without = rc.trim(case(True)), rc.trim(case(False))
    assert with_g.converged and without.converged
    assert with_g.summary()["CT"] == pytest.approx(without.summary()["CT"], rel=1e-6)
    R, g = 4.9, 9.80665
    weight = g * (15.0 * 0.05 * R + 6.0 * 0.9 * R)
    shear = with_g.blade_loads.mean("shear_vertical")[0] - without.blade_loads.mean("shear_vertical")[0]
    assert shear == pytest.approx(-weight, rel=1e-2)
    assert with_g.summary()["beta0_deg"] < without.summary()["beta0_deg"]


def test_pitch_coupling_per_mode_equals_delta3_for_the_rigid_flap_mode():
    # The rigid flap mode of a centrally hinged blade has unit root slope (w = r): K_P1 = tan 20
    # deg is delta3 = 20 deg.
    c = hinged_model_rotor()
    d3, kp = copy.deepcopy(c), copy.deepcopy(c)
    d3["rotor"]["hub"]["delta3_deg"] = 20.0
    kp["rotor"]["blade"]["modes"]["pitch_coupling"] = [math.tan(math.radians(20.0))]
    a, b, plain = rc.trim(d3).summary(), rc.trim(kp).summary(), rc.trim(c).summary()
    for key in ("collective_deg", "cyclic_sin_deg", "beta0_deg", "beta1s_deg"):
        assert b[key] == pytest.approx(a[key], abs=1e-8), key
    assert abs(a["collective_deg"] - plain["collective_deg"]) > 0.1  # the coupling acts


@pytest.mark.parametrize(
    "edit, key",
    [
        (lambda c: c["rotor"]["hub"].update(control_damping=5.0), "rotor.hub.control_damping"),
        (lambda c: c["rotor"]["hub"].update(lag_damper_limit=-1.0), "rotor.hub.lag_damper_limit"),
        (lambda c: c["rotor"]["blade"]["modes"].update(pitch_coupling=[0.1]),
         "rotor.blade.modes.pitch_coupling"),
        (lambda c: c["rotor"]["blade"]["structure"].update(cg_offset=[0.0, 0.0, 0.5, 0.5]),
         "polar_inertia"),
    ],
)
def test_bad_pitch_inputs_name_the_key(edit, key):
    c = rc.examples.load("hingeless_blade")
    edit(c)
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        rc.solve(c)


def test_gimbal_spring_moment_is_the_hub_moment():
    # A three-bladed gimballed rotor with a gimbal spring K (N m/rad): the hub moment, from the
    # blades' root loads by force integration, is the spring's moment K |tilt| (the gimbal
    # equation is the moment equilibrium of the rotor disk). 2 %: with K = 0 the same sum leaves
    # 11 N m (the second-order kinematics of the root loads), here 0.7 % of 260 N m.
    def case(k: float) -> dict:
        c = rc.examples.load("hingeless_blade")
        c["rotor"]["blades"] = 3
        c["rotor"]["hub"] = {"type": "gimballed", "flap_spring": k}
        c["operating"]["advance_ratio"] = 0.2
        c["operating"]["shaft_angle_deg"] = -4.0
        c["rotor"]["blade"]["modes"]["torsion"] = 0
        return c

    R, omega = 4.9, 425.0 * 2 * math.pi / 60
    unit = 1.225 * math.pi * R**2 * (omega * R) ** 2 * R
    k = 2.0e4
    sm = solve(case(k)).summary()
    moment = math.hypot(sm["CMx"], sm["CMy"]) * unit
    tilt = math.radians(math.hypot(sm["beta1c_deg"], sm["beta1s_deg"]))
    assert moment == pytest.approx(k * tilt, rel=0.02)
    free = solve(case(0.0)).summary()
    assert math.hypot(free["CMx"], free["CMy"]) * unit < 0.05 * moment


def test_torque_offset_adds_the_centrifugal_lead_moment():
    # The elastic axis ahead of the radial line by x_FA: the centrifugal force at each section
    # has the lead component m Omega^2 x_FA, so the mean lag moment at the root grows by
    # x_FA Omega^2 int_e^R m (r - e) dr. A lag-stiff blade (EI_lag x 100) keeps the deflections'
    # share small: 2 % (measured 0.17 %).
    base = hingeless()
    base["rotor"]["blade"]["structure"]["EI_lag"] = [1e8, 1e8, 2e7, 2e7]
    offset = copy.deepcopy(base)
    offset["rotor"]["hub"]["torque_offset_over_R"] = 0.01
    a, b = solve(base).blade_loads, solve(offset).blade_loads
    R, omega, e = 4.9, 425.0 * 2 * math.pi / 60, 0.05
    r = np.linspace(e, 1.0, 4001) * R
    m = np.where(r < 0.1 * R, 15.0, 6.0)
    expected = 0.01 * R * omega**2 * np.trapezoid(m * (r - e * R), r)
    delta = b.mean("lag_moment")[0] - a.mean("lag_moment")[0]
    assert delta == pytest.approx(expected, rel=0.02)


def test_droop_from_the_centre_is_negative_precone():
    # With the pitch bearing at the centre, droop outboard of it is the whole blade coned down:
    # the same solution as precone -beta (to round-off: the same geometry by two keys).
    c = rc.examples.load("hingeless_blade")
    c["operating"]["advance_ratio"] = 0.15
    c["rotor"]["hub"]["pitch_bearing_over_R"] = 0.0
    drooped, coned = copy.deepcopy(c), copy.deepcopy(c)
    drooped["rotor"]["hub"]["droop_deg"] = 1.5
    coned["rotor"]["hub"]["precone_deg"] = -1.5
    a, b = solve(drooped), solve(coned)
    for key in ("CT_over_sigma", "CP_over_sigma", "beta0_deg", "beta1s_deg"):
        assert a.summary()[key] == pytest.approx(b.summary()[key], rel=1e-9, abs=1e-12), key
    np.testing.assert_allclose(a.blade_loads.flap_moment, b.blade_loads.flap_moment, rtol=1e-9,
                               atol=1e-9)


def test_principal_axis_moments_turn_with_the_section_pitch():
    # Hover, rigid control: the beamwise and chordwise moments are the flap and lag moments
    # turned by the section pitch (8 deg collective, -8 deg twist, the nose-down elastic twist):
    # the magnitude is kept exactly, and the angle at the root station is the root pitch
    # theta_0 + theta_tw(0.05 R) = 7.6 deg less the elastic twist there (zero: cantilevered).
    c = rc.examples.load("hingeless_blade")
    b = solve(c).blade_loads
    np.testing.assert_allclose(np.hypot(b.beamwise_moment, b.chordwise_moment),
                               np.hypot(b.flap_moment, b.lag_moment), rtol=1e-12)
    f, lag = b.flap_moment[0, 0], b.lag_moment[0, 0]
    beam, chord = b.beamwise_moment[0, 0], b.chordwise_moment[0, 0]
    angle = math.atan2(chord * f - beam * lag, beam * f + chord * lag)
    assert math.degrees(angle) == pytest.approx(8.0 - 8.0 * 0.05, abs=1e-6)


def test_modes_follow_the_trimmed_collective():
    # rotor.blade.modes.follow_trim: the modes recomputed at the trimmed collective and the
    # trim repeated. The result is the trim with the modes given at that collective directly
    # (to the trim tolerance: the second trim starts from the first's controls), and it matters
    # for the loads of this soft-in-plane hingeless blade: computing the modes at 12.7 deg
    # instead of 8 deg nearly doubles the oscillatory root flap moment (measured 450 -> 810 N m;
    # the pitch turns the flap-lag coupling of a lag mode near 1/rev).
    c = hingeless()
    c["trim"] = {"type": "wind_tunnel", "targets": {"CT_over_sigma": 0.08, "beta1c_deg": 0.0},
                 "variables": ["collective", "cyclic_sin"]}
    plain = rc.trim(c)
    following = copy.deepcopy(c)
    following["rotor"]["blade"]["modes"]["follow_trim"] = True
    f = rc.trim(following)
    assert plain.converged and f.converged
    stages = f.core.trim.stages
    assert len(stages) >= 2 and stages[0].startswith("modes at collective 8.0")
    at = float(stages[-1].split()[3])  # the collective of the last modes
    assert abs(at - f.summary()["collective_deg"]) < 0.1
    direct = copy.deepcopy(c)
    direct["rotor"]["blade"]["modes"]["collective_deg"] = at
    d = rc.trim(direct)
    assert d.summary()["collective_deg"] == pytest.approx(f.summary()["collective_deg"], abs=1e-3)
    np.testing.assert_allclose(d.blade_loads.oscillatory("flap_moment"),
                               f.blade_loads.oscillatory("flap_moment"), rtol=1e-3)
    assert (f.blade_loads.oscillatory("flap_moment")[0] >
            1.3 * plain.blade_loads.oscillatory("flap_moment")[0])


def test_follow_trim_tolerance_ends_the_passes():
    # rotor.blade.modes.follow_trim_tolerance_deg (default 0.1 deg): the modes are not computed
    # again once the trimmed collective is within it of theirs. The first trim moves the
    # collective from 8 deg to about 12.7 deg (the test above), so with 10 deg it is the result.
    assert rc._core.ModesInput().follow_trim_tolerance_deg == 0.1
    c = hingeless()
    c["trim"] = {"type": "wind_tunnel", "targets": {"CT_over_sigma": 0.08, "beta1c_deg": 0.0},
                 "variables": ["collective", "cyclic_sin"]}
    c["rotor"]["blade"]["modes"].update(follow_trim=True, follow_trim_tolerance_deg=10.0)
    f = rc.trim(c)
    assert f.converged and len(f.core.trim.stages) == 1
    assert f.summary()["collective_deg"] > 8.0 + 1.0  # it did move, by less than 10 deg
    with pytest.raises(rc.CaseError, match=r"^rotor\.blade\.modes\.follow_trim_tolerance_deg: "
                                           r"got 0; expected 0 < value <= 10"):
        rc.load_case(c, {"rotor.blade.modes.follow_trim_tolerance_deg": 0.0})
