"""The absorbing piston's controller (wavemaker.AbsorbingPiston, method.md 8.7-8.16),
closed around linear wavemaker theory instead of SPH: at the wave's frequency the water
in front of the paddle answers the paddle's correction with its progressive wave and its
evanescent near field (theory.linear_waves.piston_near_field), so the loop's steady state
and the paddle's reflection coefficient follow exactly."""
import math

import numpy as np
import pytest

from sphtank.theory import linear_waves
from sphtank.solver.wavemakers import AbsorbingPiston, Piston, gauge_points

D, G = 0.6, 9.81


def _paddle(T=1.0, offset=0.1, width=0.03, h=0.03, **kw):
    piston = Piston.for_wave(0.04, T, D, G, ramp_periods=2.0, second_order=False)
    return AbsorbingPiston(piston, D, G, gauge_points=gauge_points(offset, width, h), limit_acceleration=1e9, **kw)


def _closed_loop(paddle, incoming, T, t_end=40.0, dt=2e-4):
    """Step the controller against linear theory: an incoming wave of complex amplitude
    `incoming` at the paddle face (eta_in = Re[I e^{i k x} e^{i w t}]), its reflection from
    the paddle as a wall, and the outgoing wave and near field of the paddle's correction
    u_c, all evaluated at the gauge's points.  The target wave is left out (linear
    superposition: it is subtracted exactly).  Returns the outgoing wave's complex
    amplitude at the face, I + (m1 / w) U_c, from the last 10 periods."""
    w = 2.0 * math.pi / T
    k = linear_waves.wavenumber(T, D)
    m1 = linear_waves.piston_height_to_stroke(k * D)
    xs = paddle.gauge_points
    wall = np.mean(np.exp(1j * k * xs) + np.exp(-1j * k * xs))
    radiated = (m1 / w) * np.mean(np.exp(-1j * k * xs) + linear_waves.piston_near_field(xs, T, D))
    ts = np.arange(0.0, t_end, dt)
    u = np.empty_like(ts)
    for n, t in enumerate(ts):
        # the correction's own wave at the gauge from its velocity and displacement, exact at
        # w: Re[c U e^{iwt}] = Re(c) u - w Im(c) X for u = dX/dt
        z = np.exp(1j * w * t)
        eta = (incoming * wall * z).real + radiated.real * paddle.correction - w * radiated.imag * paddle.deviation
        paddle.start_step(t, dt, paddle.target_elevation(t) + eta)
        paddle.end_step(dt)
        u[n] = paddle.correction
    late = ts >= t_end - 10 * T
    c, s = np.cos(w * ts[late]), np.sin(w * ts[late])
    a, b = np.linalg.lstsq(np.c_[c, s], u[late], rcond=None)[0]
    return incoming + (m1 / w) * complex(a, -b)  # U_c = a - i b for u = a cos + b sin


@pytest.mark.parametrize("T", [0.8, 1.0, 2.0])
def test_paddle_absorbs_an_incoming_wave_of_its_frequency_to_under_1pct(T):
    paddle = _paddle(T=T)
    out = _closed_loop(paddle, 0.01, T)
    assert abs(out) / 0.01 < 0.01


def test_plain_gain_of_8_8_reflects_over_a_fifth_at_T1_with_the_gauge_a_sixth_wavelength_out():
    # the formula of method.md (8.8) as DualSPHysics writes it: eta_T progressive only, no
    # filter: the gauge's distance (k x_g = 0.41 rad) and the correction's own near field
    # (E = -0.22 i at 0.1 m) leave about 30 % of the incoming wave reflected
    paddle = _paddle(T=1.0, width=0.0, controller="plain")
    out = _closed_loop(paddle, 0.01, 1.0, t_end=30.0)
    assert 0.2 < abs(out) / 0.01 < 0.4


