"""Separation of incident and reflected regular waves, and the energy-flux balance.

Units: t in s, eta and x in m, period in s, depth in m; amplitudes and heights come
back in the unit of eta, phases in rad.  Equation numbers refer to
docs/method.md, section 9.

Wave model (method.md 9), x increasing away from the wavemaker:
    eta(x, t) = a_I cos(k x - sigma t + eps_I) + a_R cos(k x + sigma t + eps_R),
k linear from (8.1).  At each gauge the first harmonic is written
eta_j = A_j cos(sigma t) + B_j sin(sigma t), fitted by least squares over a whole
number of periods with sphtank.analysis.harmonics.harmonic (no FFT, hence no
sign pitfall: B_j is the coefficient of +sin(sigma t)).  In complex form
Z_j = A_j + i B_j = I exp(i k x_j) + R exp(-i k x_j), I = a_I exp(i eps_I),
R = a_R exp(-i eps_R).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from itertools import combinations

import numpy as np

from sphtank.analysis.harmonics import harmonic
from sphtank.theory.linear_waves import G, group_speed_ratio, wavenumber

__all__ = [
    "Separation",
    "EnergyFlux",
    "spacing_warning",
    "goda_suzuki",
    "mansard_funke",
    "separate_decaying",
    "first_harmonic_amplitudes",
    "energy_fluxes",
    "decaying_separation",
    "DecayingSeparation",
    "GODA_RANGE",
    "SINGULAR_MARGIN",
]

GODA_RANGE = (0.05, 0.45)
"""Goda & Suzuki's recommended range of gauge spacing over wavelength (9.4)."""

SINGULAR_MARGIN = 0.05
"""A spacing within this fraction of L of n L/2 (n >= 1) is reported as near-singular."""

# Condition number of the two-gauge system at the edge of (9.4), Dl/L = 0.05 or 0.45:
# cond = cot(pi Dl/L).  A Mansard-Funke system worse than this is reported.
_COND_LIMIT = 1.0 / np.tan(np.pi * GODA_RANGE[0])
_EDGE_TOL = 1e-9


@dataclass(frozen=True)
class Separation:
    """Result of goda_suzuki() or mansard_funke().

    incident_amplitude, reflected_amplitude: a_I, a_R (first harmonic);
    incident_height, reflected_height: 2 a_I, 2 a_R;
    reflection_coefficient: K_R = a_R / a_I (9.3);
    incident_phase, reflected_phase: eps_I, eps_R of the model in the module docstring;
    spacing_ratio: Dl/L of the pair (Goda-Suzuki) or a tuple over all gauge pairs
        (Mansard-Funke, in the order of itertools.combinations);
    warning: empty when the gauge layout is fine, otherwise the reasons;
    residual: rms over gauges of |Z_j - model_j| (0 for two gauges);
    condition_number: 2-norm condition number of the gauge matrix [exp(ikx_j), exp(-ikx_j)];
    fits: the per-gauge HarmonicFit (window, NaN count, ...).
    """

    method: str
    period: float
    depth: float
    wavenumber: float
    wavelength: float
    incident_amplitude: float
    reflected_amplitude: float
    incident_height: float
    reflected_height: float
    reflection_coefficient: float
    incident_phase: float
    reflected_phase: float
    spacing_ratio: object
    warning: str
    residual: float
    condition_number: float
    fits: tuple

    def as_dict(self) -> dict:
        """Plain-dict view without the per-gauge fits."""
        out = asdict(self)
        out.pop("fits")
        return out


def spacing_warning(dl, L) -> str:
    """Warning text for a two-gauge spacing dl (m) at wavelength L (m); '' when it is fine.

    Checks (9.4): the two-point method is singular at dl = n L/2 (sin k dl = 0), so
    a spacing within 0.05 L of n L/2 (n >= 1) is reported, and so is one outside
    Goda & Suzuki's range 0.05 < dl/L < 0.45.  The sign of dl is ignored; the range
    edges themselves (to 1e-9) are accepted.  The paper's W1-W2 spacing, 0.49 L,
    triggers both.
    """
    r = abs(float(dl)) / float(L)
    reasons = []
    n = max(1, int(np.rint(2.0 * r)))
    if abs(r - 0.5 * n) < SINGULAR_MARGIN - _EDGE_TOL:
        reasons.append(
            f"dl/L = {r:.3f} is within {SINGULAR_MARGIN:g} of n/2 = {0.5 * n:g} (n = {n}), where the "
            f"two-point separation is singular (sin k dl = {np.sin(2.0 * np.pi * r):+.3f})"
        )
    lo, hi = GODA_RANGE
    if r < lo - _EDGE_TOL or r > hi + _EDGE_TOL:
        reasons.append(f"dl/L = {r:.3f} is outside Goda & Suzuki's range {lo:g} < dl/L < {hi:g}")
    return "; ".join(reasons)


