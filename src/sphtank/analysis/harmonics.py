"""Least-squares harmonic analysis of a regular-wave record.

Units: t in s, eta in m (any unit works; amplitudes come back in the unit of
eta), phases in rad.  This replaces the DFT of method.md section 9 ("take A_j,
B_j by a DFT or least squares at sigma"): a least-squares fit over a whole
number of periods is identical to the DFT for uniformly sampled, gap-free data,
and stays correct when samples are missing (NaN) or unevenly spaced.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["HarmonicFit", "harmonic", "wave_fraction"]


@dataclass(frozen=True)
class HarmonicFit:
    """Result of harmonic().

    amplitude[n-1], phase[n-1]: amplitude A_n and phase phi_n (rad, in (-pi, pi])
        of harmonic n, with eta(t) ~ mean + sum_n A_n cos(n omega t - phi_n),
        t being the record's own time (not the time since the window start).
    cos_coef[n-1], sin_coef[n-1]: a_n = A_n cos phi_n and b_n = A_n sin phi_n, the
        coefficients of cos(n omega t) and sin(n omega t) (A_j, B_j of method.md 9).
    mean: the fitted constant.
    window: (t_start, t_end) actually used, t_end - t_start = n_periods * period.
    residual_rms: rms of eta - fit over the samples used.
    n_samples: samples used; n_dropped: NaN samples removed inside the window.
    """

    period: float
    amplitude: np.ndarray
    phase: np.ndarray
    cos_coef: np.ndarray
    sin_coef: np.ndarray
    mean: float
    window: tuple
    n_periods: int
    residual_rms: float
    n_samples: int
    n_dropped: int

    @property
    def height(self) -> np.ndarray:
        """Height 2 A_n of each harmonic."""
        return 2.0 * self.amplitude

    def evaluate(self, t) -> np.ndarray:
        """The fitted signal at times t."""
        t = np.asarray(t, dtype=float)
        omega = 2.0 * np.pi / self.period
        out = np.full(t.shape, self.mean)
        for n, (a, b) in enumerate(zip(self.cos_coef, self.sin_coef), start=1):
            out = out + a * np.cos(n * omega * t) + b * np.sin(n * omega * t)
        return out


def clip_to_record(t_first, t_last, dt, window):
    """The window (t0, t1), or the whole record, clipped to the record [t_first, t_last + dt]."""
    record = (t_first, t_last + dt)
    if window is None:
        return record
    t0, t1 = (float(v) for v in window)
    if not t1 > t0:
        raise ValueError(f"window end must be after its start (got {window!r})")
    return max(t0, record[0]), min(t1, record[1])


def _trimmed_window(t, period, window):
    """Whole-period window [t0, t0 + N T) inside the requested one (see harmonic)."""
    finite_t = t[np.isfinite(t)]
    if finite_t.size < 2:
        raise ValueError("the record has fewer than two valid time samples")
    dt = float(np.median(np.diff(np.sort(finite_t))))
    t0, t1 = clip_to_record(float(finite_t.min()), float(finite_t.max()), dt, window)
    n_periods = int(np.floor((t1 - t0) / period + 1e-9))
    if n_periods < 1:
        raise ValueError(
            f"the analysis window ({t0:.6g} s to {t1:.6g} s, within the record) holds "
            f"{(t1 - t0) / period:.3f} periods of {period:.6g} s; at least one whole period is needed"
        )
    return t0, t0 + n_periods * period, n_periods, dt


def harmonic(t, eta, period, window=None, n_harmonics=2):
    """Fit eta(t) ~ mean + sum_{n=1}^{N} (a_n cos(n w t) + b_n sin(n w t)), w = 2 pi / period.

    Implements the "least squares at sigma" option of method.md section 9 for the
    coefficients A_j = a_1, B_j = b_1 of (9.1)-(9.2), and the harmonic
    decomposition of the transmitted wave (Ht,1, Ht,2 of Table 4).

    Window trimming: the requested window (t0, t1) is first clipped to the record,
    which is taken to cover [t[0], t[-1] + dt] (dt the median sample spacing, so a
    record np.arange(0, 10, dt) covers 10 s); then its start t0 is kept and its end
    is moved back to t0 + N * period with N = floor((t1 - t0) / period), the
    largest whole number of periods that fits.  Samples with
    t0 <= t < t0 + N * period are used (half-open, so a sample exactly one period
    after another is not counted twice).  window=None uses the whole record.

    NaN values of eta inside the window are dropped and counted in n_dropped
    (samples whose time is not finite are ignored).  Raises ValueError when the window holds less than one period, when
    fewer than 2 N_h + 2 valid samples remain (one more than the 2 N_h + 1
    unknowns), or when the mean sampling rate cannot resolve the highest harmonic
    (fewer than 2 n_harmonics + 1 samples per period).

    Phase convention: eta ~ mean + sum_n A_n cos(n w t - phi_n), t the absolute
    time of the record, so a_n = A_n cos phi_n, b_n = A_n sin phi_n and
    phi_n = atan2(b_n, a_n).
    """
    t = np.asarray(t, dtype=float).ravel()
    eta = np.asarray(eta, dtype=float).ravel()
    if t.shape != eta.shape:
        raise ValueError(f"t and eta must have the same length ({t.size} != {eta.size})")
    period = float(period)
    if not period > 0:
        raise ValueError("period must be positive")
    n_harmonics = int(n_harmonics)
    if n_harmonics < 1:
        raise ValueError("n_harmonics must be at least 1")

    t0, t_end, n_periods, _ = _trimmed_window(t, period, window)
    tol = 1e-9 * period
    with np.errstate(invalid="ignore"):
        in_window = (t >= t0 - tol) & (t < t_end - tol)
    valid = in_window & np.isfinite(eta)
    n_dropped = int(np.count_nonzero(in_window & ~np.isfinite(eta)))
    ts, ys = t[valid], eta[valid]
    n_unknowns = 2 * n_harmonics + 1
    if ts.size < n_unknowns + 1:
        raise ValueError(
            f"too few samples in the window: {ts.size} valid ({n_dropped} NaN dropped), "
            f"at least {n_unknowns + 1} needed for {n_harmonics} harmonics"
        )
    per_period = ts.size / n_periods
    if per_period < 2 * n_harmonics + 1:
        raise ValueError(
            f"too few samples per period ({per_period:.1f}) to resolve harmonic {n_harmonics}; "
            f"at least {2 * n_harmonics + 1} are needed"
        )

    omega = 2.0 * np.pi / period
    columns = [np.ones_like(ts)]
    for n in range(1, n_harmonics + 1):
        columns += [np.cos(n * omega * ts), np.sin(n * omega * ts)]
    design = np.column_stack(columns)
    coef, _, rank, _ = np.linalg.lstsq(design, ys, rcond=None)
    if rank < n_unknowns:
        raise ValueError("the samples in the window do not determine the harmonics (rank-deficient fit)")
    residual = ys - design @ coef
    a = coef[1::2].copy()
    b = coef[2::2].copy()
    return HarmonicFit(
        period=period,
        amplitude=np.hypot(a, b),
        phase=np.arctan2(b, a),
        cos_coef=a,
        sin_coef=b,
        mean=float(coef[0]),
        window=(t0, t_end),
        n_periods=n_periods,
        residual_rms=float(np.sqrt(np.mean(residual**2))),
        n_samples=int(ts.size),
        n_dropped=n_dropped,
    )


def wave_fraction(t, x, period, window=None, n_harmonics=3):
    """The share of the variance of x over the window's whole periods (harmonic's trimming)
    that its first n_harmonics harmonics carry: sum_n A_n^2 / 2 over the variance of the
    samples fitted, 1 for a series that is periodic up to that harmonic.  Returns
    (fraction, fit); the fraction is NaN for a constant series."""
    fit = harmonic(t, x, period, window=window, n_harmonics=n_harmonics)
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    used = (t >= fit.window[0]) & (t < fit.window[1]) & np.isfinite(x)
    variance = float(np.var(x[used]))
    fraction = float(0.5 * np.sum(fit.amplitude ** 2) / variance) if variance > 0.0 else float("nan")
    return fraction, fit


def trough_period(t, y, t_min=0.0):
    """The time between the first two troughs of a decaying oscillation y(t) after t_min
    (s), each trough refined by a parabola through the minimum sample and its neighbours
    (uniform sampling).  NaN when fewer than two troughs are found."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    troughs = [i for i in range(1, len(y) - 1) if y[i] < y[i - 1] and y[i] <= y[i + 1] and t[i] > t_min]
    if len(troughs) < 2:
        return float("nan")
    times = []
    for i in troughs[:2]:
        a, b, c = y[i - 1], y[i], y[i + 1]
        times.append(t[i] + 0.5 * (t[1] - t[0]) * (a - c) / (a - 2 * b + c))
    return times[1] - times[0]
