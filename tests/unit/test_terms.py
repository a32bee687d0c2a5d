"""Each pair term of the solver (solver/kernels/terms.py) against a hand calculation for two
particles, and the physical facts a pair term must keep: equal and opposite forces, no
dissipation between receding particles, no diffusion of a hydrostatic density profile.

The two particles: i at (0.03, 0.02), j at (0.02, 0.035) (m), h = 0.015 m, water-like
masses and densities; every expected value is written out from docs/method.md 1-5 with
plain floats, not with the functions under test.
"""
import math

import numpy as np
import pytest

from sphtank.solver.kernels import terms
from sphtank.solver.kernels.wendland import constants

H = 0.015
AD, FC = constants(H)
XI, YI, XJ, YJ = 0.03, 0.02, 0.02, 0.035
DX, DY = XI - XJ, YI - YJ
R2 = DX * DX + DY * DY
Q = math.sqrt(R2) / H
ETA2 = 0.01 * H * H


def hand_w(q):
    return 7.0 / (4.0 * math.pi * H * H) * (1 - q / 2) ** 4 * (2 * q + 1)


def hand_f(q):
    """(1/r) dW/dr from differentiating (1.1) by hand: dW/dr = -5 alpha_D q (1 - q/2)^3 / h."""
    return -5.0 * 7.0 / (4.0 * math.pi * H * H) * q * (1 - q / 2) ** 3 / H / (q * H)


def test_the_pair_lies_inside_the_support():
    assert 1.0 < Q < 2.0


def test_kernel_and_its_gradient_by_hand():
    t = terms.kernel_shape(Q)
    assert t == pytest.approx(1 - Q / 2, rel=1e-15)
    assert terms.wendland(t, Q, AD) == pytest.approx(hand_w(Q), rel=1e-13)
    assert terms.wendland_gradient(t, FC) == pytest.approx(hand_f(Q), rel=1e-13)


def test_continuity_of_two_approaching_particles_by_hand():
    """d rho_i/dt = m_j v_ij . grad_i W_ij (3.1): positive when they approach."""
    m_j, vxi, vyi, vxj, vyj = 0.0225, -0.1, 0.2, 0.05, -0.1
    vdotr = (vxi - vxj) * DX + (vyi - vyj) * DY
    assert vdotr < 0  # approaching
    f = terms.wendland_gradient(terms.kernel_shape(Q), FC)
    got = terms.continuity(m_j, f, vdotr)
    assert got == pytest.approx(m_j * vdotr * hand_f(Q), rel=1e-13)
    assert got > 0  # the density rises between particles that close in


def test_pressure_force_of_a_pair_is_equal_and_opposite_and_repulsive():
    """m_i dv_i/dt = -m_i m_j (p_i/rho_i^2 + p_j/rho_j^2) F_ij r_ij (3.2), and the same pair
    seen from j gives minus that: momentum is conserved pair by pair."""
    m_i, m_j = 0.0225, 0.0200
    rho_i, rho_j, p_i, p_j = 1001.0, 1003.0, 140.0, 420.0
    f = terms.wendland_gradient(terms.kernel_shape(Q), FC)
    a_i = -terms.momentum_coefficient(m_j, p_i / rho_i**2, p_j / rho_j**2, 0.0, f) * np.array([DX, DY])
    a_j = -terms.momentum_coefficient(m_i, p_j / rho_j**2, p_i / rho_i**2, 0.0, f) * np.array([-DX, -DY])
    # with viscosity, Pi_ij = Pi_ji: still equal and opposite
    v_i = -terms.momentum_coefficient(m_j, p_i / rho_i**2, p_j / rho_j**2, -0.3, f) * np.array([DX, DY])
    v_j = -terms.momentum_coefficient(m_i, p_j / rho_j**2, p_i / rho_i**2, -0.3, f) * np.array([-DX, -DY])
    np.testing.assert_allclose(m_i * v_i, -m_j * v_j, rtol=1e-13)
    expected = -m_j * (p_i / rho_i**2 + p_j / rho_j**2) * hand_f(Q) * np.array([DX, DY])
    np.testing.assert_allclose(a_i, expected, rtol=1e-13)
    np.testing.assert_allclose(m_i * a_i, -m_j * a_j, rtol=1e-13)
    assert np.dot(a_i, [DX, DY]) > 0  # positive pressure pushes i away from j


