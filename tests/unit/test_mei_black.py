"""Unit tests of the fixed-rectangle linear scattering solution (method.md 10).

SI units throughout.  Reference case of method.md 10: depth 0.4 m, draft
0.1 m, breadth 0.5 m, T = 1.2 s, A = 1 m.
"""

from pathlib import Path

import numpy as np
import pytest

from sphtank.theory.mei_black import CASE1, CASE1_PROBES, case1, convergence, dispersion_roots, solve

REF = dict(depth=0.4, breadth=0.5, period=1.2, draft=0.1)
PROBES_CSV = Path(__file__).resolve().parents[2] / "config" / "reference" / "paper" / "table1_pressure_probes.csv"


def _gauss_integral(f, a, b, panels=40, order=200):
    """Composite Gauss-Legendre integral of a vectorised f over [a, b]."""
    xg, wg = np.polynomial.legendre.leggauss(order)
    edges = np.linspace(a, b, panels + 1)
    total = 0.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        xm, hw = 0.5 * (lo + hi), 0.5 * (hi - lo)
        total = total + np.sum(wg * f(xm + hw * xg)) * hw
    return total


# --------------------------------------------------------------------------
# dispersion
# --------------------------------------------------------------------------

def test_dispersion_roots_satisfy_relation():
    omega, h, g = 2 * np.pi / 1.2, 0.4, 9.81
    kap = dispersion_roots(omega, h, 80, g)
    k0 = (1j * kap[0]).real
    assert abs(g * k0 * np.tanh(k0 * h) - omega ** 2) < 1e-12 * omega ** 2
    kn = kap[1:].real
    assert np.max(np.abs(-g * kn * np.tan(kn * h) - omega ** 2)) < 1e-9 * omega ** 2
    n = np.arange(1, 81)
    assert np.all(kn * h > (n - 0.5) * np.pi) and np.all(kn * h < n * np.pi)


# --------------------------------------------------------------------------
# energy conservation and symmetry
# --------------------------------------------------------------------------

GEOMETRIES = [
    dict(depth=0.4, breadth=0.5, period=1.2, draft=0.1),
    dict(depth=0.6, breadth=0.63, period=1.0, draft=0.075),
    dict(depth=0.6, breadth=0.63, period=0.8, draft=0.45),
    dict(depth=0.6, breadth=0.63, period=1.0, top=0.1, bottom=0.25),
    dict(depth=0.6, breadth=0.40, period=2.0, top=0.02, bottom=0.17),
    dict(depth=0.6, breadth=0.63, period=1.0, top=0.1, bottom=0.6),   # bottom-mounted
    dict(depth=0.6, breadth=0.77, period=1.0, top=-0.02, bottom=0.13),  # emerging top
]


@pytest.mark.parametrize("geom", GEOMETRIES)
@pytest.mark.parametrize("n_modes", [10, 40, 80])
@pytest.mark.parametrize("alloc", ["proportional", "equal"])
def test_energy_and_symmetry(geom, n_modes, alloc):
    s = solve(**geom, n_modes=n_modes, channel_modes=alloc)
    assert abs(s.K_R ** 2 + s.K_T ** 2 - 1.0) < 1e-10
    # symmetric body, coefficients referred to its centre: r conj(t) is
    # purely imaginary (|r + t| = |r - t| = 1); an independent check of phases
    assert abs((s.r * np.conj(s.t)).real) < 1e-10
    assert s._residual < 1e-10


def test_full_depth_wall_is_exact():
    s = solve(depth=0.4, breadth=0.5, period=1.2, draft=0.4)
    assert s.K_R == pytest.approx(1.0, abs=1e-14) and s.K_T == 0.0


# --------------------------------------------------------------------------
# reference values of method.md 10
# --------------------------------------------------------------------------

def test_reference_case_values():
    s = solve(**REF, n_modes=40)
    assert s.K_R == pytest.approx(0.8445, abs=2e-3)
    assert s.K_T == pytest.approx(0.5356, abs=2e-3)


