"""Linear scattering of normally incident regular waves by a fixed rectangle.

Matched eigenfunction expansion (EMM) equivalent of Mei & Black (1969), as
written in method.md section 10 (equations 10.1-10.8), extended to a fully
submerged box.

Units: SI throughout (m, s, kg/m^3, m/s^2; pressures in Pa, forces in N/m and
moments in N m/m, all per unit width of the body).

Coordinates: x horizontal, positive downstream (the incident wave travels
towards +x), y vertical and positive up, still-water level (SWL) at y = 0,
flat bed at y = -depth, box centred at x = 0 with half breadth b.  method.md
writes the vertical as z; here z and y are the same coordinate.

Time convention: Phi(x, y, t) = Re[phi(x, y) exp(-i omega t)] as in method.md.
The incident wave is

    eta_I(x, t) = A cos(k0 x - omega t) = Re[A exp(i (k0 x - omega t))],

so its crest is at the box centre x = 0 at t = 0 (phase reference of every
complex amplitude returned here, see ``pressure_series``).  The complex
dynamic pressure amplitude is p_hat = i omega rho phi (10.7); the total
pressure is -rho g y + Re[p_hat exp(-i omega t)].

Two body types:

(a) surface-piercing box: draft d, bottom face at y = -d, region II is the
    gap -depth < y < -d (gap modes 10.2);
(b) fully submerged box: top face at y = -top (top > 0), bottom face at
    y = -bottom.  Region II is split into a free-surface channel
    -top < y < 0 with its own dispersion relation in depth ``top``, and, if
    bottom < depth, a gap channel -depth < y < -bottom.

In region II every mode m of a channel carries two coefficients, A_m for a
function that is 1 at x = -b and decays (or propagates) towards +x, and B_m
for its mirror image, e.g. A_m exp(-mu_m (x + b)) + B_m exp(mu_m (x - b)).
This is the same field as the cosh/sinh form of (10.3) but it stays bounded
for any number of modes.  The matching equations are (10.5): continuity of
phi projected on the channel modes, continuity of u projected on the
open-water modes Z_n over the whole depth (u = 0 on the vertical faces).

Why one file of about 740 lines: the matched expansion is one linear system whose
modes, inner products, matching equations and force integrals share their notation;
split, each piece would need the others' conventions restated.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "RectangleScattering",
    "Forces",
    "solve",
    "convergence",
    "dispersion_roots",
]


# ---------------------------------------------------------------------------
# dispersion relation
# ---------------------------------------------------------------------------

def _real_root(K, h):
    """Real root k0 of omega^2 = g k tanh(k h), with K = omega^2/g (10.1)."""
    Kh = K * h
    x = Kh / np.tanh(Kh ** 0.75) ** (2.0 / 3.0)  # Fenton's explicit guess
    for _ in range(100):
        t = np.tanh(x)
        f = x * t - Kh
        df = t + x * (1.0 - t * t)
        dx = f / df
        x -= dx
        if abs(dx) <= 1e-15 * x:
            break
    return x / h


def _evanescent_roots(K, h, n):
    """Evanescent roots kappa_1..kappa_n of omega^2 = -g kappa tan(kappa h) (10.1).

    kappa_j h lies in ((j - 1/2) pi, j pi), where F(x) = x tan x + K h rises
    monotonically from -inf to K h > 0; vectorised bisection then one Newton
    step on the smooth form G(x) = x sin x + K h cos x.
    """
    if n <= 0:
        return np.zeros(0)
    Kh = K * h
    j = np.arange(1, n + 1, dtype=float)
    lo = (j - 0.5) * np.pi
    hi = j * np.pi
    for _ in range(64):
        mid = 0.5 * (lo + hi)
        neg = mid * np.tan(mid) + Kh < 0.0
        lo = np.where(neg, mid, lo)
        hi = np.where(neg, hi, mid)
    x = 0.5 * (lo + hi)
    g = x * np.sin(x) + Kh * np.cos(x)
    dg = np.sin(x) + x * np.cos(x) - Kh * np.sin(x)
    xn = x - g / dg
    ok = (xn > (j - 0.5) * np.pi) & (xn < j * np.pi)
    x = np.where(ok, xn, x)
    return x / h


def dispersion_roots(omega, depth, n_modes, g=9.81):
    """Roots of the linear dispersion relation in depth h (method.md 10.1).

    Returns a complex array kappa of length n_modes + 1 with
    kappa[0] = -i k0 (omega^2 = g k0 tanh k0 h) and kappa[j] real,
    omega^2 = -g kappa_j tan(kappa_j h), kappa_j h in ((j - 1/2) pi, j pi).
    With kappa[0] = -i k0 every mode reads cos(kappa (y + h)) and every
    x-dependence exp(+-kappa x), so the propagating mode needs no special case.
    """
    K = omega * omega / g
    kap = np.empty(n_modes + 1, dtype=complex)
    kap[0] = -1j * _real_root(K, depth)
    kap[1:] = _evanescent_roots(K, depth, n_modes)
    return kap


# ---------------------------------------------------------------------------
# small analytic helpers (complex-safe)
# ---------------------------------------------------------------------------

def _sinc(x):
    """sin(x)/x for real or complex x, exact at 0."""
    x = np.asarray(x, dtype=complex)
    small = np.abs(x) < 1e-4
    xs = np.where(small, 1.0, x)
    return np.where(small, 1.0 - x * x / 6.0 + x ** 4 / 120.0, np.sin(xs) / xs)


def _a3(x):
    """(sin x - x cos x)/x^3, -> 1/3 at 0 (first moment of cos over an interval)."""
    x = np.asarray(x, dtype=complex)
    small = np.abs(x) < 1e-2
    xs = np.where(small, 1.0, x)
    series = 1.0 / 3.0 - x * x / 30.0 + x ** 4 / 840.0 - x ** 6 / 45360.0
    return np.where(small, series, (np.sin(xs) - xs * np.cos(xs)) / xs ** 3)


def _cos_cos_integral(p, zp, q, zq, za, zb):
    """int_{za}^{zb} cos(p (z - zp)) cos(q (z - zq)) dz for arrays p (rows), q (cols).

    Inner products C_nm of (10.4), in a form valid for complex p and for
    p = q (uses int cos(r z + c) dz = L cos(r zm + c) sinc(r L / 2)).
    """
    p = np.asarray(p, dtype=complex)[:, None]
    q = np.asarray(q, dtype=complex)[None, :]
    L = zb - za
    zm = 0.5 * (za + zb)
    out = 0.0
    for sgn in (1.0, -1.0):
        r = p + sgn * q
        c = -p * zp - sgn * q * zq
        out = out + 0.5 * L * np.cos(r * zm + c) * _sinc(0.5 * r * L)
    return out


def _cos_integrals(p, zp, za, zb, zr):
    """(int cos(p (z - zp)) dz, int (z - zr) cos(p (z - zp)) dz) over [za, zb].

    Used for the face integrals J_n and the moment integrals of (10.8).
    """
    p = np.asarray(p, dtype=complex)
    L = zb - za
    zm = 0.5 * (za + zb)
    x = 0.5 * p * L
    phase = p * (zm - zp)
    i0 = L * np.cos(phase) * _sinc(x)
    # int_{-L/2}^{L/2} u cos(p (u + zm - zp)) du = -sin(phase) * int u sin(p u) du
    i1u = -np.sin(phase) * 0.5 * L * L * x * _a3(x)
    return i0, i1u + (zm - zr) * i0


def _edge_bracket(w):
    """1 - w/2 - exp(-w) (1 + w/2), series for small |w| (x-moment of an edge mode)."""
    w = np.atleast_1d(np.asarray(w, dtype=complex))
    out = 1.0 - 0.5 * w - np.exp(-w) * (1.0 + 0.5 * w)
    small = np.abs(w) < 0.5
    if small.any():
        ws = w[small]
        series = np.zeros_like(ws)
        fact = 1.0
        for j in range(1, 25):
            fact *= j
            if j >= 3:
                series = series + (-1.0) ** j * (j - 2) / (2.0 * fact) * ws ** j
        out[small] = series
    return out


# ---------------------------------------------------------------------------
# region II channels
# ---------------------------------------------------------------------------

@dataclass
class _Channel:
    """One vertical sub-interval of region II (|x| < b) with its own modes.

    kind 'gap'  : rigid top and bottom, Y_m = cos(lambda_m (y - y_lo)),
                  lambda_m = m pi / s (10.2); mode 0 is P + Q x (linear in x).
    kind 'free' : free surface at y = 0 over a rigid face at y = y_lo,
                  Y_m = cos(mu_m (y - y_lo)) / cos(mu_m (-y_lo)), roots of the
                  dispersion relation in depth -y_lo (10.1), mu_0 = -i k.
    """

    kind: str
    y_lo: float
    y_hi: float
    q: np.ndarray          # complex wavenumbers, length M + 1
    scale: np.ndarray      # normalisation of Y_m
    A: np.ndarray = field(default=None)
    B: np.ndarray = field(default=None)

    @property
    def n(self):
        return self.q.size

    def Y(self, y):
        y = np.asarray(y, dtype=float)
        return self.scale[:, None] * np.cos(self.q[:, None] * (y[None, :] - self.y_lo))

    def xfun(self, x, b):
        """(fA, fB) at points x: shape (M + 1, P)."""
        x = np.asarray(x, dtype=float)[None, :]
        q = self.q[:, None]
        fA = np.exp(-q * (x + b))
        fB = np.exp(q * (x - b))
        if self.kind == "gap":
            fA[0] = (b - x[0]) / (2.0 * b)
            fB[0] = (x[0] + b) / (2.0 * b)
        return fA, fB

    def edge_values(self, b):
        """Values and x-derivatives of fA, fB at x = -b and x = +b."""
        q = self.q
        e = np.exp(-2.0 * q * b)
        vals = {
            "A-": np.ones_like(q), "B-": e.copy(),
            "A+": e.copy(), "B+": np.ones_like(q),
            "dA-": -q, "dB-": q * e,
            "dA+": -q * e, "dB+": q.copy(),
        }
        if self.kind == "gap":
            vals["A-"][0], vals["B-"][0] = 1.0, 0.0
            vals["A+"][0], vals["B+"][0] = 0.0, 1.0
            for key in ("dA-", "dA+"):
                vals[key][0] = -1.0 / (2.0 * b)
            for key in ("dB-", "dB+"):
                vals[key][0] = 1.0 / (2.0 * b)
        return vals

    def x_integrals(self, b, xr):
        """int_{-b}^{b} fA dx, int fB dx, int (x - xr) fA dx, int (x - xr) fB dx."""
        q = self.q
        w = 2.0 * q * b
        qs = np.where(np.abs(q) > 0, q, 1.0)
        iA = 2.0 * b * _sinc_exp(w)
        iB = iA.copy()
        mA = _edge_bracket(w) / qs ** 2
        mB = -mA
        if self.kind == "gap":
            iA[0] = iB[0] = b
            mA[0] = -b * b / 3.0
            mB[0] = b * b / 3.0
        return iA, iB, mA - xr * iA, mB - xr * iB


def _sinc_exp(w):
    """(1 - exp(-w))/w, -> 1 at 0."""
    w = np.asarray(w, dtype=complex)
    small = np.abs(w) < 1e-6
    ws = np.where(small, 1.0, w)
    return np.where(small, 1.0 - 0.5 * w, -np.expm1(-ws) / ws)


# ---------------------------------------------------------------------------
# results
# ---------------------------------------------------------------------------

@dataclass
class Forces:
    """Complex force and moment amplitudes per unit width (method.md 10.8).

    Fx  horizontal force, positive downstream (+x), N/m;
    Fy  vertical force, positive up (+y; method.md's Fz), N/m;
    M   moment about the point ``about`` = (x_r, y_r), positive anticlockwise
        in the (x, y) plane drawn with x to the right and y up,
        M = int [(x - x_r) dF_y - (y - y_r) dF_x], N m/m.
        (method.md 10.8 writes My with the opposite, clockwise-positive sign.)
    Real time series: F(t) = Re[F exp(-i omega t)].
    """

    Fx: complex
    Fy: complex
    M: complex
    about: tuple

    @property
    def Fz(self):
        return self.Fy

    def amplitudes(self):
        return {"Fx": abs(self.Fx), "Fy": abs(self.Fy), "M": abs(self.M)}


class RectangleScattering:
    """Scattering of a regular wave by a fixed rectangle (method.md 10.1-10.8).

    Parameters (SI units)
    ----------
    depth : water depth h (m).
    breadth : body breadth 2 b (m), along the wave direction.
    period : wave period T (s).
    draft : draft d of a surface-piercing box (m), 0 < d <= depth.
    top, bottom : depths below the SWL of the top and bottom faces of a
        submerged box (m), 0 < top < bottom <= depth.  top <= 0 (face at or
        above the SWL) is treated as a surface-piercing box of draft bottom.
    n_modes : number N of evanescent open-water modes (N + 1 modes in all).
    channel_modes : truncation of the region-II series: 'proportional'
        (default, also None): round(N s_c / h) modes beyond the first in a
        channel of height s_c, i.e. the same vertical resolution as the
        open-water series (the edge-condition rule of mode matching; it
        converges about as N^-2 for K_R here); 'equal': N in every channel,
        as method.md 10.5 writes it (same limit, slower, about N^-1.3; use it
        to reproduce the N-table of method.md 10); an int or a pair
        (upper, lower) sets the counts explicitly.  A single-channel box
        uses the lower (gap) or upper entry as appropriate.
    rho, g : water density (kg/m^3) and gravity (m/s^2).
    amplitude : incident wave amplitude A = H/2 (m).

    Main attributes: K_R, K_T; R0, T0 (method.md normalisation, 10.3/10.6);
    r, t (complex reflection / transmission coefficients referred to x = 0:
    eta_R = A r exp(-i (k0 x + omega t)), eta_T = A t exp(i (k0 x - omega t)));
    k0, wavelength, omega.
    """

    def __init__(self, depth, breadth, period, draft=None, top=None, bottom=None,
                 n_modes=40, channel_modes=None, rho=1000.0, g=9.81, amplitude=1.0):
        self.depth = h = float(depth)
        self.breadth = float(breadth)
        self.b = b = 0.5 * self.breadth
        self.period = float(period)
        self.omega = w = 2.0 * np.pi / self.period
        self.rho = float(rho)
        self.g = float(g)
        self.amplitude = float(amplitude)
        self.n_modes = N = int(n_modes)
        if h <= 0 or b <= 0 or self.period <= 0 or N < 0:
            raise ValueError("depth, breadth and period must be positive, n_modes >= 0")

        # ---- geometry ------------------------------------------------------
        if draft is not None:
            if top is not None or bottom is not None:
                raise ValueError("give either draft or (top, bottom)")
            top, bottom = 0.0, float(draft)
        elif top is None or bottom is None:
            raise ValueError("give draft (surface-piercing) or top and bottom (submerged)")
        top, bottom = float(top), float(bottom)
        if bottom <= max(top, 0.0) or bottom > h * (1 + 1e-12):
            raise ValueError("need max(top, 0) < bottom <= depth")
        bottom = min(bottom, h)
        self.piercing = top <= 0.0
        self.top = max(top, 0.0)      # depth of the top face (0 if piercing)
        self.bottom = bottom          # depth of the bottom face
        self.draft = bottom if self.piercing else None
        self.bottom_mounted = bottom >= h * (1 - 1e-12)

        # region-II truncation: heights of the upper (free) and lower (gap) channels
        s_up = self.top if not self.piercing else 0.0
        s_lo = h - self.bottom
        if channel_modes is None or (isinstance(channel_modes, str)
                                     and channel_modes == "proportional"):
            cm = (max(1, int(round(N * s_up / h))), max(1, int(round(N * s_lo / h))))
        elif isinstance(channel_modes, str):
            if channel_modes != "equal":
                raise ValueError("channel_modes: 'proportional', 'equal', an int or a pair")
            cm = (N, N)
        elif np.ndim(channel_modes) == 0:
            cm = (int(channel_modes), int(channel_modes))
        else:
            cm = tuple(int(c) for c in channel_modes)
            if len(cm) == 1:
                cm = (cm[0], cm[0])
        self.channel_modes = cm

        # ---- open-water modes (10.1) ---------------------------------------
        self.kappa = dispersion_roots(w, h, N, self.g)
        self.k0 = float((1j * self.kappa[0]).real)
        self.wavelength = 2.0 * np.pi / self.k0
        # Z_n = cos(kappa_n (y + h)) / cos(kappa_n h), so Z_n(0) = 1 (10.1)
        self.zscale = 1.0 / np.cos(self.kappa * h)
        kh = self.kappa * h
        # Nrm_n = (h + sin(2 kappa h)/(2 kappa)) / (2 cos^2 kappa h) of (10.4)
        self.norm = 0.5 * h * (1.0 + _sinc(2.0 * kh)) * self.zscale ** 2

        # ---- region II channels ---------------------------------------------
        self.channels = []
        if not self.piercing:
            d1 = self.top
            mu = dispersion_roots(w, d1, cm[0], self.g)
            self.channels.append(_Channel("free", -d1, 0.0, mu, 1.0 / np.cos(mu * d1)))
        if not self.bottom_mounted:
            s = h - self.bottom
            mgap = cm[1]
            lam = np.arange(mgap + 1) * np.pi / s
            self.channels.append(_Channel("gap", -h, -self.bottom, lam.astype(complex),
                                          np.ones(mgap + 1, dtype=complex)))

        # incident potential coefficient I0 (10.3): crest at x = 0 at t = 0
        self.I0 = -1j * self.g * self.amplitude / w * np.exp(-1j * self.k0 * b)
        self._solve()

    # ------------------------------------------------------------------
    def _solve(self):
        """Assemble and solve the matching equations (10.5 a-d)."""
        h, b, N = self.depth, self.b, self.n_modes
        kap, zs, Nrm = self.kappa, self.zscale, self.norm
        n0 = N + 1
        sizes = [c.n for c in self.channels]
        nun = 2 * n0 + 2 * sum(sizes)
        Amat = np.zeros((nun, nun), dtype=complex)
        rhs = np.zeros(nun, dtype=complex)
        iR = slice(0, n0)
        iT = slice(n0, 2 * n0)
        row = 0
        col = 2 * n0
        # velocity rows (b) and (d) start after the potential rows
        vrow_m = 2 * sum(sizes)
        vrow_p = vrow_m + n0
        # (b), (d): open-water side
        Amat[vrow_m:vrow_m + n0, iR] = np.diag(Nrm * kap)
        rhs[vrow_m] = -Nrm[0] * 1j * self.k0 * self.I0
        Amat[vrow_p:vrow_p + n0, iT] = np.diag(-Nrm * kap)
        self._G = []
        for ch in self.channels:
            M1 = ch.n
            iA = slice(col, col + M1)
            iB = slice(col + M1, col + 2 * M1)
            # C_nm = int_channel Z_n Y_m dy (10.4)
            G = _cos_cos_integral(kap, -h, ch.q, ch.y_lo, ch.y_lo, ch.y_hi)
            G = G * zs[:, None] * ch.scale[None, :]
            Nm = _cos_cos_integral(ch.q, ch.y_lo, ch.q, ch.y_lo, ch.y_lo, ch.y_hi)
            Nm = np.diag(Nm) * ch.scale ** 2
            self._G.append(G)
            ev = ch.edge_values(b)
            # (a) phi continuity at x = -b projected on Y_m
            rows = slice(row, row + M1)
            Amat[rows, iR] = G.T
            Amat[rows, iA] = -np.diag(Nm * ev["A-"])
            Amat[rows, iB] = -np.diag(Nm * ev["B-"])
            rhs[rows] = -self.I0 * G[0, :]
            row += M1
            # (c) phi continuity at x = +b
            rows = slice(row, row + M1)
            Amat[rows, iT] = G.T
            Amat[rows, iA] = -np.diag(Nm * ev["A+"])
            Amat[rows, iB] = -np.diag(Nm * ev["B+"])
            row += M1
            # (b), (d) channel side: - sum_m C_nm phi_x,m
            Amat[vrow_m:vrow_m + n0, iA] = -G * ev["dA-"][None, :]
            Amat[vrow_m:vrow_m + n0, iB] = -G * ev["dB-"][None, :]
            Amat[vrow_p:vrow_p + n0, iA] = -G * ev["dA+"][None, :]
            Amat[vrow_p:vrow_p + n0, iB] = -G * ev["dB+"][None, :]
            ch._iA, ch._iB = iA, iB
            col += 2 * M1
        sol = np.linalg.solve(Amat, rhs)
        self.R = sol[iR]
        self.T = sol[iT]
        for ch in self.channels:
            ch.A = sol[ch._iA]
            ch.B = sol[ch._iB]
        self.R0 = self.R[0]
        self.T0 = self.T[0]
        self.K_R = float(abs(self.R0) / abs(self.I0))
        self.K_T = float(abs(self.T0) / abs(self.I0))
        ph = np.exp(-2j * self.k0 * b) / self.I0
        self.r = complex(self.R0 * ph)
        self.t = complex(self.T0 * ph)
        self._residual = float(np.linalg.norm(Amat @ sol - rhs) / max(np.linalg.norm(rhs), 1e-300))

    # ------------------------------------------------------------------
    def _Z(self, y):
        y = np.asarray(y, dtype=float)
        return self.zscale[:, None] * np.cos(self.kappa[:, None] * (y[None, :] + self.depth))

    def _phi_outer(self, x, y, side):
        """phi in region I (side -1, x <= -b) or III (side +1, x >= b), (10.3)."""
        b, kap = self.b, self.kappa
        Z = self._Z(y)
        if side < 0:
            E = np.exp(kap[:, None] * (x[None, :] + b))
            phi = (self.R[:, None] * E * Z).sum(axis=0)
            phi = phi + self.I0 * np.exp(1j * self.k0 * (x + b)) * Z[0]
        else:
            E = np.exp(-kap[:, None] * (x[None, :] - b))
            phi = (self.T[:, None] * E * Z).sum(axis=0)
        return phi

    def _phi_channel(self, ch, x, y):
        """phi in one region-II channel (10.3, region II)."""
        fA, fB = ch.xfun(x, self.b)
        Y = ch.Y(y)
        return ((ch.A[:, None] * fA + ch.B[:, None] * fB) * Y).sum(axis=0)

    def potential(self, x, y):
        """Complex velocity potential amplitude phi(x, y) (m^2/s), (10.3).

        NaN inside the body, above the SWL (y > 0) or below the bed.  Points
        with |x| >= b use the open-water expansion (on the vertical faces
        too); points with |x| < b use the region-II channel they lie in, the
        horizontal faces included; at a body corner the mean of the two
        (both converge there, from opposite sides).  Tolerance for "on a
        face": 1e-9 max(depth, b).
        """
        x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        shape = x.shape
        xf, yf = x.ravel(), y.ravel()
        out = np.full(xf.shape, np.nan + 0j)
        tol = 1e-9 * max(self.depth, self.b)
        wet = (yf <= tol) & (yf >= -self.depth - tol)
        yc = np.clip(yf, -self.depth, 0.0)
        left = wet & (xf <= -self.b + tol)
        right = wet & (xf >= self.b - tol)
        if left.any():
            out[left] = self._phi_outer(np.minimum(xf[left], -self.b), yc[left], -1)
        if right.any():
            out[right] = self._phi_outer(np.maximum(xf[right], self.b), yc[right], +1)
        inner = wet & ~left & ~right
        for ch in self.channels:
            sel = inner & (yf >= ch.y_lo - tol) & (yf <= ch.y_hi + tol)
            if sel.any():
                out[sel] = self._phi_channel(ch, xf[sel], np.clip(yc[sel], ch.y_lo, ch.y_hi))
                inner = inner & ~sel
        # body corners: phi is continuous there but both series converge
        # slowly (r^(2/3) corner singularity) and from opposite sides, so the
        # mean of the open-water and the channel value is used.
        for ch in self.channels:
            yface = ch.y_hi if ch.kind == "gap" else ch.y_lo
            corner = wet & (np.abs(np.abs(xf) - self.b) <= tol) & (np.abs(yf - yface) <= tol)
            if corner.any():
                xc = np.sign(xf[corner]) * self.b
                inside = self._phi_channel(ch, xc, np.full(xc.shape, yface))
                out[corner] = 0.5 * (out[corner] + inside)
        return out.reshape(shape)

    def pressure(self, x, y):
        """Complex dynamic pressure amplitude p_hat = i omega rho phi (Pa), (10.7).

        Real dynamic pressure: Re[p_hat exp(-i omega t)]; the incident wave
        alone gives rho g A Z_0(y) exp(i k0 x).  Coordinates: box centre at
        x = 0, SWL at y = 0, y up.  See ``potential`` for which expansion is
        used where.
        """
        return 1j * self.omega * self.rho * self.potential(x, y)

    def pressure_series(self, x, y, t):
        """Real dynamic pressure time series Re[p_hat(x, y) exp(-i omega t)] (Pa), (10.7).

        Phase reference: t = 0 is the instant the incident crest
        (eta_I = A cos(k0 x - omega t)) passes the box centre x = 0.
        x, y broadcast together; the result has shape broadcast(x, y).shape
        + t.shape.
        """
        p = np.asarray(self.pressure(x, y))
        t = np.asarray(t, dtype=float)
        return (p[..., None] * np.exp(-1j * self.omega * t.reshape(-1))).real.reshape(
            p.shape + t.shape)

    def free_surface(self, x):
        """Complex free-surface elevation amplitude eta = p_hat(x, 0)/(rho g) (m).

        NaN under a surface-piercing body.
        """
        return self.pressure(x, np.zeros_like(np.asarray(x, dtype=float))) / (self.rho * self.g)

    # ------------------------------------------------------------------
    def forces(self, about=None):
        """Complex force and moment amplitudes per unit width (method.md 10.8).

        about : (x_r, y_r) reference point of the moment.  Default: (0, 0),
            the box centre on the SWL, for a surface-piercing box (the centre
            of the case-1 box); the centroid (0, -(top + bottom)/2) for a
            submerged box.
        Force on the body = -p n dS with n the outward body normal:
        upstream face x = -b pushes +x, downstream face -x, bottom face +y,
        top face (submerged box) -y.  Returns a ``Forces`` record.
        """
        if about is None:
            about = (0.0, 0.0) if self.piercing else (0.0, -0.5 * (self.top + self.bottom))
        xr, yr = float(about[0]), float(about[1])
        iwr = 1j * self.omega * self.rho
        h, b = self.depth, self.b
        ya, yb = -self.bottom, -self.top        # vertical extent of the faces
        i0, i1 = _cos_integrals(self.kappa, -h, ya, yb, yr)
        i0 = i0 * self.zscale
        i1 = i1 * self.zscale
        # region I at x = -b: coefficient of Z_n is R_n (+ I0 for n = 0)
        cl = self.R.copy()
        cl[0] += self.I0
        cr = self.T
        Fx = iwr * (np.sum(cl * i0) - np.sum(cr * i0))
        M = -iwr * (np.sum(cl * i1) - np.sum(cr * i1))     # -(y - y_r) dFx
        Fy = 0.0 + 0.0j
        for ch in self.channels:
            iA, iB, mA, mB = ch.x_integrals(b, xr)
            if ch.kind == "gap":
                yface, sgn = -self.bottom, +1.0      # bottom face, n = -y
            else:
                yface, sgn = -self.top, -1.0         # top face, n = +y
            Yf = ch.Y(np.array([yface]))[:, 0]
            Fy += sgn * iwr * np.sum((ch.A * iA + ch.B * iB) * Yf)
            M += sgn * iwr * np.sum((ch.A * mA + ch.B * mB) * Yf)
        return Forces(complex(Fx), complex(Fy), complex(M), (xr, yr))

    def summary(self):
        """Dict of the main scalar results."""
        f = self.forces()
        return {
            "K_R": self.K_R, "K_T": self.K_T, "energy": self.K_R ** 2 + self.K_T ** 2,
            "k0": self.k0, "wavelength": self.wavelength,
            "|Fx|": abs(f.Fx), "|Fy|": abs(f.Fy), "|M|": abs(f.M),
        }


def solve(depth, breadth, period, draft=None, top=None, bottom=None, n_modes=40,
          rho=1000.0, g=9.81, amplitude=1.0, channel_modes=None):
    """Solve the fixed-rectangle scattering problem (method.md 10.1-10.8).

    Thin wrapper around ``RectangleScattering``; see its docstring for the
    parameters (SI units) and conventions.
    """
    return RectangleScattering(depth, breadth, period, draft=draft, top=top, bottom=bottom,
                               n_modes=n_modes, channel_modes=channel_modes, rho=rho, g=g,
                               amplitude=amplitude)


def convergence(depth, breadth, period, draft=None, top=None, bottom=None,
                modes=(10, 20, 40, 80), probes=None, rho=1000.0, g=9.81, amplitude=1.0,
                about=None, channel_modes=None):
    """Truncation study in N with Richardson-type extrapolation (method.md 10, numerical check).

    For each N in ``modes`` (a geometric sequence, e.g. doubling) computes
    K_R, K_T, |Fx|, |Fy|, |M| and, if ``probes`` (sequence of (x, y)) is
    given, |p| at each probe.  From the last three values q1, q2, q3 with
    differences d1 = q2 - q1, d2 = q3 - q2 and mode ratio r, the observed
    algebraic order is p = log|d1/d2|/log(r) (error ~ N^-p) and the
    extrapolated value q3 + d2/(d1/d2 - 1) (sum of a geometric tail of
    differences; also used when the differences alternate in sign, which
    'monotone' flags).  Where the differences do not shrink the order is
    NaN and the last value is returned.  K_R, K_T and the forces converge
    monotonically with p of about 1-1.5 (corner singularity); pressures on
    the vertical faces oscillate at the 0.1-1 % level.

    Returns a dict: 'modes', 'values' {name: array}, 'extrapolated'
    {name: float}, 'order' {name: float}, 'ratios' {name: array of
    successive difference ratios d_i/d_(i+1)}, 'monotone' {name: bool}.
    """
    modes = tuple(int(m) for m in modes)
    vals = {}
    for N in modes:
        sol = RectangleScattering(depth, breadth, period, draft=draft, top=top, bottom=bottom,
                                  n_modes=N, rho=rho, g=g, amplitude=amplitude,
                                  channel_modes=channel_modes)
        f = sol.forces(about)
        q = {"K_R": sol.K_R, "K_T": sol.K_T, "|Fx|": abs(f.Fx), "|Fy|": abs(f.Fy),
             "|M|": abs(f.M)}
        if probes is not None:
            pts = np.asarray(probes, dtype=float)
            pv = np.abs(sol.pressure(pts[:, 0], pts[:, 1]))
            for i, v in enumerate(pv):
                q["|p%d|" % (i + 1)] = float(v)
        for k, v in q.items():
            vals.setdefault(k, []).append(float(v))
    out = {"modes": modes, "values": {}, "extrapolated": {}, "order": {}, "ratios": {},
           "monotone": {}}
    for k, v in vals.items():
        v = np.asarray(v)
        out["values"][k] = v
        d = np.diff(v)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratios = d[:-1] / d[1:] if d.size >= 2 else np.zeros(0)
        out["ratios"][k] = ratios
        out["monotone"][k] = bool(d.size >= 2 and np.all(ratios > 0))
        if d.size >= 2 and np.isfinite(ratios[-1]) and abs(ratios[-1]) > 1.0:
            rN = modes[-1] / modes[-2]
            out["order"][k] = float(np.log(abs(ratios[-1])) / np.log(rN))
            # geometric tail d2/rho + d2/rho^2 + ... = d2/(rho - 1), |rho| > 1
            out["extrapolated"][k] = float(v[-1] + d[-1] / (ratios[-1] - 1.0))
        else:
            out["order"][k] = float("nan")
            out["extrapolated"][k] = float(v[-1])
    return out


# ---------------------------------------------------------------------------
# validation case 1 of the study (paper Sec. 4.1; docs/assumptions.md): fixed surface-piercing box
# ---------------------------------------------------------------------------

#: Case-1 set-up (paper Sec. 4.1; docs/assumptions.md): depth 0.6 m, box 0.63 m wide,
#: draft 0.075 m, T = 1.0 s and H = 0.04 m (T and H are the project's
#: assumptions, the paper does not state them).
CASE1 = {"depth": 0.6, "breadth": 0.63, "draft": 0.075, "period": 1.0, "height": 0.04}

#: The nine pressure probes of table1_pressure_probes.csv, (x, y) in m
#: relative to the box centre at the SWL: 1-3 upstream face (top to
#: corner), 4-6 bottom face, 7-9 downstream face (corner to top).
CASE1_PROBES = np.array([
    [-0.315, 0.0], [-0.315, -0.038], [-0.315, -0.075],
    [-0.158, -0.075], [0.0, -0.075], [0.158, -0.075],
    [0.315, -0.075], [0.315, -0.038], [0.315, 0.0],
])


def case1(n_modes=80, probes=None, rho=1000.0, g=9.81):
    """Linear reference for validation case 1 (method.md 10.6-10.8).

    Returns a dict with the solution object ('solution'), K_R, K_T, the
    complex probe pressures 'p' (Pa, phase referred to the incident crest at
    x = 0 at t = 0), their amplitudes '|p|' for H = 0.04 m, and the Forces
    record (moment about the box centre at the SWL, anticlockwise positive).
    """
    c = CASE1
    sol = RectangleScattering(c["depth"], c["breadth"], c["period"], draft=c["draft"],
                              n_modes=n_modes, rho=rho, g=g, amplitude=0.5 * c["height"])
    pts = CASE1_PROBES if probes is None else np.asarray(probes, dtype=float)
    p = sol.pressure(pts[:, 0], pts[:, 1])
    return {"solution": sol, "K_R": sol.K_R, "K_T": sol.K_T, "probes": pts, "p": p,
            "|p|": np.abs(p), "forces": sol.forces((0.0, 0.0))}


if __name__ == "__main__":  # pragma: no cover - manual report
    res = case1()
    print("case 1: K_R = %.5f  K_T = %.5f  L = %.4f m" % (res["K_R"], res["K_T"],
                                                          res["solution"].wavelength))
    for i, ((x, y), p) in enumerate(zip(res["probes"], res["p"])):
        print("probe %d  x = %+.3f  y = %+.3f  |p| = %7.2f Pa  phase = %+7.2f deg"
              % (i + 1, x, y, abs(p), np.degrees(np.angle(p))))
    f = res["forces"]
    print("|Fx| = %.3f N/m  |Fy| = %.3f N/m  |M| = %.4f N m/m" % (abs(f.Fx), abs(f.Fy), abs(f.M)))