def test_artificial_viscosity_by_hand_and_only_between_approaching_particles():
    """Pi_ij = -alpha cbar mu / rhobar with mu = h v.r/(r^2 + eta^2) (3.3-3.5), zero when receding."""
    alpha, c_i, c_j, rho_i, rho_j = 0.01, 14.0, 14.2, 1001.0, 1003.0
    vdotr = -0.003
    mu = terms.viscosity_mu(H, vdotr, R2, ETA2)
    assert mu == pytest.approx(H * vdotr / (R2 + 0.01 * H * H), rel=1e-14)
    pi = -terms.monaghan_viscosity(alpha, c_i, c_j, mu, rho_i, rho_j)
    assert pi == pytest.approx(-alpha * 0.5 * (c_i + c_j) * mu / (0.5 * (rho_i + rho_j)), rel=1e-13)
    assert pi > 0  # a positive pressure-like term: it resists the approach
    receding = terms.viscosity_mu(H, -vdotr, R2, ETA2)
    assert terms.monaghan_viscosity(alpha, c_i, c_j, receding, rho_i, rho_j) == 0.0


def test_xsph_weight_by_hand():
    """eps sum_j (m_j / rhobar_ij) (v_j - v_i) W_ij (3.6): the weight m_j W / rhobar."""
    m_j, rho_i, rho_j = 0.0225, 1001.0, 1003.0
    w = terms.wendland(terms.kernel_shape(Q), Q, AD)
    got = terms.xsph_weight(w, m_j, rho_i, rho_j)
    assert got == pytest.approx(m_j / (0.5 * (rho_i + rho_j)) * hand_w(Q), rel=1e-13)


def test_density_diffusion_by_hand_and_silent_on_a_hydrostatic_profile():
    """delta-SPH (3.7): the share is -(rho_j - rho_i - rho0 g (y_i - y_j)/c0^2) F r^2/(r^2+eta^2) m_j/rho_j;
    a pair whose densities differ exactly by the hydrostatic step diffuses nothing."""
    rho0, g, c0, m_j = 1000.0, 9.81, 14.0, 0.0225
    hydro_c = rho0 * g / c0**2
    f = terms.wendland_gradient(terms.kernel_shape(Q), FC)
    rho_i, rho_j = 1002.0, 1001.0
    got = terms.density_diffusion(rho_i, rho_j, DY, f, R2, ETA2, m_j, hydro_c)
    want = -(rho_j - rho_i - hydro_c * DY) * hand_f(Q) * R2 / (R2 + ETA2) * m_j / rho_j
    assert got == pytest.approx(want, rel=1e-12)
    # j is above i (DY < 0): hydrostatic means rho_j = rho_i + hydro_c * DY
    hydrostatic_j = rho_i + hydro_c * DY
    assert abs(terms.density_diffusion(rho_i, hydrostatic_j, DY, f, R2, ETA2, m_j, hydro_c)) < 1e-12 * abs(want)
    # a denser neighbour raises the density: the diffusion flows down the (dynamic) gradient
    assert terms.density_diffusion(rho_i, rho_i + 1.0, 0.0, f, R2, ETA2, m_j, hydro_c) > 0


def test_the_hydrostatic_gradient_is_the_tait_columns_at_the_particles_density():
    """hydrostatic_gradient (3.7) is d rho / d z of a column at rest under the Tait equation,
    rho g / (dp/d rho), at particle i's density: by a central difference of tait_density,
    at the surface (rho0 g / c0^2) and 0.6 m down, where it is 5 % less; a pair whose
    densities differ by that step diffuses nothing, where rho0 g / c0^2 would diffuse."""
    from sphtank.solver.kernels.eos import tait_density

    rho0, g, gamma, d = 1000.0, 9.81, 7.0, 0.6
    c0 = 10.0 * (g * d) ** 0.5
    b = rho0 * c0**2 / gamma
    hydro_c = rho0 * g / c0**2
    for depth in (0.0, d):
        p = rho0 * g * depth
        rho = tait_density(p, rho0, b, gamma)
        cs = c0 * (rho / rho0) ** (0.5 * (gamma - 1.0))
        dp = 1.0
        drho_dp = (tait_density(p + dp, rho0, b, gamma) - tait_density(p - dp, rho0, b, gamma)) / (2.0 * dp)
        got = terms.hydrostatic_gradient(hydro_c, rho, rho0, c0, cs)
        assert got == pytest.approx(rho * g * drho_dp, rel=1e-7)
    assert got == pytest.approx(0.95 * hydro_c, rel=0.01)  # the bed of a 0.6 m column, c0 = 10 sqrt(g d)
    f = terms.wendland_gradient(terms.kernel_shape(Q), FC)
    j_above = rho + got * DY  # DY < 0: j above i, lighter by the column's own step
    local = terms.density_diffusion(rho, j_above, DY, f, R2, ETA2, 0.0225, got)
    linear = terms.density_diffusion(rho, j_above, DY, f, R2, ETA2, 0.0225, hydro_c)
    assert abs(local) < 1e-10 * abs(linear) and abs(linear) > 0  # round-off of rho ~ 1006 kg/m3