def test_reference_case_method_md_table_equal_truncation():
    # method.md truncates every series at the same N; its printed table
    # (5 decimals) must be reproduced to the printed precision.
    table = {10: (0.84386, 0.53656), 20: (0.84429, 0.53588),
             40: (0.84441, 0.53569), 80: (0.84446, 0.53561)}
    for N, (kr, kt) in table.items():
        s = solve(**REF, n_modes=N, channel_modes="equal")
        assert s.K_R == pytest.approx(kr, abs=1e-5)
        assert s.K_T == pytest.approx(kt, abs=1e-5)
    f = solve(**REF, n_modes=40, channel_modes="equal").forces()
    assert abs(f.Fx) == pytest.approx(1653.0, rel=1e-3)
    assert abs(f.Fy) == pytest.approx(3124.0, rel=1e-3)


def test_small_draft_froude_krylov():
    # method.md 10: d = 0.002 m, Bw = 0.1 m, T = 3 s, h = 0.4 m, A = 1 m:
    # K_R = 0.057 and |Fz| = 955 N/m against the Froude-Krylov value 980 N/m.
    s = solve(depth=0.4, breadth=0.1, period=3.0, draft=0.002, n_modes=40)
    f = s.forces()
    k, h, b, d = s.k0, 0.4, 0.05, 0.002
    fk = 1000 * 9.81 * np.cosh(k * (h - d)) / np.cosh(k * h) * 2 * np.sin(k * b) / k
    assert fk == pytest.approx(980.0, rel=2e-3)
    assert abs(f.Fy) == pytest.approx(955.0, rel=0.02)
    assert 0.95 < abs(f.Fy) / fk < 1.0          # diffraction lowers |Fz| by ~2.5 %
    assert s.K_R == pytest.approx(0.057, rel=0.05)


# --------------------------------------------------------------------------
# convergence in N
# --------------------------------------------------------------------------

def test_convergence_equal_truncation_monotone():
    c = convergence(**REF, modes=(10, 20, 40, 80), channel_modes="equal")
    for key in ("K_R", "K_T", "|Fx|", "|Fy|"):
        d = np.abs(np.diff(c["values"][key]))
        assert np.all(d[1:] < d[:-1]), key
        assert c["monotone"][key]
        assert 0.8 < c["order"][key] < 3.0, key
    # the extrapolated value sits closer to the fine-N limit than N = 80 does
    fine = solve(**REF, n_modes=320).K_R
    assert abs(c["extrapolated"]["K_R"] - fine) < abs(c["values"]["K_R"][-1] - fine)
    assert c["extrapolated"]["K_R"] == pytest.approx(0.8445, abs=1e-4)


@pytest.mark.parametrize("geom", [
    dict(REF),
    dict(depth=0.6, breadth=0.63, period=1.0, draft=0.075),
    dict(depth=0.6, breadth=0.63, period=1.0, top=0.1, bottom=0.25),
])
def test_convergence_default_truncation_shrinks(geom):
    c = convergence(**geom, modes=(10, 20, 40, 80))
    for key in ("K_R", "K_T", "|Fx|", "|Fy|", "|M|"):
        v = c["values"][key]
        d = np.abs(np.diff(v))
        assert d[-1] < d[0], key
        assert d[-1] < 2e-3 * abs(v[-1]), key      # < 0.2 % change from N = 40 to 80


def test_allocations_agree_in_the_limit():
    # equal and proportional truncation converge to the same answer
    g = dict(depth=0.6, breadth=0.63, period=1.0, top=0.1, bottom=0.25)
    prop = solve(**g, n_modes=80).K_R
    eq = convergence(**g, modes=(40, 80, 160), channel_modes="equal")["extrapolated"]["K_R"]
    assert prop == pytest.approx(eq, abs=3e-4)


# --------------------------------------------------------------------------
# physical limits
# --------------------------------------------------------------------------

def test_limit_nearly_full_depth_wall():
    s = solve(depth=0.4, breadth=0.5, period=1.2, draft=0.999 * 0.4)
    assert s.K_R > 0.9999 and s.K_T < 0.01