def _first_harmonics(t, etas, period, window, n_harmonics):
    fits = tuple(harmonic(t, eta, period, window=window, n_harmonics=n_harmonics) for eta in etas)
    z = np.array([f.cos_coef[0] + 1j * f.sin_coef[0] for f in fits])
    return fits, z


def first_harmonic_amplitudes(t, etas, period, window=None, n_harmonics=2) -> np.ndarray:
    """Z_j = A_j + i B_j of each series (the module's convention; see separate_decaying)."""
    return _first_harmonics(t, [np.asarray(e, dtype=float) for e in etas], period, window, n_harmonics)[1]


def _result(method, period, depth, k, incident, reflected, spacing, warning, residual, cond, fits):
    a_i, a_r = abs(incident), abs(reflected)
    return Separation(
        method=method,
        period=float(period),
        depth=float(depth),
        wavenumber=float(k),
        wavelength=float(2.0 * np.pi / k),
        incident_amplitude=float(a_i),
        reflected_amplitude=float(a_r),
        incident_height=float(2.0 * a_i),
        reflected_height=float(2.0 * a_r),
        reflection_coefficient=float(a_r / a_i) if a_i > 0 else float("nan"),
        incident_phase=float(np.angle(incident)),
        reflected_phase=float(-np.angle(reflected)),
        spacing_ratio=spacing,
        warning=warning,
        residual=float(residual),
        condition_number=float(cond),
        fits=fits,
    )


def goda_suzuki(t, eta1, eta2, x1, x2, period, depth, window=None, n_harmonics=2, g=G) -> Separation:
    """Two-point separation of Goda & Suzuki (1976), (9.1)-(9.3).

    eta1, eta2: records (m) at gauges x1, x2 (m) sharing the time base t (s).
    A_j, B_j come from a least-squares harmonic fit (n_harmonics harmonics, the
    fundamental used) over the whole-period part of `window` (see harmonic()).
    With Dl = x2 - x1:
      a_I = |(A2 - A1 cos kDl - B1 sin kDl) + i (B2 + A1 sin kDl - B1 cos kDl)| / (2 |sin kDl|)  (9.1)
      a_R = |(A2 - A1 cos kDl + B1 sin kDl) + i (B2 - A1 sin kDl - B1 cos kDl)| / (2 |sin kDl|)  (9.2)
    The phases follow from the same complex solution.  The result's warning
    carries spacing_warning(Dl, L) (9.4).
    """
    k = float(wavenumber(period, depth, g))
    L = 2.0 * np.pi / k
    fits, z = _first_harmonics(t, (eta1, eta2), period, window, n_harmonics)
    a1, b1 = z[0].real, z[0].imag
    a2, b2 = z[1].real, z[1].imag
    dl = float(x2) - float(x1)
    c, s = np.cos(k * dl), np.sin(k * dl)
    if s == 0.0:
        raise ValueError("gauge spacing is a multiple of L/2: the two-point separation is singular")
    denom = 2.0 * abs(s)
    a_i = np.hypot(a2 - a1 * c - b1 * s, b2 + a1 * s - b1 * c) / denom  # (9.1)
    a_r = np.hypot(a2 - a1 * c + b1 * s, b2 - a1 * s - b1 * c) / denom  # (9.2)
    # Complex amplitudes at x = 0 (their moduli equal (9.1), (9.2)).
    incident = (z[1] - z[0] * np.exp(-1j * k * dl)) / (2j * s) * np.exp(-1j * k * float(x1))
    reflected = (z[0] * np.exp(1j * k * dl) - z[1]) / (2j * s) * np.exp(1j * k * float(x1))
    incident = a_i * np.exp(1j * np.angle(incident))
    reflected = a_r * np.exp(1j * np.angle(reflected))
    # cond of [[e^{ikx1}, e^{-ikx1}], [e^{ikx2}, e^{-ikx2}]] = sqrt((1+|cos|)/(1-|cos|))
    cond = np.sqrt((1.0 + abs(c)) / (1.0 - abs(c))) if abs(c) < 1.0 else np.inf
    return _result("goda_suzuki", period, depth, k, incident, reflected, dl / L,
                   spacing_warning(dl, L), 0.0, cond, fits)


