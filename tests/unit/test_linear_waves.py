"""Unit tests of sphtank.theory.linear_waves (method.md section 8)."""

import numpy as np
import pytest
from scipy.integrate import quad

from sphtank.theory import linear_waves as lw

G = 9.81
D = 0.6  # paper depth (m)


# --- dispersion (8.1) --------------------------------------------------------------

@pytest.mark.parametrize("period, expected", [(1.0, 1.538), (2.0, 4.362), (0.8, 0.998)])
def test_paper_wavelengths(period, expected):
    # the paper: L(2.0 s) = 4.362 m, L(1.0 s) = 1.538 m, L(0.8 s) = 0.998 m at d = 0.6 m,
    # printed to 1 mm, so they must agree to half a millimetre.
    assert abs(lw.wavelength(period, D) - expected) < 5e-4


def test_dispersion_residual_machine_precision():
    periods = np.geomspace(0.2, 60.0, 40)[:, None]
    depths = np.geomspace(1e-3, 5e3, 50)[None, :]
    k = lw.wavenumber(periods, depths)
    omega = 2 * np.pi / periods
    residual = np.abs(omega**2 - G * k * np.tanh(k * depths)) / omega**2
    assert k.shape == (40, 50)
    assert residual.max() < 1e-12


def test_dispersion_round_trip_and_scalar_type():
    k = lw.wavenumber(1.0, D)
    assert isinstance(k, float)
    assert abs(lw.dispersion_from_k(k, D) - 2 * np.pi) < 1e-12


def test_deep_water_limit():
    omega = 2 * np.pi / 1.0
    # kd ~ 4000: tanh(kd) = 1 in double precision, so k = omega^2/g to round-off.
    assert lw.wavenumber(1.0, 1000.0) == pytest.approx(omega**2 / G, rel=1e-14)
    assert lw.wavenumber(1.0, np.inf) == pytest.approx(omega**2 / G, rel=1e-15)
    assert lw.group_speed_factor(1.0, 1000.0) == pytest.approx(0.5, abs=1e-14)


def test_shallow_water_limit():
    period, depth = 10.0, 1e-3
    omega = 2 * np.pi / period
    k_shallow = omega / np.sqrt(G * depth)
    k = lw.wavenumber(period, depth)
    kd = k * depth
    # omega^2 = g d k^2 (1 - (kd)^2/3 + ...): relative offset (kd)^2/6 ~ 7e-6 here.
    assert k == pytest.approx(k_shallow, rel=1e-5)
    assert k / k_shallow - 1 == pytest.approx(kd**2 / 6, rel=1e-3)
    assert lw.phase_speed(period, depth) == pytest.approx(np.sqrt(G * depth), rel=1e-5)
    assert lw.group_speed_factor(period, depth) == pytest.approx(1.0, abs=1e-4)


def test_group_speed_ratio_paper_value():
    # the paper: Cg(2w)/Cg(w) = 0.473 at T = 1 s, d = 0.6 m.
    assert abs(lw.group_speed_ratio(1.0, D) - 0.473) < 1e-3


def test_group_speed_is_n_times_c():
    k = lw.wavenumber(1.3, 0.45)
    n = 0.5 * (1 + 2 * k * 0.45 / np.sinh(2 * k * 0.45))
    assert lw.group_speed(1.3, 0.45) == pytest.approx(n * 2 * np.pi / 1.3 / k, rel=1e-14)


# --- Biesel transfer functions (8.2) ----------------------------------------------

def test_piston_transfer_matches_8_2():
    kd = np.linspace(0.05, 6.0, 50)
    expected = 2 * (np.cosh(2 * kd) - 1) / (np.sinh(2 * kd) + 2 * kd)
    np.testing.assert_allclose(lw.piston_height_to_stroke(kd), expected, rtol=1e-13)


def test_piston_limits():
    assert lw.piston_height_to_stroke(1e-3) == pytest.approx(1e-3, rel=1e-6)  # shallow: kd
    assert lw.piston_height_to_stroke(20.0) == pytest.approx(2.0, rel=1e-12)  # deep: 2
    assert np.isfinite(lw.piston_height_to_stroke(2000.0))


