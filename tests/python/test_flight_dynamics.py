"""Flight dynamics (issue 17; seed Part II section 2.3, docs/theory/flight-dynamics.md):
``rc.flight_dynamics`` derivatives, the linear model, modes, transfer functions, bandwidth.

Asserted:
- analytic checks on a rigid, untwisted, linear-lift rotor pair (a coaxial of two classical
  rotors, no interference, no airframe) with uniform momentum inflow through hover
  (``inflow.vortex_ring: momentum``):
  * hover heave damping Z_w = -(2 a sigma A rho Omega R lambda) / ((16 lambda + a sigma) M)
    (validation README) summed over the two rotors, within 2 % (the closed form's small-angle
    lift against the model's section: 0.4 % at 8 deg in tests/cpp/stability, the heave test);
  * hover speed stability M_u > 0;
  * pitch damping against rigid flapping: a pitch rate tilts each disk against the shaft by
    beta_1c = 16 q / (gamma Omega) (central hinge, nu = 1), and the hub force of that
    rate-tilted disk is H = T beta_1c (1 - sigma a lambda / (8 C_T)), not T beta_1c: the air
    sees the blades' motion relative to space, and the induced drag's tilt differs from a
    cyclic tilt's (derivation in docs/theory/flight-dynamics.md); per rotor within 2 %, with
    the hub's own velocity -h q a kinematic correction, and M_q = -sum h_i X_q,i;
  * the derivatives converge in the step (a Richardson table of three steps: the central
    difference's O(h^2) error falls by 4 per halving);
- a gust is the air moving: its derivatives are minus the velocity derivatives (exactly);
- the parts (rotors, components) add up to the total;
- the linear model's gravity terms are the closed form (-g cos theta_0 in X over theta, ...);
- the UH-60A-like example: in hover the pitch oscillation is unstable, in the coupled model
  and in the longitudinal partition, and the roll oscillation is unstable in the lateral
  partition; heave and yaw are subsidences; in forward flight (60 m/s) a phugoid and a Dutch
  roll;
- transfer functions: poles are the eigenvalues; the frequency response equals the transfer
  function's polynomials evaluated at i omega (two independent formulas, 1e-8);
- the ADS-33 bandwidth of a known response (a second-order attitude response with a delay)
  against its closed-form crossing frequencies;
- bad input: a case that does not trim raises TrimFailedError naming the residuals before any
  derivative; missing inertia is named.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

import rotorcraft as rc
from rotorcraft.flight_dynamics import Steps, bandwidth_from_response


def _classical(rotor: dict, position: list[float]) -> dict:
    r = copy.deepcopy(rotor)
    r["hub"] = {"type": "articulated", "flap_hinge_over_R": 0.0}
    b = r["blade"]
    b.update({"root_cutout_over_R": 0.0, "twist_deg": 0.0, "tip_loss": 1.0,
              "section_model": "linear", "linear_lift_slope": 5.73, "lock_lift_slope": 5.73,
              "linear_drag": 0.0})
    b.pop("airfoils", None)
    r["installation"] = {"position": position, "shaft_tilt_deg": 0.0}
    return r


@pytest.fixture(scope="module")
def classical_pair():
    """Two counter-rotating classical rotors 2.5 m and 1.0 m above the c.g. (the coaxial
    example's rotors made rigid, untwisted, linear and tip-loss free), hover."""
    base = rc.examples.load("coaxial")
    c = copy.deepcopy(base)
    c["rotors"] = [_classical(base["rotors"][0], [0.0, 0.0, -2.5]),
                   _classical(base["rotors"][1], [0.0, 0.0, -1.0])]
    c.pop("airframe", None)
    c["inflow"] = {"model": "uniform", "kappa_hover": 1.0, "vortex_ring": "momentum"}
    c["solution"] = dict(c.get("solution", {}), tip_points=0)
    c["operating"] = {"speed": 0.0}
    fd = rc.flight_dynamics(c)
    assert fd.trim.converged
    return fd


def _rotor_constants(fd, name):
    s = fd.trim.rotors[name].summary()
    CT = s["CT"]
    lam = math.sqrt(CT / 2.0)
    R, V, rho = 8.1778, 220.80, 1.225
    sigma = 4 * 0.5273 / (math.pi * R)
    T = CT * rho * math.pi * R * R * V * V
    return CT, lam, R, V, rho, sigma, T


def test_hover_heave_damping_matches_momentum_closed_form(classical_pair):
    fd = classical_pair
    D = fd.derivatives["dimensional"]
    expected = 0.0
    for name in ("upper", "lower"):
        _, lam, R, V, rho, sigma, _ = _rotor_constants(fd, name)
        a, A = 5.73, math.pi * R * R
        expected += -(2 * a * sigma * A * rho * V * lam) / (16 * lam + a * sigma)
    got = float(D.sel(part="total", output="Z", input="w"))
    assert got == pytest.approx(expected, rel=0.02)
    # Z_w in 1/s (the closed form over M): the specific derivative.
    spec = float(fd.derivatives["specific"].sel(part="total", output="Z", input="w"))
    assert spec == pytest.approx(expected / fd.mass, rel=0.02)


def test_hover_speed_stability_and_pitch_damping(classical_pair):
    fd = classical_pair
    D = fd.derivatives["dimensional"]
    assert float(D.sel(part="total", output="M", input="u")) > 0.0
    gamma, omega, a = 8.07, 220.80 / 8.1778, 5.73
    Mq, remainders = 0.0, []
    for name, h in (("upper", 2.5), ("lower", 1.0)):
        CT, lam, R, V, _, sigma, T = _rotor_constants(fd, name)
        part = D.sel(part=name)
        # The rate-tilted disk's in-plane force (docs/theory/flight-dynamics.md, "pitch
        # damping"): H = T beta_1c (1 - sigma a lambda / (8 C_T)), beta_1c = 16 q / (gamma
        # Omega), at the hub; the hub's own velocity -h q (aft) adds -h X_u (kinematics).
        H_q = T * 16.0 / (gamma * omega) * (1.0 - sigma * a * lam / (8.0 * CT))
        X_q, X_u = float(part.sel(output="X", input="q")), float(part.sel(output="X", input="u"))
        assert X_q + h * X_u == pytest.approx(H_q, rel=0.02), name
        # The pitch moment is the hub force's about the c.g. plus the rotor's own hub moment,
        # which the closed form leaves out: with a central hinge it is not zero, because the
        # coned blades' forces act above the hub plane (measured +350 N m s per rotor for both
        # rotation directions, 6 % of the upper rotor's M_q and 18 % of the lower's; its
        # closed form is not derived yet). Asserted: the lever arm within 20 %, and that the
        # remainder is the same for both rotors (a property of the coned disk, not of the arm).
        M_q = float(part.sel(output="M", input="q"))
        assert M_q == pytest.approx(-h * X_q, rel=0.20), name
        remainders.append(M_q + h * X_q)
        Mq += -h * H_q + h * h * X_u
    assert remainders[0] == pytest.approx(remainders[1], rel=0.10)
    total = float(D.sel(part="total", output="M", input="q"))
    assert total == pytest.approx(Mq + sum(remainders), rel=0.02)


def test_derivatives_converge_in_the_step(classical_pair):
    # Richardson table: the central difference's error is O(h^2); halving h twice, the change
    # falls by about 4 each time (>= 2.5 accepted: round-off and the solutions' 1e-8 tolerance),
    # or is already below 1e-6 of the derivative's size.
    fd0 = classical_pair
    case = fd0.case
    table = [rc.flight_dynamics(case, solution=fd0.trim, steps=Steps().scaled(f))
             for f in (2.0, 1.0, 0.5)]
    for out, inp in (("Z", "w"), ("M", "q"), ("M", "u"), ("X", "u"), ("L", "p")):
        d = [float(t.derivatives["dimensional"].sel(part="total", output=out, input=inp))
             for t in table]
        c1, c2 = abs(d[0] - d[1]), abs(d[1] - d[2])
        assert c2 < 1e-6 * abs(d[2]) or c1 / c2 > 2.5, (out, inp, d)


def test_gust_is_the_air_moving_and_parts_add_up(classical_pair):
    D = classical_pair.derivatives["dimensional"]
    for g, v in (("u_gust", "u"), ("v_gust", "v"), ("w_gust", "w")):
        np.testing.assert_allclose(D.sel(input=g).values, -D.sel(input=v).values,
                                   rtol=1e-9, atol=1e-9 * float(np.abs(D).max()))
    total = D.sel(part="total").values
    parts = sum(D.sel(part=p).values for p in D.part.values if p != "total")
    np.testing.assert_allclose(parts, total, rtol=1e-12, atol=1e-9 * float(np.abs(total).max()))


def test_gravity_terms_of_the_linear_model(classical_pair):
    fd = classical_pair
    A, _, _, _ = fd.state_space()
    g = fd.gravity
    phi, theta = fd.attitude
    i = {s: k for k, s in enumerate(fd.states())}
    assert A[i["u"], i["theta"]] == pytest.approx(-g * math.cos(theta), rel=1e-9)
    assert A[i["v"], i["phi"]] == pytest.approx(g * math.cos(phi) * math.cos(theta), rel=1e-9)
    assert A[i["theta"], i["q"]] == pytest.approx(math.cos(phi), rel=1e-9)
    assert A[i["psi"], i["r"]] == pytest.approx(math.cos(phi) / math.cos(theta), rel=1e-9)


@pytest.fixture(scope="module")
def uh60_hover():
    return rc.flight_dynamics(rc.load_case(rc.examples.load("uh60a"), {"operating.speed": 0.0}))


@pytest.fixture(scope="module")
def uh60_cruise():
    return rc.flight_dynamics(rc.load_case(rc.examples.load("uh60a"), {"operating.speed": 60.0}))


def _modes(fd, partition="coupled"):
    e = fd.eigen(partition)
    return list(zip(e["mode"], e["eigenvalue"]))


def test_uh60a_hover_modes(uh60_hover):
    coupled = _modes(uh60_hover)
    names = [m for m, _ in coupled]
    pitch = [s for m, s in coupled if m == "hover pitch oscillation"]
    assert pitch and pitch[0].real > 0 and pitch[0].imag > 0
    long = [s for m, s in _modes(uh60_hover, "longitudinal") if m == "hover pitch oscillation"]
    lat = [s for m, s in _modes(uh60_hover, "lateral") if m == "hover roll oscillation"]
    assert long and long[0].real > 0
    assert lat and lat[0].real > 0
    for m in ("heave subsidence", "yaw subsidence"):
        assert m in names
        assert all(s.real < 0 and abs(s.imag) < 1e-9 for n, s in coupled if n == m)
    # Reported as modes with their stability, never as an error.
    e = uh60_hover.eigen()
    assert not e["stable"].all() and e["time_to_double_s"].notna().any()


def test_uh60a_forward_flight_has_phugoid_and_dutch_roll(uh60_cruise):
    names = [m for m, _ in _modes(uh60_cruise)]
    assert "phugoid" in names and "Dutch roll" in names
    dutch = [s for m, s in _modes(uh60_cruise) if m == "Dutch roll"][0]
    assert dutch.imag > 0.5  # rad/s: a lateral oscillation of a few seconds' period


def test_transfer_function_poles_zeros_and_frequency_response(uh60_cruise):
    fd = uh60_cruise
    tf = fd.transfer_function("theta", "longitudinal_stick")
    A, _, _, _ = fd.state_space()
    np.testing.assert_allclose(np.sort_complex(tf["poles"]),
                               np.sort_complex(np.linalg.eigvals(A)), atol=1e-9)
    w = np.logspace(-1, 1, 7)
    f = fd.frequency_response("theta", "longitudinal_stick", w)
    s = 1j * w
    H = np.polyval(tf["numerator"], s) / np.polyval(tf["denominator"], s)
    np.testing.assert_allclose(f["response"], H, rtol=1e-8)
    # The zeros are where the numerator vanishes.
    for z in tf["zeros"]:
        scale = np.polyval(np.abs(tf["numerator"]), abs(z))
        assert abs(np.polyval(tf["numerator"], z)) <= 1e-8 * max(scale, 1.0)


def test_bandwidth_of_a_known_response():
    # theta / delta = K e^{-tau s} / (s (s / a + 1)): phase -90 - atan(w / a) - w tau (deg);
    # the -135 and -180 crossings are solved here by bisection, independently of the code.
    a, tau, K = 4.0, 0.05, 2.0
    w = np.logspace(-2, 3, 20000)
    G = K * np.exp(-1j * w * tau) / (1j * w * (1j * w / a + 1))
    mag = 20 * np.log10(np.abs(G))
    phase = -90 - np.degrees(np.arctan(w / a)) - np.degrees(w * tau)

    def solve(level):
        lo, hi = 1e-3, 1e3
        for _ in range(200):
            mid = math.sqrt(lo * hi)
            p = -90 - math.degrees(math.atan(mid / a)) - math.degrees(mid * tau)
            lo, hi = (mid, hi) if p > level else (lo, mid)
        return math.sqrt(lo * hi)

    bw = bandwidth_from_response(w, mag, phase)
    w135, w180 = solve(-135.0), solve(-180.0)
    assert bw["phase_bandwidth_rad_s"] == pytest.approx(w135, rel=1e-3)
    assert bw["omega_180_rad_s"] == pytest.approx(w180, rel=1e-3)
    p2 = -90 - math.degrees(math.atan(2 * w180 / a)) - math.degrees(2 * w180 * tau)
    assert bw["phase_delay_s"] == pytest.approx(-(p2 + 180) / (57.3 * 2 * w180), rel=1e-3)
    g180 = 20 * math.log10(K / (w180 * math.hypot(1, w180 / a)))
    lo, hi = 1e-3, w180
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        g = 20 * math.log10(K / (mid * math.hypot(1, mid / a)))
        lo, hi = (mid, hi) if g > g180 + 6 else (lo, mid)
    assert bw["gain_bandwidth_rad_s"] == pytest.approx(math.sqrt(lo * hi), rel=1e-3)
    assert bw["bandwidth_rad_s"] == min(bw["gain_bandwidth_rad_s"],
                                        bw["phase_bandwidth_rad_s"])


def test_aircraft_bandwidth_is_finite(uh60_cruise):
    for axis in ("pitch", "roll"):
        bw = uh60_cruise.bandwidth(axis)
        assert bw["phase_bandwidth_rad_s"] > 0


def test_a_case_that_does_not_trim_is_refused():
    case = rc.load_case(rc.examples.load("uh60a"), {"trim.max_iterations": 1})
    with pytest.raises(rc.TrimFailedError) as err:
        rc.flight_dynamics(case)
    assert "residuals by equation" in str(err.value) and "Fx/W" in str(err.value)


def test_missing_inertia_is_named():
    data = rc.examples.load("uh60a")
    data["aircraft"].pop("inertia")
    with pytest.raises(ValueError) as err:
        rc.flight_dynamics(data)
    assert "aircraft.inertia" in str(err.value)


def test_bad_names_are_named(uh60_cruise):
    with pytest.raises(ValueError, match="partition"):
        uh60_cruise.eigen("vertical")
    with pytest.raises(ValueError, match="inputs"):
        uh60_cruise.state_space(inputs=["stick"])
    with pytest.raises(ValueError, match="output"):
        uh60_cruise.transfer_function("alpha", "pedal")


def test_cli_prints_derivatives_and_modes(capsys):
    from rotorcraft.cli import main
    assert main(["flight-dynamics", "uh60a", "--set", "operating.speed=60"]) == 0
    out = capsys.readouterr().out
    assert "stability derivatives" in out and "Dutch roll" in out and "phugoid" in out
    assert main(["flight-dynamics", "uh60a", "--set", "trim.max_iterations=1"]) == 2
    assert "residuals by equation" in capsys.readouterr().err


def test_flight_dynamics_plots(uh60_hover, uh60_cruise):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from rotorcraft import plots
    ax = plots.flight_modes_vs_speed([uh60_hover, uh60_cruise])
    labels = {t.get_text() for t in ax.get_legend().get_texts()}
    assert {"phugoid", "Dutch roll", "hover pitch oscillation"} <= labels
    am, ap = plots.bode(uh60_cruise, "theta", "longitudinal_stick")
    assert len(am.get_lines()) >= 1 and ap.get_ylabel() == "phase (deg)"
    r = rc.transient(uh60_cruise, {"longitudinal_stick": rc.inputs.doublet(0.5, 0.2, 0.5)},
                     1.0, 0.05)
    axes = plots.time_history([r, r], labels=["a", "b"])
    assert len(axes) == 4 and len(axes[0].get_lines()) == 2
    with pytest.raises(ValueError, match="states"):
        plots.time_history(r, ["alpha"])
    plt.close("all")


@pytest.mark.parametrize("name", ["tandem", "tiltrotor", "side_by_side", "coaxial"])
def test_every_aircraft_example_has_a_flight_dynamics_model(name):
    # Every configuration trims, takes its derivatives and names all nine roots (one zero for
    # the heading); a positive real root is a divergence, never a subsidence.
    fd = rc.flight_dynamics(rc.examples.load(name))
    e = fd.eigen()
    assert (e["mode"] == "heading").sum() == 1
    for mode, ev in zip(e["mode"], e["eigenvalue"]):
        if "subsidence" in mode:
            assert ev.real < 0
        if "divergence" in mode:
            assert ev.real > 0
    D = fd.derivatives["dimensional"]
    assert np.all(np.isfinite(D.values))