def test_limit_small_body():
    s = solve(depth=0.4, breadth=0.002, period=1.2, draft=0.002)
    assert s.K_R < 0.01


def test_limit_deep_thin_submerged_box():
    s = solve(depth=0.4, breadth=0.5, period=1.2, top=0.36, bottom=0.37)
    assert s.K_R < 0.01


def test_limit_vanishing_draft_tends_to_dock():
    L = solve(**REF).wavelength
    kr = {d: solve(depth=0.4, breadth=L, period=1.2, draft=d).K_R for d in (1e-4, 1e-3, 1e-2)}
    dock = kr[1e-4]
    assert dock > 0.5                                    # a dock reflects, clearly non-zero
    e3, e2 = abs(kr[1e-3] - dock), abs(kr[1e-2] - dock)
    assert e3 < e2 and e3 < 1e-3
    assert dock < kr[1e-3] < kr[1e-2]                    # monotone approach from above


def test_long_wave_limit_bottom_mounted_bar():
    # A bottom-mounted box of length l (depth above it h2) in very long waves
    # is a shallow-water bar: |R| = |(1 - a) sin(k2 l)| /
    # sqrt(4 a + (1 - a)^2 sin^2(k2 l)), a = h2/h1, k2 = omega/sqrt(g h2).
    # The EMM error is O(k0 h) (corner inertia, dispersion): check it shrinks.
    h1, h2 = 0.6, 0.3
    errs = []
    for T, l in ((20.0, 5.0), (200.0, 50.0)):
        s = solve(depth=h1, breadth=l, period=T, top=h2, bottom=h1, n_modes=20)
        k2 = 2 * np.pi / T / np.sqrt(9.81 * h2)
        a = h2 / h1
        sn = np.sin(k2 * l)
        r_lw = abs((1 - a) * sn) / np.sqrt(4 * a + (1 - a) ** 2 * sn ** 2)
        errs.append(abs(s.K_R - r_lw) / r_lw)
    assert errs[1] < 0.01 and errs[1] < errs[0] / 5


# --------------------------------------------------------------------------
# pressure field
# --------------------------------------------------------------------------

def test_far_field_is_plane_waves():
    s = solve(**REF, n_modes=40)
    h, k, A, rg = 0.4, s.k0, s.amplitude, s.rho * s.g

    def deviation(dist, y):
        Z0 = np.cosh(k * (y + h)) / np.cosh(k * h)
        xu, xd = -s.b - dist, s.b + dist
        pu = rg * A * Z0 * (np.exp(1j * k * xu) + s.r * np.exp(-1j * k * xu))
        pd = rg * A * Z0 * s.t * np.exp(1j * k * xd)
        scale = rg * A * Z0                                # incident amplitude there
        return (abs(s.pressure(xu, y) - pu) / scale, abs(s.pressure(xd, y) - pd) / scale)

    for y in (0.0, -0.5 * h):
        du, dd = deviation(2 * h, y)
        assert du < 1e-3 and dd < 1e-3
        # what is left is the first evanescent mode: it decays as exp(-kappa_1 x)
        du3, dd3 = deviation(3 * h, y)
        decay = np.exp(-s.kappa[1].real * h)
        assert du3 / du == pytest.approx(decay, rel=0.05)
        assert dd3 / dd == pytest.approx(decay, rel=0.05)
    # free-surface elevation far downstream is the transmitted wave
    x = s.b + 5 * h
    assert abs(s.free_surface(x) - A * s.t * np.exp(1j * k * x)) < 1e-4 * A


def test_pressure_continuous_across_gap_interface():
    s = solve(**REF, n_modes=80)
    y = np.linspace(-0.39, -0.11, 7)
    x = np.full_like(y, -s.b)
    c = 1j * s.omega * s.rho
    p_out = c * s._phi_outer(x, y, -1)
    p_in = c * s._phi_channel(s.channels[0], x, y)
    assert np.max(np.abs(p_out - p_in)) < 3e-3 * s.rho * s.g * s.amplitude