def test_flap_bed_hinge_matches_textbook_form():
    kd = np.linspace(0.05, 6.0, 50)
    expected = 4 * np.sinh(kd) / kd * (kd * np.sinh(kd) - np.cosh(kd) + 1) / (np.sinh(2 * kd) + 2 * kd)
    np.testing.assert_allclose(lw.flap_height_to_stroke(kd), expected, rtol=1e-12)


def test_flap_limits():
    # Bed hinge: shallow water kd/2 (depth-mean displacement is S/4 against S/2 for a piston).
    assert lw.flap_height_to_stroke(1e-3) == pytest.approx(5e-4, rel=1e-6)
    # Deep water: 2 (1 - (1 - sech kd)/kd) + O(exp(-2kd)), i.e. 2 approached algebraically,
    # so H/S = 1.9 at kd = 20, not 2 (sech 20 = 4e-9 still shows at 1e-10).
    assert lw.flap_height_to_stroke(20.0) == pytest.approx(2 * (1 - (1 - 1 / np.cosh(20)) / 20), rel=1e-12)
    assert lw.flap_height_to_stroke(20.0) == pytest.approx(1.9, rel=1e-9)
    assert lw.flap_height_to_stroke(1e6) == pytest.approx(2.0, rel=2e-6)
    # Hinge at b = d/2 (l = d/2): shallow kd l/(2d) = kd/4, deep 2 (1 - 1/(k l)).
    assert lw.flap_height_to_stroke(1e-3, 0.5) == pytest.approx(2.5e-4, rel=1e-5)
    # (the neglected term is of order exp(-k l) / (k l), 1e-19 at k l = 40).
    assert lw.flap_height_to_stroke(80.0, 0.5) == pytest.approx(2 * (1 - 1 / 40), rel=1e-12)
    # Hinge far below the bed: piston; hinge at the SWL: no wave.
    assert lw.flap_height_to_stroke(1.0, -1e9) == pytest.approx(lw.piston_height_to_stroke(1.0), rel=1e-8)
    assert lw.flap_height_to_stroke(1.0, 1 - 1e-9) == pytest.approx(0.0, abs=1e-8)


@pytest.mark.parametrize("hinge_ratio", [-0.7, 0.0, 0.3, 0.8])
@pytest.mark.parametrize("kd", [0.2, 1.0, 3.0])
def test_flap_general_hinge_against_quadrature(kd, hinge_ratio):
    # H/S = 4 sinh(kd) k INT f(z) cosh k(d+z) dz / (sinh 2kd + 2kd), f = (z + l)/l above the hinge.
    d = 1.0
    k = kd / d
    b = hinge_ratio * d
    l = d - b
    z_low = -d if b < 0 else -l
    integral, _ = quad(lambda z: (z + l) / l * np.cosh(k * (d + z)), z_low, 0.0, epsabs=1e-14, epsrel=1e-13)
    expected = 4 * np.sinh(kd) * k * integral / (np.sinh(2 * kd) + 2 * kd)
    assert lw.flap_height_to_stroke(kd, hinge_ratio) == pytest.approx(expected, rel=1e-10)


def test_strokes_invert_transfer_functions():
    H, T = 0.046, 1.0
    kd = lw.wavenumber(T, D) * D
    assert lw.piston_stroke(H, T, D) * lw.piston_height_to_stroke(kd) == pytest.approx(H, rel=1e-14)
    s = lw.flap_stroke(H, T, D, hinge_height=0.1)
    assert s * lw.flap_height_to_stroke(kd, 0.1 / D) == pytest.approx(H, rel=1e-14)
    assert lw.flap_stroke(H, T, D) > lw.piston_stroke(H, T, D)


# --- Madsen (8.4)-(8.5) -----------------------------------------------------------

def test_madsen_validity():
    # Paper's case 2: H L^2/d^3 = 0.046 * 1.538^2 / 0.216 = 0.50, far below 8 pi^2/3 = 26.3.
    assert lw.ursell_number(0.046, 1.0, D) == pytest.approx(0.046 * lw.wavelength(1.0, D) ** 2 / D**3)
    assert lw.madsen_valid(0.046, 1.0, D) is True
    # Steep long wave in shallow water: H = 0.1 m, T = 4 s, d = 0.3 m gives about 170.
    assert lw.madsen_valid(0.1, 4.0, 0.3) is False
    assert lw.ursell_number(0.1, 4.0, 0.3) > 100


