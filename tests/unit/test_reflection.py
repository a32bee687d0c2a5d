"""Unit tests of sphtank.analysis.harmonics and sphtank.analysis.reflection (method.md section 9)."""

from pathlib import Path

import numpy as np
import pytest

from sphtank.analysis.harmonics import harmonic
from sphtank.analysis.reflection import energy_fluxes, goda_suzuki, mansard_funke, spacing_warning
from sphtank.theory.linear_waves import wavenumber

from sphtank.reproduction import paper_tables

PAPER = Path(str(paper_tables.path("table4_floating_immersion"))).parent
T, D = 1.0, 0.6
K = wavenumber(T, D)
L = 2 * np.pi / K
W = 2 * np.pi / T
DT = 0.01
TIME = np.arange(0.0, 20.0, DT)

A_I, A_R = 0.04, 0.012
EPS_I, EPS_R = 0.7, -1.9


def standing_pattern(x, t=TIME, a_i=A_I, a_r=A_R, eps_i=EPS_I, eps_r=EPS_R, mean=0.003, a2=0.004):
    """Incident + reflected linear wave (method.md 9 model) plus a set-up and a bound-like second harmonic."""
    return (a_i * np.cos(K * x - W * t + eps_i) + a_r * np.cos(K * x + W * t + eps_r)
            + mean + a2 * np.cos(2 * (K * x - W * t) + 0.4))


# --- harmonic fit --------------------------------------------------------------------

def test_harmonic_recovers_two_harmonics_exactly():
    eta = 0.01 + 0.03 * np.cos(W * TIME - 1.1) + 0.007 * np.cos(2 * W * TIME - (-2.5))
    fit = harmonic(TIME, eta, T, window=(3.0, 15.55), n_harmonics=2)
    np.testing.assert_allclose(fit.amplitude, [0.03, 0.007], atol=1e-9)
    np.testing.assert_allclose(fit.phase, [1.1, -2.5], atol=1e-9)
    assert fit.mean == pytest.approx(0.01, abs=1e-9)
    # Window trimmed to whole periods: start kept, end moved back to 3 + 12 T.
    assert fit.n_periods == 12
    assert fit.window == pytest.approx((3.0, 15.0))
    assert fit.n_samples == 1200
    assert fit.residual_rms < 1e-12
    assert fit.n_dropped == 0


def test_harmonic_drops_nan_and_reports_them():
    eta = 0.02 * np.cos(W * TIME - 0.3)
    eta[[400, 401, 777, 1500]] = np.nan  # 1500 is outside the window
    fit = harmonic(TIME, eta, T, window=(2.0, 12.0))
    assert fit.n_dropped == 3
    assert fit.n_samples == 1000 - 3
    assert fit.amplitude[0] == pytest.approx(0.02, abs=1e-12)
    assert fit.phase[0] == pytest.approx(0.3, abs=1e-10)


def test_harmonic_rejects_short_windows_and_sparse_samples():
    eta = np.cos(W * TIME)
    with pytest.raises(ValueError, match="one whole period"):
        harmonic(TIME, eta, T, window=(2.0, 2.9))
    with pytest.raises(ValueError, match="too few samples"):
        t = np.arange(0.0, 10.0, 0.3)  # 3.3 samples per period cannot resolve the 2nd harmonic
        harmonic(t, np.cos(W * t), T, n_harmonics=2)
    eta_nan = eta.copy()
    eta_nan[200:300] = np.nan
    with pytest.raises(ValueError, match="too few samples"):
        harmonic(TIME, eta_nan, T, window=(2.0, 3.0))