def test_pressure_nan_inside_body_and_above_swl():
    s = solve(**REF, n_modes=20)
    assert np.isnan(s.pressure(0.0, -0.05))
    assert np.isnan(s.pressure(-1.0, 0.1))
    assert np.isfinite(s.pressure(0.0, -0.1))


def test_pressure_series_phase_reference():
    # a body that scatters nothing: the dynamic pressure at the SWL above it
    # is the incident rho g A cos(k0 x - omega t), maximal at x = 0, t = 0
    s = solve(depth=0.4, breadth=0.02, period=1.2, top=0.36, bottom=0.361, amplitude=0.01)
    t = np.linspace(0.0, s.period, 9)
    ps = s.pressure_series(0.0, 0.0, t)
    expected = s.rho * s.g * s.amplitude * np.cos(-s.omega * t)
    assert ps.shape == t.shape
    assert np.max(np.abs(ps - expected)) < 1e-3 * s.rho * s.g * s.amplitude
    x = np.array([-1.0, 1.0])
    series = s.pressure_series(x, -0.2, t)
    assert series.shape == (2, t.size)
    assert np.allclose(series[:, 0], s.pressure(x, -0.2).real)


@pytest.mark.parametrize("geom,about", [
    (dict(REF), (0.0, 0.0)),
    (dict(depth=0.6, breadth=0.63, period=1.0, top=0.1, bottom=0.25), (0.1, -0.2)),
])
def test_forces_match_pressure_quadrature(geom, about):
    s = solve(**geom, n_modes=20)
    f = s.forces(about)
    xr, yr = about
    lo, hi = -s.bottom, -s.top
    e = s.b * (1 - 1e-12)

    def p_faces(y):
        return s.pressure(np.full_like(y, -s.b), y) - s.pressure(np.full_like(y, s.b), y)

    def p_horiz(x):
        p = s.pressure(x, np.full_like(x, lo))
        if not s.piercing:
            p = p - s.pressure(x, np.full_like(x, hi))
        return p

    Fx = _gauss_integral(p_faces, lo, hi)
    Fy = _gauss_integral(p_horiz, -e, e)
    M = (_gauss_integral(lambda x: (x - xr) * p_horiz(x), -e, e)
         - _gauss_integral(lambda y: (y - yr) * p_faces(y), lo, hi))
    assert abs(f.Fx - Fx) < 1e-9 * abs(Fx)
    assert abs(f.Fy - Fy) < 1e-9 * abs(Fy)
    assert abs(f.M - M) < 1e-9 * abs(M)


# --------------------------------------------------------------------------
# validation case 1 geometry
# --------------------------------------------------------------------------

def test_case1_probes_and_forces():
    if PROBES_CSV.exists():
        table = np.loadtxt(PROBES_CSV, delimiter=",", skiprows=1)
        assert np.allclose(table[:, 1:], CASE1_PROBES)
    res = case1(n_modes=80)
    s, p = res["solution"], res["|p|"]
    assert s.amplitude == pytest.approx(0.5 * CASE1["height"])
    print("\ncase 1: K_R = %.5f K_T = %.5f" % (res["K_R"], res["K_T"]))
    for i, v in enumerate(p):
        print("  probe %d |p| = %.2f Pa" % (i + 1, v))
    f = res["forces"]
    print("  |Fx| = %.3f N/m |Fy| = %.3f N/m |M| = %.4f N m/m" % (abs(f.Fx), abs(f.Fy), abs(f.M)))
    assert np.all(np.isfinite(res["p"])) and np.isfinite([f.Fx, f.Fy, f.M]).all()
    assert abs(res["K_R"] ** 2 + res["K_T"] ** 2 - 1) < 1e-10
    # upstream face (probes 1-3) sees more than the downstream face (9-7)
    assert p[0] > p[8] and p[1] > p[7] and p[2] > p[6]
    # pressure under the bottom falls from the upstream to the downstream side
    assert p[2] > p[3] > p[4] > p[5]
    # near-standing wave in front of the box: |p| at the SWL close to (1 + K_R) rho g A
    rga = s.rho * s.g * s.amplitude
    assert p[0] == pytest.approx((1 + res["K_R"]) * rga, rel=0.05)