def test_madsen_amplitude_formula():
    H, T = 0.046, 1.0
    kd = lw.wavenumber(T, D) * D
    m1 = lw.piston_height_to_stroke(kd)
    expected = H**2 / (32 * D) * (3 * np.cosh(kd) / np.sinh(kd) ** 3 - 2 / m1)
    assert lw.madsen_second_order_amplitude(H, T, D) == pytest.approx(expected, rel=1e-13)


def test_piston_displacement_and_velocity():
    H, T, phase = 0.046, 1.0, 0.3
    t = np.linspace(0.0, 3.0, 3001)
    x1, u1 = lw.piston_displacement(t, H, T, D, phase=phase, second_order=False)
    s0 = lw.piston_stroke(H, T, D)
    assert np.ptp(x1) == pytest.approx(s0, rel=1e-5)
    x2, u2 = lw.piston_displacement(t, H, T, D, phase=phase)
    a2 = lw.madsen_second_order_amplitude(H, T, D)
    w = 2 * np.pi / T
    np.testing.assert_allclose(x2 - x1, a2 * np.sin(2 * (w * t + phase)), atol=1e-15)
    # The velocity is the time derivative of the position (central differences, O(dt^2)).
    dxdt = np.gradient(x2, t)
    np.testing.assert_allclose(u2[1:-1], dxdt[1:-1], atol=1e-4 * np.abs(u2).max())


def test_piston_displacement_warns_outside_madsen_range():
    with pytest.warns(RuntimeWarning, match="8.5"):
        lw.piston_displacement(0.1, 0.1, 4.0, 0.3)


# --- Stokes II and breaking --------------------------------------------------------

def test_stokes2_deep_water_coefficient_and_linear_part():
    H, T, d = 0.05, 1.0, 50.0  # kd ~ 200
    k = lw.wavenumber(T, d)
    x = np.linspace(0, 3, 7)
    eta = lw.stokes2_elevation(x, 0.0, H, T, d)
    np.testing.assert_allclose(eta, H / 2 * np.cos(k * x) + k * H**2 / 8 * np.cos(2 * k * x), rtol=1e-12)


def test_stokes2_matches_printed_form():
    H, T = 0.08, 1.0
    k = lw.wavenumber(T, D)
    L, kd = 2 * np.pi / k, k * D
    x, t = 0.37, 1.9
    theta = k * x - 2 * np.pi / T * t
    expected = H / 2 * np.cos(theta) + np.pi * H**2 / (8 * L) * np.cosh(kd) * (2 + np.cosh(2 * kd)) / np.sinh(kd) ** 3 * np.cos(2 * theta)
    assert lw.stokes2_elevation(x, t, H, T, D) == pytest.approx(expected, rel=1e-13)


def test_breaking_limit():
    assert lw.breaking_limit(1.0, 1000.0) == pytest.approx(0.142 * G / (2 * np.pi), rel=1e-12)
    L = lw.wavelength(1.0, D)
    assert lw.breaking_limit(1.0, D) == pytest.approx(0.142 * L * np.tanh(2 * np.pi / L * D), rel=1e-14)
    # The paper's H = 8 cm at T = 1 s is about 37 % of Miche's limit (0.215 m).
    assert 0.08 < lw.breaking_limit(1.0, D)


def test_rejects_nonpositive_input():
    with pytest.raises(ValueError):
        lw.wavenumber(1.0, 0.0)
    with pytest.raises(ValueError):
        lw.wavenumber(-1.0, 0.6)
    with pytest.raises(ValueError):
        lw.flap_height_to_stroke(1.0, 1.0)