def test_molteni_colagrossi_diffusion_is_the_plain_difference_and_smooths_a_hydrostatic_step():
    """Molteni & Colagrossi (2009) is (3.7) with hydro_c = 0: the plain density difference,
    so the hydrostatic step between two particles at different heights diffuses (the form's
    known defect in a still column, which Fourtakas et al. and Antuono et al. remove)."""
    rho0, g, c0, m_j = 1000.0, 9.81, 14.0, 0.0225
    f = terms.wendland_gradient(terms.kernel_shape(Q), FC)
    rho_i = 1002.0
    hydrostatic_j = rho_i + rho0 * g / c0**2 * DY  # j above i, lighter by the hydrostatic step
    got = terms.density_diffusion(rho_i, hydrostatic_j, DY, f, R2, ETA2, m_j, 0.0)
    want = -(hydrostatic_j - rho_i) * hand_f(Q) * R2 / (R2 + ETA2) * m_j / hydrostatic_j
    assert got == pytest.approx(want, rel=1e-12)
    assert got < 0  # the lighter neighbour above pulls rho_i down: the column would homogenise


def test_renormalised_diffusion_by_hand_and_silent_on_any_linear_density_field():
    """Antuono et al. (2010) (3.8): the share is -(rho_j - rho_i + (1/2)(G_i + G_j) . r_ij)
    F r^2/(r^2+eta^2) m_j/rho_j; for densities on a plane rho = rho_0 + a . r with both
    gradients G = a (a hydrostatic column, or any uniform gradient) it is zero."""
    m_j = 0.0225
    f = terms.wendland_gradient(terms.kernel_shape(Q), FC)
    a = (3.0, -7.0)  # kg/m4
    rho_i = 1002.0
    rho_j = rho_i + a[0] * (XJ - XI) + a[1] * (YJ - YI)
    gdr = 0.5 * ((a[0] + a[0]) * DX + (a[1] + a[1]) * DY)
    assert abs(terms.renormalised_density_diffusion(rho_i, rho_j, gdr, f, R2, ETA2, m_j)) < 1e-12
    got = terms.renormalised_density_diffusion(rho_i, rho_j + 0.5, gdr, f, R2, ETA2, m_j)
    want = -(0.5) * hand_f(Q) * R2 / (R2 + ETA2) * m_j / (rho_j + 0.5)
    assert got == pytest.approx(want, rel=1e-9)
    assert got > 0  # the excess above the plane flows to i


def test_renormalisation_matrix_share_by_hand():
    """-V_j F_ij r_ij (x) r_ij (3.9): with grad_i W = F r_ij and r_j - r_i = -r_ij."""
    v_j = 2.2e-5
    f = terms.wendland_gradient(terms.kernel_shape(Q), FC)
    lxx, lxy, lyy = terms.renormalisation_terms(f, DX, DY, v_j)
    for got, (a, b) in zip((lxx, lxy, lyy), ((DX, DX), (DX, DY), (DY, DY))):
        assert got == pytest.approx(-v_j * hand_f(Q) * a * b, rel=1e-12)
    assert lxx > 0 and lyy > 0  # F < 0: L is positive definite


def test_boundary_pressure_carries_the_neighbours_pressure_along_gravity():
    """p_j + rho_j g . (r_i - r_j) (5.3): a wall particle 1.5 cm below a fluid particle at
    p_j reads p_j + rho_j g 0.015."""
    rho_j, p_j, g = 1001.0, 300.0, -9.81
    got = terms.boundary_pressure(p_j / rho_j**2, rho_j, 0.0, g, 0.0, -0.015)
    assert got == pytest.approx(p_j + rho_j * 9.81 * 0.015, rel=1e-13)
    w = terms.wendland(terms.kernel_shape(Q), Q, AD)
    assert terms.shepard_volume_weight(w, 0.0225, rho_j) == pytest.approx(hand_w(Q) * 0.0225 / rho_j, rel=1e-13)
