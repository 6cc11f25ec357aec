"""Elastic blade in the trim (issue 6, must-show 4, groundwork): a case with a structural
section table (rotor.blade.structure) trims with the blade in its rotating flap-lag bending
modes (core/rotor/elastic_blade.hpp) instead of the rigid flap degree of freedom.

Asserted:
- with one mode, the rigid flap rotation of a centrally hinged blade, the trimmed elastic
  solution is the rigid blade's: controls and flapping within 1e-4 deg, power and thrust within
  1e-5 relative, hub in-plane forces within 1 % (measured: 2e-5 deg, 3e-6, 0.5 % of C_Y: the
  root loads of the elastic blade use the deflected-blade kinematics to second order, the rigid
  blade's are exact);
- with three elastic modes on a four-bladed hingeless rotor the hub loads contain only the
  multiples of 4/rev (the blades' 1, 2, 3 /rev cancel in the sum; measured below 1e-17 of the
  mean thrust), and the elastic 4/rev vertical force is present;
- the hingeless blade cones less than the articulated one (its first flap mode is stiffer:
  1.5 / rev).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import rotorcraft as rc


def case(elastic: bool, modes: int = 1, hub: str = "articulated", EI: float = 200.0) -> dict:
    """The model rotor with its inertia from a mass per length (0.176 kg/m, Lock number 5.8), so
    that the rigid and elastic blades carry the same mass; EI_lag = 100 EI_flap."""
    c = rc.examples.load("model_rotor")
    c["rotor"]["blade"].pop("lock_number")
    c["rotor"]["blade"]["mass_per_length"] = 0.176
    c["rotor"]["hub"] = {"type": hub, "flap_hinge_over_R": 0.0}
    if elastic:
        c["rotor"]["blade"]["structure"] = {
            "r_over_R": [0.0, 1.0], "mass_per_length": [0.176, 0.176], "EI_flap": [EI, EI],
            "EI_lag": [100 * EI, 100 * EI], "GJ": [50.0, 50.0]}
        # Without the weight: the rigid blade has none (its inertia may come from a Lock number).
        c["rotor"]["blade"]["modes"] = {"bending": modes, "torsion": 0, "gravity": False}
    return c


@pytest.fixture(scope="module")
def rigid():
    s = rc.trim(case(False))
    assert s.converged
    return s


def test_one_rigid_flap_mode_is_the_rigid_blade(rigid):
    m = rc.modes(case(True, 1))
    assert m.kind == ("flap",) and m.frequencies_per_rev[0] == pytest.approx(1.0, abs=1e-9)
    s = rc.trim(case(True, 1))
    assert s.converged, s.info.message
    a, b = rigid.summary(), s.summary()
    for key in ("collective_deg", "cyclic_sin_deg", "beta0_deg", "beta1s_deg", "beta1c_deg"):
        assert b[key] == pytest.approx(a[key], abs=1e-4), key
    for key in ("CP_over_sigma", "CT_over_sigma"):
        assert b[key] == pytest.approx(a[key], rel=1e-5), key
    assert b["CH"] == pytest.approx(a["CH"], rel=0.01)
    assert b["CY"] == pytest.approx(a["CY"], rel=0.01)


def test_hub_loads_carry_only_multiples_of_the_blade_number():
    s = rc.trim(case(True, 3, hub="hingeless"))
    assert s.converged, s.info.message
    h = s.hub.history
    spectrum = np.abs(np.fft.rfft(h, axis=0)) / h.shape[0]
    mean_thrust = spectrum[0, 2]
    for n in range(1, spectrum.shape[0]):
        if n % 4:
            assert np.all(spectrum[n] < 1e-12 * mean_thrust), n
    assert spectrum[4, 2] > 1e-6 * mean_thrust  # the 4/rev vertical force of the elastic blades
    np.testing.assert_array_equal(s.hub.harmonic_numbers[:3], [0, 4, 8])


def test_hingeless_blade_cones_less(rigid):
    s = rc.trim(case(True, 3, hub="hingeless"))
    assert s.converged
    assert 0.3 * rigid.summary()["beta0_deg"] < s.summary()["beta0_deg"] < rigid.summary()["beta0_deg"]
    assert rc.modes(case(True, 3, hub="hingeless")).frequencies_per_rev[0] == pytest.approx(1.5, abs=0.01)


def test_blade_loads_balance_the_thrust_and_vanish_at_the_tip():
    # Force integration: the mean vertical shear at the root of each blade, times the number of
    # blades, is the rotor thrust (the root shear is the hub reaction's vertical component; the
    # rotating and shaft vertical axes coincide). 1e-9 relative: the same forces, summed.
    c = case(True, 3, hub="hingeless")
    s = rc.trim(c)
    b = s.blade_loads
    assert b is not None and b.flap_moment.shape == (10, len(s.motion.psi))
    R, tip_speed = c["rotor"]["radius"], c["rotor"]["tip_speed"]
    thrust = s.summary()["CT"] * 1.225 * math.pi * R**2 * tip_speed**2
    assert 4 * b.mean("shear_vertical")[0] == pytest.approx(thrust, rel=1e-9)
    # The loads fall to zero toward the tip; the hingeless root carries the largest moment.
    assert np.argmax(np.abs(b.mean("flap_moment"))) == 0
    assert abs(b.mean("flap_moment")[-1]) < 0.05 * abs(b.mean("flap_moment")[0])
    assert np.all(b.oscillatory("flap_moment") >= 0)
    assert b.oscillatory("flap_moment")[0] > 0.1 * b.mean("flap_moment")[0]  # forward flight
    with pytest.raises(ValueError, match="expected one of"):
        b.mean("lift")
    assert rc.trim(case(False)).blade_loads is None


@pytest.mark.parametrize("hub, blades, allowed", [
    ("gimballed", 3, lambda n: n % 3 in (1, 2)),   # pN +- 1
    ("teetering", 2, lambda n: n % 2 == 1),        # odd harmonics
])
def test_gimbal_and_teeter_with_elastic_blades(hub, blades, allowed):
    # The hub rotation is its own degree of freedom (w = r, not orthogonal to the cantilevered
    # modes: full mass and stiffness matrices), carrying only the harmonics the hub transmits;
    # the cantilevered modes carry every harmonic, among them the coning the hub cannot.
    c = case(True, 3, hub=hub, EI=2000.0)
    c["rotor"]["blades"] = blades
    c["rotor"]["blade"]["chord"] = 0.0582 * 4 / blades  # the same solidity
    s = rc.trim(c)
    assert s.converged, s.info.message
    m = s.motion
    assert m.dof_names[0] == ("gimbal" if hub == "gimballed" else "teeter")
    hub_harmonics = np.abs(m.harmonics[0])
    for n, h in enumerate(hub_harmonics):
        if not allowed(n):
            assert h == 0.0, n
    assert hub_harmonics[1] > 1e-3  # the hub tilts at 1/rev (deg)
    assert np.abs(m.harmonics[1, 0]) > 0  # the first cantilevered mode cones
    sm = s.summary()
    assert sm["beta0_deg"] > 0.1  # elastic coning, the rigid hub carries none
    # Lateral tilt from the coning in forward flight (about -4/3 mu beta_0, the rigid-blade
    # coupling): toward the advancing side, within a factor of two of the estimate.
    estimate = -4.0 / 3.0 * 0.15 * sm["beta0_deg"]
    assert 0.5 * estimate > sm["beta1s_deg"] > 2.0 * estimate


def torsion_case(GJ: float, torsion: int = 1, x_A: float = 0.05) -> dict:
    c = case(True, 3, hub="hingeless")
    st = c["rotor"]["blade"]["structure"]
    st["GJ"] = [GJ, GJ]
    st["polar_inertia"] = [2e-4, 2e-4]
    c["rotor"]["blade"]["modes"]["torsion"] = torsion
    c["rotor"]["blade"]["x_A_over_chord"] = x_A  # lift 5 % of the chord aft of the elastic axis
    return c


def test_torsion_twists_the_blade_nose_down_when_the_lift_acts_aft():
    # The elastic twist adds to the pitch; its generalised force is the section pitching moment
    # about the elastic axis. With the lift aft of the axis the blade twists nose down and the
    # trim needs more collective; a torsionally stiff blade is the blade without torsion.
    none = rc.trim(torsion_case(50.0, torsion=0)).summary()["collective_deg"]
    stiff = rc.trim(torsion_case(1e5))
    assert stiff.converged
    assert stiff.summary()["collective_deg"] == pytest.approx(none, abs=1e-3)
    soft = rc.trim(torsion_case(50.0))
    assert soft.converged, soft.info.message
    assert soft.motion.dof_names[-1] == "torsion 1"
    tip_twist = soft.motion.harmonics[-1, 0].real  # deg, mean
    assert tip_twist < -0.05
    # The collective rises by a fraction of the tip twist (the twist grows from zero at the root).
    rise = soft.summary()["collective_deg"] - none
    assert 0.5 * abs(tip_twist) < rise < 1.0 * abs(tip_twist)


def test_lag_damper_damps_the_elastic_lag_motion():
    # Articulated blade with a lag hinge (0.05 R), a lag spring and the lag degree of freedom:
    # the damper moment C zeta' at the hinge (zeta = -v'(e)) acts on the motion only, so the mean
    # lag stays (within 0.01 deg, the trim moving with it) while the 1/rev lag motion falls as
    # the damper grows (the lag mode is at 0.38 / rev, below 1 / rev).
    def lag_case(damper):
        c = case(True, 3)
        c["rotor"]["hub"] = {"type": "articulated", "flap_hinge_over_R": 0.05,
                             "lag_hinge_over_R": 0.05, "lag": True, "lag_spring": 50.0,
                             "lag_damper": damper}
        c["rotor"]["blade"]["structure"]["EI_lag"] = [2000.0, 2000.0]
        return c

    out = []
    for damper in (0.0, 5.0, 50.0):
        c = lag_case(damper)
        s = rc.trim(c)
        assert s.converged, s.info.message
        j = rc.modes(c).kind.index("lag")
        out.append((s.motion.harmonics[j, 0].real, abs(s.motion.harmonics[j, 1])))
    means, one_per_rev = zip(*out)
    assert max(means) - min(means) < 0.01
    assert one_per_rev[0] > one_per_rev[1] > one_per_rev[2]
    assert one_per_rev[2] < 0.1 * one_per_rev[0]


def test_structural_damping_damps_the_elastic_modes():
    # rotor.blade.structure.structural_damping: loss factor g as an equivalent viscous damping
    # g nu_k M_k of each elastic mode. The mean deflection stays (within 0.5 %, the trim moving
    # with it); the 1/rev and 2/rev response of the first mode (1.5 / rev, hingeless) falls.
    amplitudes = []
    for g in (0.0, 0.2, 1.0):
        c = case(True, 3, hub="hingeless")
        c["rotor"]["blade"]["structure"]["structural_damping"] = g
        s = rc.trim(c)
        assert s.converged, s.info.message
        amplitudes.append(np.abs(s.motion.harmonics[0, :3]))
    a = np.array(amplitudes)
    assert np.ptp(a[:, 0]) < 0.005 * a[0, 0]
    assert a[0, 1] > a[1, 1] > a[2, 1] and a[0, 2] > a[1, 2] > a[2, 2]


def test_soft_gimballed_proprotor_blade_converges():
    # Regression: a three-bladed gimballed rotor with a soft elastic blade (the hingeless_blade
    # example's stiffness, flap 1.18 / rev and lag 0.76 / rev cantilevered at the axis) diverged
    # while the harmonic balance's damping estimate was diagonal: the aerodynamic damping couples
    # the hub rotation with the flap modes (ElasticBladeComponent: the full matrix).
    c = rc.examples.load("hingeless_blade")
    c["rotor"]["blades"] = 3
    c["rotor"]["hub"] = {"type": "gimballed"}
    c["rotor"]["blade"]["twist_deg"] = -30.0
    c["rotor"]["blade"]["chord"] = 0.462
    c["rotor"]["blade"]["modes"] = {"bending": 3, "torsion": 0}
    c["operating"] = {"advance_ratio": 0.1}
    c["trim"] = {"type": "wind_tunnel", "targets": {"CT_over_sigma": 0.08, "beta1c_deg": 0.0},
                 "variables": ["collective", "cyclic_sin"]}
    c["controls"] = {"collective_deg": 28.0}
    for steps in (24, 48):
        c["solution"] = {"azimuth_steps": steps}
        s = rc.trim(c)
        assert s.converged, (steps, s.info.message)
        assert s.summary()["CT_over_sigma"] == pytest.approx(0.08, rel=1e-3)