def test_harmonic_sign_matches_numpy_fft_pitfall():
    # method.md 9: numpy's FFT uses exp(-i w t), so A = 2 Re(X_k)/N and B = -2 Im(X_k)/N.
    eta = 0.02 * np.cos(W * TIME) + 0.013 * np.sin(W * TIME)
    n_per = 10
    seg = eta[: int(round(n_per * T / DT))]
    spec = np.fft.rfft(seg)
    fit = harmonic(TIME, eta, T, window=(0.0, n_per * T))
    assert fit.cos_coef[0] == pytest.approx(2 * spec[n_per].real / seg.size, abs=1e-12)
    assert fit.sin_coef[0] == pytest.approx(-2 * spec[n_per].imag / seg.size, abs=1e-12)
    assert fit.sin_coef[0] == pytest.approx(0.013, abs=1e-12)


# --- separation ------------------------------------------------------------------------

def test_goda_suzuki_recovers_synthetic_waves():
    x1 = 1.3
    x2 = x1 + 0.25 * L
    res = goda_suzuki(TIME, standing_pattern(x1), standing_pattern(x2), x1, x2, T, D, window=(5.0, 15.3))
    assert res.incident_amplitude == pytest.approx(A_I, abs=1e-6)
    assert res.reflected_amplitude == pytest.approx(A_R, abs=1e-6)
    assert res.reflection_coefficient == pytest.approx(A_R / A_I, abs=1e-6)
    assert res.incident_height == pytest.approx(2 * A_I, abs=2e-6)
    assert res.incident_phase == pytest.approx(EPS_I, abs=1e-6)
    assert res.reflected_phase == pytest.approx(EPS_R, abs=1e-6)
    assert res.spacing_ratio == pytest.approx(0.25)
    assert res.warning == ""


def test_goda_suzuki_gauge_order_does_not_matter():
    x1, x2 = 0.4, 0.4 + 0.3 * L
    a = goda_suzuki(TIME, standing_pattern(x1), standing_pattern(x2), x1, x2, T, D, window=(5.0, 15.0))
    b = goda_suzuki(TIME, standing_pattern(x2), standing_pattern(x1), x2, x1, T, D, window=(5.0, 15.0))
    assert a.incident_amplitude == pytest.approx(b.incident_amplitude, abs=1e-12)
    assert a.reflected_amplitude == pytest.approx(b.reflected_amplitude, abs=1e-12)
    assert a.incident_phase == pytest.approx(b.incident_phase, abs=1e-10)


def test_mansard_funke_recovers_synthetic_waves():
    xs = np.array([0.0, 0.2, 0.45]) * L + 0.8
    res = mansard_funke(TIME, [standing_pattern(x) for x in xs], xs, T, D, window=(5.0, 15.0))
    assert res.incident_amplitude == pytest.approx(A_I, abs=1e-6)
    assert res.reflected_amplitude == pytest.approx(A_R, abs=1e-6)
    assert res.incident_phase == pytest.approx(EPS_I, abs=1e-6)
    assert res.reflected_phase == pytest.approx(EPS_R, abs=1e-6)
    assert res.residual < 1e-10
    np.testing.assert_allclose(res.spacing_ratio, [0.2, 0.45, 0.25], atol=1e-12)


def test_mansard_funke_with_paper_gauges_and_a_third_gauge():
    # Parameter study: W1, W2 at 1.27 L and 0.78 L seaward of the body (spacing 0.49 L),
    # plus an extra gauge 0.2 L landward of W1.  The pair W1-W2 is flagged, but the
    # three-gauge least squares stays well conditioned and exact.
    x_face = 6.0
    xs = np.array([x_face - 1.27 * L, x_face - 1.27 * L + 0.2 * L, x_face - 0.78 * L])
    res = mansard_funke(TIME, [standing_pattern(x) for x in xs], xs, T, D, window=(5.0, 15.0))
    assert "gauges 1-3" in res.warning and "singular" in res.warning
    assert "ill-conditioned" not in res.warning
    assert res.incident_amplitude == pytest.approx(A_I, abs=1e-6)
    assert res.reflected_amplitude == pytest.approx(A_R, abs=1e-6)


