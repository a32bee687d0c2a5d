"""The line-tension statistics of a study case (analysis.study.tension_statistics): what
each one reads from a series whose wave part, ringing and spikes are known."""
import numpy as np
import pytest

from sphtank.analysis.study import TENSION_STATISTICS, period_peaks, tension_statistics

T = 1.0  # wave period, s
DT = 0.01  # output interval, s
WINDOW = (8.0, 16.0)  # eight whole periods


def series(ringing=0.0, spike=0.0, spike_at=10.37):
    """Pretension 200 N/m, a wave response of 50 N/m at the first harmonic and 30 N/m at
    the second, optional ringing at 10 Hz (the body on its stiff lines) and one spike."""
    t = np.round(np.arange(0.0, 16.0 + 0.5 * DT, DT), 9)
    w = 2 * np.pi / T
    x = 200 + 50 * np.cos(w * t - 0.4) + 30 * np.sin(2 * w * t) + ringing * np.sin(2 * np.pi * 10.0 * t)
    x[np.argmin(abs(t - spike_at))] += spike
    return t, x


def test_wave_part_and_ringing_are_told_apart():
    t, x = series(ringing=20.0)
    s = tension_statistics(t, x, T, WINDOW)
    assert set(s) == set(TENSION_STATISTICS)
    # sampled at 100 Hz over whole periods, 10 Hz is orthogonal to harmonics 1-3: the fit is exact
    assert s["tension_amplitude_1"] == pytest.approx(50.0, rel=1e-9)
    assert s["tension_wave_fraction"] == pytest.approx((50**2 + 30**2) / (50**2 + 30**2 + 20**2), rel=1e-9)
    # the mean takes the window's end sample too (801 samples): off by at most 100 N/m / 801
    assert s["tension_mean"] == pytest.approx(200.0, abs=0.125)


def test_one_spike_moves_the_largest_sample_but_the_period_peaks_only_by_its_share():
    t, x = series()
    clean = tension_statistics(t, x, T, WINDOW)
    # the largest of 50 cos(wt - 0.4) + 30 sin(2wt) over a period, found on a fine grid
    phase = np.linspace(0, 2 * np.pi, 200001)
    peak = 200 + np.max(50 * np.cos(phase - 0.4) + 30 * np.sin(2 * phase))
    assert clean["tension_peak_mean"] == pytest.approx(peak, abs=0.2)  # 0.01 s samples of a 1 s wave
    spiked = tension_statistics(t, *series(spike=800.0)[1:], T, WINDOW)
    assert spiked["tension_max"] - clean["tension_max"] > 600.0
    # the spike's period peak rises to about 200 + 800: the mean of eight peaks by an eighth of that rise
    rise = (x[np.argmin(abs(t - 10.37))] + 800.0) - peak
    assert spiked["tension_peak_mean"] - clean["tension_peak_mean"] == pytest.approx(rise / 8, rel=0.01)


def test_period_peaks_are_one_per_whole_period_of_the_window():
    t, x = series()
    assert period_peaks(t, x, T, (8.0, 16.0)).size == 8
    assert period_peaks(t, x, T, (8.5, 16.0)).size == 7  # the part period at the end is left out
    x[(t >= 9.0) & (t < 10.0)] = np.nan  # a period without samples gives no peak
    assert period_peaks(t, x, T, (8.0, 16.0)).size == 7
