"""The noise measures and spectra of a run's raw signals (sphtank.analysis.noise) on
synthetic records whose wave and noise are known."""
import math

import numpy as np
import pytest
import xarray as xr

from sphtank.analysis import noise

T, D, C0 = 1.0, 0.6, 24.26


def _run(tension_noise=30.0, pressure_noise=20.0, f_noise=10.1, paddle_noise=0.0):
    t = np.round(np.arange(0.0, 20.0, 0.01), 10)
    w = 2 * math.pi / T
    wave = np.cos(w * t)
    tension = np.stack([125 + 40 * wave + tension_noise * np.sin(2 * math.pi * f_noise * t),
                        125 + 60 * np.cos(w * t + 1) + 5 * np.cos(2 * w * t)], axis=1)
    pressure = np.stack([300 * wave + pressure_noise * np.cos(2 * math.pi * f_noise * t + 0.3)], axis=1)
    paddle = 0.05 * np.cos(w * t) + paddle_noise * np.cos(2 * math.pi * 17.3 * t)
    return xr.Dataset(
        {"line_tension": (("time", "line"), tension), "pressure": (("time", "probe"), pressure),
         "paddle_velocity": ("time", paddle, {"units": "m s-1"})},
        coords={"time": t, "line": ["seaward", "leeward"], "probe": ["P5"]}, attrs={"c0_m_s": C0})


def test_acoustic_modes_are_the_quarter_wave_resonator_of_the_column():
    f = noise.acoustic_frequencies(C0, D)
    assert f[0] == pytest.approx(C0 / (4 * D)) and np.allclose(f / f[0], [1, 3, 5])
    assert f[0] == pytest.approx(10.1, abs=0.02)  # c0 = 10 sqrt(g d), d = 0.6 m


def test_the_strongest_line_finds_an_acoustic_mode_and_tells_a_line_from_broadband_noise():
    """A wave with harmonics 1-2 plus an 8.5 Hz line: the line's frequency within a bin and
    all the residual's variance near it; the same wave with white noise instead: a share of
    about 2 x 0.5 Hz over the 50 Hz band, not a line."""
    t = np.round(np.arange(0.0, 14.0, 0.01), 10)
    w = 2 * math.pi / T
    wave = 100 + 50 * np.cos(w * t - 0.4) + 8 * np.cos(2 * w * t)
    f, share = noise.strongest_line(t, wave + 7 * np.sin(2 * math.pi * 8.5 * t), T, (8.0, 14.0))
    assert f == pytest.approx(8.5, abs=1 / 6) and share > 0.99
    noisy = wave + np.random.default_rng(1).normal(0.0, 7.0, t.size)
    _, share = noise.strongest_line(t, noisy, T, (8.0, 14.0))
    assert 0.005 < share < 0.1


def test_noise_ratio_is_the_residual_over_the_first_harmonic():
    run = _run()
    t, p = run.time.values, run.pressure.sel(probe="P5").values
    # residual 20 cos(...) has rms 20 / sqrt(2); first harmonic 300
    assert noise.noise_ratio(t, p, T, (8.0, 20.0)) == pytest.approx(20 / math.sqrt(2) / 300, rel=1e-3)
    assert noise.noise_ratio(t, run.line_tension.sel(line="leeward").values, T, (8.0, 20.0)) < 1e-10


def test_high_share_counts_only_what_is_above_three_wave_frequencies():
    run = _run(paddle_noise=0.005)
    t, u = run.time.values, run.paddle_velocity.values
    # variances: wave 0.05^2 / 2, noise 0.005^2 / 2 at 17.3 Hz
    assert noise.high_share(t, u, T, (8.0, 20.0)) == pytest.approx(0.005**2 / (0.05**2 + 0.005**2), rel=1e-3)
    assert noise.high_share(t, _run().paddle_velocity.values, T, (8.0, 20.0)) < 1e-20


def test_spectra_show_the_noise_peak_at_its_amplitude_beside_the_acoustic_modes():
    ds = noise.spectra(_run(), T, D, (8.0, 20.0))
    assert ds.attrs["spectrum_window_start_s"] == 8.0 and ds.attrs["spectrum_window_end_s"] == pytest.approx(20.0)
    f = ds.frequency.values
    k = int(np.argmin(abs(f - 10.1)))
    # 10.1 Hz is not a bin of the 12 s window (bins 1/12 Hz apart): the peak bin holds most of it
    assert 0.8 * 30 < ds.tension_spectrum.sel(line="seaward").values[k - 1:k + 2].max() <= 30 + 1e-9
    assert ds.tension_spectrum.sel(line="seaward").values[int(np.argmin(abs(f - 1.0)))] == pytest.approx(40, rel=5e-3)  # leakage of the 10.1 Hz tone
    assert ds.tension_noise_rms.sel(line="leeward") == pytest.approx(0.0, abs=1e-9)
    assert ds.pressure_noise_ratio.sel(probe="P5") == pytest.approx(20 / math.sqrt(2) / 300, rel=2e-3)
    assert ds.acoustic_frequency.values[0] == pytest.approx(C0 / (4 * D))
    assert float(ds.paddle_velocity_high_share) < 1e-20


def test_a_run_shorter_than_the_window_is_analysed_over_its_last_period():
    run = _run().sel(time=slice(0.0, 1.19))
    ds = noise.analyse(run, T, D, (8.0, 20.0))
    assert "its last period" in ds.attrs["note"] and ds.attrs["spectrum_window_start_s"] == pytest.approx(0.19)
    ds = noise.analyse(run.sel(time=slice(0.0, 0.5)), T, D, (8.0, 20.0))
    assert "shorter than one wave period" in ds.attrs["note"] and not ds.data_vars
