"""Airframe interference from a vortex wake (issue 16; seed Part II section 1.2): with
inflow.model prescribed_wake the flow at an airframe component is the air's velocity relative to
the aircraft plus K times the rotor wake's time-averaged induced velocity computed at the
component (not the momentum estimate K C lambda_i Omega R).

Asserted on the UH-60A-like example at 10 m/s (the stabilator, K = 1 from the main rotor, in the
main rotor's wake): the stabilator's dynamic pressure and angle of attack equal those of the
flight velocity plus the wake velocity recomputed here with Solution.wake.induced_velocity (the
mean over the J azimuths) at the stabilator's position in the main rotor's hub frame (1e-9:
the same Biot-Savart sums by another path; the analysis averages J / N azimuths, exact since
the wake of identical blades is N/rev periodic), the dynamic pressure with the wake's mean-square
fluctuation sigma^2 (q = 1/2 rho (|u|^2 + sigma^2), seed section 1.2; sigma^2 recomputed from the
velocity at each of the J azimuths). And the vortex wake's velocity there differs from the
momentum estimate (it is the point of computing it).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotorcraft as rc


def shaft_from_body(tilt: float, cant: float) -> np.ndarray:
    ct, st, cc, sc = math.cos(tilt), math.sin(tilt), math.cos(cant), math.sin(cant)
    return np.array([[-ct, -sc * st, cc * st], [0.0, cc, sc], [-st, sc * ct, -cc * ct]])


@pytest.fixture(scope="module")
def wake_trim():
    case = rc.load_case(rc.examples.load("uh60a"),
                        overrides={"operating.speed": 10.0, "inflow.model": "prescribed_wake"})
    s = rc.trim(case, progress=False)
    assert s.converged, s.message
    return s


def test_stabilator_flow_is_the_wake_velocity_computed_there(wake_trim):
    s = wake_trim
    data = rc.examples.load("uh60a")
    main = data["rotors"][0]
    hub = np.array(main["installation"]["position"])
    R = main["radius"]
    omega_R = main["tip_speed"]
    S = shaft_from_body(math.radians(main["installation"]["shaft_tilt_deg"]), 0.0)
    tail = np.array(data["airframe"]["horizontal_tail"]["position"])
    point = (S @ (tail - hub) / R)[None, :]  # counterclockwise rotor: no mirror
    wake = s.rotors["main"].wake
    v_air = S.T @ wake.induced_velocity(point)[0] * omega_R
    u = np.asarray(s.velocity) - 1.0 * v_air  # K = 1; level flight, no angular velocity
    # The wake's fluctuation about its mean over all J azimuths (seed section 1.2: it raises the
    # mean dynamic pressure by 1/2 rho sigma^2).
    samples = np.array([wake.induced_velocity(point, psi)[0] for psi in wake.psi_deg]) * omega_R
    sigma2 = float(np.mean(np.sum((samples - samples.mean(axis=0)) ** 2, axis=1)))
    flow = s.component_loads()["horizontal_tail"]
    rho = 1.225
    assert sigma2 > 0.0  # 0.008 m^2/s^2 here: 1/2 rho sigma^2 = 0.005 Pa of the 656
    assert flow["wake_mean_square"] == pytest.approx(sigma2, rel=1e-9)
    assert flow["q"] == pytest.approx(0.5 * rho * (float(u @ u) + sigma2), rel=1e-9)
    assert flow["alpha_deg"] == pytest.approx(math.degrees(math.atan2(u[2], u[0])), abs=1e-7)


def test_wake_velocity_differs_from_the_momentum_estimate(wake_trim):
    momentum = rc.trim(rc.load_case(rc.examples.load("uh60a"),
                                    overrides={"operating.speed": 10.0}), progress=False)
    q_wake = wake_trim.component_loads()["horizontal_tail"]["q"]
    q_momentum = momentum.component_loads()["horizontal_tail"]["q"]
    assert abs(q_wake - q_momentum) > 0.1 * q_momentum
