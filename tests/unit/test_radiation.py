"""Unit tests of the linear radiation / response solution of a floating rectangle.

SI units, per unit width.  Reference box of the study: depth 0.6 m, breadth
0.4 m, draft 0.105 m (density 700 box of height 0.15 m), mass 42 kg/m,
inertia about the CoG 0.64 kg m^2/m, CoG at y = -0.03 m.
"""

import numpy as np
import pytest

from sphtank.theory import radiation as R
from sphtank.theory.linear_waves import group_speed, piston_height_to_stroke
from sphtank.theory.mei_black import solve as diffraction

RHO, G = 1000.0, 9.81
BOX = dict(depth=0.6, breadth=0.4, draft=0.105)
BODY = dict(mass=42.0, inertia=0.64, cog_y=-0.03)
PERIODS = (0.7, 1.0, 1.4, 3.0)


# --------------------------------------------------------------------------
# matrices
# --------------------------------------------------------------------------

@pytest.mark.parametrize("period", PERIODS)
@pytest.mark.parametrize("axis", [0.0, -0.03, -0.105])
def test_matrices_symmetric_decoupled_psd(period, axis):
    r = R.radiation(**BOX, period=period, n_modes=40, roll_axis_y=axis)
    for m in (r.added_mass, r.damping):
        scale = np.abs(m).max()
        # reciprocity a_13 = a_31 (Green's theorem; exact for this truncated
        # scheme, measured ~1e-14 relative)
        assert abs(m[0, 2] - m[2, 0]) <= 1e-8 * abs(m[0, 2])
        # heave decoupled by symmetry (measured ~1e-17 relative)
        for i, j in ((0, 1), (1, 0), (1, 2), (2, 1)):
            assert abs(m[i, j]) <= 1e-10 * scale
    b = r.damping
    ev = np.linalg.eigvalsh(0.5 * (b + b.T))
    assert ev.min() >= -1e-10 * ev.max()
    assert np.all(np.diag(b) > 0)
    # one antisymmetric outgoing wave only: the sway-roll damping block has
    # rank one, b11 b33 = b13^2
    assert abs(b[0, 0] * b[2, 2] - b[0, 2] ** 2) <= 1e-8 * b[0, 0] * b[2, 2]


@pytest.mark.parametrize("period", PERIODS)
def test_far_field_symmetry_and_common_antisymmetric_phase(period):
    r = R.radiation(**BOX, period=period, n_modes=40, roll_axis_y=-0.03)
    Ap, Am = r.amp_plus, r.amp_minus
    assert abs(Ap[1] - Am[1]) <= 1e-10 * abs(Am[1])          # heave symmetric
    for j in (0, 2):                                         # sway, roll antisymmetric
        assert abs(Ap[j] + Am[j]) <= 1e-10 * abs(Am[j])
    # Newman (1976): all antisymmetric modes radiate with the same phase
    # (mod pi), fixed by the antisymmetric scattering phase
    assert abs((Am[2] * np.conj(Am[0])).imag) <= 1e-10 * abs(Am[2] * Am[0])


# --------------------------------------------------------------------------
# energy and Haskind relations
# --------------------------------------------------------------------------

@pytest.mark.parametrize("period", PERIODS)
@pytest.mark.parametrize("n_modes", [10, 40, 80])
def test_damping_equals_radiated_energy_flux(period, n_modes):
    # mean power (1/2) b_jj |U|^2 = sum over both sides of (1/2) rho g |A|^2 Cg:
    # b_jj = rho g Cg (|A_j^+|^2 + |A_j^-|^2), A per unit velocity (R.7)
    r = R.radiation(**BOX, period=period, n_modes=n_modes, roll_axis_y=-0.03)
    cg = group_speed(period, BOX["depth"], G)
    flux = RHO * G * cg * (np.abs(r.amp_plus) ** 2 + np.abs(r.amp_minus) ** 2)
    np.testing.assert_allclose(np.diag(r.damping), flux, rtol=1e-6)
    # off-diagonal sway-roll term from the cross flux
    b13 = RHO * G * cg * (r.amp_plus[0] * np.conj(r.amp_plus[2])
                          + r.amp_minus[0] * np.conj(r.amp_minus[2])).real
    assert r.damping[0, 2] == pytest.approx(b13, rel=1e-6)


