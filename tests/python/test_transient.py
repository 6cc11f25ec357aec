"""Transient response (issue 17; seed Part II section 2.3): ``rc.transient`` and ``rc.inputs``.

Asserted:
- the linear RK4 response to a step equals the exact solution of x' = A x + B u,
  x(t) = int_0^t e^{A s} ds B u (scipy's expm of the augmented matrix; 1e-6 of the peak: RK4's
  O(dt^4) at dt = 0.01 s);
- a held degree of freedom stays at its trim value, and holding all six leaves no motion;
- for a small input (a 0.5 deg longitudinal-stick doublet at 60 m/s) the linear response equals
  the full one (the rotors re-solved at every Runge-Kutta stage, nonlinear rigid-body
  equations) within 5 % of the peak over 3 s in pitch attitude, pitch rate and heave velocity
  (measured 2.0 %, 1.1 %, 1.6 %); for a 3 deg doublet they part (measured 10 % in pitch, 52 %
  in roll): asserted to differ by more than the small input's;
- with no input the full transient stays at the trim (the increments formulation: the trim's
  residual is not a forcing);
- the input shapes and bad arguments.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotorcraft as rc


@pytest.fixture(scope="module")
def cruise():
    return rc.flight_dynamics(rc.load_case(rc.examples.load("uh60a"), {"operating.speed": 60.0}))


def test_linear_step_response_is_the_exact_solution(cruise):
    from scipy.linalg import expm
    r = rc.transient(cruise, {"collective_stick": rc.inputs.step(0.5)}, 2.0, 0.01)
    A, B, _, _ = cruise.state_space(inputs=["collective_stick"])
    u = math.radians(0.5)
    for t in (0.5, 1.0, 2.0):
        # A is singular (the heading's zero eigenvalue): the augmented exponential
        # exp([[A, B u], [0, 0]] t) has x(t) = int_0^t e^{A s} ds B u in its last column.
        Z = np.zeros((10, 10))
        Z[:9, :9] = A
        Z[:9, 9] = B[:, 0] * u
        exact = expm(Z * t)[:9, 9]
        k = int(round(t / 0.01))
        got = np.array([r[s].values[k] * (math.pi / 180 if s in ("phi", "theta", "psi") else 1)
                        for s in ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi")])
        np.testing.assert_allclose(got, exact, atol=1e-6 * np.abs(exact).max())


def test_held_degrees_of_freedom(cruise):
    inp = {"lateral_stick": rc.inputs.doublet(1.0, start=0.2, width=0.5)}
    r = rc.transient(cruise, inp, 2.0, 0.02, hold=["p"])
    assert np.all(r["p"].values == 0.0) and np.all(r["phi"].values == 0.0)
    assert np.abs(r["r"].values).max() > 0
    r = rc.transient(cruise, inp, 2.0, 0.02, hold=["u", "v", "w", "p", "q", "r"])
    for s in ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi"):
        assert np.all(r[s].values == 0.0)


def test_linear_equals_full_for_small_inputs_and_parts_for_large(cruise):
    def compare(amplitude):
        inp = {"longitudinal_stick": rc.inputs.doublet(amplitude, start=0.5, width=0.5)}
        lin = rc.transient(cruise, inp, 3.0, 0.02)
        full = rc.transient(cruise, inp, 3.0, 0.02, model="full")
        return {s: float(np.abs(lin[s] - full[s]).max() / np.abs(full[s]).max())
                for s in ("theta", "q", "w", "phi")}
    small = compare(0.5)
    for s in ("theta", "q", "w"):
        assert small[s] < 0.05, (s, small)
    large = compare(3.0)
    assert large["theta"] > 2 * small["theta"] and large["phi"] > small["phi"]


def test_full_transient_without_input_stays_at_trim(cruise):
    r = rc.transient(cruise, {}, 1.0, 0.05, model="full")
    assert np.abs(r["theta"].values).max() < 1e-3  # deg
    assert np.abs(r["w"].values).max() < 1e-3      # m/s


def test_vertical_gust_response(cruise):
    r = rc.transient(cruise, {"w_gust": rc.inputs.one_minus_cosine(3.0, start=0.5, length=1.0)},
                     3.0, 0.02)
    assert float(r["w_gust"].max()) == pytest.approx(3.0, rel=1e-3)
    # An upward air velocity (w_gust < 0 is up; + is down through the disk from above): the
    # aircraft follows the air partly, heaving the same way.
    assert float(r["w"].values[np.argmax(np.abs(r["w"].values))]) > 0


def test_input_shapes():
    d = rc.inputs.doublet(2.0, start=1.0, width=0.5)
    assert (d(0.9), d(1.2), d(1.7), d(2.1)) == (0.0, 2.0, -2.0, 0.0)
    r = rc.inputs.ramp(1.0, start=1.0, end=3.0)
    assert (r(0.0), r(2.0), r(5.0)) == (0.0, 0.5, 1.0)
    g = rc.inputs.one_minus_cosine(4.0, start=0.0, length=2.0)
    assert g(1.0) == pytest.approx(4.0) and g(2.5) == 0.0
    s = rc.inputs.frequency_sweep(1.0, 0.5, 1.0, 10.0)
    assert abs(s(0.25)) == pytest.approx(abs(math.sin(2 * math.pi * (0.125 + 0.5 * 0.05 * 0.0625))))
    with pytest.raises(ValueError, match="width"):
        rc.inputs.doublet(1.0, width=0.0)


@pytest.mark.parametrize("kwargs, name", [
    ({"inputs": {"stick": rc.inputs.step(1.0)}}, "inputs"),
    ({"inputs": {"pedal": 1.0}}, "inputs"),
    ({"duration": -1.0}, "duration"),
    ({"dt": 0.0}, "dt"),
    ({"hold": ["x"]}, "hold"),
    ({"model": "exact"}, "model"),
])
def test_bad_arguments_are_named(cruise, kwargs, name):
    args = {"inputs": {}, "duration": 1.0, "dt": 0.1, **kwargs}
    with pytest.raises(ValueError, match=name):
        rc.transient(cruise, args.pop("inputs"), args.pop("duration"), args.pop("dt"), **args)
