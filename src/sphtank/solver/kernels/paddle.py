"""Prescribed motion of the paddle's boundary particles."""
import numpy as np
from numba import njit, prange

from sphtank.solver.kinds import PADDLE


@njit(cache=True, parallel=True)
def move_piston(x, vx, x_ref, kind, displacement, velocity):
    """Piston particles: x = x_ref + X(t), vx = U(t)."""
    for i in prange(x.shape[0]):
        if kind[i] == PADDLE:
            x[i] = x_ref[i] + displacement
            vx[i] = velocity


@njit(cache=True, parallel=True)
def move_flap(x, y, vx, vy, x_ref, y_ref, kind, x_hinge, y_hinge, theta, omega):
    """Flap particles above the hinge: rotation by theta (clockwise, top towards +x) about
    (x_hinge, y_hinge); velocity omega x r.  Particles below the hinge stay fixed."""
    c = np.cos(theta)
    s = np.sin(theta)
    for i in prange(x.shape[0]):
        if kind[i] != PADDLE or y_ref[i] < y_hinge:
            continue
        rx = x_ref[i] - x_hinge
        ry = y_ref[i] - y_hinge
        x[i] = x_hinge + rx * c + ry * s
        y[i] = y_hinge - rx * s + ry * c
        vx[i] = omega * (y[i] - y_hinge)
        vy[i] = -omega * (x[i] - x_hinge)