@pytest.mark.parametrize("period", [0.7, 1.0, 1.4])
def test_haskind_relation_same_truncation(period):
    # X_i = -2 rho g Cg A_i^- (R.8) against pressure integration of the
    # diffraction solution; same N: the discrete scheme satisfies Green's
    # theorem, agreement to round-off (measured <= 1.3e-13), roll included,
    # which also confirms mei_black's anticlockwise moment sign.
    for axis in (0.0, -0.03):
        fd = R.exciting_forces(**BOX, period=period, n_modes=40, roll_axis_y=axis)
        fh = R.radiation(**BOX, period=period, n_modes=40, roll_axis_y=axis).haskind_forces()
        np.testing.assert_allclose(fh, fd, rtol=1e-10)


def test_haskind_relation_independent_truncations():
    # radiation at N = 80 against diffraction at N = 160: truncation errors
    # are independent here (measured 1.2e-5 sway, 2.5e-5 heave, 7.6e-5 roll)
    T = 1.0
    fd = R.exciting_forces(**BOX, period=T, n_modes=160, roll_axis_y=-0.03)
    fh = R.exciting_forces(**BOX, period=T, n_modes=80, roll_axis_y=-0.03, method="haskind")
    rel = np.abs(fh - fd) / np.abs(fd)
    assert np.all(rel < 1e-3), rel


def test_exciting_moment_convention_and_long_wave_heave_force():
    f0 = R.exciting_forces(**BOX, period=1.0, roll_axis_y=0.0)
    f1 = R.exciting_forces(**BOX, period=1.0, roll_axis_y=-0.03)
    # anticlockwise M = int x dFy - (y - y_r) dFx  =>  M(y_r) = M(0) + y_r Fx
    assert f1[2] == pytest.approx(f0[2] - 0.03 * f0[0], rel=1e-10)
    assert f1[:2] == pytest.approx(f0[:2], rel=1e-12)
    # very long waves: the heave force is hydrostatic, rho g B per unit amplitude
    fl = R.exciting_forces(**BOX, period=50.0)
    assert abs(fl[1]) == pytest.approx(RHO * G * BOX["breadth"], rel=1e-3)


# --------------------------------------------------------------------------
# response of the floating box
# --------------------------------------------------------------------------

@pytest.mark.parametrize("period", [0.8, 1.0, 1.4, 2.0])
@pytest.mark.parametrize("moored", [False, True])
def test_free_body_conserves_energy(period, moored):
    K = np.diag([500.0, 0.0, 0.0]) if moored else None
    res = R.response(**BOX, period=period, **BODY, stiffness=K, n_modes=40)
    assert abs(res.K_R ** 2 + res.K_T ** 2 - 1.0) < 1e-6
    # the motion does change the scattered field
    fixed = diffraction(BOX["depth"], BOX["breadth"], period, draft=BOX["draft"], n_modes=40)
    assert abs(res.r_total - fixed.r) > 1e-3
    # the impedance equation (R.9) holds
    assert np.allclose(res.matrix @ res.rao, res.forces, rtol=1e-12, atol=0.0)


LONG = dict(depth=0.6, breadth=0.4, draft=0.1)
LONG_BODY = dict(mass=RHO * 0.4 * 0.1, inertia=40.0 * (0.4 ** 2 + 0.2 ** 2) / 12.0, cog_y=0.0)


