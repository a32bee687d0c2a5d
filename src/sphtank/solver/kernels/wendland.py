"""Quintic Wendland (C2) kernel in 2D, support 2h (docs/method.md 1.1-1.4): the kernel as a
function of q with its support, over the terms the pair passes inline (terms.py)."""
import math

from numba import njit

from sphtank.solver.kernels import terms

ALPHA_D_2D = 7.0 / (4.0 * math.pi)  # alpha_D h^2 in 2D (1.2)


@njit(cache=True, inline="always")
def w(q, ad):
    """W = alpha_D (1 - q/2)^4 (2q + 1) for q = r/h < 2, else 0   (1.1); ad = alpha_D."""
    if q >= 2.0:
        return 0.0
    return terms.wendland(terms.kernel_shape(q), q, ad)


@njit(cache=True, inline="always")
def f(q, fc):
    """F = (1/r) dW/dr = fc (1 - q/2)^3 with fc = -5 alpha_D / h^2   (1.3-1.4).

    grad_a W_ab = F r_ab with r_ab = r_a - r_b.
    """
    if q >= 2.0:
        return 0.0
    return terms.wendland_gradient(terms.kernel_shape(q), fc)


def constants(h):
    """alpha_D and the gradient factor fc for smoothing length h (m)."""
    ad = ALPHA_D_2D / (h * h)
    return ad, -5.0 * ad / (h * h)