@pytest.mark.parametrize("f, bound", [(10.1, 0.1), (20.0, 0.02)])
def test_acoustic_band_reaches_the_paddle_attenuated(f, bound):
    # the water column's first acoustic mode c0 / (4 d) = 10.1 Hz at c0 = 10 sqrt(g d):
    # its share of the gauge's signal reaches the correction velocity at under a tenth of
    # the unfiltered gain's response
    paddle = _paddle()
    dt = 2e-4
    ts = np.arange(0.0, 6.0, dt)
    u = np.empty_like(ts)
    for n, t in enumerate(ts):
        paddle.start_step(t, dt, paddle.target_elevation(t) + 1e-3 * math.cos(2 * math.pi * f * t))
        paddle.end_step(dt)
        u[n] = paddle.correction
    late = ts >= 3.0
    c, s = np.cos(2 * math.pi * f * ts[late]), np.sin(2 * math.pi * f * ts[late])
    a, b = np.linalg.lstsq(np.c_[c, s], u[late], rcond=None)[0]
    assert math.hypot(a, b) / (paddle.gain * 1e-3) < bound


def test_target_at_the_gauge_is_linear_theory_with_the_near_field():
    # after the ramp: eta_T = Re[a (e^{-ikx} + E(x)) e^{i w t}] averaged over the gauge's points
    T = 1.0
    paddle = _paddle(T=T)
    k = linear_waves.wavenumber(T, D)
    xs = paddle.gauge_points
    theory = paddle.amplitude * np.mean(np.exp(-1j * k * xs) + linear_waves.piston_near_field(xs, T, D))
    for t in (3.0, 3.3, 4.71):
        assert paddle.target_elevation(t) == pytest.approx((theory * np.exp(2j * math.pi * t / T)).real,
                                                           abs=1e-12)


def test_near_field_matches_a_direct_projection_on_the_evanescent_modes():
    # E(x) = i sum_n q_n e^{-k_n x} / q_0 with q the projection of a uniform velocity on each
    # mode times its surface value, here by quadrature over the depth
    T, x = 1.0, 0.1
    w = 2 * math.pi / T
    z = np.linspace(-D, 0.0, 20001)
    k = linear_waves.wavenumber(T, D)
    f0 = np.cosh(k * (z + D))
    q0 = np.trapezoid(f0, z) / np.trapezoid(f0 * f0, z) * f0[-1] / k
    total = 0.0
    for n in range(1, 200):
        lo, hi = (n - 0.5) * math.pi / D, n * math.pi / D
        for _ in range(80):  # bisection on w^2 + g q tan(q d) = 0
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if w * w + G * mid * math.tan(mid * D) < 0 else (lo, mid)
        kn = 0.5 * (lo + hi)
        fn = np.cos(kn * (z + D))
        total += np.trapezoid(fn, z) / np.trapezoid(fn * fn, z) * fn[-1] / kn * math.exp(-kn * x)
    assert linear_waves.piston_near_field(x, T, D) == pytest.approx(1j * total / q0, abs=2e-4)


def test_near_field_is_in_phase_with_the_displacement_and_vanishes_far_from_the_paddle():
    E = linear_waves.piston_near_field(np.array([0.0, 0.05, 0.1, 0.2, 1.0]), 1.0, D)
    assert np.allclose(E.real, 0.0)
    assert np.all(np.diff(np.abs(E)) < 0) and abs(E[-1]) < 0.01
    assert -0.36 < E[0].imag < -0.34  # kd = 2.45


def test_filter_state_starts_at_zero_and_the_ramp_keeps_the_correction_off():
    paddle = _paddle()
    paddle.start_step(1.0, 1e-4, paddle.target_elevation(1.0) + 0.01)
    assert paddle.correction == 0.0 and paddle.last_eta_reflected == pytest.approx(0.01)


def _reflection(paddle, T, f):
    """The paddle's reflection coefficient for an incoming wave of frequency f (Hz) by linear
    theory, from the controller's transfer function (AbsorbingPiston.response)."""
    w = 2.0 * math.pi * f
    k = float(linear_waves.wavenumber(1.0 / f, D))
    m1 = float(linear_waves.piston_height_to_stroke(k * D))
    xs = paddle.gauge_points
    near = linear_waves.piston_near_field(xs, 1.0 / f, D)
    c = -paddle.response(f) * m1 / w  # outgoing wave per unit eta_R
    return (1.0 - c * np.mean(np.exp(1j * k * xs) - near)) / (1.0 + c * np.mean(np.exp(-1j * k * xs) + near))