def mansard_funke(t, etas, xs, period, depth, window=None, n_harmonics=2, g=G) -> Separation:
    """Least-squares separation from three or more gauges (Mansard & Funke 1980).

    etas: sequence (or 2-D array, one row per gauge) of records (m) at positions
    xs (m), sharing the time base t (s).  Each record's first harmonic Z_j = A_j + i B_j
    is fitted as in goda_suzuki; then I and R minimise
    sum_j |I exp(i k x_j) + R exp(-i k x_j) - Z_j|^2, the frequency-domain least
    squares of Mansard & Funke (the extension of method.md 9 that section 9 names
    as the robust option).  The warning reports every gauge pair that fails
    spacing_warning (9.4), prefixed with the pair, and the whole layout when the
    least-squares system is worse conditioned than a two-gauge pair at the edge of
    (9.4) (condition number > cot(0.05 pi) = 6.31).  A pair warning alone does not
    make the estimate unreliable when the other pairs are well spaced.
    """
    xs = np.asarray(xs, dtype=float).ravel()
    etas = [np.asarray(e, dtype=float) for e in etas]
    if len(etas) != xs.size:
        raise ValueError(f"{len(etas)} records but {xs.size} gauge positions")
    if xs.size < 3:
        raise ValueError("Mansard-Funke needs at least three gauges; use goda_suzuki for two")
    k = float(wavenumber(period, depth, g))
    L = 2.0 * np.pi / k
    fits, z = _first_harmonics(t, etas, period, window, n_harmonics)
    m = np.column_stack([np.exp(1j * k * xs), np.exp(-1j * k * xs)])
    sol, _, rank, sv = np.linalg.lstsq(m, z, rcond=None)
    cond = float(sv[0] / sv[-1]) if sv[-1] > 0 else np.inf
    if rank < 2:
        raise ValueError("all gauge spacings are multiples of L/2: the separation is singular")
    residual = float(np.sqrt(np.mean(np.abs(m @ sol - z) ** 2)))
    spacings, reasons = [], []
    for i, j in combinations(range(xs.size), 2):
        dl = xs[j] - xs[i]
        spacings.append(float(dl / L))
        w = spacing_warning(dl, L)
        if w:
            reasons.append(f"gauges {i + 1}-{j + 1}: {w}")
    if cond > _COND_LIMIT * (1.0 + _EDGE_TOL):
        reasons.insert(
            0,
            f"the gauge layout is ill-conditioned (condition number {cond:.2f} > {_COND_LIMIT:.2f}, "
            "the value of a two-gauge pair at the edge of 0.05 < dl/L < 0.45)",
        )
    return _result("mansard_funke", period, depth, k, sol[0], sol[1], tuple(spacings),
                   "; ".join(reasons), residual, cond, fits)


@dataclass(frozen=True)
class DecayingSeparation:
    """Result of decaying_separation(): amplitudes referred to x_ref (m).

    decay: the spatial amplitude decay rate delta (1/m) fitted (or given); the incident
    wave is I exp((i k - delta) x), the reflected R exp((-i k + delta) x), so that both
    lose amplitude in their direction of travel.  incident_amplitude, reflected_amplitude:
    |I|, |R| at x_ref; reflection_coefficient: their ratio there; residual: rms misfit of
    the gauges' first harmonics (m); residual_no_decay: the same with delta = 0.
    """

    decay: float
    x_ref: float
    incident_amplitude: float
    reflected_amplitude: float
    reflection_coefficient: float
    residual: float
    residual_no_decay: float


def decaying_separation(t, etas, xs, period, depth, x_ref, window=None, decay=None, max_decay=0.2,
                        n_harmonics=2, g=G) -> DecayingSeparation:
    """Incident/reflected separation with the waves' own decay (three or more gauges).

    Mansard & Funke's least squares with each wave damped along its path, Z_j =
    I exp((i k - delta) x_j) + R exp((-i k + delta) x_j), so that a reflection
    coefficient measured some way off the structure can be referred to it (x_ref, e.g.
    the body's seaward face).  decay=None fits delta (1/m) in [0, max_decay] by
    minimising the misfit (golden-section search over the linear solutions for I, R);
    a given decay (e.g. measured in the empty tank) is used as it is.
    """
    xs = np.asarray(xs, dtype=float).ravel()
    if xs.size < 3:
        raise ValueError("decaying_separation needs at least three gauges")
    k = float(wavenumber(period, depth, g))
    z = first_harmonic_amplitudes(t, etas, period, window, n_harmonics)

    def misfit(delta):
        return _fit_decaying(z, xs, k, delta)[1]

    if decay is None:
        a, b = 0.0, float(max_decay)
        ratio = (np.sqrt(5.0) - 1.0) / 2.0
        c, d = b - ratio * (b - a), a + ratio * (b - a)
        for _ in range(60):
            if misfit(c) < misfit(d):
                b, d = d, c
                c = b - ratio * (b - a)
            else:
                a, c = c, d
                d = a + ratio * (b - a)
        decay = 0.5 * (a + b)
    return separate_decaying(z, xs, k, float(decay), x_ref)


