"""Loads on rigid bodies from their boundary particles (method.md 6.1-6.2)."""
from numba import njit

from .rates import BODY


@njit(cache=True)
def body_loads(x, y, ax, ay, mass, kind, xc, yc, out):
    """out[k] = (Fx, Fy, M) of body k: F = sum_a m_a dv_a/dt|SPH (6.1, gravity excluded),
    M = sum_a (x_a - xc) F_a,y - (y_a - yc) F_a,x about (xc[k], yc[k]), anticlockwise
    positive (per unit width: N/m and N m/m)."""
    out[:, :] = 0.0
    for i in range(x.shape[0]):
        b = kind[i] - BODY
        if b < 0:
            continue
        fx = mass[i] * ax[i]
        fy = mass[i] * ay[i]
        out[b, 0] += fx
        out[b, 1] += fy
        out[b, 2] += (x[i] - xc[b]) * fy - (y[i] - yc[b]) * fx