def test_mansard_funke_clean_layout_has_no_warning():
    xs = np.array([0.0, 0.12, 0.3]) * L
    res = mansard_funke(TIME, [standing_pattern(x) for x in xs], xs, T, D)
    assert res.warning == ""
    assert res.condition_number < 6.31


def test_mansard_funke_flags_ill_conditioned_layout():
    # Every pair within 0.02 L of a multiple of L/2: cond = 1/tan(pi 0.02) ~ 16.
    xs = np.array([0.0, 0.48, 0.98]) * L
    res = mansard_funke(TIME, [standing_pattern(x) for x in xs], xs, T, D)
    assert "ill-conditioned" in res.warning
    assert res.condition_number > 6.31
    with pytest.raises(ValueError, match="singular"):
        xs = np.array([0.0, 0.5, 1.0]) * L
        mansard_funke(TIME, [standing_pattern(x) for x in xs], xs, T, D)


def test_spacing_warning():
    assert spacing_warning(0.25 * L, L) == ""
    w = spacing_warning(0.49 * L, L)  # the paper's W1-W2 spacing
    assert "singular" in w and "outside" in w
    assert spacing_warning(-0.49 * L, L) == w
    assert "singular" in spacing_warning(1.02 * L, L)  # near n = 2
    assert "outside" in spacing_warning(0.03 * L, L)
    assert spacing_warning(0.45 * L, L) == ""  # the edge itself is accepted


def test_goda_suzuki_warns_at_paper_spacing():
    x1 = 0.3
    x2 = x1 + 0.49 * L
    res = goda_suzuki(TIME, standing_pattern(x1), standing_pattern(x2), x1, x2, T, D, window=(5.0, 15.0))
    assert "singular" in res.warning
    # Noise-free data are still separated exactly; the warning is about error amplification.
    assert res.incident_amplitude == pytest.approx(A_I, abs=1e-6)


# --- energy flux, Tables 4 and 5 -------------------------------------------------------

def _tables():
    t4 = np.genfromtxt(PAPER / "table4_floating_immersion.csv", delimiter=",", names=True)
    t5 = np.genfromtxt(PAPER / "table5_energy_flux.csv", delimiter=",", names=True)
    np.testing.assert_array_equal(t4["d1_cm"], t5["d1_cm"])
    return t4, t5


def test_energy_flux_definition():
    e = energy_fluxes(8.0, 4.0, 3.0, 2.0, T, D)
    assert e.incident == 1.0
    assert e.reflected == pytest.approx(0.25)
    assert e.transmitted == pytest.approx((3 / 8) ** 2 + e.cg_ratio * (2 / 8) ** 2)
    assert e.loss == pytest.approx(1 - e.reflected - e.transmitted)
    assert e.cg_ratio == pytest.approx(0.473, abs=1e-3)


def test_table5_from_table4_with_nominal_incident_height():
    # The paper does not give the separated incident height Hi used for Table 5.
    # With the nominal Hi = 8 cm the balance is only approximate: Er and Et agree with
    # Table 5 within 0.06 (largest misses 0.053 and 0.022, both at d1 = -2 cm).
    # Eloss = 1 - Er - Et accumulates both misses: 0.074 at d1 = -2 cm (0.032 or less
    # elsewhere), so its tolerance is 0.08.  The next test shows that a per-row Hi of
    # 7.5-8.2 cm closes the table to its printed precision.
    t4, t5 = _tables()
    e = energy_fluxes(8.0, t4["Hr_cm"], t4["Ht1_cm"], t4["Ht2_cm"], T, D)
    np.testing.assert_allclose(e.reflected, t5["E_reflected"], atol=0.06)
    np.testing.assert_allclose(e.transmitted, t5["E_transmitted"], atol=0.06)
    np.testing.assert_allclose(e.loss, t5["E_loss"], atol=0.08)
    rows_not_minus2 = t4["d1_cm"] != -2
    np.testing.assert_allclose(e.loss[rows_not_minus2], t5["E_loss"][rows_not_minus2], atol=0.04)
    # Table 4's Ct1 is Ht1 / H with the nominal H = 8 cm (printed to 0.01: half-unit tolerance).
    np.testing.assert_allclose(t4["Ht1_cm"] / 8.0, t4["Ct1"], atol=0.005 + 1e-12)


