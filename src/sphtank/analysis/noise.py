"""Noise in a run's raw signals: what is not the wave.

A regular-wave run's line tensions, probe pressures and paddle motion should be the
wave's harmonics plus little else.  Weakly compressible SPH adds acoustic ringing: the
water column's vertical modes f_n = (2n - 1) c0 / (4 d) (10.1 Hz for the first at
c0 = 10 sqrt(g d), d = 0.6 m; method.md 8.14), particle noise, and a moored body's
vibration on its stiff lines.  The measures here judge raw signals, never only a
harmonic fit that hides the noise:

- noise_ratio: the rms of the signal minus its mean and harmonics 1-3, over the first
  harmonic's amplitude (the probe noise ratio of the numerics issue);
- high_share: the share of the variance (mean removed) above a multiple of the wave
  frequency;
- strongest_line: the frequency of the residual's strongest spectral line (what is left
  after the harmonics 0-3) and its share of the residual's variance: where the noise of a
  noise ratio comes from (an acoustic mode is one narrow line; the wave's slow
  modulation sits within a bin or two of the harmonics);
- spectra: the amplitude spectra of a run's tensions, probe pressures and paddle
  velocity over a window, with the acoustic frequencies as a coordinate;
- field_pressure_noise: the rms of the fluid particles' pressure about a field smooth in
  space and in time (the checkerboard of a pressure snapshot, Fig. 16).

Units: t in s, signals in their own unit (N/m, Pa, m/s), frequencies in Hz.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from sphtank.analysis.harmonics import harmonic

__all__ = ["acoustic_frequencies", "noise_ratio", "strongest_line", "high_share", "spectra", "field_pressure_noise"]


def acoustic_frequencies(c0, depth, n_modes=3):
    """The water column's vertical acoustic modes f_n = (2n - 1) c0 / (4 d), n = 1..n_modes
    (Hz): a rigid bed and a free surface, the quarter-wave resonator of a weakly
    compressible column."""
    n = np.arange(1, n_modes + 1)
    return (2 * n - 1) * float(c0) / (4.0 * float(depth))


def _finite(t, x, window):
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    sel = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9) & np.isfinite(x)
    return t[sel], x[sel]


def noise_ratio(t, x, period, window, n_harmonics=3):
    """rms(x - mean - harmonics 1..n_harmonics) / first-harmonic amplitude over the window's
    whole periods (harmonics.harmonic's trimming): 0 for a clean periodic signal.  NaN for
    a signal without a first harmonic (dry probe, constant series)."""
    fit = harmonic(t, x, period, window=window, n_harmonics=n_harmonics)
    a1 = float(fit.amplitude[0])
    return fit.residual_rms / a1 if a1 > 0.0 else float("nan")


def strongest_line(t, x, period, window, n_harmonics=3, half_width=0.5):
    """(f_line, share): the frequency (Hz) of the largest bin of the residual's periodogram
    (x minus its mean and harmonics 1..n_harmonics over the window's whole periods, as
    noise_ratio) and the share of the residual's variance within +-half_width Hz of it.
    A narrow line, such as an acoustic mode of the weakly compressible fluid, gives a share
    near 1; broadband noise a share near 2 half_width / (the Nyquist frequency).  NaN, NaN
    for a residual of zero or fewer than 8 samples."""
    fit = harmonic(t, x, period, window=window, n_harmonics=n_harmonics)
    ts, xs = _finite(t, x, fit.window)
    keep = ts < fit.window[1] - 1e-9
    ts, xs = ts[keep], xs[keep]
    if ts.size < 8:
        return float("nan"), float("nan")
    residual = xs - fit.evaluate(ts)
    power = np.abs(np.fft.rfft(residual)) ** 2
    f = np.fft.rfftfreq(residual.size, float(np.median(np.diff(ts))))
    total = power[1:].sum()
    if not total > 0.0:
        return float("nan"), float("nan")
    k = 1 + int(np.argmax(power[1:]))
    near = np.abs(f - f[k]) <= half_width + 1e-12
    return float(f[k]), float(power[near].sum() / total)


def high_share(t, x, period, window, above=3.0):
    """The share of the variance of x (mean removed) above `above` times the wave
    frequency 1 / period, from the periodogram of the window's uniformly spaced samples
    over its whole periods.
    Samples are taken as they were written (a point sample at each output time): noise
    above the Nyquist frequency folds into the band and counts as noise."""
    ts, xs = _finite(t, x, window)
    if ts.size < 4:
        return float("nan")
    dt = float(np.median(np.diff(ts)))
    # whole periods only, so that the wave's harmonics fall on bins and leak nothing
    n = int(round(np.floor((ts[-1] + dt - ts[0]) / period + 1e-9) * period / dt))
    if n < 4:
        return float("nan")
    xs = xs[:n] - xs[:n].mean()
    power = np.abs(np.fft.rfft(xs)) ** 2
    f = np.fft.rfftfreq(xs.size, dt)
    total = power[1:].sum()
    # strictly above: the bin of the harmonic `above` itself is the wave's (half a bin of margin)
    band = f > above / period + 0.5 / (xs.size * dt)
    return float(power[band].sum() / total) if total > 0.0 else float("nan")


def _amplitude(t, x, window, n_freq):
    """One-sided amplitude spectrum (a sinusoid on a bin gives its amplitude) of the
    window's samples, mean removed; NaN where the window holds non-finite samples."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    sel = (t >= window[0] - 1e-9) & (t < window[1] - 1e-9)
    xs = x[sel]
    if xs.size != 2 * (n_freq - 1) or not np.all(np.isfinite(xs)):
        return np.full(n_freq, np.nan)
    spec = 2.0 * np.abs(np.fft.rfft(xs - xs.mean())) / xs.size
    spec[-1] /= 2.0
    return spec


def spectra(run: xr.Dataset, period: float, depth: float, window, c0=None) -> xr.Dataset:
    """Amplitude spectra and noise measures of a run's raw signals over a window (s).

    The window is trimmed to a whole number of periods with an even number of samples, so
    that the wave's harmonics fall on bins.  Variables (those the run has):
    tension_spectrum (line, frequency), pressure_spectrum (probe, frequency),
    paddle_velocity_spectrum (frequency); per series the noise measures tension_noise_rms,
    tension_high_share (line), pressure_noise_ratio,
    pressure_high_share (probe), paddle_velocity_high_share; and the coordinate
    acoustic_frequency (mode) from c0 (the run's c0_m_s attribute when not given)."""
    t = run.time.values
    dt = float(np.median(np.diff(t)))
    n_periods = int(np.floor((min(window[1], t[-1] + dt) - window[0]) / period + 1e-9))
    if n_periods < 1:
        raise ValueError(f"window {window!r}: holds less than one period of {period:g} s of the record")
    n = int(round(n_periods * period / dt)) // 2 * 2
    win = (float(window[0]), float(window[0]) + n * dt)
    n_freq = n // 2 + 1
    freq = np.arange(n_freq) / (n * dt)
    c0 = float(run.attrs["c0_m_s"]) if c0 is None else float(c0)
    out = xr.Dataset(coords={
        "frequency": ("frequency", freq, {"units": "Hz", "long_name": "frequency"}),
        "acoustic_frequency": ("mode", acoustic_frequencies(c0, depth),
                               {"units": "Hz", "long_name": "vertical acoustic modes of the water column, "
                                "(2n - 1) c0 / (4 d)"}),
    })
    out.attrs.update(spectrum_window_start_s=win[0], spectrum_window_end_s=win[1], wave_period_s=float(period))
    if "line_tension" in run and run.sizes.get("line", 0):
        out = _signal_measures(out, run, "line", "line_tension", "tension", "N m-1", "line tension", t, win, n_freq,
                               period, ("tension_noise_rms", _residual_rms, "N m-1",
                                        "rms of the tension minus its mean and harmonics 1-3"))
    if run.sizes.get("probe", 0):
        out = _signal_measures(out, run, "probe", "pressure", "pressure", "Pa", "probe pressure", t, win, n_freq,
                               period, ("pressure_noise_ratio", _safe_noise_ratio, "1",
                                        "rms of the pressure minus harmonics 0-3, over the first-harmonic amplitude"))
    if "paddle_velocity" in run:
        u = run.paddle_velocity.values
        out["paddle_velocity_spectrum"] = ("frequency", _amplitude(t, u, win, n_freq),
                                           {"units": str(run.paddle_velocity.attrs.get("units", "m s-1")),
                                            "long_name": "amplitude spectrum of the paddle velocity"})
        out["paddle_velocity_high_share"] = ((), high_share(t, u, period, win),
                                             {"units": "1", "long_name": "share of the paddle velocity variance "
                                              "above 3 wave frequencies"})
    return out


def _signal_measures(out, run, dim, variable, prefix, unit, what, t, win, n_freq, period, noise):
    """The amplitude spectrum, a noise measure and the high-frequency share of each series
    of run[variable] along dim (a line, a probe); noise = (name, function, unit, long name)."""
    names = [str(v) for v in run[dim].values]
    series = [run[variable].sel({dim: n}).values for n in names]
    out = out.assign_coords({dim: names})
    out[f"{prefix}_spectrum"] = ((dim, "frequency"), np.array([_amplitude(t, x, win, n_freq) for x in series]),
                                 {"units": unit, "long_name": f"amplitude spectrum of the {what}"})
    name, measure, noise_unit, long_name = noise
    out[name] = (dim, [measure(t, x, period, win) for x in series], {"units": noise_unit, "long_name": long_name})
    out[f"{prefix}_high_share"] = (dim, [high_share(t, x, period, win) for x in series],
                                   {"units": "1", "long_name": f"share of the {prefix} variance above 3 wave "
                                    "frequencies"})
    return out


def _residual_rms(t, x, period, window):
    try:
        return harmonic(t, x, period, window=window, n_harmonics=3).residual_rms
    except ValueError:
        return float("nan")


def _safe_noise_ratio(t, x, period, window):
    try:
        return noise_ratio(t, x, period, window)
    except ValueError:
        return float("nan")


def analyse(run: xr.Dataset, period: float, depth: float, window) -> xr.Dataset:
    """A run's noise analysis (spectra) with the run's provenance and the analysis' commit
    as attributes: the analysis.nc of a case that is not a study case."""
    from sphtank.provenance import git_commit, run_provenance

    t = run.time.values
    end = float(t[-1])
    window = (float(window[0]), min(float(window[1]), end))
    note = ""
    if window[1] - window[0] < period - 1e-9:  # a short run (the smoke profile): its last period
        window = (max(float(t[0]), end - period), end)
        note = (f"the run ends at {end:g} s, before the window's start plus one period: "
                f"the spectra are of its last period, {window[0]:g}-{window[1]:g} s")
    if window[1] - window[0] < period - 1e-9:
        out = xr.Dataset()
        note = f"the run ({end:g} s) is shorter than one wave period: no spectra"
    else:
        out = spectra(run, period, depth, window)
    if note:
        out.attrs["note"] = note
    out.attrs.update({k: run.attrs[k] for k in ("case", "dx_m") if k in run.attrs})
    out.attrs.update(run_provenance(run.attrs))
    commit, dirty = git_commit()
    out.attrs["analysis_git_commit"] = commit + (" (dirty)" if dirty else "")
    return out


def field_pressure_noise(times, xs, ys, ps, period, depth, rho0, g, bin_size, window=None, min_count=4):
    """The particle noise of pressure snapshots (Pa): the rms over fluid particles and
    snapshots of p_i - rho0 g (d - y_i) - P(bin_i, t), where P is, in each square bin of
    side bin_size (m) on a fixed grid, the bin's mean dynamic pressure fitted in time by a
    mean and the first harmonic of the wave period over the snapshots.  The hydrostatic
    part is taken out first, so that a bin's own hydrostatic range (rho0 g bin_size) is not
    counted; what is left is what varies from particle to particle.  times (n_s,) s; xs,
    ys, ps: sequences of the fluid particles' arrays per snapshot (m, m, Pa); window:
    (x0, x1) m, the span measured (default all); bins with fewer than min_count particles
    in any snapshot (the surface, splashes) are left out.  Returns (rms Pa, particles
    counted over all snapshots)."""
    times = np.asarray(times, dtype=float)
    if times.size < 3:
        raise ValueError(f"field_pressure_noise: {times.size} snapshots; the fit in time needs at least 3")
    keys, dyn = [], []
    for x, y, p in zip(xs, ys, ps):
        x, y, p = (np.asarray(a, dtype=float) for a in (x, y, p))
        sel = np.isfinite(p)
        if window is not None:
            sel &= (x >= window[0]) & (x <= window[1])
        ix = np.floor(x[sel] / bin_size).astype(np.int64)
        iy = np.floor(y[sel] / bin_size).astype(np.int64)
        keys.append(ix * 1_000_003 + iy)
        dyn.append(p[sel] - rho0 * g * (depth - y[sel]))
    common = set(np.unique(keys[0]))
    for k in keys[1:]:
        common &= set(np.unique(k))
    common = np.array(sorted(common), dtype=np.int64)
    means = np.full((times.size, common.size), np.nan)
    for s, (k, d) in enumerate(zip(keys, dyn)):
        idx = np.searchsorted(common, k)
        ok = (idx < common.size) & (common[np.minimum(idx, common.size - 1)] == k)
        count = np.bincount(idx[ok], minlength=common.size)
        total = np.bincount(idx[ok], weights=d[ok], minlength=common.size)
        means[s] = np.where(count >= min_count, total / np.maximum(count, 1), np.nan)
    full = np.all(np.isfinite(means), axis=0)
    w = 2.0 * np.pi / period
    basis = np.column_stack([np.ones_like(times), np.cos(w * times), np.sin(w * times)])
    coef, *_ = np.linalg.lstsq(basis, np.where(np.isfinite(means), means, 0.0), rcond=None)
    smooth = basis @ coef  # (n_s, bins): the bins' fitted dynamic pressure at each snapshot
    sq, n = 0.0, 0
    for s, (k, d) in enumerate(zip(keys, dyn)):
        idx = np.searchsorted(common, k)
        ok = (idx < common.size) & (common[np.minimum(idx, common.size - 1)] == k)
        ok[ok] &= full[idx[ok]]
        r = d[ok] - smooth[s, idx[ok]]
        sq += float(np.sum(r * r))
        n += int(r.size)
    return (float(np.sqrt(sq / n)) if n else float("nan")), n