def test_long_wave_limit():
    errs = {}
    for T in (10.0, 20.0):
        res = R.response(**LONG, period=T, **LONG_BODY, n_modes=40)
        kh = res.k0 * LONG["depth"]
        # heave follows the surface (measured 1.0002 at T = 20 s)
        assert abs(res.heave) == pytest.approx(1.0, rel=0.01)
        # sway follows the horizontal water-particle excursion at the SWL,
        # A cosh(k h)/sinh(k h) = A coth(k h) (-> A/(k h) in shallow water)
        errs[T] = abs(abs(res.sway) * np.tanh(kh) - 1.0)
        # roll follows the wave slope k0 A
        assert abs(res.roll) / res.k0 == pytest.approx(1.0, rel=0.01)
        # phases: heave with the crest, sway and roll a quarter period later
        assert abs(np.angle(res.heave)) < 0.01
        assert np.angle(res.sway) == pytest.approx(0.5 * np.pi, abs=0.01)
    # measured 0.33 % at T = 10 s and 0.08 % at T = 20 s: O((k h)^2)
    assert errs[20.0] < 2e-3 and errs[20.0] < errs[10.0] / 3.0


# --------------------------------------------------------------------------
# natural periods
# --------------------------------------------------------------------------

def test_heave_natural_period_is_fixed_point():
    Tn = R.heave_natural_period(**BOX, mass=BODY["mass"], n_modes=40)
    a = R.radiation(**BOX, period=Tn, n_modes=40).added_mass[1, 1]
    C = R.hydrostatic_stiffness(BOX["breadth"], BOX["draft"], BODY["cog_y"])[1, 1]
    assert Tn == pytest.approx(2 * np.pi * np.sqrt((BODY["mass"] + a) / C), rel=1e-9)
    assert Tn > 2 * np.pi * np.sqrt(BODY["mass"] / C)          # added mass lengthens it
    assert Tn == pytest.approx(0.99707, abs=2e-4)               # regression (N = 40)


def test_roll_natural_period_is_fixed_point():
    Tn = R.roll_natural_period(**BOX, inertia=BODY["inertia"], cog_y=BODY["cog_y"], n_modes=40)
    a = R.radiation(**BOX, period=Tn, n_modes=40, roll_axis_y=BODY["cog_y"]).added_mass[2, 2]
    C = R.hydrostatic_stiffness(BOX["breadth"], BOX["draft"], BODY["cog_y"])[2, 2]
    assert Tn == pytest.approx(2 * np.pi * np.sqrt((BODY["inertia"] + a) / C), rel=1e-9)


def test_hydrostatics_and_mass():
    C = R.hydrostatic_stiffness(0.4, 0.105, -0.03)
    assert C[1, 1] == pytest.approx(RHO * G * 0.4)
    assert C[2, 2] == pytest.approx(RHO * G * (0.4 ** 3 / 12 + 0.4 * 0.105 * (-0.0525 + 0.03)))
    assert np.count_nonzero(C) == 2
    np.testing.assert_array_equal(R.mass_matrix(42.0, 0.64), np.diag([42.0, 42.0, 0.64]))


# --------------------------------------------------------------------------
# convergence and a literature limit
# --------------------------------------------------------------------------

def test_convergence_in_modes():
    c = R.convergence(**BOX, period=1.0, modes=(20, 40, 80), roll_axis_y=-0.03)
    for key, v in c["values"].items():
        # < 1 % change from N = 40 to 80 (measured at most 0.06 %, a_sway_roll)
        assert c["rel_change"][key] < 0.01, key
        d = np.abs(np.diff(v))
        assert d[1] < d[0], key


@pytest.mark.parametrize("period", [1.0, 2.0])
def test_piston_limit_biesel(period):
    # draft -> depth: sway is a full-depth piston on both sides, and the
    # radiated amplitude per unit stroke tends to Biesel's H/S0 (method.md
    # 8.2).  Leakage under the box makes the error ~ 0.8-1.0 (depth-draft)/depth.
    errs = []
    for frac in (0.99, 0.999):
        r = R.radiation(0.6, 0.4, frac * 0.6, period, n_modes=40)
        hs = piston_height_to_stroke(r.k0 * 0.6)
        for A in (r.amp_plus_motion[0], r.amp_minus_motion[0]):
            errs.append(abs(abs(A) / hs - 1.0))
    assert errs[2] < 2e-3 and errs[3] < 2e-3
    assert 5.0 < errs[0] / errs[2] < 20.0