def _fit_decaying(z, xs, k, delta):
    """Least-squares I, R of Z_j = I exp((i k - delta) x_j) + R exp((-i k + delta) x_j) and
    the rms misfit (unit of Z)."""
    m = np.column_stack([np.exp((1j * k - delta) * xs), np.exp((-1j * k + delta) * xs)])
    sol = np.linalg.lstsq(m, z, rcond=None)[0]
    return sol, float(np.sqrt(np.mean(np.abs(m @ sol - z) ** 2)))


def separate_decaying(z, xs, k, decay, x_ref) -> DecayingSeparation:
    """The separation of decaying_separation() from given complex first-harmonic amplitudes.

    z: Z_j = A_j + i B_j at the gauges xs (m), in the convention of this module (so also
    a linear theory's complex elevation for exp(-i sigma t)); k: wavenumber (1/m); decay:
    delta (1/m), given; x_ref: where I and R are referred to (m).  Putting an analytical
    surface through the same gauges and fit gives the value an SPH field measured this way
    should be compared with (the evanescent modes near a body bias both alike).
    """
    z = np.asarray(z, dtype=complex).ravel()
    xs = np.asarray(xs, dtype=float).ravel()
    if xs.size < 3 or z.size != xs.size:
        raise ValueError(f"separate_decaying needs three or more gauges and one amplitude each "
                         f"(got {xs.size} positions, {z.size} amplitudes)")
    sol, res = _fit_decaying(z, xs, k, decay)
    a_i = abs(sol[0]) * np.exp(-decay * x_ref)
    a_r = abs(sol[1]) * np.exp(decay * x_ref)
    return DecayingSeparation(float(decay), float(x_ref), float(a_i), float(a_r), float(a_r / a_i), res,
                              _fit_decaying(z, xs, k, 0.0)[1])


@dataclass(frozen=True)
class EnergyFlux:
    """Energy fluxes normalised by the incident flux (the paper's Table 5).

    incident = 1; reflected = (Hr/Hi)^2; transmitted = transmitted_fundamental +
    transmitted_second with (Ht1/Hi)^2 and cg_ratio (Ht2/Hi)^2; loss = 1 - reflected - transmitted.
    """

    incident: object
    reflected: object
    transmitted: object
    loss: object
    transmitted_fundamental: object
    transmitted_second: object
    cg_ratio: float


def energy_fluxes(Hi, Hr, Ht1, Ht2, period, depth, g=G) -> EnergyFlux:
    """Flux balance E = H^2 Cg per component, normalised by the incident flux.

    Er = (Hr/Hi)^2, Et = (Ht1/Hi)^2 + (Cg(2w)/Cg(w)) (Ht2/Hi)^2, Eloss = 1 - Er - Et
    (the paper's Table 5; the (9.3) balance K_L^2 = 1 - K_R^2 - K_T^2
    with the free second harmonic weighted by its group speed).  Heights in any
    one unit; arrays broadcast.
    """
    hi = np.asarray(Hi, dtype=float)
    ratio = float(group_speed_ratio(period, depth, 2, g))
    er = (np.asarray(Hr, dtype=float) / hi) ** 2
    et1 = (np.asarray(Ht1, dtype=float) / hi) ** 2
    et2 = ratio * (np.asarray(Ht2, dtype=float) / hi) ** 2
    et = et1 + et2
    return EnergyFlux(
        incident=np.ones_like(er) if er.ndim else 1.0,
        reflected=er if er.ndim else float(er),
        transmitted=et if et.ndim else float(et),
        loss=(1.0 - er - et) if er.ndim else float(1.0 - er - et),
        transmitted_fundamental=et1 if et1.ndim else float(et1),
        transmitted_second=et2 if et2.ndim else float(et2),
        cg_ratio=ratio,
    )