@pytest.mark.parametrize("T, offset", [(0.8, 0.1), (1.0, 0.05), (1.0, 0.1), (1.0, 0.2), (2.0, 0.1), (2.0, 0.2)])
def test_paddle_never_amplifies_a_wave_of_another_frequency_by_over_5pct(T, offset):
    # a paddle that sends out more than comes in makes a closed tank, or a tank with a
    # reflecting body, ring up at that frequency: |K| <= 1.05 from 0.02 to 12 wave frequencies
    # (the plain (8.8) reaches 2.8 at 2 f with the gauge 0.2 m out)
    paddle = _paddle(T=T, offset=offset)
    K = np.array([abs(_reflection(paddle, T, f / T)) for f in np.geomspace(0.02, 12.0, 60)])
    assert K.max() < 1.05
    assert abs(_reflection(paddle, T, 1.0 / T)) < 0.01


def test_transfer_function_is_what_the_stepped_controller_does():
    # response() (used for the design and the passivity test) against the controller stepped
    # in time with a sinusoidal eta_R: same amplitude and phase of u_c + u_d
    T, dt = 1.0, 2e-4
    for f in (0.5, 1.0, 2.0):
        paddle = _paddle(T=T)
        ts = np.arange(0.0, 30.0, dt)
        u = np.empty_like(ts)
        for n, t in enumerate(ts):
            paddle.start_step(t, dt, paddle.target_elevation(t) + 1e-3 * math.cos(2 * math.pi * f * t))
            paddle.end_step(dt)
            u[n] = paddle.correction
        late = ts >= 20.0
        c, s = np.cos(2 * math.pi * f * ts[late]), np.sin(2 * math.pi * f * ts[late])
        a, b = np.linalg.lstsq(np.c_[c, s], u[late], rcond=None)[0]
        assert complex(a, -b) / 1e-3 == pytest.approx(complex(paddle.response(f)), rel=0.01)


@pytest.mark.parametrize("paddle", ["piston", "flap"])
def test_a_file_driven_paddle_targets_the_wave_its_recorded_motion_makes(tmp_path, paddle):
    """A motion file holding the theory paddle's own first-order motion (8.19): the file's
    absorber finds its frequency, stroke and gain, and its target elevation at the gauge is
    the theory absorber's to 0.1 % of the wave amplitude between the ramps (measured: 2e-5
    for the piston, 4e-4 for the flap, whose theory takes tan theta where the file's arm
    takes theta)."""
    from sphtank.solver.wavemakers import AbsorbingFileFlap, AbsorbingFilePiston, AbsorbingFlap, FileMotion, Flap

    T, b = 1.0, 0.1  # a 25-period train, ramped up and down over 2 periods, logged to 30 s
    if paddle == "piston":
        theory = Piston.for_wave(0.04, T, D, G, ramp_periods=2.0, second_order=False, periods=25)
    else:
        theory = Flap.for_wave(0.04, T, D, G, hinge_height=b, ramp_periods=2.0, periods=25)
    t = np.arange(0.0, 30.0, 0.005)
    path = tmp_path / "paddle.txt"
    np.savetxt(path, np.c_[t, [theory.motion(s)[0] for s in t]])
    points = gauge_points(0.1, 0.03, 0.03)
    if paddle == "piston":
        ref = AbsorbingPiston(theory, D, G, gauge_points=points)
        got = AbsorbingFilePiston(FileMotion(path, D), D, G, gauge_points=points)
    else:
        ref = AbsorbingFlap(theory, D, G, gauge_points=points)
        got = AbsorbingFileFlap(FileMotion(path, D, hinge_height=b), D, G, gauge_points=points)
    assert got.piston.omega == pytest.approx(2 * math.pi / T, rel=0.005)
    assert got.gain == pytest.approx(ref.gain, rel=0.01)
    assert got.amplitude == pytest.approx(ref.amplitude, rel=0.01)
    steady = np.arange(4.0, 23.0, 0.013)
    err = [got.target_elevation(s) - ref.target_elevation(s) for s in steady]
    assert np.max(np.abs(err)) < 0.001 * ref.amplitude