@pytest.mark.parametrize("period, depth, hinge", [(1.0, 0.6, 0.0), (1.0, 0.6, 0.1), (0.897, 1.0, 0.1)])
def test_flap_near_field_is_the_projection_of_its_profile_on_the_modes(period, depth, hinge):
    """flap_near_field's closed-form projections against a quadrature of the flap's profile
    f = (z + l)/l above the hinge on each mode, and its progressive projection against the
    flap's transfer function."""
    from sphtank.theory.mei_black import dispersion_roots

    kap = dispersion_roots(2 * np.pi / period, depth, 40)
    k, kn = float(-kap[0].imag), kap[1:].real
    z = np.linspace(-depth, 0.0, 50_001)
    f = np.where(z >= -(depth - hinge), (z + depth - hinge) / (depth - hinge), 0.0)
    i0 = np.trapezoid(f * np.cosh(k * (z + depth)), z)
    q0 = np.cosh(k * depth) * i0 / (k * np.trapezoid(np.cosh(k * (z + depth)) ** 2, z))
    qn = np.array([np.cos(m * depth) * np.trapezoid(f * np.cos(m * (z + depth)), z)
                   / (m * np.trapezoid(np.cos(m * (z + depth)) ** 2, z)) for m in kn])
    for x in (0.02, 0.1, 0.3):
        e = 1j * np.sum(qn * np.exp(-kn * x)) / q0
        assert lw.flap_near_field(x, period, depth, hinge, n_modes=40) == pytest.approx(e, abs=1e-7)
    m1 = 4 * np.sinh(k * depth) * k * i0 / (np.sinh(2 * k * depth) + 2 * k * depth)
    assert m1 == pytest.approx(lw.flap_height_to_stroke(k * depth, hinge / depth), rel=1e-7)


# --- the front of a ramped wave train (8.20) -------------------------------------------

def test_a_ramped_train_at_the_paddle_is_the_ramped_motion_times_the_transfer_function():
    """At x = 0 in deep water (d = 5 m, T = 1 s: the piston's transfer function 2 over the
    band round the wave's frequency) the wave is the paddle's own ramped sinusoid (8.6): to
    2e-4 after the ramp, to 5e-3 during it (the ramp's low-frequency sidebands see a
    transfer function below 2)."""
    t = np.arange(0.0, 20.0, 1.0 / 32)
    eta = lw.ramped_front(0.0, t, 1.0, 5.0, 2.0)
    tau = np.clip(t / 2.0, 0.0, 1.0)
    error = np.abs(eta - tau * tau * (3 - 2 * tau) * np.sin(2 * np.pi * t))
    assert np.max(error[t >= 4.0]) < 2e-4 and np.max(error) < 5e-3


@pytest.mark.parametrize("paddle", ["piston", "flap"])
def test_a_ramped_front_travels_at_the_group_speed_and_settles_to_the_progressive_wave(paddle):
    """Down the tank the front's half height passes at the ramp's middle plus x / Cg (within a
    period: the group speed of (8.1)), and once settled the train is sin(omega t - k x) of
    unit amplitude four periods after the settling time (within 1 %)."""
    x, T, ramp = 5.0, 1.0, 2.0
    t = np.arange(0.0, 40.0, T / 64)
    eta = lw.ramped_front(x, t, T, D, ramp, paddle=paddle)
    per = 64
    amp = np.array([np.abs(np.dot(eta[i:i + per], np.exp(-2j * np.pi * np.arange(per) / per))) * 2 / per
                    for i in range(0, len(t) - per, per // 4)])
    half = t[np.argmax(amp > 0.5) * (per // 4) + per // 2]
    assert half == pytest.approx(ramp / 2 + x / lw.group_speed(T, D), abs=T)
    settled = lw.front_settled_time(x, T, D, ramp, tolerance=0.005, paddle=paddle)
    assert settled > ramp + x / lw.group_speed(T, D)  # the front's tail lags its middle
    late = t >= settled + 4 * T
    k = lw.wavenumber(T, D)
    assert np.max(np.abs(eta[late] - np.sin(2 * np.pi * t[late] / T - k * x))) < 0.01


def test_the_front_settles_later_the_farther_it_travels_and_overshoots_on_its_way():
    """A dispersive front spreads as it travels (its settling time grows faster than x / Cg
    alone would give) and overshoots the steady height by more than 5 % before it settles."""
    times = [lw.front_settled_time(x, 1.0, D, 2.0) for x in (2.0, 5.0, 10.0)]
    assert times[0] < times[1] < times[2]
    cg = lw.group_speed(1.0, D)
    assert times[2] - 10.0 / cg > times[0] - 2.0 / cg
    t = np.arange(0.0, 30.0, 1.0 / 64)
    assert np.max(np.abs(lw.ramped_front(10.0, t, 1.0, D, 2.0))) > 1.05
