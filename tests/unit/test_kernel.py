"""Wendland C2 kernel (method.md 1.1-1.4)."""
import numpy as np
import pytest
from scipy import integrate

from sphtank.solver.kernels import wendland


def _lattice_sum(h_over_dx, offset=(0.0, 0.0)):
    dx = 1.0
    h = h_over_dx * dx
    ad, fc = wendland.constants(h)
    r = np.arange(-6, 7) * dx
    X, Y = np.meshgrid(r + offset[0], r + offset[1])
    q = np.hypot(X, Y) / h
    w = np.array([wendland.w(qq, ad) for qq in q.ravel()])
    return w.sum() * dx * dx


def test_normalisation_integral_is_one_within_1e_6():
    h = 0.015
    ad, _ = wendland.constants(h)
    val, _ = integrate.quad(lambda r: 2 * np.pi * r * wendland.w(r / h, ad), 0, 2 * h,
                            epsabs=1e-14, epsrel=1e-13)
    assert abs(val - 1.0) < 1e-6


@pytest.mark.parametrize("h_over_dx", [2.2, 2.5, 3.0])
def test_partition_of_unity_on_lattice_within_1e_3(h_over_dx):
    for off in [(0.0, 0.0), (0.5, 0.5), (0.3, 0.1)]:
        assert abs(_lattice_sum(h_over_dx, off) - 1.0) < 1e-3


def test_partition_of_unity_at_paper_h_within_6e_3():
    # At h = 1.5 dx (the paper's) the lattice sum is 1.0051 at a lattice node: the quintic
    # Wendland kernel is under-resolved by 9 neighbours per direction.  Stated, not hidden.
    for off in [(0.0, 0.0), (0.5, 0.5), (0.3, 0.1)]:
        assert abs(_lattice_sum(1.5, off) - 1.0) < 6e-3


def test_gradient_factor_matches_derivative_of_w():
    h = 0.02
    ad, fc = wendland.constants(h)
    for q in np.linspace(0.05, 1.95, 39):
        r = q * h
        eps = 1e-7 * h
        dwdr = (wendland.w((r + eps) / h, ad) - wendland.w((r - eps) / h, ad)) / (2 * eps)
        assert wendland.f(q, fc) * r == pytest.approx(dwdr, rel=1e-6)


def test_gradient_is_antisymmetric_and_points_to_the_neighbour():
    h = 0.015
    _, fc = wendland.constants(h)
    ri, rj = np.array([0.1, 0.2]), np.array([0.112, 0.207])
    rij = ri - rj
    q = np.linalg.norm(rij) / h
    grad_i = wendland.f(q, fc) * rij
    grad_j = wendland.f(q, fc) * (-rij)
    np.testing.assert_allclose(grad_i, -grad_j, rtol=0, atol=0)
    assert np.dot(grad_i, rj - ri) > 0  # grad_a W_ab points from a to b (dW/dr < 0)


def test_kernel_vanishes_beyond_support():
    ad, fc = wendland.constants(1.0)
    assert wendland.w(2.0, ad) == 0.0 and wendland.f(2.0, fc) == 0.0
    assert wendland.w(1.999, ad) > 0.0