def test_table5_from_table4_with_inferred_incident_height():
    # Invert Er = (Hr/Hi)^2 for each row's Hi; the paper says Hi is "about 7.5-8.1 cm".
    # Et and Eloss are then independent checks of the Cg-weighted flux definition;
    # tolerance 0.01 = the rounding of two-decimal table entries (Hi inherits the
    # rounding of Er, and row d1 = 5 cm of Table 5 sums to 0.99, not 1).
    t4, t5 = _tables()
    hi = t4["Hr_cm"] / np.sqrt(t5["E_reflected"])
    assert hi.min() > 7.5 and hi.max() < 8.2
    e = energy_fluxes(hi, t4["Hr_cm"], t4["Ht1_cm"], t4["Ht2_cm"], T, D)
    np.testing.assert_allclose(e.transmitted, t5["E_transmitted"], atol=0.01)
    np.testing.assert_allclose(e.loss, t5["E_loss"], atol=0.01)


# --- separation with decay --------------------------------------------------------------

def _decaying_pattern(x, delta, x_face, a_i_face, a_r_face):
    """Incident and reflected waves that each lose amplitude along their path (1/m)."""
    a_i = a_i_face * np.exp(-delta * (x - x_face))   # larger upstream of the face
    a_r = a_r_face * np.exp(-delta * (x_face - x))   # smaller upstream of the face
    return a_i * np.cos(K * x - W * TIME + EPS_I) + a_r * np.cos(K * x + W * TIME + EPS_R)


def test_decaying_separation_recovers_the_decay_and_the_reflection_at_the_face():
    from sphtank.analysis.reflection import decaying_separation

    xs = [1.0, 1.385, 1.7]              # the fixed-box case's U1-U3
    x_face, delta = 2.2, 0.045          # 4.5 %/m, as the dx = 0.02 tank measures
    etas = [_decaying_pattern(x, delta, x_face, 0.02, 0.0188) for x in xs]
    sep = decaying_separation(TIME, etas, xs, T, D, x_ref=x_face, window=(5.0, 15.0))
    assert sep.decay == pytest.approx(delta, abs=1e-6)
    assert sep.reflection_coefficient == pytest.approx(0.94, abs=1e-6)
    assert sep.residual < 1e-9 < sep.residual_no_decay
    # without the decay the same gauges report a smaller reflection
    assert mansard_funke(TIME, etas, xs, T, D, window=(5.0, 15.0)).reflection_coefficient < 0.90


def test_decaying_separation_with_no_decay_is_mansard_funke():
    from sphtank.analysis.reflection import decaying_separation

    xs = [1.0, 1.385, 1.7]
    etas = [standing_pattern(x, mean=0.0, a2=0.0) for x in xs]
    sep = decaying_separation(TIME, etas, xs, T, D, x_ref=2.2, window=(5.0, 15.0))
    assert sep.decay < 1e-6
    assert sep.reflection_coefficient == pytest.approx(A_R / A_I, abs=1e-6)


def test_trough_period_of_a_damped_cosine_is_its_period():
    from sphtank.analysis.harmonics import trough_period

    t = np.arange(0.0, 3.0, 0.01)
    y = np.exp(-0.3 * t) * np.cos(2 * np.pi * t / 0.937)
    # damping moves each trough by atan(zeta)-order amounts equally: the spacing stays T
    assert trough_period(t, y, t_min=0.2) == pytest.approx(0.937, abs=2e-3)
    assert np.isnan(trough_period(t[:50], y[:50]))
